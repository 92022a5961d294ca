// Flood fill of a large ragged region through rastrum and OpenCV (cv::floodFill).
//
// Workload (defined here; the shared definitions have no fill workload), in the style of
// the others: a 4096 x 4096 image, one Rng (std::mt19937 seeded 1) drawing byte = r() >> 24
// for each pixel, rows from j = 0 up, i increasing within a row; the pixel is black when
// byte < 77 (probability 77/256, about 0.30), else white. White at 0.70 lies above the
// percolation thresholds of both connectivities (about 0.593 for 4, 0.407 for 8), so one
// white region spans the image, full of holes and dead ends. The seed is the first white
// pixel of row 2048, going right from i = 2048, whose 4-connected region holds at least a
// quarter of the image.
//
// Timed, for every library alike: restore the image from an untouched copy, then fill the
// seed's region (white to red, exact colour match), 4-connected in Fill4_noise and
// 8-connected in Fill8_noise. rastrum fills RGBA8 pixels; cv::floodFill takes 1- or
// 3-channel 8-bit images, not 4, so the like-for-like anchor is CV_8UC3 ("opencv"), with
// CV_8UC1 ("opencv-8uc1") beside it for reference. OpenCV runs with zero tolerance
// (FLOODFILL_FIXED_RANGE, loDiff = upDiff = 0) and no mask. Metric: Mpixel/s of region
// filled, and ms per run. Check: every library fills exactly the pixels that a plain BFS
// counts (the region's size).
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "harness.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/raster/fill.hpp"
#include "workloads.hpp"

#ifdef RASTRUM_HAVE_OPENCV
#include <opencv2/core.hpp>
#include <opencv2/core/version.hpp>
#include <opencv2/imgproc.hpp>
#endif

namespace rastrum_bench {
namespace {

constexpr int kFillSide = 4096;
constexpr unsigned kBlackBelow = 77;

// The noise, row-major from row 0; true = white.
struct Noise {
  std::vector<std::uint8_t> white;
  int seed_x = -1, seed_y = kFillSide / 2;
  std::uint64_t region4 = 0, region8 = 0;  // BFS counts of the seed's region
};

// Plain BFS over pixels: the size of the seed's white region.
std::uint64_t bfs_region_size(const std::vector<std::uint8_t>& white, int sx, int sy,
                              int connectivity) {
  const int n = kFillSide;
  std::vector<std::uint8_t> seen(white.size(), 0);
  std::vector<std::int32_t> queue{sy * n + sx};
  seen[std::size_t(sy) * n + sx] = 1;
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  const int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int x = queue[head] % n, y = queue[head] / n;
    for (int k = 0; k < connectivity; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (nx < 0 || nx >= n || ny < 0 || ny >= n) continue;
      const std::size_t i = std::size_t(ny) * n + nx;
      if (white[i] && !seen[i]) {
        seen[i] = 1;
        queue.push_back(std::int32_t(i));
      }
    }
  }
  return queue.size();
}

const Noise& noise() {
  static const Noise n = [] {
    Noise x;
    Rng rng;
    x.white.resize(std::size_t(kFillSide) * kFillSide);
    for (std::uint8_t& w : x.white)
      w = rng.byte() >= kBlackBelow;
    const std::size_t row = std::size_t(x.seed_y) * kFillSide;
    for (int i = kFillSide / 2; i < kFillSide && x.seed_x < 0; ++i) {
      if (!x.white[row + i]) continue;
      const std::uint64_t size = bfs_region_size(x.white, i, x.seed_y, 4);
      if (size >= std::uint64_t(kFillSide) * kFillSide / 4) {
        x.seed_x = i;
        x.region4 = size;
      }
    }
    if (x.seed_x < 0) {
      std::fprintf(stderr, "rastrum_bench: the fill workload has no giant region\n");
      std::abort();
    }
    x.region8 = bfs_region_size(x.white, x.seed_x, x.seed_y, 8);
    return x;
  }();
  return n;
}

std::string describe(double a, double b) {
  char buf[128];
  std::snprintf(buf, sizeof buf, "%.0f pixels filled, the BFS counts %.0f", a, b);
  return buf;
}

Workload make_workload(int connectivity) {
  const std::uint64_t region = connectivity == 4 ? noise().region4 : noise().region8;
  Workload w;
  w.id = "Fill" + std::to_string(connectivity) + "_noise";
  w.title = "Fill " + std::to_string(connectivity) + "-conn";
  w.metrics = {{"Mpixel/s", double(region) * 1e-6, true}, {"ms/run", 0, false}};
  w.goals = {{"opencv", 1.0}};
  w.reference_coverage = double(region);
  w.check = [region](const std::string&, std::uint64_t coverage) -> std::string {
    if (coverage != region) return describe(double(coverage), double(region));
    return {};
  };
  return w;
}

const Workload& fill4_workload() {
  static const Workload w = make_workload(4);
  return w;
}
const Workload& fill8_workload() {
  static const Workload w = make_workload(8);
  return w;
}

constexpr rastrum::Rgba8 kFillColor{220, 30, 40, 255};

// ---------------------------------------------------------------------------------------
// rastrum. Coverage here is the number of pixels of the fill colour (the region's size).

class RastrumFill : public Drawing {
 public:
  explicit RastrumFill(int connectivity)
      : connectivity_(connectivity == 4 ? rastrum::raster::Connectivity::four
                                        : rastrum::raster::Connectivity::eight) {
    auto img = rastrum::Image::create(kFillSide, kFillSide);
    if (!img) {
      std::fprintf(stderr, "rastrum_bench: %s\n", img.error().message.c_str());
      std::abort();
    }
    pristine_ = std::move(img).value();
    const auto& white = noise().white;
    auto pixels = pristine_.pixels();
    for (std::size_t i = 0; i < white.size(); ++i) {
      pixels[i] = white[i] ? rastrum::Rgba8{255, 255, 255, 255} : rastrum::Rgba8{0, 0, 0, 255};
    }
    image_ = pristine_;
  }
  void run() override {
    std::copy(pristine_.pixels().begin(), pristine_.pixels().end(), image_.pixels().begin());
    const rastrum::Status s = rastrum::raster::flood_fill(image_, {noise().seed_x, noise().seed_y},
                                                          kFillColor, connectivity_, &stats_);
    if (!s.ok()) [[unlikely]] {
      error_ = s.message();
    }
  }
  std::uint64_t coverage() const override {
    std::uint64_t n = 0;
    for (rastrum::Rgba8 p : image_.pixels())
      n += p == kFillColor;
    return n;
  }
  std::string check() const override {
    if (!error_.empty()) return "flood_fill failed: " + error_;
    if (stats_.pixels != coverage()) return describe(double(stats_.pixels), double(coverage()));
    return {};
  }
  std::vector<std::pair<std::string, double>> extra_counters() override {
    return {{"spans", double(stats_.spans)}, {"peak_pending", double(stats_.peak_pending)}};
  }

 private:
  rastrum::raster::Connectivity connectivity_;
  rastrum::Image pristine_, image_;
  rastrum::raster::FillStats stats_;
  std::string error_;
};

// ---------------------------------------------------------------------------------------
// OpenCV: cv::floodFill on CV_8UC3 (or CV_8UC1), zero tolerance, no mask.

#ifdef RASTRUM_HAVE_OPENCV
class OpenCvFill : public Drawing {
 public:
  OpenCvFill(int connectivity, int channels)
      : connectivity_(connectivity),
        pristine_(kFillSide, kFillSide, channels == 3 ? CV_8UC3 : CV_8UC1),
        fill_(channels == 3 ? cv::Scalar(40, 30, 220) : cv::Scalar(128)) {
    const auto& white = noise().white;
    for (int y = 0; y < kFillSide; ++y) {
      std::uint8_t* row = pristine_.ptr<std::uint8_t>(y);
      for (int x = 0; x < kFillSide * channels; ++x)
        row[x] = white[std::size_t(y) * kFillSide + x / channels] ? 255 : 0;
    }
    pristine_.copyTo(image_);
  }
  void run() override {
    pristine_.copyTo(image_);
    area_ = cv::floodFill(image_, cv::Point(noise().seed_x, noise().seed_y), fill_, nullptr,
                          cv::Scalar::all(0), cv::Scalar::all(0),
                          connectivity_ | cv::FLOODFILL_FIXED_RANGE);
  }
  std::uint64_t coverage() const override {
    std::uint64_t n = 0;
    const int channels = image_.channels();
    for (int y = 0; y < kFillSide; ++y) {
      const std::uint8_t* row = image_.ptr<std::uint8_t>(y);
      for (int x = 0; x < kFillSide; ++x) {
        bool filled = true;
        for (int c = 0; c < channels; ++c)
          filled &= row[x * channels + c] == std::uint8_t(fill_[c]);
        n += filled;
      }
    }
    return n;
  }
  std::string check() const override {
    if (std::uint64_t(area_) != coverage()) return describe(double(area_), double(coverage()));
    return {};
  }

 private:
  int connectivity_;
  cv::Mat pristine_, image_;
  cv::Scalar fill_;
  int area_ = 0;
};
#endif

}  // namespace

void register_fill_cases() {
  for (const int connectivity : {4, 8}) {
    const Workload& w = connectivity == 4 ? fill4_workload() : fill8_workload();
    add_case(w, "rastrum", [connectivity] { return std::make_unique<RastrumFill>(connectivity); });
#ifdef RASTRUM_HAVE_OPENCV
    add_case(w, "opencv", [connectivity] { return std::make_unique<OpenCvFill>(connectivity, 3); });
    add_case(w, "opencv-8uc1",
             [connectivity] { return std::make_unique<OpenCvFill>(connectivity, 1); });
#endif
  }
#ifdef RASTRUM_HAVE_OPENCV
  note_anchor(std::string("opencv: OpenCV ") + CV_VERSION +
              " imgproc (cv::floodFill on CV_8UC3; opencv-8uc1: on CV_8UC1)");
#endif
}

}  // namespace rastrum_bench
