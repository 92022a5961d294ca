#include "render_scene.hpp"

#include <GL/glu.h>

namespace glu_test {

int render_case(const QuadricCase& q) {
  glClearColor(0.1f, 0.1f, 0.15f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glLoadIdentity();
  glTranslated(0.0, 0.0, -3.0);
  glRotated(-55.0, 1.0, 0.0, 0.0);
  glRotated(25.0, 0.0, 0.0, 1.0);
  if (q.shape == Shape::cylinder) glTranslated(0.0, 0.0, -0.4);
  // Normals show through lighting (both sides lit, so inside orientation shows too);
  // without normals the current colour alone.
  if (q.normals != GLU_NONE) {
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightModeli(GL_LIGHT_MODEL_TWO_SIDE, GL_TRUE);
    const GLfloat position[] = {0.6f, 0.8f, 1.0f, 0.0f};
    glLightfv(GL_LIGHT0, GL_POSITION, position);
    const GLfloat diffuse[] = {0.9f, 0.8f, 0.6f, 1.0f};
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    const GLfloat back[] = {0.3f, 0.6f, 0.9f, 1.0f};
    glMaterialfv(GL_BACK, GL_DIFFUSE, back);
  } else {
    glDisable(GL_LIGHTING);
    glColor3f(0.8f, 0.7f, 0.3f);
  }
  glShadeModel(q.normals == GLU_FLAT ? GL_FLAT : GL_SMOOTH);
  if (q.texture) {
    bind_checkerboard_texture();
    glEnable(GL_TEXTURE_2D);
  } else {
    glDisable(GL_TEXTURE_2D);
  }
  // Unlit, culling shows which way the faces wind; lit, the two sides' materials show it.
  if (q.normals == GLU_NONE) {
    glEnable(GL_CULL_FACE);
    glCullFace(GL_BACK);
  } else {
    glDisable(GL_CULL_FACE);
  }
  glPointSize(2.0f);
  // Default normal and texture coordinate, so that a quadric that sends none is drawn the
  // same whatever the previous case left behind.
  glNormal3f(0.0f, 0.0f, 1.0f);
  glTexCoord2f(0.0f, 0.0f);
  const int error = draw_quadric(q);
  glDisable(GL_LIGHTING);
  glDisable(GL_TEXTURE_2D);
  glDisable(GL_CULL_FACE);
  return error;
}

}  // namespace glu_test
