// OffscreenContext over rastrum's GL (the context API of GL/rastrum.h).
#include <GL/gl.h>
#include <GL/rastrum.h>

#include "render_scene.hpp"

namespace glu_test {

std::unique_ptr<OffscreenContext> OffscreenContext::create(int width, int height,
                                                           std::string& error) {
  std::unique_ptr<OffscreenContext> result(new OffscreenContext());
  RastrumContext* context = rastrumCreateContext(width, height);
  if (!context) {
    error = "rastrumCreateContext refused the context";
    return nullptr;
  }
  result->context_ = context;
  result->width_ = width;
  result->height_ = height;
  if (!rastrumMakeCurrent(context)) {
    error = "rastrumMakeCurrent failed";
    return nullptr;
  }
  return result;
}

OffscreenContext::~OffscreenContext() {
  if (context_) rastrumDestroyContext(static_cast<RastrumContext*>(context_));
}

std::vector<std::uint8_t> OffscreenContext::read_pixels() const {
  glFinish();
  const unsigned char* buffer =
      rastrumGetColorBuffer(static_cast<RastrumContext*>(context_), nullptr, nullptr);
  return std::vector<std::uint8_t>(buffer, buffer + std::size_t(width_) * std::size_t(height_) * 4);
}

// rastrum's GL has no texture objects yet: textured cases are left out of its comparison.
bool OffscreenContext::has_textures() {
  return false;
}

void bind_checkerboard_texture() {}

}  // namespace glu_test
