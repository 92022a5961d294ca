// The chaos game: one point hops from map to map, chosen at random by weight, and every
// landing is counted in its pixel.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <new>
#include <system_error>
#include <thread>

#include "fractal/affine_p.hpp"
#include "rastrum/fractal/render.hpp"

namespace rastrum::fractal {
namespace {

// Buffers (all threads together) are limited to this many bytes.
constexpr std::uint64_t kMaxBufferBytes = std::uint64_t(2) << 30;

struct Coefficients {
  double a, b, c, d, e, f;
};

struct Plan {
  std::vector<Coefficients> maps;  // in plotting coordinates: pixel (i, j) is [i, i+1) x [j, j+1)
  MapSelector selector;
  Point2d start;
  int width, height;  // of the plotting grid
  std::uint64_t points;
  int warmup;
  std::uint64_t seed;
};

// Runs chunk `chunk` of the plan, adding its counts into `counts`.
void run_chunk(const Plan& plan, std::uint64_t chunk, std::uint32_t* counts) {
  std::uint64_t state =
      detail::splitmix_mix(plan.seed ^ detail::splitmix_mix(chunk + 0x9e3779b97f4a7c15ull));
  auto next = [&state] { return detail::splitmix_mix(state += 0x9e3779b97f4a7c15ull); };
  const std::uint64_t begin = chunk * kChaosChunk;
  const std::uint64_t n = std::min(kChaosChunk, plan.points - begin);
  const Coefficients* maps = plan.maps.data();
  const std::uint64_t* thresholds = plan.selector.thresholds.data();
  const std::size_t last = plan.selector.thresholds.size() - 1;
  const double w = plan.width, h = plan.height;
  const std::size_t stride = std::size_t(plan.width);
  double x = plan.start.x, y = plan.start.y;
  auto pick = [&](std::uint32_t r) {
    std::size_t k = 0;
    for (std::size_t t = 0; t < last; ++t)
      k += std::uint64_t(r) >= thresholds[t] ? 1 : 0;
    return k;
  };
  auto step = [&](std::uint32_t r) {
    const Coefficients& m = maps[pick(r)];
    const double nx = m.a * x + m.b * y + m.c;
    y = m.d * x + m.e * y + m.f;
    x = nx;
  };
  auto plot = [&] {
    // Non-negative, so truncation is floor; NaN fails both tests.
    if (x >= 0 && x < w && y >= 0 && y < h) ++counts[std::size_t(y) * stride + std::size_t(x)];
  };
  for (int i = 0; i < plan.warmup; ++i)
    step(std::uint32_t(next()));
  std::uint64_t i = 0;
  // Two choices from every 64-bit number.
  for (; i + 2 <= n; i += 2) {
    const std::uint64_t r = next();
    step(std::uint32_t(r));
    plot();
    step(std::uint32_t(r >> 32));
    plot();
  }
  if (i < n) {
    step(std::uint32_t(next()));
    plot();
  }
}

}  // namespace

std::uint32_t DensityImage::max_count() const {
  std::uint32_t m = 0;
  for (std::uint32_t c : counts)
    m = std::max(m, c);
  return m;
}

std::uint64_t DensityImage::total() const {
  std::uint64_t t = 0;
  for (std::uint32_t c : counts)
    t += c;
  return t;
}

Result<DensityImage> chaos_game(const Ifs& ifs, const RenderRegion& region,
                                const ChaosOptions& options) {
  if (Status s = check_contractive(ifs); !s) return s.error();
  if (!ifs.condensation.empty())
    return make_error("condensation sets need the deterministic method");
  if (options.points > kMaxChaosPoints)
    return make_error("points: " + std::to_string(options.points) + " is more than the " +
                      std::to_string(kMaxChaosPoints) + " allowed");
  if (options.warmup < 0 || options.warmup > 1'000'000)
    return make_error("warmup: expected 0 to 1000000");
  if (options.supersample < 1 || options.supersample > 4)
    return make_error("supersample: expected 1 to 4");
  if (options.threads < 0) return make_error("threads: expected 0 (every core) or more");
  if (region.width < 1 || region.height < 1 || region.width > kMaxImageSide ||
      region.height > kMaxImageSide)
    return make_error("the region's size is out of range (1 to 16384 a side)");
  const int k = options.supersample;
  const std::uint64_t fine_pixels = std::uint64_t(region.width) * region.height * k * k;
  if (fine_pixels * 4 > kMaxBufferBytes)
    return make_error("the supersampled image needs more than 2 GiB");
  auto probabilities = map_probabilities(ifs, options.weights);
  if (!probabilities) return probabilities.error();
  auto selector = make_selector(*probabilities);
  if (!selector) return selector.error();

  // Plotting coordinates: the supersampled grid shifted by half a fine pixel, so a point's
  // fine pixel is (floor(x), floor(y)). Coarse pixel i spans fine pixels k i .. k i + k - 1.
  const double half = 0.5 * k;
  const Mat3 to_plot = Mat3::affine(k, 0, half, 0, k, half) * region.to_pixel;
  Plan plan;
  for (const IfsMap& m : ifs.maps) {
    const Mat3 c = detail::conjugate(m.transform, to_plot);
    plan.maps.push_back({c(0, 0), c(0, 1), c(0, 2), c(1, 0), c(1, 1), c(1, 2)});
  }
  plan.selector = std::move(*selector);
  plan.start = to_plot.apply(fixed_point(ifs.maps[0].transform));
  plan.width = region.width * k;
  plan.height = region.height * k;
  plan.points = options.points;
  plan.warmup = options.warmup;
  plan.seed = options.seed;

  const std::uint64_t chunks = (options.points + kChaosChunk - 1) / kChaosChunk;
  std::uint64_t threads = options.threads == 0 ? std::max(1u, std::thread::hardware_concurrency())
                                               : unsigned(options.threads);
  threads = std::clamp<std::uint64_t>(threads, 1, std::max<std::uint64_t>(chunks, 1));
  threads = std::min<std::uint64_t>(
      threads, std::max<std::uint64_t>(1, kMaxBufferBytes / (fine_pixels * 4)));

  // Buffers are allocated here, before any thread starts, so that running out of memory is
  // an error rather than a failure inside a thread.
  std::vector<std::vector<std::uint32_t>> buffers;
  try {
    for (std::size_t t = 0; t < threads; ++t)
      buffers.emplace_back(fine_pixels, 0u);
  } catch (const std::bad_alloc&) {
    if (buffers.empty()) return make_error("not enough memory for the density image");
  }
  std::atomic<std::uint64_t> next_chunk{0};
  auto worker = [&](std::size_t t) {
    for (std::uint64_t c; (c = next_chunk.fetch_add(1)) < chunks;)
      run_chunk(plan, c, buffers[t].data());
  };
  // The chunk split does not depend on how many threads start: if the system refuses one,
  // the others (and this thread) take its chunks.
  std::vector<std::thread> pool;
  try {
    for (std::size_t t = 1; t < buffers.size(); ++t)
      pool.emplace_back(worker, t);
  } catch (const std::system_error&) {
  }
  worker(0);
  for (std::thread& th : pool)
    th.join();
  std::vector<std::uint32_t>& sum = buffers[0];
  for (std::size_t t = 1; t < buffers.size(); ++t)
    for (std::size_t p = 0; p < fine_pixels; ++p)
      sum[p] += buffers[t][p];

  DensityImage out;
  out.width = region.width;
  out.height = region.height;
  if (k == 1) {
    out.counts = std::move(sum);
    return out;
  }
  out.counts.assign(std::size_t(region.width) * region.height, 0);
  const std::size_t fine_width = std::size_t(plan.width);
  for (int fj = 0; fj < plan.height; ++fj)
    for (int fi = 0; fi < plan.width; ++fi)
      out.counts[std::size_t(fj / k) * region.width + std::size_t(fi / k)] +=
          sum[fj * fine_width + fi];
  return out;
}

}  // namespace rastrum::fractal
