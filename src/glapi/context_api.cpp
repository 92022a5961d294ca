// The context C API of GL/rastrum.h over rastrum::gl::Context.
#include <GL/rastrum.h>

#include <memory>
#include <new>

#include "glapi/current_p.hpp"
#include "rastrum/core/image.hpp"

struct RastrumContext {
  std::unique_ptr<rastrum::gl::Context> context;
};

namespace {

// Initial-exec TLS, as Mesa uses for its current context: one load from the thread pointer
// instead of a __tls_get_addr call on every gl* entry point.
[[gnu::tls_model("initial-exec")]] constinit thread_local RastrumContext* t_current = nullptr;

bool size_in_range(int width, int height) {
  return width >= 1 && height >= 1 && width <= rastrum::kMaxImageSide &&
         height <= rastrum::kMaxImageSide;
}

}  // namespace

namespace rastrum::glapi {

rastrum::gl::Context* current_context() {
  return t_current != nullptr ? t_current->context.get() : nullptr;
}

}  // namespace rastrum::glapi

// The library is C to its callers: nothing may throw through these functions, so an
// allocation failure becomes a NULL or a 0.
extern "C" {

RastrumContext* rastrumCreateContext(int width, int height) {
  if (!size_in_range(width, height)) return nullptr;
  try {
    auto created = rastrum::gl::Context::create(width, height);
    if (!created.ok()) return nullptr;
    auto* handle = new RastrumContext{std::move(created.value())};
    return handle;
  } catch (const std::bad_alloc&) {
    return nullptr;
  }
}

void rastrumDestroyContext(RastrumContext* context) {
  if (context == nullptr) return;
  if (t_current == context) t_current = nullptr;
  delete context;
}

int rastrumMakeCurrent(RastrumContext* context) {
  t_current = context;
  return 1;
}

RastrumContext* rastrumGetCurrentContext(void) {
  return t_current;
}

int rastrumResizeContext(RastrumContext* context, int width, int height) {
  if (context == nullptr || !size_in_range(width, height)) return 0;
  try {
    return context->context->resize(width, height).ok() ? 1 : 0;
  } catch (const std::bad_alloc&) {
    return 0;
  }
}

const unsigned char* rastrumGetColorBuffer(RastrumContext* context, int* width, int* height) {
  if (context == nullptr) return nullptr;
  const rastrum::Image& color = context->context->framebuffer().color();
  if (width != nullptr) *width = color.width();
  if (height != nullptr) *height = color.height();
  // Rgba8 is four bytes r, g, b, a and rows are stored bottom to top without padding, which
  // is exactly the layout the header promises.
  static_assert(sizeof(rastrum::Rgba8) == 4);
  return reinterpret_cast<const unsigned char*>(color.pixels().data());
}

int rastrumSetThreads(RastrumContext* context, int threads) {
  if (context == nullptr || threads < 0) return 0;
  try {
    return context->context->set_threads(threads).ok() ? 1 : 0;
  } catch (const std::bad_alloc&) {
    return 0;
  }
}

}  // extern "C"
