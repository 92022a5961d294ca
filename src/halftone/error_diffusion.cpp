#include "rastrum/halftone/error_diffusion.hpp"
#include "rastrum/color/models.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include "halftone/halftone_p.hpp"
#include "rastrum/halftone/dither.hpp"

namespace rastrum::halftone {

namespace {

constexpr DiffusionTap kFloydSteinberg[] = {{1, 0, 7}, {-1, 1, 3}, {0, 1, 5}, {1, 1, 1}};
constexpr DiffusionTap kJarvisJudiceNinke[] = {{1, 0, 7},  {2, 0, 5}, {-2, 1, 3}, {-1, 1, 5},
                                               {0, 1, 7},  {1, 1, 5}, {2, 1, 3},  {-2, 2, 1},
                                               {-1, 2, 3}, {0, 2, 5}, {1, 2, 3},  {2, 2, 1}};
constexpr DiffusionTap kStucki[] = {{1, 0, 8},  {2, 0, 4}, {-2, 1, 2}, {-1, 1, 4},
                                    {0, 1, 8},  {1, 1, 4}, {2, 1, 2},  {-2, 2, 1},
                                    {-1, 2, 2}, {0, 2, 4}, {1, 2, 2},  {2, 2, 1}};
constexpr DiffusionTap kBurkes[] = {{1, 0, 8}, {2, 0, 4}, {-2, 1, 2}, {-1, 1, 4},
                                    {0, 1, 8}, {1, 1, 4}, {2, 1, 2}};
constexpr DiffusionTap kSierra[] = {{1, 0, 5}, {2, 0, 3}, {-2, 1, 2}, {-1, 1, 4}, {0, 1, 5},
                                    {1, 1, 4}, {2, 1, 2}, {-1, 2, 2}, {0, 2, 3},  {1, 2, 2}};
constexpr DiffusionTap kAtkinson[] = {{1, 0, 1}, {2, 0, 1}, {-1, 1, 1},
                                      {0, 1, 1}, {1, 1, 1}, {0, 2, 1}};

const std::array<DiffusionKernel, 6> kKernels{{
    {"floyd-steinberg", kFloydSteinberg, 16},
    {"jarvis-judice-ninke", kJarvisJudiceNinke, 48},
    {"stucki", kStucki, 42},
    {"burkes", kBurkes, 32},
    {"sierra", kSierra, 32},
    {"atkinson", kAtkinson, 8},
}};

constexpr int kMaxReach = 2;  // largest |dx| and dy a tap may have
constexpr int kRows = kMaxReach + 1;

Status check_kernel(const DiffusionKernel& kernel) {
  if (kernel.divisor < 1) return make_error("diffusion kernel divisor must be positive");
  long total = 0;
  for (const DiffusionTap& t : kernel.taps) {
    if (t.dy < 0 || t.dy > kMaxReach || t.dx < -kMaxReach || t.dx > kMaxReach ||
        (t.dy == 0 && t.dx <= 0)) {
      return make_error("diffusion tap must reach only unvisited pixels within 2 of the current");
    }
    if (t.weight < 0) return make_error("diffusion tap weights must not be negative");
    total += t.weight;
  }
  if (total > kernel.divisor) {
    return make_error("diffusion kernel weights must not sum past the divisor");
  }
  return {};
}

}  // namespace

const DiffusionKernel& diffusion_kernel(KernelId id) {
  return kKernels[std::size_t(id)];
}

std::span<const DiffusionKernel> diffusion_kernels() {
  return kKernels;
}

Status error_diffuse(Image& image, const DiffusionKernel& kernel, const DiffusionOptions& options) {
  if (Status s = detail::check_levels(options.levels); !s) return s;
  if (Status s = check_kernel(kernel); !s) return s;
  const int levels = options.levels;
  const int width = image.width();

  // Tone of each code value and of each output level in the space errors are measured in.
  std::array<float, 256> tone{};
  for (int v = 0; v < 256; ++v) {
    const double e = v / 255.0;
    tone[std::size_t(v)] = float(options.linear_light ? color::srgb_decode(e) : e);
  }
  std::vector<std::uint8_t> level_code(static_cast<std::size_t>(levels));
  std::vector<float> level_tone(static_cast<std::size_t>(levels));
  for (int k = 0; k < levels; ++k) {
    level_code[std::size_t(k)] = level_value(k, levels);
    level_tone[std::size_t(k)] = tone[level_code[std::size_t(k)]];
  }
  struct Share {
    int dx, dy;
    float fraction;
  };
  std::vector<Share> shares;
  for (const DiffusionTap& t : kernel.taps) {
    if (t.weight > 0) shares.push_back({t.dx, t.dy, float(t.weight) / float(kernel.divisor)});
  }

  // A ring of three error rows per channel, padded by kMaxReach on each side so taps past
  // the left and right edges land in discarded cells.
  const std::size_t padded = std::size_t(width + 2 * kMaxReach);
  std::vector<float> errors(std::size_t(kRows) * 3 * padded, 0.0f);
  auto error_row = [&](int scan_row, int c) {
    return errors.data() + (std::size_t(scan_row % kRows) * 3 + std::size_t(c)) * padded +
           kMaxReach;
  };

  for (int scan_row = 0; scan_row < image.height(); ++scan_row) {
    const int j = image.height() - 1 - scan_row;
    const bool reversed = options.serpentine && (scan_row % 2 == 1);
    const int step = reversed ? -1 : 1;
    auto row = image.row(j);
    for (int c = 0; c < 3; ++c) {
      std::array<float*, kRows> err{};
      for (int r = 0; r < kRows; ++r)
        err[std::size_t(r)] = error_row(scan_row + r, c);
      for (int n = 0; n < width; ++n) {
        const int i = reversed ? width - 1 - n : n;
        std::uint8_t& v = detail::channel(row[std::size_t(i)], c);
        const float wanted = tone[v] + err[0][i];
        // Nearest level tone: the first level above `wanted`, or the one below it.
        auto above = std::upper_bound(level_tone.begin(), level_tone.end(), wanted);
        std::size_t k = std::size_t(above - level_tone.begin());
        if (k == level_tone.size() ||
            (k > 0 && wanted - level_tone[k - 1] <= level_tone[k] - wanted)) {
          --k;
        }
        v = level_code[k];
        const float residual = wanted - level_tone[k];
        for (const Share& s : shares)
          err[std::size_t(s.dy)][i + step * s.dx] += residual * s.fraction;
      }
      // The row just finished becomes the ring's row two ahead: clear it for reuse.
      std::fill_n(err[0] - kMaxReach, padded, 0.0f);
    }
  }
  return {};
}

Status diffused_halftone(Image& image, int n, CellOrder order, const DiffusionKernel& kernel,
                         std::uint64_t seed) {
  // Up to n = 15 the block level k survives the trip through 8 bits: level_value(k, n^2 + 1)
  // is within 1/2 of k * 255 / n^2, which moves k by at most n^2 / 510 < 1/2.
  if (n < 1 || n > 15) {
    return make_error("diffused halftone cell size must be in 1..15, got " + std::to_string(n));
  }
  if (order != CellOrder::random) {
    // Reject a bad cell before the image is touched.
    if (auto cell = halftone_cell(n, order); !cell) return cell.error();
  }
  const int bw = (image.width() + n - 1) / n, bh = (image.height() + n - 1) / n;
  auto blocks = Image::create(bw, bh);
  if (!blocks) return blocks.error();
  for (int by = 0; by < bh; ++by) {
    for (int bx = 0; bx < bw; ++bx) {
      const int x0 = bx * n, y0 = by * n;
      const int w = std::min(n, image.width() - x0), h = std::min(n, image.height() - y0);
      std::array<long, 3> sum{};
      for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
          Rgba8 p = image.at(x0 + x, y0 + y);
          for (int c = 0; c < 3; ++c)
            sum[std::size_t(c)] += detail::channel(p, c);
        }
      }
      const long pixels = long(w) * h;
      Rgba8& b = blocks->at(bx, by);
      for (int c = 0; c < 3; ++c) {
        detail::channel(b, c) = std::uint8_t((2 * sum[std::size_t(c)] + pixels) / (2 * pixels));
      }
    }
  }
  if (Status s = error_diffuse(*blocks, kernel, {n * n + 1, false, false}); !s) return s;
  // Every block becomes flat at its chosen level; halftoning then draws that level's pattern.
  for (int j = 0; j < image.height(); ++j) {
    for (int i = 0; i < image.width(); ++i) {
      const Rgba8 b = blocks->at(i / n, j / n);
      Rgba8& p = image.at(i, j);
      p = {b.r, b.g, b.b, p.a};
    }
  }
  return halftone(image, n, order, seed);
}

}  // namespace rastrum::halftone
