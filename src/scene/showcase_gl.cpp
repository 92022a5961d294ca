// The showcase's OpenGL 1.x panel: four small programs written against the GL front end
// (rastrum::gl::Context, the same state machine the C API and GLUT drive), each drawn in a
// context of its cell's size and laid over the poster.
#include <GL/gl.h>

#include <array>
#include <cmath>
#include <memory>
#include <vector>

#include "rastrum/gl/context.hpp"
#include "scene/showcase_gl_p.hpp"

namespace rastrum::scene::detail {

namespace {

using gl::Context;

constexpr double kPi = 3.14159265358979323846;

void set_background(Context& c) {
  c.ClearColor(28 / 255.0f, 30 / 255.0f, 40 / 255.0f, 1);
  c.ClearDepth(1);
  c.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void perspective(Context& c, int width, int height, double fovy_deg, double near_val,
                 double far_val) {
  const double top = near_val * std::tan(fovy_deg * kPi / 360);
  const double right = top * double(width) / double(height);
  c.MatrixMode(GL_PROJECTION);
  c.LoadIdentity();
  c.Frustum(-right, right, -top, top, near_val, far_val);
  c.MatrixMode(GL_MODELVIEW);
  c.LoadIdentity();
}

// A box from -1 to 1 on each axis, one normal per face, as a display list's body.
void unit_box(Context& c) {
  static constexpr float kFaces[6][3] = {{1, 0, 0},  {-1, 0, 0}, {0, 1, 0},
                                         {0, -1, 0}, {0, 0, 1},  {0, 0, -1}};
  c.Begin(GL_QUADS);
  for (const auto& n : kFaces) {
    // Two axes across the face, ordered so that the quad winds counter-clockwise.
    const int axis = n[0] != 0 ? 0 : (n[1] != 0 ? 1 : 2);
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    const float s = n[axis];
    c.Normal(n[0], n[1], n[2]);
    const float corners[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
    for (int k = 0; k < 4; ++k) {
      const int at = s > 0 ? k : 3 - k;
      float p[3];
      p[axis] = s;
      p[u] = corners[at][0];
      p[v] = corners[at][1];
      c.Vertex(p[0], p[1], p[2], 1);
    }
  }
  c.End();
}

// (1) A robot arm on the matrix stack: shoulder, elbow and a two-fingered hand, each
// segment the same display list scaled, lit by one light, fading into linear fog.
void robot_arm(Context& c, int width, int height) {
  set_background(c);
  perspective(c, width, height, 40, 1, 30);
  const GLfloat light[4] = {0.4f, 1, 1, 0};
  c.Light(GL_LIGHT0, GL_POSITION, light);
  c.Enable(GL_LIGHTING);
  c.Enable(GL_LIGHT0);
  c.Enable(GL_DEPTH_TEST);
  c.Enable(GL_NORMALIZE);
  c.Enable(GL_COLOR_MATERIAL);
  c.ColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
  const GLfloat fog[4] = {28 / 255.0f, 30 / 255.0f, 40 / 255.0f, 1};
  c.Enable(GL_FOG);
  c.Fog(GL_FOG_MODE, float(GL_LINEAR));
  c.Fog(GL_FOG_START, 8);
  c.Fog(GL_FOG_END, 17);
  c.Fog(GL_FOG_COLOR, fog);
  const GLuint box = c.GenLists(1);
  c.NewList(box, GL_COMPILE);
  unit_box(c);
  c.EndList();
  // A part: the box scaled in the current frame, which it leaves as it was.
  const auto part = [&](float r, float g, float b, double sx, double sy, double sz) {
    c.Color(r, g, b, 1);
    c.PushMatrix();
    c.Scale(sx, sy, sz);
    c.CallList(box);
    c.PopMatrix();
  };
  // The floor: a grid of tiles running into the fog.
  c.Translate(0, -1.5, -9);
  c.Rotate(24, 1, 0, 0);
  for (int i = -6; i <= 6; ++i)
    for (int k = -8; k <= 3; ++k) {
      const float shade = (i + k) % 2 == 0 ? 0.0f : 0.3f;
      c.PushMatrix();
      c.Translate(i, -0.05, k);
      part(0.25f + shade, 0.27f + shade, 0.32f + shade, 0.5, 0.05, 0.5);
      c.PopMatrix();
    }
  // The arm, as the notes' hierarchy: each joint a rotation about z at the end of the
  // segment before, each segment a part centred half its length further on.
  const auto joint = [&](double angle, double half_length) {
    c.Rotate(angle, 0, 0, 1);
    c.Translate(half_length, 0, 0);
  };
  c.Translate(-1.7, 0, 0.5);
  c.Scale(1.15, 1.15, 1.15);
  part(0.5f, 0.5f, 0.55f, 0.7, 0.3, 0.7);  // the base
  c.Rotate(-30, 0, 1, 0);
  c.Translate(0, 0.3, 0);
  joint(65, 1.0);  // shoulder
  part(0.85f, 0.45f, 0.1f, 1.0, 0.25, 0.3);
  c.Translate(1.0, 0, 0);
  joint(-80, 0.8);  // elbow
  part(0.2f, 0.55f, 0.85f, 0.8, 0.2, 0.25);
  c.Translate(0.8, 0, 0);
  for (const double finger : {25.0, -25.0}) {
    c.PushMatrix();
    joint(finger, 0.3);
    part(0.9f, 0.85f, 0.3f, 0.3, 0.06, 0.12);
    c.PopMatrix();
  }
  c.DeleteLists(box, 1);
}

// (2) Blending: a stippled polygon under a fan of antialiased lines of growing width and
// smooth points, all blended with GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA.
void smooth_lines(Context& c, int width, int height) {
  set_background(c);
  c.MatrixMode(GL_PROJECTION);
  c.LoadIdentity();
  c.Ortho(-1.0 * width / height, 1.0 * width / height, -1, 1, -1, 1);
  c.MatrixMode(GL_MODELVIEW);
  c.LoadIdentity();
  std::array<GLubyte, 128> stipple{};
  for (int row = 0; row < 32; ++row)
    for (int byte = 0; byte < 4; ++byte)
      stipple[std::size_t(4 * row + byte)] = ((row / 4) % 2 == 0) ? 0xCC : 0x33;
  c.Enable(GL_POLYGON_STIPPLE);
  c.PolygonStipple(stipple.data());
  c.Color(0.3f, 0.35f, 0.5f, 1);
  c.Begin(GL_POLYGON);
  for (int k = 0; k < 7; ++k) {
    const double a = 2 * kPi * k / 7 + 0.3;
    c.Vertex(float(0.8 * std::cos(a)), float(0.8 * std::sin(a)), 0, 1);
  }
  c.End();
  c.Disable(GL_POLYGON_STIPPLE);
  c.Enable(GL_BLEND);
  c.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  c.Enable(GL_LINE_SMOOTH);
  c.Hint(GL_LINE_SMOOTH_HINT, GL_NICEST);
  constexpr int kLines = 14;
  for (int k = 0; k < kLines; ++k) {
    const double a = kPi * (k + 0.5) / kLines;
    const float t = float(k) / (kLines - 1);
    c.LineWidth(1 + 3 * t);
    c.Begin(GL_LINES);
    c.Color(1, 0.55f + 0.4f * t, 0.2f, 0.9f);
    c.Vertex(0, -0.9f, 0, 1);
    c.Color(0.3f, 0.8f, 1 - 0.5f * t, 0.6f);
    c.Vertex(float(0.95 * std::cos(a) * width / height), float(-0.9 + 1.75 * std::sin(a)), 0, 1);
    c.End();
  }
  c.Enable(GL_POINT_SMOOTH);
  c.PointSize(9);
  c.Begin(GL_POINTS);
  for (int k = 0; k < 9; ++k) {
    c.Color(1, 1, 1, 0.35f + 0.07f * k);
    c.Vertex(float(-1.1 + 0.27 * k), 0.78f, 0, 1);
  }
  c.End();
}

// (3) Polygon offset: a lit solid torus with its wireframe drawn over it, the filled
// faces pushed back so that the lines win the depth test without stitching.
void offset_outlines(Context& c, int width, int height) {
  set_background(c);
  perspective(c, width, height, 35, 1, 20);
  const GLfloat light[4] = {-0.5f, 1, 1, 0};
  const GLfloat white[4] = {1, 1, 1, 1};
  const GLfloat body[4] = {0.55f, 0.2f, 0.6f, 1};
  c.Light(GL_LIGHT0, GL_POSITION, light);
  c.Material(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, body);
  c.Material(GL_FRONT, GL_SPECULAR, white);
  c.Material(GL_FRONT, GL_SHININESS, 40);
  c.Enable(GL_DEPTH_TEST);
  c.Enable(GL_CULL_FACE);
  c.Translate(0, 0, -7.5);
  c.Rotate(60, 1, 0, 0);
  c.Rotate(20, 0, 1, 0);
  constexpr int kRings = 24, kSides = 12;
  constexpr double kMajor = 1.3, kMinor = 0.5;
  const auto vertex = [&](int ring, int side) {
    const double u = 2 * kPi * ring / kRings, v = 2 * kPi * side / kSides;
    const double nx = std::cos(u) * std::cos(v), ny = std::sin(u) * std::cos(v), nz = std::sin(v);
    c.Normal(float(nx), float(ny), float(nz));
    c.Vertex(float(kMajor * std::cos(u) + kMinor * nx), float(kMajor * std::sin(u) + kMinor * ny),
             float(kMinor * nz), 1);
  };
  const auto torus = [&] {
    for (int ring = 0; ring < kRings; ++ring) {
      c.Begin(GL_QUAD_STRIP);
      for (int side = 0; side <= kSides; ++side) {
        vertex(ring + 1, side);
        vertex(ring, side);
      }
      c.End();
    }
  };
  c.Enable(GL_LIGHTING);
  c.Enable(GL_LIGHT0);
  c.Enable(GL_POLYGON_OFFSET_FILL);
  c.PolygonOffset(1, 1);
  c.ShadeModel(GL_SMOOTH);
  torus();
  c.Disable(GL_POLYGON_OFFSET_FILL);
  c.Disable(GL_LIGHTING);
  c.PolygonMode(GL_FRONT_AND_BACK, GL_LINE);
  c.Color(0.95f, 0.9f, 0.6f, 1);
  torus();
}

// A mipmapped checker floor seen in perspective (trilinear filtering), and above it a lit
// torus wearing a sphere-mapped sky, mirrored in the floor where the stencil marks it.
void textured_reflection(Context& c, int width, int height) {
  set_background(c);
  c.ClearStencil(0);
  c.Clear(GL_STENCIL_BUFFER_BIT);
  perspective(c, width, height, 40, 1, 40);
  c.Translate(0, -0.6, -7);
  c.Rotate(24, 1, 0, 0);
  // The floor's checker, each level box-filtered from the one above.
  GLuint names[2];
  c.GenTextures(2, names);
  c.BindTexture(GL_TEXTURE_2D, names[0]);
  int size = 64;
  std::vector<GLubyte> level(std::size_t(size) * std::size_t(size) * 3);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      const bool on = ((i / 8) + (j / 8)) % 2 == 0;
      GLubyte* p = &level[(std::size_t(j) * std::size_t(size) + std::size_t(i)) * 3];
      p[0] = on ? 225 : 70;
      p[1] = on ? 215 : 80;
      p[2] = on ? 190 : 110;
    }
  c.PixelStore(GL_UNPACK_ALIGNMENT, 1);
  for (int k = 0; size >= 1; ++k, size /= 2) {
    c.TexImage(GL_TEXTURE_2D, k, GL_RGB, size, size, 0, GL_RGB, GL_UNSIGNED_BYTE, level.data());
    if (size == 1) break;
    const int half = size / 2;
    std::vector<GLubyte> next(std::size_t(half) * std::size_t(half) * 3);
    for (int j = 0; j < half; ++j)
      for (int i = 0; i < half; ++i)
        for (int ch = 0; ch < 3; ++ch) {
          const auto at = [&](int x, int y) {
            return int(
                level[(std::size_t(y) * std::size_t(size) + std::size_t(x)) * 3 + std::size_t(ch)]);
          };
          next[(std::size_t(j) * std::size_t(half) + std::size_t(i)) * 3 + std::size_t(ch)] =
              GLubyte((at(2 * i, 2 * j) + at(2 * i + 1, 2 * j) + at(2 * i, 2 * j + 1) +
                       at(2 * i + 1, 2 * j + 1) + 2) /
                      4);
        }
    level = std::move(next);
  }
  c.TexParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLfloat(GL_LINEAR_MIPMAP_LINEAR));
  // The torus's sky: blue above the horizon, warm below, with rings.
  c.BindTexture(GL_TEXTURE_2D, names[1]);
  std::vector<GLubyte> sky(32 * 32 * 3);
  for (int j = 0; j < 32; ++j)
    for (int i = 0; i < 32; ++i) {
      const double dx = (i - 15.5) / 16, dy = (j - 15.5) / 16;
      const bool ring = int((dx * dx + dy * dy) * 5) % 2 == 0;
      GLubyte* p = &sky[(std::size_t(j) * 32 + std::size_t(i)) * 3];
      p[0] = GLubyte(j >= 16 ? (ring ? 120 : 90) : (ring ? 240 : 200));
      p[1] = GLubyte(j >= 16 ? (ring ? 180 : 150) : (ring ? 170 : 120));
      p[2] = GLubyte(j >= 16 ? 250 : (ring ? 90 : 60));
    }
  c.TexImage(GL_TEXTURE_2D, 0, GL_RGB, 32, 32, 0, GL_RGB, GL_UNSIGNED_BYTE, sky.data());
  c.TexParameter(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GLfloat(GL_LINEAR));
  const auto floor = [&] {
    c.BindTexture(GL_TEXTURE_2D, names[0]);
    c.Begin(GL_QUADS);
    c.Normal(0, 1, 0);
    c.TexCoord(0, 0, 0, 1);
    c.Vertex(-5, 0, 3, 1);
    c.TexCoord(5, 0, 0, 1);
    c.Vertex(5, 0, 3, 1);
    c.TexCoord(5, 8, 0, 1);
    c.Vertex(5, 0, -13, 1);
    c.TexCoord(0, 8, 0, 1);
    c.Vertex(-5, 0, -13, 1);
    c.End();
  };
  const GLfloat light[4] = {0.4f, 1, 0.7f, 0};
  const auto torus = [&] {
    c.BindTexture(GL_TEXTURE_2D, names[1]);
    c.TexGen(GL_S, GL_TEXTURE_GEN_MODE, GLdouble(GL_SPHERE_MAP));
    c.TexGen(GL_T, GL_TEXTURE_GEN_MODE, GLdouble(GL_SPHERE_MAP));
    c.Enable(GL_TEXTURE_GEN_S);
    c.Enable(GL_TEXTURE_GEN_T);
    c.Enable(GL_LIGHTING);
    c.PushMatrix();
    c.Translate(0, 0.75, -0.5);
    c.Rotate(55, 1, 0, 0);
    constexpr int kRings = 40, kSides = 20;
    constexpr double kMajor = 0.9, kMinor = 0.35;
    for (int ring = 0; ring < kRings; ++ring) {
      c.Begin(GL_QUAD_STRIP);
      for (int side = 0; side <= kSides; ++side) {
        for (int r : {ring + 1, ring}) {
          const double u = 2 * kPi * r / kRings, v = 2 * kPi * side / kSides;
          const double nx = std::cos(u) * std::cos(v), ny = std::sin(u) * std::cos(v),
                       nz = std::sin(v);
          c.Normal(float(nx), float(ny), float(nz));
          c.Vertex(float(kMajor * std::cos(u) + kMinor * nx),
                   float(kMajor * std::sin(u) + kMinor * ny), float(kMinor * nz), 1);
        }
      }
      c.End();
    }
    c.PopMatrix();
    c.Disable(GL_LIGHTING);
    c.Disable(GL_TEXTURE_GEN_S);
    c.Disable(GL_TEXTURE_GEN_T);
  };
  c.Enable(GL_TEXTURE_2D);
  c.Enable(GL_LIGHT0);
  c.Enable(GL_NORMALIZE);
  c.TexEnv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GLfloat(GL_MODULATE));
  // The floor marks the stencil; the mirrored torus is drawn only there.
  c.Enable(GL_STENCIL_TEST);
  c.StencilFunc(GL_ALWAYS, 1, 0xFF);
  c.StencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
  c.ColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
  floor();
  c.ColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  c.StencilFunc(GL_EQUAL, 1, 0xFF);
  c.StencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
  c.Enable(GL_DEPTH_TEST);
  c.PushMatrix();
  c.Scale(1, -1, 1);
  c.Light(GL_LIGHT0, GL_POSITION, light);
  c.FrontFace(GL_CW);
  torus();
  c.FrontFace(GL_CCW);
  c.PopMatrix();
  c.Disable(GL_STENCIL_TEST);
  // The floor over its reflection, then the torus itself.
  c.Light(GL_LIGHT0, GL_POSITION, light);
  c.Enable(GL_BLEND);
  c.BlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  c.Color(1, 1, 1, 0.45f);
  floor();
  c.Disable(GL_BLEND);
  c.Color(1, 1, 1, 1);
  torus();
}

}  // namespace

Status draw_gl_panel(Image& poster, const PixelRect& area) {
  constexpr int kInset = 16, kGap = 12, kCells = 4;
  const int w = int(area.xmax - area.xmin + 1), h = int(area.ymax - area.ymin + 1);
  const int cell_w = (w - 2 * kInset - (kCells - 1) * kGap) / kCells;
  const int cell_h = h - 2 * kInset;
  void (*const programs[kCells])(Context&, int, int) = {robot_arm, smooth_lines, offset_outlines,
                                                        textured_reflection};
  for (int k = 0; k < kCells; ++k) {
    auto context = Context::create(cell_w, cell_h);
    if (!context) return context.error();
    Context& c = **context;
    c.Viewport(0, 0, cell_w, cell_h);
    programs[k](c, cell_w, cell_h);
    c.Finish();
    if (c.GetError() != GL_NO_ERROR) return make_error("showcase: a GL panel program failed");
    const Image& picture = c.framebuffer().color();
    const int x0 = int(area.xmin) + kInset + k * (cell_w + kGap), y0 = int(area.ymin) + kInset;
    for (int j = 0; j < cell_h; ++j)
      for (int i = 0; i < cell_w; ++i) {
        const Rgba8 p = picture.at(i, j);
        poster.at(x0 + i, y0 + j) = {p.r, p.g, p.b, 255};
      }
  }
  return {};
}

}  // namespace rastrum::scene::detail
