// The rastrum backend: windows are contexts of rastrum's own GL (GL/rastrum.h).
#include <GL/rastrum.h>

#include <cstddef>
#include <cstdlib>
#include <cstring>

#include "glut/backend_p.hpp"

namespace rastrum::glut {
namespace {

// RASTRUM_GLUT_THREADS, checked by the configuration before any window exists.
int configured_threads() {
  const char* text = std::getenv("RASTRUM_GLUT_THREADS");
  return text ? std::atoi(text) : 1;
}

class RastrumSurface final : public Surface {
 public:
  explicit RastrumSurface(RastrumContext* context) : context_(context) {}
  ~RastrumSurface() override {
    if (rastrumGetCurrentContext() == context_) rastrumMakeCurrent(nullptr);
    rastrumDestroyContext(context_);
  }
  bool make_current() override { return rastrumMakeCurrent(context_) == 1; }
  bool resize(int width, int height) override {
    return rastrumResizeContext(context_, width, height) == 1;
  }
  bool read_color(std::vector<std::uint8_t>& rgba) override {
    if (rastrumGetCurrentContext() == context_) glFinish();
    int width = 0, height = 0;
    const unsigned char* pixels = rastrumGetColorBuffer(context_, &width, &height);
    if (!pixels) return false;
    rgba.assign(pixels, pixels + std::size_t(width) * std::size_t(height) * 4);
    return true;
  }
  int width() const override {
    int width = 0, height = 0;
    rastrumGetColorBuffer(context_, &width, &height);
    return width;
  }
  int height() const override {
    int width = 0, height = 0;
    rastrumGetColorBuffer(context_, &width, &height);
    return height;
  }

 private:
  RastrumContext* context_;
};

}  // namespace

std::unique_ptr<Surface> create_surface(int width, int height) {
  RastrumContext* context = rastrumCreateContext(width, height);
  if (!context) return nullptr;
  rastrumSetThreads(context, configured_threads());
  return std::make_unique<RastrumSurface>(context);
}

void release_current() {
  rastrumMakeCurrent(nullptr);
}

const char* backend_name() {
  return "rastrum";
}

}  // namespace rastrum::glut
