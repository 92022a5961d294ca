// GLU's quadrics through rastrum's GL front end (librastrum-glu.so over librastrum-gl.so):
// a sphere, a cone (a cylinder with a zero top radius), a disk with a hole and a partial
// disk, each in the four draw styles GLU_FILL, GLU_LINE, GLU_POINT and GLU_SILHOUETTE,
// lit with smooth normals. Writes PATH (default glu-quadrics.png).
#include <GL/glu.h>
#include <GL/rastrum.h>

#include <cstdio>
#include <string>

#include "rastrum/core/image.hpp"
#include "rastrum/io/png.hpp"

namespace {

constexpr int kCell = 160;
constexpr int kColumns = 4;
constexpr int kRows = 4;

void set_up_lighting() {
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
  const GLfloat position[] = {0.5f, 0.7f, 1.0f, 0.0f};
  const GLfloat white[] = {1.0f, 1.0f, 1.0f, 1.0f};
  glLightfv(GL_LIGHT0, GL_POSITION, position);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  const GLfloat front[] = {0.85f, 0.62f, 0.25f, 1.0f};
  const GLfloat back[] = {0.25f, 0.5f, 0.85f, 1.0f};
  const GLfloat shine[] = {0.4f, 0.4f, 0.4f, 1.0f};
  glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, front);
  glMaterialfv(GL_BACK, GL_AMBIENT_AND_DIFFUSE, back);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, shine);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 24.0f);
}

void draw_shape(GLUquadric* quadric, int row) {
  switch (row) {
    case 0:
      gluSphere(quadric, 0.8, 20, 14);
      break;
    case 1:
      glTranslated(0.0, 0.0, -0.6);
      gluCylinder(quadric, 0.7, 0.0, 1.3, 20, 5);
      break;
    case 2:
      gluDisk(quadric, 0.3, 0.9, 20, 4);
      break;
    default:
      gluPartialDisk(quadric, 0.2, 0.9, 16, 3, 30.0, 250.0);
      break;
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "glu-quadrics.png";
  const int width = kColumns * kCell, height = kRows * kCell;
  RastrumContext* context = rastrumCreateContext(width, height);
  if (!context || !rastrumMakeCurrent(context)) {
    std::fprintf(stderr, "glu_quadrics: no GL context\n");
    return 1;
  }
  glClearColor(0.09f, 0.1f, 0.13f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glPointSize(2.0f);
  set_up_lighting();

  GLUquadric* quadric = gluNewQuadric();
  if (!quadric) return 1;
  gluQuadricNormals(quadric, GLU_SMOOTH);
  const GLenum styles[kColumns] = {GLU_FILL, GLU_LINE, GLU_POINT, GLU_SILHOUETTE};
  for (int row = 0; row < kRows; ++row)
    for (int column = 0; column < kColumns; ++column) {
      // Row 0 at the top of the picture; GL's window origin is at the bottom.
      glViewport(column * kCell, (kRows - 1 - row) * kCell, kCell, kCell);
      glMatrixMode(GL_PROJECTION);
      glLoadIdentity();
      gluPerspective(35.0, 1.0, 1.0, 10.0);
      glMatrixMode(GL_MODELVIEW);
      glLoadIdentity();
      gluLookAt(0.0, -2.6, 2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0);
      gluQuadricDrawStyle(quadric, styles[column]);
      draw_shape(quadric, row);
    }
  gluDeleteQuadric(quadric);
  glFinish();

  int buffer_width = 0, buffer_height = 0;
  const unsigned char* pixels = rastrumGetColorBuffer(context, &buffer_width, &buffer_height);
  auto image = rastrum::Image::create(buffer_width, buffer_height);
  if (!pixels || !image) return 1;
  for (int y = 0; y < buffer_height; ++y)
    for (int x = 0; x < buffer_width; ++x) {
      const unsigned char* p = pixels + 4 * (std::size_t(y) * buffer_width + x);
      image->at(x, y) = rastrum::Rgba8{p[0], p[1], p[2], 255};
    }
  rastrumDestroyContext(context);
  const rastrum::Status written = rastrum::io::write_png(*image, path);
  if (!written) {
    std::fprintf(stderr, "glu_quadrics: %s\n", written.message().c_str());
    return 1;
  }
  return 0;
}
