// OffscreenContext over Mesa's OSMesa.
#include <GL/osmesa.h>

#include "render_scene.hpp"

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

bool OffscreenContext::has_textures() {
  return true;
}

void bind_checkerboard_texture() {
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
  glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
}

}  // namespace glu_test
