// Line clipping: real segments through rastrum's Cohen-Sutherland and Liang-Barsky against
// OpenCV's cv::clipLine, and W5's lines drawn clipped to a window smaller than the canvas
// against OpenCV's cv::line on a region-of-interest view of the same window.
//
// Real segments (this file's own workload, generated like W1 to W8: std::mt19937 seeded
// with 1, uni(a, b) from u01): 10^6 segments with every coordinate uni(-256, 1280), against
// the window [256.5, 256.25] x [767.5, 767.75]. cv::clipLine works on integer points and a
// half-open integer rectangle, so it gets the segments' end points rounded (lround) and
// the rectangle of pixels (257, 257) to (767, 767), and it answers in integers, without
// the exact decisions near corners. The harness counts pixels; here the "coverage" is the
// number of segments found visible, which the two rastrum clippers must agree on exactly
// and OpenCV (with rounded input) to within 1%.
//
// Clipped W5 lines: the window [128, 128] x [895.5, 895.5] of W5's coordinates, i.e. the
// pixels 128 <= i, j <= 895 after the workloads' half-pixel shift (bench_raster.cpp).
// rastrum draws each line with draw_line(..., clip); OpenCV draws into cv::Mat(img, roi),
// which clips to the ROI, with the end points shifted by the ROI's origin.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "harness.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/geometry/clip_line.hpp"
#include "rastrum/raster/line.hpp"
#include "workloads.hpp"

#ifdef RASTRUM_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace rastrum_bench {
namespace {

constexpr int kSegments = 1'000'000;
const rastrum::geometry::Window kWindow{256.5, 256.25, 767.5, 767.75};

const std::vector<rastrum::geometry::Segment>& segments() {
  static const std::vector<rastrum::geometry::Segment> v = [] {
    Rng rng;
    std::vector<rastrum::geometry::Segment> out;
    out.reserve(kSegments);
    for (int k = 0; k < kSegments; ++k) {
      rastrum::geometry::Segment s;
      s.a.x = rng.uni(-256, 1280);
      s.a.y = rng.uni(-256, 1280);
      s.b.x = rng.uni(-256, 1280);
      s.b.y = rng.uni(-256, 1280);
      out.push_back(s);
    }
    return out;
  }();
  return v;
}

std::string format(const char* fmt, double a, double b = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b);
  return buf;
}

// The number of visible segments by Liang-Barsky, the reference for the checks.
std::uint64_t reference_visible() {
  static const std::uint64_t n = [] {
    std::uint64_t count = 0;
    for (const auto& s : segments()) {
      auto r = rastrum::geometry::clip_line_liang_barsky(s, kWindow);
      count += r.ok() && r->has_value();
    }
    return count;
  }();
  return n;
}

Workload real_workload(const char* id, const char* title) {
  Workload x;
  x.id = id;
  x.title = title;
  x.metrics = {{"Mseg/s", kSegments * 1e-6, true}};
  x.check = [](const std::string& library, std::uint64_t visible) -> std::string {
    const double want = double(reference_visible());
    if (library == "rastrum" && double(visible) != want)
      return format("%.0f segments visible, Liang-Barsky finds %.0f", double(visible), want);
    if (std::abs(double(visible) - want) > 0.01 * want)
      return format("%.0f segments visible, rastrum finds %.0f", double(visible), want);
    return {};
  };
  return x;
}

const Workload& real_cs_workload() {
  static const Workload w = real_workload("ClipLine_real_cs", "clip-line CS");
  return w;
}
const Workload& real_lb_workload() {
  static const Workload w = real_workload("ClipLine_real_lb", "clip-line LB");
  return w;
}

template <bool kLiangBarsky>
class RastrumSegments : public Drawing {
 public:
  void run() override {
    std::uint64_t visible = 0;
    double sum = 0;
    for (const auto& s : segments()) {
      auto r = kLiangBarsky ? rastrum::geometry::clip_line_liang_barsky(s, kWindow)
                            : rastrum::geometry::clip_line_cohen_sutherland(s, kWindow);
      if (r.ok() && r->has_value()) {
        ++visible;
        sum += (*r)->a.x + (*r)->b.y;
      }
    }
    visible_ = visible;
    sum_ = sum;
  }
  std::uint64_t coverage() const override { return visible_; }
  std::vector<std::pair<std::string, double>> extra_counters() override {
    rastrum::geometry::ClipLineStats stats;
    for (const auto& s : segments()) {
      (void)(kLiangBarsky ? rastrum::geometry::clip_line_liang_barsky(s, kWindow, &stats)
                          : rastrum::geometry::clip_line_cohen_sutherland(s, kWindow, &stats));
    }
    return {{"divisions/seg", double(stats.divisions) / kSegments},
            {"splits/seg", double(stats.splits) / kSegments},
            {"checksum", sum_}};
  }

 private:
  std::uint64_t visible_ = 0;
  double sum_ = 0;
};

// ---------------------------------------------------------------------------------------
// Clipped W5 lines.

constexpr int kSide = kTargetSize;
constexpr int kClipLo = 128, kClipHi = 895;
constexpr std::uint64_t kClipPixels =
    std::uint64_t(kClipHi - kClipLo + 1) * (kClipHi - kClipLo + 1);

const std::vector<Line>& w5() {
  static const std::vector<Line> v = w5_lines();
  return v;
}

const Workload& raster_workload() {
  static const Workload w = [] {
    Workload x;
    x.id = "ClipLine_raster";
    x.title = "W5 clipped";
    x.metrics = {{"Mlines/s", kW5Count * 1e-6, true}};
    x.check = [](const std::string&, std::uint64_t coverage) -> std::string {
      // W5 writes ~9 pixels per pixel of the canvas, so nearly all of the window is set
      // and nothing else (checked by the drawings).
      if (coverage < kClipPixels * 95 / 100 || coverage > kClipPixels)
        return format("%.0f pixels set, the window has %.0f", double(coverage),
                      double(kClipPixels));
      return {};
    };
    return x;
  }();
  return w;
}

template <class Pixel>
std::uint64_t count_set(const Pixel* rows, int stride, bool* outside_set) {
  std::uint64_t n = 0;
  for (int j = 0; j < kSide; ++j)
    for (int i = 0; i < kSide; ++i) {
      const Pixel& p = rows[std::size_t(j) * std::size_t(stride) + std::size_t(i)];
      if ((p.r | p.g | p.b) == 0) continue;
      ++n;
      if (i < kClipLo || i > kClipHi || j < kClipLo || j > kClipHi) *outside_set = true;
    }
  return n;
}

class RastrumClippedLines : public Drawing {
 public:
  explicit RastrumClippedLines(rastrum::raster::LineClipper clipper) {
    auto img = rastrum::Image::create(kSide, kSide);
    if (!img) std::abort();
    img_ = std::move(img).value();
    options_.clipper = clipper;
    auto clip = rastrum::raster::window_pixels(kClipLo, kClipLo, kClipHi + 0.5, kClipHi + 0.5);
    if (!clip) std::abort();
    clip_ = *clip;
    for (const Line& l : w5()) {
      from_.push_back({std::int64_t(std::floor(l.p0.x)), std::int64_t(std::floor(l.p0.y))});
      to_.push_back({std::int64_t(std::floor(l.p1.x)), std::int64_t(std::floor(l.p1.y))});
      color_.push_back({l.color.r, l.color.g, l.color.b, 255});
    }
  }
  void run() override {
    img_.clear({0, 0, 0, 255});
    for (std::size_t k = 0, n = from_.size(); k < n; ++k) {
      if (!rastrum::raster::draw_line(img_, from_[k], to_[k], color_[k], options_, clip_).ok())
          [[unlikely]]
        failed_ = true;
    }
  }
  std::uint64_t coverage() const override {
    bool outside = false;
    return count_set(img_.pixels().data(), int(img_.stride()), &outside);
  }
  std::string check() const override {
    if (failed_) return "draw_line failed";
    bool outside = false;
    (void)count_set(img_.pixels().data(), int(img_.stride()), &outside);
    if (outside) return "a pixel outside the clip window is set";
    return {};
  }

 private:
  rastrum::Image img_;
  rastrum::raster::LineOptions options_;
  rastrum::PixelRect clip_;
  std::vector<rastrum::Point2i> from_, to_;
  std::vector<rastrum::Rgba8> color_;
  bool failed_ = false;
};

#ifdef RASTRUM_HAVE_OPENCV
class OpenCvClipSegments : public Drawing {
 public:
  OpenCvClipSegments() {
    for (const auto& s : segments()) {
      a_.emplace_back(int(std::lround(s.a.x)), int(std::lround(s.a.y)));
      b_.emplace_back(int(std::lround(s.b.x)), int(std::lround(s.b.y)));
    }
  }
  void run() override {
    // The pixels of the real window: x in [257, 767], y in [257, 767].
    const cv::Rect rect(257, 257, 511, 511);
    std::uint64_t visible = 0;
    double sum = 0;
    for (std::size_t k = 0, n = a_.size(); k < n; ++k) {
      cv::Point p = a_[k], q = b_[k];
      if (cv::clipLine(rect, p, q)) {
        ++visible;
        sum += p.x + q.y;
      }
    }
    visible_ = visible;
    sum_ = sum;
  }
  std::uint64_t coverage() const override { return visible_; }
  std::vector<std::pair<std::string, double>> extra_counters() override {
    return {{"checksum", sum_}};
  }

 private:
  std::vector<cv::Point> a_, b_;
  std::uint64_t visible_ = 0;
  double sum_ = 0;
};

struct Bgra {
  std::uint8_t b, g, r, a;
};

class OpenCvClippedLines : public Drawing {
 public:
  OpenCvClippedLines() : img_(kSide, kSide, CV_8UC4) {
    for (const Line& l : w5()) {
      from_.emplace_back(int(std::floor(l.p0.x)) - kClipLo, int(std::floor(l.p0.y)) - kClipLo);
      to_.emplace_back(int(std::floor(l.p1.x)) - kClipLo, int(std::floor(l.p1.y)) - kClipLo);
      color_.emplace_back(l.color.r, l.color.g, l.color.b, 255);
    }
  }
  void run() override {
    img_.setTo(cv::Scalar(0, 0, 0, 255));
    cv::Mat roi(img_, cv::Rect(kClipLo, kClipLo, kClipHi - kClipLo + 1, kClipHi - kClipLo + 1));
    for (std::size_t k = 0, n = from_.size(); k < n; ++k)
      cv::line(roi, from_[k], to_[k], color_[k], 1, cv::LINE_8, 0);
  }
  std::uint64_t coverage() const override {
    bool outside = false;
    return count_set(reinterpret_cast<const Bgra*>(img_.data), int(img_.step1() / 4), &outside);
  }
  std::string check() const override {
    bool outside = false;
    (void)count_set(reinterpret_cast<const Bgra*>(img_.data), int(img_.step1() / 4), &outside);
    return outside ? "a pixel outside the ROI is set" : "";
  }

 private:
  cv::Mat img_;
  std::vector<cv::Point> from_, to_;
  std::vector<cv::Scalar> color_;
};
#endif

}  // namespace

void register_clip_line_cases() {
  using rastrum::raster::LineClipper;
  add_case(real_cs_workload(), "rastrum",
           [] { return std::make_unique<RastrumSegments<false>>(); });
  add_case(real_lb_workload(), "rastrum", [] { return std::make_unique<RastrumSegments<true>>(); });
  add_case(raster_workload(), "rastrum",
           [] { return std::make_unique<RastrumClippedLines>(LineClipper::cohen_sutherland); });
  add_case(raster_workload(), "rastrum-lb",
           [] { return std::make_unique<RastrumClippedLines>(LineClipper::liang_barsky); });
#ifdef RASTRUM_HAVE_OPENCV
  add_case(real_cs_workload(), "opencv", [] { return std::make_unique<OpenCvClipSegments>(); });
  add_case(real_lb_workload(), "opencv", [] { return std::make_unique<OpenCvClipSegments>(); });
  add_case(raster_workload(), "opencv", [] { return std::make_unique<OpenCvClippedLines>(); });
#endif
}

}  // namespace rastrum_bench
