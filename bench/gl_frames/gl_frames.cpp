// Frames drawn through the OpenGL 1.x C API, built twice from this one source: against
// rastrum's GL/gl.h and librastrum-gl (rastrum_gl_frames), and against Mesa's OSMesa
// (mesa_gl_frames, with RASTRUM_FRAMES_OSMESA). The benchmark (bench_gl.cpp) starts each as
// a child process and times its frames; see child_process.hpp for the protocol.
//
// Usage: PROGRAM gears|w1|w3|texquads|texlit THREADS [small]
//   gears: the classic three lit gears, each a display list, rotating 2 degrees a frame,
//          1024 x 1024 (256 x 256 with `small`).
//   w1, w3: workloads.md's W1 (glDrawArrays of 100,000 flat triangles from client arrays)
//          and W3 (glDrawElements of the lit 1,000,000-triangle sphere), 1024 x 1024 (W1
//          with a tenth of its triangles and W3 with a coarse sphere with `small`).
//   texquads: eight full-window quads of a bilinearly filtered 256 x 256 texture a frame,
//          1024 x 1024; texlit: W3's lit sphere with a trilinear-filtered texture.
// THREADS: rastrum's rasterizer threads; Mesa takes LP_NUM_THREADS from the environment.
#include <GL/gl.h>

#ifdef RASTRUM_FRAMES_OSMESA
#include <GL/osmesa.h>
#else
#include <GL/rastrum.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "workloads.hpp"

namespace {

using rastrum_bench::kPi;

// ---- Gears ------------------------------------------------------------------------------

// One gear: `teeth` teeth of depth `tooth_depth` on a ring from `inner` to `outer` radius,
// `width` thick, centred on z = 0, in the xy plane. Flat-shaded faces, a smooth inner
// cylinder.
void gear(float inner, float outer, float width, int teeth, float tooth_depth) {
  const float r0 = inner, r1 = outer - tooth_depth / 2, r2 = outer + tooth_depth / 2;
  const float step = float(2 * kPi / teeth), quarter = step / 4;
  const float hw = width / 2;
  auto cs = [](float a) { return std::cos(a); };
  auto sn = [](float a) { return std::sin(a); };

  glShadeModel(GL_FLAT);
  // Front and back rings between the inner radius and the teeth's roots.
  for (const float z : {hw, -hw}) {
    glNormal3f(0, 0, z > 0 ? 1.0f : -1.0f);
    glBegin(GL_QUAD_STRIP);
    for (int i = 0; i <= teeth; ++i) {
      const float a = float(i) * step;
      if (z > 0) {
        glVertex3f(r0 * cs(a), r0 * sn(a), z);
        glVertex3f(r1 * cs(a), r1 * sn(a), z);
        if (i < teeth) {
          glVertex3f(r0 * cs(a), r0 * sn(a), z);
          glVertex3f(r1 * cs(a + 3 * quarter), r1 * sn(a + 3 * quarter), z);
        }
      } else {
        glVertex3f(r1 * cs(a), r1 * sn(a), z);
        glVertex3f(r0 * cs(a), r0 * sn(a), z);
        if (i < teeth) {
          glVertex3f(r1 * cs(a + 3 * quarter), r1 * sn(a + 3 * quarter), z);
          glVertex3f(r0 * cs(a), r0 * sn(a), z);
        }
      }
    }
    glEnd();
    // The teeth's front and back faces.
    glBegin(GL_QUADS);
    for (int i = 0; i < teeth; ++i) {
      const float a = float(i) * step;
      const float pts[4][2] = {{r1 * cs(a), r1 * sn(a)},
                               {r2 * cs(a + quarter), r2 * sn(a + quarter)},
                               {r2 * cs(a + 2 * quarter), r2 * sn(a + 2 * quarter)},
                               {r1 * cs(a + 3 * quarter), r1 * sn(a + 3 * quarter)}};
      for (int k = 0; k < 4; ++k) {
        const int v = z > 0 ? k : 3 - k;  // counter-clockwise seen from outside
        glVertex3f(pts[v][0], pts[v][1], z);
      }
    }
    glEnd();
  }
  // The teeth's outward faces: each face's own normal.
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i < teeth; ++i) {
    const float a = float(i) * step;
    const float angles[4] = {a, a + quarter, a + 2 * quarter, a + 3 * quarter};
    const float radii[4] = {r1, r2, r2, r1};
    for (int k = 0; k < 4; ++k) {
      const float x = radii[k] * cs(angles[k]), y = radii[k] * sn(angles[k]);
      if (k == 0 || k == 2) {
        // The face from this corner to the next: its outward normal.
        const float nx = radii[k + 1] * cs(angles[k + 1]) - x;
        const float ny = radii[k + 1] * sn(angles[k + 1]) - y;
        glNormal3f(ny, -nx, 0);
      } else {
        glNormal3f(cs(angles[k]), sn(angles[k]), 0);  // the tooth's top or the root
      }
      glVertex3f(x, y, hw);
      glVertex3f(x, y, -hw);
    }
  }
  glVertex3f(r1, 0, hw);
  glVertex3f(r1, 0, -hw);
  glEnd();

  glShadeModel(GL_SMOOTH);
  // The inner cylinder, facing the axis.
  glBegin(GL_QUAD_STRIP);
  for (int i = 0; i <= teeth; ++i) {
    const float a = float(i) * step;
    glNormal3f(-cs(a), -sn(a), 0);
    glVertex3f(r0 * cs(a), r0 * sn(a), -hw);
    glVertex3f(r0 * cs(a), r0 * sn(a), hw);
  }
  glEnd();
}

struct Gears {
  GLuint lists[3] = {0, 0, 0};
  float angle = 0;

  void setup(int width, int height) {
    const GLfloat light_position[4] = {5, 5, 10, 0};
    const GLfloat red[4] = {0.8f, 0.1f, 0, 1}, green[4] = {0, 0.8f, 0.2f, 1},
                  blue[4] = {0.2f, 0.2f, 1, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glEnable(GL_CULL_FACE);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    const GLuint base = glGenLists(3);
    const struct {
      const GLfloat* color;
      float inner, outer, width;
      int teeth;
    } spec[3] = {
        {red, 1.0f, 4.0f, 1.0f, 20}, {green, 0.5f, 2.0f, 2.0f, 10}, {blue, 1.3f, 2.0f, 0.5f, 10}};
    for (int g = 0; g < 3; ++g) {
      lists[g] = base + GLuint(g);
      glNewList(lists[g], GL_COMPILE);
      glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, spec[g].color);
      gear(spec[g].inner, spec[g].outer, spec[g].width, spec[g].teeth, 0.7f);
      glEndList();
    }
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double aspect = double(height) / double(width);
    glFrustum(-1, 1, -aspect, aspect, 5, 60);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0, 0, -40);
  }

  void frame() {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(20, 1, 0, 0);
    glRotatef(30, 0, 1, 0);
    const float placement[3][3] = {{-3, -2, 1}, {3.1f, -2, -2}, {-3.1f, 4.2f, -2}};
    const float spin[3] = {angle, -2 * angle - 9, -2 * angle - 25};
    for (int g = 0; g < 3; ++g) {
      glPushMatrix();
      glTranslatef(placement[g][0], placement[g][1], 0);
      glRotatef(spin[g], 0, 0, 1);
      glCallList(lists[g]);
      glPopMatrix();
    }
    glPopMatrix();
    glFinish();
    angle += 2;
  }
};

// ---- W1 and W3 ----------------------------------------------------------------------------

struct W1 {
  std::vector<float> positions;
  std::vector<GLubyte> colors;
  GLsizei vertices = 0;

  void setup(int width, int height, bool small) {
    auto triangles = rastrum_bench::w1_triangles();
    if (small) triangles.resize(triangles.size() / 10);
    for (const auto& t : triangles) {
      for (const auto& p : t.v) {
        positions.insert(positions.end(), {float(p.x), float(p.y)});
        colors.insert(colors.end(), {t.color.r, t.color.g, t.color.b, 255});
      }
    }
    vertices = GLsizei(positions.size() / 2);
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, rastrum_bench::kTargetSize, 0, rastrum_bench::kTargetSize, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, positions.data());
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, colors.data());
  }
  void frame() {
    glClear(GL_COLOR_BUFFER_BIT);
    glDrawArrays(GL_TRIANGLES, 0, vertices);
    glFinish();
  }
};

struct W3 {
  rastrum_bench::IndexedMesh mesh;
  std::vector<GLuint> indices;

  void setup(int width, int height, bool small) {
    mesh = small ? rastrum_bench::w3_sphere(100, 51) : rastrum_bench::w3_sphere();
    indices.assign(mesh.indices.begin(), mesh.indices.end());
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    const double t = std::tan(22.5 * kPi / 180);
    glFrustum(-t, t, -t, t, 1, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    const GLfloat black[4] = {0, 0, 0, 1};
    const GLfloat p0[4] = {1, 1, 1, 0}, d0[4] = {0.8f, 0.8f, 0.8f, 1}, s0[4] = {1, 1, 1, 1};
    const GLfloat p1[4] = {-1, 0.5f, 0.5f, 0}, d1[4] = {0.3f, 0.3f, 0.6f, 1},
                  s1[4] = {0.5f, 0.5f, 0.5f, 1};
    glLightfv(GL_LIGHT0, GL_POSITION, p0);
    glLightfv(GL_LIGHT0, GL_AMBIENT, black);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, d0);
    glLightfv(GL_LIGHT0, GL_SPECULAR, s0);
    glLightfv(GL_LIGHT1, GL_POSITION, p1);
    glLightfv(GL_LIGHT1, GL_AMBIENT, black);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, d1);
    glLightfv(GL_LIGHT1, GL_SPECULAR, s1);
    const GLfloat ma[4] = {0.2f, 0.2f, 0.2f, 1}, md[4] = {0.8f, 0.3f, 0.3f, 1},
                  ms[4] = {1, 1, 1, 1};
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ma);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, md);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, ms);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 32);
    glTranslatef(0, 0, -3);
    glRotatef(20, 1, 0, 0);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, mesh.positions.data());
    glNormalPointer(GL_FLOAT, 0, mesh.positions.data());  // a unit sphere: normal = position
  }
  void frame() {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDrawElements(GL_TRIANGLES, GLsizei(indices.size()), GL_UNSIGNED_INT, indices.data());
    glFinish();
  }
};

// ---- Textures ------------------------------------------------------------------------------

// A 256 x 256 RGBA texture of smooth gradients and a checker, with its mipmap chain (box
// filtered by hand: the frames program uses GL alone).
std::vector<std::vector<GLubyte>> texture_levels() {
  std::vector<std::vector<GLubyte>> levels;
  int size = 256;
  std::vector<GLubyte> base(std::size_t(size) * size * 4);
  for (int j = 0; j < size; ++j)
    for (int i = 0; i < size; ++i) {
      GLubyte* p = &base[(std::size_t(j) * size + i) * 4];
      const bool on = ((i / 32) + (j / 32)) % 2 == 0;
      p[0] = GLubyte(on ? i : 255 - i);
      p[1] = GLubyte(j);
      p[2] = GLubyte(on ? 200 : 60);
      p[3] = 255;
    }
  levels.push_back(base);
  while (size > 1) {
    const int half = size / 2;
    const std::vector<GLubyte>& from = levels.back();
    std::vector<GLubyte> next(std::size_t(half) * half * 4);
    for (int j = 0; j < half; ++j)
      for (int i = 0; i < half; ++i)
        for (int c = 0; c < 4; ++c) {
          const auto at = [&](int x, int y) {
            return int(from[(std::size_t(y) * size + x) * 4 + c]);
          };
          next[(std::size_t(j) * half + i) * 4 + c] =
              GLubyte((at(2 * i, 2 * j) + at(2 * i + 1, 2 * j) + at(2 * i, 2 * j + 1) +
                       at(2 * i + 1, 2 * j + 1) + 2) /
                      4);
        }
    levels.push_back(std::move(next));
    size = half;
  }
  return levels;
}

void upload_texture(bool mipmapped) {
  const auto levels = texture_levels();
  GLuint name = 0;
  glGenTextures(1, &name);
  glBindTexture(GL_TEXTURE_2D, name);
  int size = 256;
  for (std::size_t k = 0; k < (mipmapped ? levels.size() : 1); ++k, size /= 2) {
    glTexImage2D(GL_TEXTURE_2D, GLint(k), GL_RGBA, size, size, 0, GL_RGBA, GL_UNSIGNED_BYTE,
                 levels[k].data());
  }
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                  mipmapped ? GL_LINEAR_MIPMAP_LINEAR : GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glEnable(GL_TEXTURE_2D);
}

// Full-window quads of a bilinearly filtered texture, magnified about 3 times and rotated
// a little (so that every pixel blends four texels), kTexQuads a frame.
inline constexpr int kTexQuads = 8;
struct TexQuads {
  void setup(int width, int height) {
    glViewport(0, 0, width, height);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 1, 0, 1, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    upload_texture(false);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  }
  void frame() {
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_QUADS);
    for (int k = 0; k < kTexQuads; ++k) {
      const float o = 0.01f * float(k);
      glColor3f(1, 1, 1);
      glTexCoord2f(o, 0.05f);
      glVertex2f(0, 0);
      glTexCoord2f(1.3f + o, 0.1f);
      glVertex2f(1, 0);
      glTexCoord2f(1.25f + o, 1.4f);
      glVertex2f(1, 1);
      glTexCoord2f(o - 0.05f, 1.35f);
      glVertex2f(0, 1);
    }
    glEnd();
    glFinish();
  }
};

// W3's lit sphere with a trilinear-filtered texture modulating its lit colour.
struct TexLit {
  W3 w3;
  std::vector<float> texcoords;
  void setup(int width, int height, bool small) {
    w3.setup(width, height, small);
    const auto& p = w3.mesh.positions;
    for (std::size_t k = 0; k + 2 < p.size(); k += 3) {
      const double u = std::atan2(double(p[k + 2]), double(p[k])) / (2 * kPi) + 0.5;
      const double v = std::acos(std::clamp(double(p[k + 1]), -1.0, 1.0)) / kPi;
      texcoords.insert(texcoords.end(), {float(4 * u), float(2 * v)});
    }
    glEnableClientState(GL_TEXTURE_COORD_ARRAY);
    glTexCoordPointer(2, GL_FLOAT, 0, texcoords.data());
    upload_texture(true);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
  }
  void frame() { w3.frame(); }
};

// ---- Contexts -----------------------------------------------------------------------------

struct Target {
  int width = 0, height = 0;
#ifdef RASTRUM_FRAMES_OSMESA
  OSMesaContext context = nullptr;
  std::vector<GLubyte> buffer;
#else
  RastrumContext* context = nullptr;
#endif

  std::string create(int w, int h, int threads) {
    width = w;
    height = h;
#ifdef RASTRUM_FRAMES_OSMESA
    (void)threads;
    context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, nullptr);
    if (context == nullptr) return "OSMesaCreateContextExt failed";
    buffer.resize(std::size_t(w) * std::size_t(h) * 4);
    if (!OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, w, h)) {
      return "OSMesaMakeCurrent failed";
    }
#else
    context = rastrumCreateContext(w, h);
    if (context == nullptr) return "rastrumCreateContext failed";
    if (!rastrumMakeCurrent(context)) return "rastrumMakeCurrent failed";
    if (!rastrumSetThreads(context, threads)) return "rastrumSetThreads failed";
#endif
    return {};
  }
  std::vector<std::uint8_t> pixels() const {
#ifdef RASTRUM_FRAMES_OSMESA
    return {buffer.begin(), buffer.end()};  // OSMesa's rows are bottom to top, as GL's
#else
    int w = 0, h = 0;
    const unsigned char* p = rastrumGetColorBuffer(context, &w, &h);
    return {p, p + std::size_t(w) * std::size_t(h) * 4};
#endif
  }
  std::string renderer() const {
    const GLubyte* r = glGetString(GL_RENDERER);
    return r != nullptr ? reinterpret_cast<const char*>(r) : "unknown";
  }
};

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::fprintf(stderr, "usage: %s gears|w1|w3|texquads|texlit THREADS [small]\n", argv[0]);
    return 2;
  }
  const std::string workload = argv[1];
  const int threads = std::atoi(argv[2]);
  const bool small = argc == 4 && std::strcmp(argv[3], "small") == 0;
  const int side = workload == "gears" && small ? 256 : rastrum_bench::kTargetSize;
  Target target;
  Gears gears;
  W1 w1;
  W3 w3;
  TexQuads texquads;
  TexLit texlit;
  std::string renderer;
  const auto frame = [&]() -> std::string {
    if (workload == "gears") {
      gears.frame();
    } else if (workload == "w1") {
      w1.frame();
    } else if (workload == "texquads") {
      texquads.frame();
    } else if (workload == "texlit") {
      texlit.frame();
    } else {
      w3.frame();
    }
    const GLenum e = glGetError();
    return e == GL_NO_ERROR ? std::string() : "GL error " + std::to_string(e);
  };
  const auto setup = [&]() -> std::string {
    if (workload != "gears" && workload != "w1" && workload != "w3" && workload != "texquads" &&
        workload != "texlit") {
      return "unknown workload " + workload;
    }
    if (std::string e = target.create(side, side, threads); !e.empty()) return e;
    renderer = target.renderer();
    glClearColor(0, 0, 0, 1);
    if (workload == "gears") {
      gears.setup(side, side);
    } else if (workload == "w1") {
      w1.setup(side, side, small);
    } else if (workload == "texquads") {
      texquads.setup(side, side);
    } else if (workload == "texlit") {
      texlit.setup(side, side, small);
    } else {
      w3.setup(side, side, small);
    }
    return frame();  // one frame untimed: llvmpipe compiles its shaders on the first draw
  };
  return rastrum_bench::serve_frames(renderer, setup, frame, [&] { return target.pixels(); });
}
