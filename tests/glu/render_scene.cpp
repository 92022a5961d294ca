#include "render_scene.hpp"

#include <GL/glu.h>
#include <GL/osmesa.h>

namespace glu_test {

std::unique_ptr<OffscreenContext> OffscreenContext::create(int width, int height,
                                                           std::string& error) {
  std::unique_ptr<OffscreenContext> result(new OffscreenContext());
  const int attributes[] = {
      OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!context) {
    error = "OSMesa refused the context";
    return nullptr;
  }
  result->context_ = context;
  result->width_ = width;
  result->height_ = height;
  result->buffer_.assign(std::size_t(width) * std::size_t(height) * 4, 0);
  if (!OSMesaMakeCurrent(context, result->buffer_.data(), GL_UNSIGNED_BYTE, width, height)) {
    error = "OSMesaMakeCurrent failed";
    return nullptr;
  }
  return result;
}

OffscreenContext::~OffscreenContext() {
  if (context_) OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

std::vector<std::uint8_t> OffscreenContext::read_pixels() const {
  std::vector<std::uint8_t> pixels(std::size_t(width_) * std::size_t(height_) * 4);
  glFinish();
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width_, height_, GL_RGBA, GL_UNSIGNED_BYTE, pixels.data());
  return pixels;
}

namespace {

void set_checkerboard_texture() {
  static GLuint texture = 0;
  if (texture == 0) {
    GLubyte texels[8 * 8 * 4];
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        GLubyte* t = texels + 4 * (8 * y + x);
        const bool dark = ((x + y) & 1) != 0;
        t[0] = dark ? 40 : 250;
        t[1] = static_cast<GLubyte>(30 * x);
        t[2] = static_cast<GLubyte>(30 * y);
        t[3] = 255;
      }
    glGenTextures(1, &texture);
    glBindTexture(GL_TEXTURE_2D, texture);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
  }
  glBindTexture(GL_TEXTURE_2D, texture);
}

}  // namespace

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
    set_checkerboard_texture();
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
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
