// The OSMesa backend: each window renders into a buffer owned here, bottom row first.
#include <GL/osmesa.h>

#include <algorithm>
#include <cstddef>

#include "glut/backend_p.hpp"

namespace rastrum::glut {
namespace {

constexpr int kMaxSide = 16384;

class OsmesaSurface final : public Surface {
 public:
  OsmesaSurface(OSMesaContext context, int width, int height)
      : context_(context), width_(width), height_(height) {
    buffer_.resize(std::size_t(width) * std::size_t(height) * 4);
  }
  ~OsmesaSurface() override {
    if (OSMesaGetCurrentContext() == context_) OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
    OSMesaDestroyContext(context_);
  }
  bool make_current() override {
    return OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_) ==
           GL_TRUE;
  }
  bool resize(int width, int height) override {
    if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) return false;
    const bool was_current = OSMesaGetCurrentContext() == context_;
    width_ = width;
    height_ = height;
    buffer_.assign(std::size_t(width) * std::size_t(height) * 4, 0);
    // OSMesa keeps a pointer to the old buffer until the context is bound again.
    return was_current ? make_current() : true;
  }
  bool read_color(std::vector<std::uint8_t>& rgba) override {
    if (OSMesaGetCurrentContext() == context_) glFinish();
    rgba.assign(buffer_.begin(), buffer_.end());
    return true;
  }
  int width() const override { return width_; }
  int height() const override { return height_; }

 private:
  OSMesaContext context_;
  int width_, height_;
  std::vector<std::uint8_t> buffer_;
};

}  // namespace

std::unique_ptr<Surface> create_surface(int width, int height) {
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide) return nullptr;
  // 24 depth, 8 stencil and 16 accumulation bits a component, as rastrum's contexts have.
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 16, nullptr);
  if (!context) return nullptr;
  return std::make_unique<OsmesaSurface>(context, width, height);
}

void release_current() {
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);
}

const char* backend_name() {
  return "osmesa";
}

}  // namespace rastrum::glut
