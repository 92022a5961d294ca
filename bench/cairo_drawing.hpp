// The cairo anchor's target, shared by the benchmark files: an ARGB32 image surface of the
// workloads' size with antialiasing off, and cairo's drawing of the W4 polygon.
#pragma once

#ifdef RASTRUM_HAVE_CAIRO
#include <cairo.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include "harness.hpp"
#include "workloads.hpp"

namespace rastrum_bench {

class CairoDrawing : public Drawing {
 public:
  CairoDrawing()
      : surface_(cairo_image_surface_create(CAIRO_FORMAT_ARGB32, kTargetSize, kTargetSize)),
        cr_(cairo_create(surface_)) {
    cairo_set_antialias(cr_, CAIRO_ANTIALIAS_NONE);
  }
  ~CairoDrawing() override {
    cairo_destroy(cr_);
    cairo_surface_destroy(surface_);
  }
  CairoDrawing(const CairoDrawing&) = delete;
  CairoDrawing& operator=(const CairoDrawing&) = delete;

  std::uint64_t coverage() const override {
    cairo_surface_flush(surface_);
    const unsigned char* data = cairo_image_surface_get_data(surface_);
    const int stride = cairo_image_surface_get_stride(surface_);
    std::uint64_t n = 0;
    for (int y = 0; y < kTargetSize; ++y) {
      for (int x = 0; x < kTargetSize; ++x) {
        std::uint32_t px;
        std::memcpy(&px, data + std::ptrdiff_t(y) * stride + 4 * x, 4);
        n += (px & 0xffffffu) != 0;
      }
    }
    return n;
  }
  std::string check() const override {
    if (cairo_status(cr_) != CAIRO_STATUS_SUCCESS) {
      return std::string("cairo: ") + cairo_status_to_string(cairo_status(cr_));
    }
    return {};
  }

 protected:
  void clear() {
    cairo_set_source_rgb(cr_, 0, 0, 0);
    cairo_paint(cr_);
  }
  cairo_surface_t* surface_;
  cairo_t* cr_;
};

// W4: the star polygon, even-odd, white.
class CairoW4Polygon : public CairoDrawing {
 public:
  CairoW4Polygon() : points_(w4_star_polygon()) {
    cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_EVEN_ODD);
  }
  void run() override {
    clear();
    const std::vector<Pt>& p = points_;
    cairo_set_source_rgb(cr_, 1, 1, 1);
    cairo_move_to(cr_, p[0].x, p[0].y);
    for (std::size_t k = 1; k < p.size(); ++k)
      cairo_line_to(cr_, p[k].x, p[k].y);
    cairo_close_path(cr_);
    cairo_fill(cr_);
    cairo_surface_flush(surface_);
  }

 private:
  std::vector<Pt> points_;
};

}  // namespace rastrum_bench
#endif
