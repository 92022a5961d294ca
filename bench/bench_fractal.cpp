// The chaos game: Barnsley's fern, 2^24 points into a 1024 x 1024 density image, by
// rastrum on one thread and on two, beside a plain reference loop (`naive-cpp-ref`: one
// double-precision step per point, the map found by walking the cumulative probabilities
// with a 53-bit uniform number, then floor() to the pixel). Coverage is the number of pixels
// with a count > 0.
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "harness.hpp"
#include "rastrum/fractal/ifs.hpp"
#include "rastrum/fractal/render.hpp"

namespace rastrum_bench {
namespace {

namespace fractal = rastrum::fractal;

constexpr int kSide = 1024;
constexpr std::uint64_t kPoints = std::uint64_t(1) << 24;

const fractal::Ifs& fern() {
  static const fractal::Ifs f = *fractal::ifs_preset("fern");
  return f;
}

const fractal::RenderRegion& fern_region() {
  static const fractal::RenderRegion r = *fractal::fit(
      *fractal::attractor_bounds(fern()), kSide, kSide, fractal::default_region(kSide, kSide));
  return r;
}

class RastrumChaos : public Drawing {
 public:
  explicit RastrumChaos(int threads) : threads_(threads) {}
  void run() override {
    fractal::ChaosOptions options;
    options.points = kPoints;
    options.threads = threads_;
    auto d = fractal::chaos_game(fern(), fern_region(), options);
    if (d.ok()) density_ = std::move(*d);
  }
  std::uint64_t coverage() const override {
    std::uint64_t n = 0;
    for (std::uint32_t c : density_.counts)
      n += c > 0 ? 1 : 0;
    return n;
  }
  std::string check() const override {
    if (density_.total() != kPoints)
      return std::to_string(density_.total()) + " points plotted, expected " +
             std::to_string(kPoints);
    return {};
  }

 private:
  int threads_;
  fractal::DensityImage density_;
};

class NaiveReference : public Drawing {
 public:
  NaiveReference() : counts_(std::size_t(kSide) * kSide) {}
  void run() override {
    std::fill(counts_.begin(), counts_.end(), 0u);
    const auto probabilities = *fractal::map_probabilities(fern(), fractal::MapWeights::area);
    std::uint64_t state = 1;
    auto next = [&state] {
      std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      return z ^ (z >> 31);
    };
    const rastrum::Mat3& to_pixel = fern_region().to_pixel;
    rastrum::Point2d p{0, 0};
    for (std::uint64_t n = 0; n < kPoints + 100; ++n) {
      double u = double(next() >> 11) * 0x1p-53;
      std::size_t k = 0;
      while (k + 1 < probabilities.size() && u >= probabilities[k])
        u -= probabilities[k++];
      p = fern().maps[k].transform.apply(p);
      if (n < 100) continue;
      const rastrum::Point2d q = to_pixel.apply(p);
      const double x = std::floor(q.x + 0.5), y = std::floor(q.y + 0.5);
      if (x >= 0 && x < kSide && y >= 0 && y < kSide)
        ++counts_[std::size_t(y) * kSide + std::size_t(x)];
    }
  }
  std::uint64_t coverage() const override {
    std::uint64_t n = 0;
    for (std::uint32_t c : counts_)
      n += c > 0 ? 1 : 0;
    return n;
  }

 private:
  std::vector<std::uint32_t> counts_;
};

Workload& chaos_workload() {
  static Workload w = [] {
    Workload w;
    w.id = "fern_chaos";
    w.title = "fern chaos game";
    w.metrics = {{"Mpoints/s", double(kPoints) / 1e6, true}};
    // The fern covers about a fifth of the 1024 x 1024 square at this density.
    w.check = [](const std::string&, std::uint64_t coverage) -> std::string {
      if (coverage > 100000 && coverage < 400000) return {};
      return std::to_string(coverage) + " pixels reached, expected 100000 to 400000";
    };
    w.goals = {{"naive-cpp-ref", 1.0}};
    return w;
  }();
  return w;
}

}  // namespace

void register_fractal_cases() {
  const Workload& w = chaos_workload();
  add_case(w, "rastrum", [] { return std::make_unique<RastrumChaos>(1); });
  add_case(w, "naive-cpp-ref", [] { return std::make_unique<NaiveReference>(); });
  add_case(w, "rastrum-2-threads", [] { return std::make_unique<RastrumChaos>(2); });
}

}  // namespace rastrum_bench
