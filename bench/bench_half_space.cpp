// The half-space polygon path (PolygonAlgorithm::half_space) on W4 (one star polygon of
// 10,000 vertices) and W1 (100,000 small triangles, the GPU's workload). Each is its own
// workload, so the ratio table compares the half-space path ("rastrum") with cairo and with
// rastrum's own scanline path ("scanline"), all from the same run. The half-space drawing
// must equal the scanline drawing pixel for pixel (both are exact under the same rule).
//
// Coordinates as in bench_raster.cpp: rastrum samples pixel (i, j) at the integer point, so
// it gets x - 0.5 of the workloads' continuous coordinates; cairo takes them as they are.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "cairo_drawing.hpp"
#include "harness.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/raster/polygon.hpp"
#include "rastrum_target.hpp"
#include "workloads.hpp"

#ifdef RASTRUM_HAVE_CAIRO
#include <cairo.h>
#endif

namespace rastrum_bench {
namespace {

namespace rr = rastrum::raster;

constexpr int kSide = kTargetSize;

std::string describe(const char* fmt, double a, double b = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

const std::vector<Pt>& w4() {
  static const std::vector<Pt> v = w4_star_polygon();
  return v;
}
const std::vector<Triangle>& w1() {
  static const std::vector<Triangle> v = w1_triangles();
  return v;
}

const Workload& w4hs_workload() {
  static const Workload w = [] {
    Workload x;
    x.id = "W4hs_polygon";
    x.title = "W4 half-space";
    x.metrics = {{"ms/fill", 0, false}, {"Mpixel/s", kW4Area * 1e-6, true}};
    x.reference_coverage = kW4Area;
    x.check = [](const std::string& library, std::uint64_t coverage) -> std::string {
      // As for W4: cairo's rule differs, so bound it by 90% of the area and the disc of
      // radius 506.88 + 1 that holds the polygon.
      const double disc = kPi * 507.88 * 507.88;
      if (library == "cairo" && (double(coverage) < 0.9 * kW4Area || double(coverage) > disc)) {
        return describe("%.0f pixels set, outside [0.9 * area, disc %.0f]", double(coverage), disc);
      }
      return {};
    };
    return x;
  }();
  return w;
}

const Workload& w1hs_workload() {
  static const Workload w = [] {
    Workload x;
    x.id = "W1hs_triangles";
    x.title = "W1 half-space";
    x.metrics = {{"Mtri/s", kW1Count * 1e-6, true}};
    x.check = [](const std::string&, std::uint64_t coverage) -> std::string {
      // 100,000 triangles of 50 px^2 on 2^20 pixels: the union covers most of the target.
      if (coverage < std::uint64_t(kSide) * kSide * 90 / 100) {
        return describe("only %.0f pixels set", double(coverage));
      }
      return {};
    };
    return x;
  }();
  return w;
}

// ---------------------------------------------------------------------------------------
// rastrum, either algorithm. The half-space drawing is compared with a scanline drawing
// made once, untimed, when the case is set up.

class RastrumStar : public Drawing {
 public:
  explicit RastrumStar(rr::PolygonAlgorithm algorithm) : img_(make_image()) {
    for (const Pt& p : w4())
      points_.push_back({p.x - 0.5, p.y - 0.5});
    options_.rule = rr::FillRule::even_odd;
    options_.algorithm = algorithm;
    if (algorithm == rr::PolygonAlgorithm::half_space) {
      reference_ = make_image();
      rr::PolygonOptions scanline = options_;
      scanline.algorithm = rr::PolygonAlgorithm::scanline;
      (void)rr::fill_polygon(*reference_, std::span<const rastrum::Point2d>(points_),
                             {255, 255, 255, 255}, scanline);
    }
  }
  void run() override {
    img_.clear({0, 0, 0, 255});
    const rastrum::Status s = rr::fill_polygon(img_, std::span<const rastrum::Point2d>(points_),
                                               {255, 255, 255, 255}, options_);
    if (!s.ok()) [[unlikely]] {
      error_ = s.message();
    }
  }
  std::uint64_t coverage() const override { return count_set(img_); }
  std::string check() const override {
    if (!error_.empty()) return "fill_polygon failed: " + error_;
    if (reference_ && !(img_ == *reference_)) return "differs from the scanline drawing";
    return {};
  }
  std::vector<std::pair<std::string, double>> extra_counters() override {
    rr::ScanStats stats;
    rastrum::Image scratch = make_image();
    (void)rr::fill_polygon(scratch, std::span<const rastrum::Point2d>(points_),
                           {255, 255, 255, 255}, options_, &stats);
    return {{"crossings", double(stats.crossings)},
            {"exact_calls", double(stats.exact_calls)},
            {"rational_calls", double(stats.rational_calls)}};
  }

 private:
  rastrum::Image img_;
  std::optional<rastrum::Image> reference_;
  std::vector<rastrum::Point2d> points_;
  rr::PolygonOptions options_;
  std::string error_;
};

class RastrumTriangles : public Drawing {
 public:
  explicit RastrumTriangles(rr::PolygonAlgorithm algorithm) : img_(make_image()) {
    for (const Triangle& t : w1()) {
      for (const Pt& p : t.v)
        points_.push_back({p.x - 0.5, p.y - 0.5});
      colors_.push_back({t.color.r, t.color.g, t.color.b, 255});
    }
    options_.rule = rr::FillRule::nonzero;
    options_.algorithm = algorithm;
    if (algorithm == rr::PolygonAlgorithm::half_space) {
      const rr::PolygonAlgorithm mine = options_.algorithm;
      options_.algorithm = rr::PolygonAlgorithm::scanline;
      run();
      reference_ = img_;
      options_.algorithm = mine;
    }
  }
  void run() override {
    img_.clear({0, 0, 0, 255});
    for (std::size_t k = 0, n = colors_.size(); k < n; ++k) {
      const rastrum::Status s = rr::fill_polygon(
          img_, std::span<const rastrum::Point2d>(points_.data() + 3 * k, 3), colors_[k], options_);
      if (!s.ok()) [[unlikely]] {
        error_ = s.message();
      }
    }
  }
  std::uint64_t coverage() const override { return count_set(img_); }
  std::string check() const override {
    if (!error_.empty()) return "fill_polygon failed: " + error_;
    if (reference_ && !(img_ == *reference_)) return "differs from the scanline drawing";
    return {};
  }

 private:
  rastrum::Image img_;
  std::optional<rastrum::Image> reference_;
  std::vector<rastrum::Point2d> points_;
  std::vector<rastrum::Rgba8> colors_;
  rr::PolygonOptions options_;
  std::string error_;
};

// ---------------------------------------------------------------------------------------
// cairo: the shared target (cairo_drawing.hpp).

#ifdef RASTRUM_HAVE_CAIRO
class CairoTriangles : public CairoDrawing {
 public:
  CairoTriangles() { cairo_set_fill_rule(cr_, CAIRO_FILL_RULE_WINDING); }
  void run() override {
    clear();
    for (const Triangle& t : w1()) {
      cairo_set_source_rgb(cr_, t.color.r / 255.0, t.color.g / 255.0, t.color.b / 255.0);
      cairo_move_to(cr_, t.v[0].x, t.v[0].y);
      cairo_line_to(cr_, t.v[1].x, t.v[1].y);
      cairo_line_to(cr_, t.v[2].x, t.v[2].y);
      cairo_close_path(cr_);
      cairo_fill(cr_);
    }
    cairo_surface_flush(surface_);
  }
};
#endif

}  // namespace

void register_half_space_cases() {
  add_case(w4hs_workload(), "rastrum",
           [] { return std::make_unique<RastrumStar>(rr::PolygonAlgorithm::half_space); });
  add_case(w4hs_workload(), "scanline",
           [] { return std::make_unique<RastrumStar>(rr::PolygonAlgorithm::scanline); });
#ifdef RASTRUM_HAVE_CAIRO
  add_case(w4hs_workload(), "cairo", [] { return std::make_unique<CairoW4Polygon>(); });
#endif
  add_case(w1hs_workload(), "rastrum",
           [] { return std::make_unique<RastrumTriangles>(rr::PolygonAlgorithm::half_space); });
  add_case(w1hs_workload(), "scanline",
           [] { return std::make_unique<RastrumTriangles>(rr::PolygonAlgorithm::scanline); });
#ifdef RASTRUM_HAVE_CAIRO
  add_case(w1hs_workload(), "cairo", [] { return std::make_unique<CairoTriangles>(); });
#endif
}

}  // namespace rastrum_bench
