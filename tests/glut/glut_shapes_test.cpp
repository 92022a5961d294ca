// Every GLUT shape: silhouette areas against closed forms, faces turned counter-clockwise
// with outward normals (back-face culling under a head-on light), sizes within the
// documented radii, and wire forms that draw edges only.
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "glut/glut_fixture.hpp"

namespace rastrum_glut_test {
namespace {

constexpr int kSide = 256;

class Shapes : public GlutTest {
 protected:
  void SetUp() override {
    GlutTest::SetUp();
    init();
    glutInitDisplayMode(GLUT_RGBA | GLUT_DEPTH);
    glutInitWindowSize(kSide, kSide);
    glutCreateWindow("shapes");
  }
  // An orthographic view of [-half, half]^2, everything drawn white on black.
  void prepare(double half) {
    glViewport(0, 0, kSide, kSide);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-half, half, -half, half, -10, 10);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_LIGHTING);
    glDisable(GL_CULL_FACE);
    glDisable(GL_DEPTH_TEST);
    glColor3f(1, 1, 1);
  }
  // Lit from the viewer: front faces with outward normals are bright, back faces black.
  void light_head_on() {
    const GLfloat none[] = {0, 0, 0, 1}, white[] = {1, 1, 1, 1}, toward_viewer[] = {0, 0, 1, 0};
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_AMBIENT, none);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_POSITION, toward_viewer);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, none);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, white);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
  }
  std::vector<unsigned char> pixels() { return read_color_buffer(kSide, kSide); }
  int lit() {
    const auto rgba = pixels();
    int count = 0;
    for (std::size_t i = 0; i < rgba.size(); i += 4)
      count += rgba[i] > 0;
    return count;
  }
  // The farthest lit pixel centre from the window's centre, in pixels.
  double farthest_lit() {
    const auto rgba = pixels();
    double farthest = 0;
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x < kSide; ++x)
        if (rgba[(std::size_t(y) * kSide + x) * 4] > 0)
          farthest = std::max(farthest, std::hypot(x + 0.5 - kSide / 2.0, y + 0.5 - kSide / 2.0));
    return farthest;
  }
};

struct ShapeCase {
  std::string name;
  double radius;  // every vertex lies within this distance of the origin
  std::function<void()> solid, wire;
  bool closed = true;
  double wire_fraction = 0.6;  // wire pixels at most this fraction of the silhouette
};

std::vector<ShapeCase> shape_cases() {
  const double root3 = std::sqrt(3.0);
  return {
      {"sphere", 0.9, [] { glutSolidSphere(0.9, 24, 12); }, [] { glutWireSphere(0.9, 24, 12); }},
      {"cube", root3 * 0.6, [] { glutSolidCube(1.2); }, [] { glutWireCube(1.2); }},
      {"cone", std::hypot(0.7, 1.2), [] { glutSolidCone(0.7, 1.2, 20, 5); },
       [] { glutWireCone(0.7, 1.2, 20, 5); }},
      {"cylinder", std::hypot(0.6, 1.0), [] { glutSolidCylinder(0.6, 1.0, 20, 4); },
       [] { glutWireCylinder(0.6, 1.0, 20, 4); }},
      {"torus", 1.2, [] { glutSolidTorus(0.3, 0.9, 16, 24); },
       [] { glutWireTorus(0.3, 0.9, 16, 24); }},
      {"tetrahedron", root3, [] { glutSolidTetrahedron(); }, [] { glutWireTetrahedron(); }},
      {"octahedron", 1, [] { glutSolidOctahedron(); }, [] { glutWireOctahedron(); }},
      {"dodecahedron", root3, [] { glutSolidDodecahedron(); }, [] { glutWireDodecahedron(); }},
      {"icosahedron", 1, [] { glutSolidIcosahedron(); }, [] { glutWireIcosahedron(); }},
      {"rhombic dodecahedron", 1, [] { glutSolidRhombicDodecahedron(); },
       [] { glutWireRhombicDodecahedron(); }},
      {"teapot", 1.8 * 0.8, [] { glutSolidTeapot(0.8); }, [] { glutWireTeapot(0.8); }, false, 0.95},
  };
}

void turn() {
  glRotated(35, 1, 0.4, 0);
  glRotated(20, 0, 0, 1);
}

TEST_F(Shapes, SphereSilhouetteIsItsEquatorPolygon) {
  prepare(1);
  const int slices = 64;
  glutSolidSphere(0.8, slices, 32);
  const double r = 0.8 * kSide / 2;
  const double polygon = 0.5 * slices * std::sin(2 * std::numbers::pi / slices) * r * r;
  EXPECT_NEAR(lit(), polygon, 0.004 * polygon);
  EXPECT_NEAR(polygon, std::numbers::pi * r * r, 0.002 * std::numbers::pi * r * r);
}

TEST_F(Shapes, CubeSilhouetteIsTheProjectedSquare) {
  prepare(1);
  glutSolidCube(1);
  EXPECT_EQ(lit(), (kSide / 2) * (kSide / 2));
  prepare(1);
  glutWireCube(1);
  const int outline = lit();
  EXPECT_GT(outline, 4 * (kSide / 2) - 8);
  EXPECT_LT(outline, 4 * (kSide / 2) + 8);
  EXPECT_EQ(pixels()[(std::size_t(kSide / 2) * kSide + kSide / 2) * 4], 0);  // hollow
}

TEST_F(Shapes, ShadedSphereFollowsTheCosineOfItsNormal) {
  prepare(1);
  light_head_on();
  glutSolidSphere(0.8, 96, 48);
  const auto rgba = pixels();
  const double r = 0.8 * kSide / 2;
  for (double fraction : {0.0, 0.3, 0.6, 0.8}) {
    const int x = int(kSide / 2 + fraction * r), y = kSide / 2;
    const double d = std::hypot(x + 0.5 - kSide / 2.0, y + 0.5 - kSide / 2.0) / r;
    const double expected = 255 * std::sqrt(1 - d * d);
    EXPECT_NEAR(rgba[(std::size_t(y) * kSide + x) * 4], expected, 6) << fraction;
  }
}

TEST_F(Shapes, EveryShapeFitsItsRadius) {
  for (const auto& shape : shape_cases()) {
    SCOPED_TRACE(shape.name);
    prepare(2);
    turn();
    shape.solid();
    const double pixels_per_unit = kSide / 4.0;
    EXPECT_GT(lit(), 0);
    EXPECT_LE(farthest_lit(), shape.radius * pixels_per_unit + 1.5);
  }
}

TEST_F(Shapes, FrontFacesTurnCounterClockwiseWithOutwardNormals) {
  for (const auto& shape : shape_cases()) {
    SCOPED_TRACE(shape.name);
    prepare(2);
    turn();
    shape.solid();
    const int silhouette = lit();
    prepare(2);
    light_head_on();
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
    turn();
    shape.solid();
    EXPECT_GE(lit(), (shape.closed ? 0.97 : 0.9) * silhouette);
    if (!shape.closed) continue;
    prepare(2);
    light_head_on();
    glEnable(GL_CULL_FACE);
    glCullFace(GL_FRONT);
    turn();
    shape.solid();
    EXPECT_LE(lit(), 0.03 * silhouette);
  }
}

TEST_F(Shapes, WireShapesDrawEdgesOnly) {
  for (const auto& shape : shape_cases()) {
    SCOPED_TRACE(shape.name);
    prepare(2);
    turn();
    shape.solid();
    const int solid = lit();
    prepare(2);
    turn();
    shape.wire();
    const int wire = lit();
    EXPECT_GT(wire, 0);
    EXPECT_LT(wire, shape.wire_fraction * solid);
  }
}

TEST_F(Shapes, SlicesAndStacksBelowOneDrawNothing) {
  prepare(1);
  glutSolidSphere(0.5, 0, 4);
  glutSolidCone(0.5, 1, 8, 0);
  glutSolidTorus(0.2, 0.5, -1, 8);
  EXPECT_EQ(lit(), 0);
  EXPECT_EQ(glGetError(), GLenum(GL_NO_ERROR));
}

}  // namespace
}  // namespace rastrum_glut_test
