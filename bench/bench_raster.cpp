// W4 (polygon fill) and W5 (lines) through rastrum, OpenCV and cairo.
//
// Coordinates (workloads.md): the workloads' continuous coordinates put the centre of
// pixel (i, j) at (i + 0.5, j + 0.5). rastrum samples pixel (i, j) at the integer point
// (i, j), as OpenCV does, so both get x - 0.5: polygon vertices as doubles (rastrum) or
// lround((x - 0.5) * 16) with shift = 4 (OpenCV); line end points floor(x), floor(y), the
// pixel that holds the point (both). cairo takes the coordinates as they are.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "cairo_drawing.hpp"
#include "harness.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/raster/line.hpp"
#include "rastrum/raster/polygon.hpp"
#include "rastrum_target.hpp"
#include "workloads.hpp"

#ifdef RASTRUM_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/core/version.hpp>
#include <opencv2/imgproc.hpp>
#endif
#ifdef RASTRUM_HAVE_CAIRO
#include <cairo.h>
#endif

namespace rastrum_bench {
namespace {

constexpr int kSide = kTargetSize;
constexpr std::uint64_t kPixels = std::uint64_t(kSide) * kSide;

const std::vector<Pt>& w4() {
  static const std::vector<Pt> v = w4_star_polygon();
  return v;
}
const std::vector<Line>& w5() {
  static const std::vector<Line> v = w5_lines();
  return v;
}

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

// Independent count of the pixels of the W4 polygon under rastrum's rule (polygon.hpp):
// on row j, crossings of y = j with the edges that have ymin <= j < ymax; pixel i is inside
// when an odd number of crossings have x <= i. Plain double arithmetic, so a crossing that
// lies within rounding error of an integer may be decided differently from rastrum's exact
// predicate; such ties are rare (the difference is reported).
std::uint64_t w4_oracle_pixel_count() {
  std::vector<Pt> p = w4();
  for (Pt& q : p)
    q = {q.x - 0.5, q.y - 0.5};
  std::uint64_t count = 0;
  std::vector<double> xs;
  for (int j = 0; j < kSide; ++j) {
    xs.clear();
    for (std::size_t k = 0, n = p.size(); k < n; ++k) {
      Pt a = p[k], b = p[(k + 1) % n];
      if (a.y == b.y) continue;
      if (a.y > b.y) std::swap(a, b);
      if (!(a.y <= j && j < b.y)) continue;
      xs.push_back(a.x + (j - a.y) * (b.x - a.x) / (b.y - a.y));
    }
    std::sort(xs.begin(), xs.end());
    for (std::size_t k = 0; k + 1 < xs.size(); k += 2) {
      // Integers i in [xs[k], xs[k+1]), clipped to [0, kSide).
      const double lo = std::clamp(std::ceil(xs[k]), 0.0, double(kSide));
      const double hi = std::clamp(std::ceil(xs[k + 1]), 0.0, double(kSide));
      count += static_cast<std::uint64_t>(hi - lo);
    }
  }
  return count;
}

// ---------------------------------------------------------------------------------------
// The workloads' metrics and the checks that every library's drawing must pass.

const Workload& w5_workload() {
  static const Workload w = [] {
    Workload x;
    x.id = "W5_lines";
    x.title = "W5 lines";
    x.metrics = {{"Mlines/s", kW5Count * 1e-6, true}};
    x.goals = {{"opencv", 1.0}};
    x.check = [](const std::string&, std::uint64_t coverage) -> std::string {
      // 100,000 lines of 100 px write ~9 pixels per pixel of the target: nearly all set.
      if (coverage < kPixels * 95 / 100) {
        return format("only %.0f of %.0f pixels set", double(coverage), double(kPixels));
      }
      return {};
    };
    return x;
  }();
  return w;
}

const Workload& w4_workload() {
  static const Workload w = [] {
    Workload x;
    x.id = "W4_polygon";
    x.title = "W4 polygon";
    x.metrics = {{"ms/fill", 0, false}, {"Mpixel/s", kW4Area * 1e-6, true}};
    x.goals = {{"cairo", 2.0}};
    x.reference_coverage = kW4Area;
    x.check = [](const std::string& library, std::uint64_t coverage) -> std::string {
      // rastrum's count is checked exactly against an oracle (RastrumPolygon::check).
      // The anchors' rules differ (OpenCV also draws every edge's pixels, which for these
      // sub-pixel spikes doubles the count), so only bound them: at least 90% of the area,
      // at most the disc of radius 506.88 + 1 that holds the polygon.
      const double disc = kPi * 507.88 * 507.88;
      if (library != "rastrum" && (double(coverage) < 0.9 * kW4Area || double(coverage) > disc)) {
        return format("%.0f pixels set, outside [0.9 * area %.2f, disc %.0f]", double(coverage),
                      kW4Area, disc);
      }
      return {};
    };
    return x;
  }();
  return w;
}

// ---------------------------------------------------------------------------------------
// rastrum

class RastrumLines : public Drawing {
 public:
  RastrumLines() : img_(make_image()) {
    for (const Line& l : w5()) {
      from_.push_back({static_cast<std::int64_t>(std::floor(l.p0.x)),
                       static_cast<std::int64_t>(std::floor(l.p0.y))});
      to_.push_back({static_cast<std::int64_t>(std::floor(l.p1.x)),
                     static_cast<std::int64_t>(std::floor(l.p1.y))});
      color_.push_back({l.color.r, l.color.g, l.color.b, 255});
    }
  }
  void run() override {
    img_.clear({0, 0, 0, 255});
    for (std::size_t k = 0, n = from_.size(); k < n; ++k) {
      rastrum::Status s = rastrum::raster::draw_line(img_, from_[k], to_[k], color_[k]);
      if (!s.ok()) [[unlikely]] {
        error_ = s.message();
      }
    }
  }
  std::uint64_t coverage() const override { return count_set(img_); }
  std::string check() const override {
    if (!error_.empty()) return "draw_line failed: " + error_;
    // Both end pixels of the last line are drawn last, in its colour.
    const std::size_t last = from_.size() - 1;
    for (const rastrum::Point2i& p : {from_[last], to_[last]}) {
      if (img_.at(int(p.x), int(p.y)) != color_[last]) {
        return format("end pixel (%.0f, %.0f) of the last line lacks its colour", double(p.x),
                      double(p.y));
      }
    }
    return {};
  }

 private:
  rastrum::Image img_;
  std::vector<rastrum::Point2i> from_, to_;
  std::vector<rastrum::Rgba8> color_;
  std::string error_;
};

class RastrumPolygon : public Drawing {
 public:
  RastrumPolygon() : img_(make_image()) {
    for (const Pt& p : w4())
      points_.push_back({p.x - 0.5, p.y - 0.5});
    options_.rule = rastrum::raster::FillRule::even_odd;
  }
  void run() override {
    img_.clear({0, 0, 0, 255});
    rastrum::Status s = rastrum::raster::fill_polygon(
        img_, std::span<const rastrum::Point2d>(points_), {255, 255, 255, 255}, options_);
    if (!s.ok()) [[unlikely]] {
      error_ = s.message();
    }
  }
  std::uint64_t coverage() const override { return count_set(img_); }
  std::string check() const override {
    if (!error_.empty()) return "fill_polygon failed: " + error_;
    const std::uint64_t mine = count_set(img_);
    if (mine != oracle_) {
      return format("%.0f pixels set, the scanline oracle counts %.0f", double(mine),
                    double(oracle_));
    }
    return {};
  }
  std::vector<std::pair<std::string, double>> extra_counters() override {
    // One untimed scan with statistics: how often the exact predicate was needed.
    rastrum::raster::ScanStats stats;
    rastrum::Image scratch = make_image();
    (void)rastrum::raster::fill_polygon(scratch, std::span<const rastrum::Point2d>(points_),
                                        {255, 255, 255, 255}, options_, &stats);
    return {{"crossings", double(stats.crossings)},
            {"exact_calls", double(stats.exact_calls)},
            {"rational_calls", double(stats.rational_calls)}};
  }

 private:
  rastrum::Image img_;
  std::vector<rastrum::Point2d> points_;
  rastrum::raster::PolygonOptions options_;
  std::string error_;
  std::uint64_t oracle_ = w4_oracle_pixel_count();
};

// ---------------------------------------------------------------------------------------
// OpenCV: CV_8UC4, LINE_8.

#ifdef RASTRUM_HAVE_OPENCV
std::uint64_t count_set(const cv::Mat& img) {
  std::uint64_t n = 0;
  for (int y = 0; y < img.rows; ++y) {
    const cv::Vec4b* row = img.ptr<cv::Vec4b>(y);
    for (int x = 0; x < img.cols; ++x)
      n += (row[x][0] | row[x][1] | row[x][2]) != 0;
  }
  return n;
}

class OpenCvLines : public Drawing {
 public:
  OpenCvLines() : img_(kSide, kSide, CV_8UC4) {
    for (const Line& l : w5()) {
      from_.emplace_back(int(std::floor(l.p0.x)), int(std::floor(l.p0.y)));
      to_.emplace_back(int(std::floor(l.p1.x)), int(std::floor(l.p1.y)));
      color_.emplace_back(l.color.r, l.color.g, l.color.b, 255);
    }
  }
  void run() override {
    img_.setTo(cv::Scalar(0, 0, 0, 255));
    for (std::size_t k = 0, n = from_.size(); k < n; ++k) {
      cv::line(img_, from_[k], to_[k], color_[k], 1, cv::LINE_8, 0);
    }
  }
  std::uint64_t coverage() const override { return count_set(img_); }
  std::string check() const override {
    const std::size_t last = from_.size() - 1;
    const cv::Scalar& c = color_[last];
    const cv::Vec4b want(cv::saturate_cast<uchar>(c[0]), cv::saturate_cast<uchar>(c[1]),
                         cv::saturate_cast<uchar>(c[2]), 255);
    for (const cv::Point& p : {from_[last], to_[last]}) {
      if (img_.at<cv::Vec4b>(p.y, p.x) != want) {
        return format("end pixel (%.0f, %.0f) of the last line lacks its colour", p.x, p.y);
      }
    }
    return {};
  }

 private:
  cv::Mat img_;
  std::vector<cv::Point> from_, to_;
  std::vector<cv::Scalar> color_;
};

class OpenCvPolygon : public Drawing {
 public:
  OpenCvPolygon() : img_(kSide, kSide, CV_8UC4), contours_(1) {
    for (const Pt& p : w4()) {
      contours_[0].emplace_back(int(std::lround((p.x - 0.5) * 16)),
                                int(std::lround((p.y - 0.5) * 16)));
    }
  }
  void run() override {
    img_.setTo(cv::Scalar(0, 0, 0, 255));
    cv::fillPoly(img_, contours_, cv::Scalar(255, 255, 255, 255), cv::LINE_8, 4);
  }
  std::uint64_t coverage() const override { return count_set(img_); }

 private:
  cv::Mat img_;
  std::vector<std::vector<cv::Point>> contours_;
};
#endif

// ---------------------------------------------------------------------------------------
// cairo: the shared target (cairo_drawing.hpp).

#ifdef RASTRUM_HAVE_CAIRO
class CairoLines : public CairoDrawing {
 public:
  CairoLines() {
    cairo_set_line_width(cr_, 1.0);
    cairo_set_line_cap(cr_, CAIRO_LINE_CAP_BUTT);
    for (const Line& l : w5()) {
      color_.push_back({l.color.r / 255.0, l.color.g / 255.0, l.color.b / 255.0});
    }
  }
  void run() override {
    clear();
    const std::vector<Line>& lines = w5();
    for (std::size_t k = 0, n = lines.size(); k < n; ++k) {
      cairo_set_source_rgb(cr_, color_[k][0], color_[k][1], color_[k][2]);
      cairo_move_to(cr_, lines[k].p0.x, lines[k].p0.y);
      cairo_line_to(cr_, lines[k].p1.x, lines[k].p1.y);
      cairo_stroke(cr_);
    }
    cairo_surface_flush(surface_);
  }

 private:
  std::vector<std::array<double, 3>> color_;
};

#endif

template <class T>
std::unique_ptr<Drawing> make() {
  return std::make_unique<T>();
}

}  // namespace

void register_raster_cases() {
  add_case(w5_workload(), "rastrum", make<RastrumLines>);
#ifdef RASTRUM_HAVE_OPENCV
  add_case(w5_workload(), "opencv", make<OpenCvLines>);
#endif
#ifdef RASTRUM_HAVE_CAIRO
  add_case(w5_workload(), "cairo", make<CairoLines>);
#endif
  add_case(w4_workload(), "rastrum", make<RastrumPolygon>);
#ifdef RASTRUM_HAVE_OPENCV
  add_case(w4_workload(), "opencv", make<OpenCvPolygon>);
  note_anchor(std::string("opencv: OpenCV ") + CV_VERSION + " imgproc (cv::line, cv::fillPoly)");
#else
  note_anchor("opencv: NOT BUILT (OpenCV imgproc not found or switched off at configure time)");
#endif
#ifdef RASTRUM_HAVE_CAIRO
  add_case(w4_workload(), "cairo", make<CairoW4Polygon>);
  note_anchor(std::string("cairo: cairo ") + cairo_version_string() +
              " (ARGB32 image surface, CAIRO_ANTIALIAS_NONE)");
#else
  note_anchor("cairo: NOT BUILT (cairo not found or switched off at configure time)");
#endif
}

}  // namespace rastrum_bench
