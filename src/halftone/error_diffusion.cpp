#include "rastrum/halftone/error_diffusion.hpp"
#include "rastrum/color/models.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <iterator>
#include <string>
#include <utility>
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

// Tones are integers: code values (or linear light on the same 0..255 scale) in units of
// 2^-16, so every error and every share of it is an exact integer. 64 bits because the
// bound below grows with the image: after n pixels no residual exceeds half the range
// plus 12 n units (each of at most 12 shares is rounded by less than one unit), far
// below 2^63 for any image Image::create allows.
using Tone = std::int64_t;
constexpr int kFractionBits = 16;
constexpr Tone kFullScale = Tone(255) << kFractionBits;

// Everything the quantiser needs, built once per call.
struct LevelSet {
  std::array<Tone, 256> tone_of_code{};  // tone of each input code value
  int levels = 2;
  std::array<std::uint8_t, 256> code{};    // output code of level k
  std::array<Tone, 256> tone{};            // tone of level k
  std::array<Tone, 255> twice_midpoint{};  // tone[k] + tone[k + 1]
  // Code-value tones only: level of each half-code bin (b/2, (b+1)/2], b = 0..509.
  std::array<std::uint8_t, 510> level_of_bin{};
};

LevelSet make_level_set(int levels, bool linear_light) {
  LevelSet s;
  s.levels = levels;
  for (int v = 0; v < 256; ++v) {
    s.tone_of_code[std::size_t(v)] =
        linear_light ? Tone(std::llround(color::srgb_decode(v / 255.0) * double(kFullScale)))
                     : Tone(v) << kFractionBits;
  }
  for (int k = 0; k < levels; ++k) {
    s.code[std::size_t(k)] = level_value(k, levels);
    s.tone[std::size_t(k)] = s.tone_of_code[s.code[std::size_t(k)]];
  }
  for (int k = 0; k + 1 < levels; ++k)
    s.twice_midpoint[std::size_t(k)] = s.tone[std::size_t(k)] + s.tone[std::size_t(k) + 1];
  if (!linear_light) {
    // Midpoints of code-value levels are half-integers: midpoint m/2 lies in no bin's
    // interior, so each bin holds one level (ties go to the lower level).
    for (int b = 0; b < 510; ++b) {
      int k = 0;
      while (k + 1 < levels && s.code[std::size_t(k)] + s.code[std::size_t(k) + 1] <= b)
        ++k;
      s.level_of_bin[std::size_t(b)] = std::uint8_t(k);
    }
  }
  return s;
}

// The nearest level to a tone, ties to the lower one: its output code and its tone. Three
// ways with one answer: a compare for two levels, a table of half-code bins for code-value
// tones, and a binary search of the midpoints for linear light. Each copies what it needs
// out of the LevelSet, so the pixel stores cannot make the compiler reload it.
struct Pick {
  std::uint8_t code;
  Tone tone;
};
class TwoLevels {
 public:
  static constexpr bool two_levels = true;
  explicit TwoLevels(const LevelSet& s)
      : threshold_(s.twice_midpoint[0] >> 1),  // 2w > m exactly when w > floor(m / 2)
        low_code_(s.code[0]),
        high_code_(s.code[1]),
        low_tone_(s.tone[0]),
        high_tone_(s.tone[1]) {}
  // All ones when `wanted` takes the high level, else zero. The outcome is close to random,
  // so it is a mask for bitwise selects, not a condition: a branch would be mispredicted
  // half the time. (|threshold - wanted| < 2^62, see Tone.)
  Tone high_mask(Tone wanted) const { return (threshold_ - wanted) >> 63; }
  static Tone select(Tone mask, Tone low, Tone high) { return low ^ ((low ^ high) & mask); }
  Pick operator()(Tone wanted) const {
    const Tone mask = high_mask(wanted);
    return {std::uint8_t(select(mask, low_code_, high_code_)), select(mask, low_tone_, high_tone_)};
  }
  std::uint8_t code(Tone mask) const { return std::uint8_t(select(mask, low_code_, high_code_)); }
  Tone low_tone() const { return low_tone_; }
  Tone high_tone() const { return high_tone_; }

 private:
  Tone threshold_;
  Tone low_code_, high_code_;
  Tone low_tone_, high_tone_;
};
class BinnedLevels {
 public:
  static constexpr bool two_levels = false;
  explicit BinnedLevels(const LevelSet& s) : s_(s) {}
  Pick operator()(Tone wanted) const {
    const Tone clamped = std::clamp<Tone>(wanted, 1, kFullScale);
    const std::size_t k = s_.level_of_bin[std::size_t((clamped - 1) >> (kFractionBits - 1))];
    return {s_.code[k], s_.tone[k]};
  }

 private:
  const LevelSet& s_;
};
class SearchedLevels {
 public:
  static constexpr bool two_levels = false;
  explicit SearchedLevels(const LevelSet& s) : s_(s) {}
  Pick operator()(Tone wanted) const {
    // Counts the midpoints below `wanted`; steps 128, 64, ..., 1 reach all 255.
    const int midpoints = s_.levels - 1;
    int k = 0;
    for (int step = 128; step > 0; step >>= 1) {
      if (k + step <= midpoints && 2 * wanted > s_.twice_midpoint[std::size_t(k + step - 1)]) {
        k += step;
      }
    }
    return {s_.code[std::size_t(k)], s_.tone[std::size_t(k)]};
  }

 private:
  const LevelSet& s_;
};

// floor(x / d), also for negative x.
constexpr Tone floor_div(Tone x, Tone d) {
  const Tone q = x / d;
  return q - Tone((x % d != 0) && ((x < 0) != (d < 0)));
}

// A kernel known at compile time: the taps are unrolled and the shares along the row are
// carried in registers.
template <const DiffusionTap* Taps, std::size_t Count, int Divisor>
struct FixedKernel {
  static constexpr std::size_t count = Count;
  static constexpr int divisor = Divisor;
  static constexpr DiffusionTap tap(std::size_t k) { return Taps[k]; }
  // The farthest row a tap reaches.
  static constexpr int reach = [] {
    int r = 0;
    for (std::size_t k = 0; k < Count; ++k)
      r = std::max(r, Taps[k].dy);
    return r;
  }();
  static constexpr Tone cumulative(std::size_t k) {
    Tone c = 0;
    for (std::size_t t = 0; t <= k; ++t)
      c += Taps[t].weight;
    return c;
  }
};

// Splits the residual among the taps in their order: tap k gets
// floor(R C_k / D) - floor(R C_(k-1) / D), C_k the sum of the first k + 1 weights, so the
// shares add up to floor(R W / D) exactly (all of R when the weights sum to the divisor).
template <class Kernel, class Quantiser, int Step>
void diffuse_row_fixed(std::uint8_t* pixels, int width, Tone* const* rows, const LevelSet& s,
                       const DiffusionKernel&) {
  constexpr auto share_floor = [](Tone product) {
    if constexpr (std::has_single_bit(unsigned(Kernel::divisor))) {
      return product >> std::countr_zero(unsigned(Kernel::divisor));
    } else {
      return floor_div(product, Kernel::divisor);
    }
  };
  const Quantiser quantise(s);
  const std::array<Tone, 256> tone_of_code = s.tone_of_code;
  const Tone* const current = rows[0];
  const std::array<Tone*, kMaxReach> next_rows{rows[1], rows[2]};
  // This row's shares, kept in registers until no later pixel of the row adds to them:
  // along the row for the next two pixels, and for the cells i - 2 .. i + 2 (in scan
  // direction) of each of the next two rows.
  Tone ahead1 = 0, ahead2 = 0;
  std::array<std::array<Tone, 2 * kMaxReach + 1>, kMaxReach> below{};
  int i = Step > 0 ? 0 : width - 1;
  for (int n = 0; n < width; ++n, i += Step) {
    const Tone wanted = (tone_of_code[pixels[i]] + current[i]) + ahead1;
    // The residual, and the first tap's share floor(R C_0 / D) (which the next pixel waits
    // for): with two levels both candidates are worked out while the comparison runs.
    Tone residual, first_upto;
    if constexpr (Quantiser::two_levels) {
      const Tone low = wanted - quantise.low_tone(), high = wanted - quantise.high_tone();
      const Tone low_upto = share_floor(low * Kernel::cumulative(0));
      const Tone high_upto = share_floor(high * Kernel::cumulative(0));
      const Tone mask = quantise.high_mask(wanted);
      pixels[i] = quantise.code(mask);
      residual = TwoLevels::select(mask, low, high);
      first_upto = TwoLevels::select(mask, low_upto, high_upto);
    } else {
      const Pick level = quantise(wanted);
      pixels[i] = level.code;
      residual = wanted - level.tone;
      first_upto = share_floor(residual * Kernel::cumulative(0));
    }
    ahead1 = ahead2;
    ahead2 = 0;
    Tone before = 0;
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      (
          [&] {
            constexpr DiffusionTap t = Kernel::tap(K);
            const Tone upto = K == 0 ? first_upto : share_floor(residual * Kernel::cumulative(K));
            const Tone share = upto - before;
            before = upto;
            if constexpr (t.dy == 0) {
              (t.dx == 1 ? ahead1 : ahead2) += share;
            } else {
              below[std::size_t(t.dy - 1)][std::size_t(t.dx + kMaxReach)] += share;
            }
          }(),
          ...);
    }
    (std::make_index_sequence<Kernel::count>{});
    for (int dy = 1; dy <= Kernel::reach; ++dy) {
      auto& window = below[std::size_t(dy - 1)];
      next_rows[std::size_t(dy - 1)][i - kMaxReach * Step] += window[0];
      for (std::size_t m = 0; m + 1 < window.size(); ++m)
        window[m] = window[m + 1];
      window.back() = 0;
    }
  }
  // Still held: the cells last - 1 .. last + 2 of the last pixel, windows already shifted
  // past it (cells past the edge are padding).
  for (int dy = 1; dy <= Kernel::reach; ++dy) {
    const auto& window = below[std::size_t(dy - 1)];
    for (int m = 0; m + 1 < int(window.size()); ++m)
      next_rows[std::size_t(dy - 1)][i + (m - kMaxReach) * Step] += window[std::size_t(m)];
  }
}

// Any kernel that passes check_kernel, with the same split.
template <class Quantiser, int Step>
void diffuse_row_general(std::uint8_t* pixels, int width, Tone* const* rows, const LevelSet& s,
                         const DiffusionKernel& kernel) {
  const Quantiser quantise(s);
  for (int n = 0; n < width; ++n) {
    const int i = Step > 0 ? n : width - 1 - n;
    const Tone wanted = s.tone_of_code[pixels[i]] + rows[0][i];
    const Pick level = quantise(wanted);
    pixels[i] = level.code;
    const Tone residual = wanted - level.tone;
    Tone cumulative = 0, before = 0;
    for (const DiffusionTap& t : kernel.taps) {
      cumulative += t.weight;
      const Tone upto = floor_div(residual * cumulative, kernel.divisor);
      rows[t.dy][i + Step * t.dx] += upto - before;
      before = upto;
    }
  }
}

using RowFn = void (*)(std::uint8_t*, int, Tone* const*, const LevelSet&, const DiffusionKernel&);

using FloydSteinberg = FixedKernel<kFloydSteinberg, std::size(kFloydSteinberg), 16>;
using JarvisJudiceNinke = FixedKernel<kJarvisJudiceNinke, std::size(kJarvisJudiceNinke), 48>;
using Stucki = FixedKernel<kStucki, std::size(kStucki), 42>;
using Burkes = FixedKernel<kBurkes, std::size(kBurkes), 32>;
using Sierra = FixedKernel<kSierra, std::size(kSierra), 32>;
using Atkinson = FixedKernel<kAtkinson, std::size(kAtkinson), 8>;

// The built-in kernel with exactly these taps (in this order) and divisor, if any.
int fixed_kernel_index(const DiffusionKernel& kernel) {
  for (std::size_t k = 0; k < kKernels.size(); ++k) {
    const DiffusionKernel& known = kKernels[k];
    if (known.divisor != kernel.divisor || known.taps.size() != kernel.taps.size()) continue;
    bool same = true;
    for (std::size_t t = 0; t < known.taps.size(); ++t) {
      const DiffusionTap a = known.taps[t], b = kernel.taps[t];
      same &= a.dx == b.dx && a.dy == b.dy && a.weight == b.weight;
    }
    if (same) return int(k);
  }
  return -1;
}

template <class Quantiser, int Step>
RowFn row_function(int fixed_index) {
  switch (fixed_index) {
    case 0:
      return diffuse_row_fixed<FloydSteinberg, Quantiser, Step>;
    case 1:
      return diffuse_row_fixed<JarvisJudiceNinke, Quantiser, Step>;
    case 2:
      return diffuse_row_fixed<Stucki, Quantiser, Step>;
    case 3:
      return diffuse_row_fixed<Burkes, Quantiser, Step>;
    case 4:
      return diffuse_row_fixed<Sierra, Quantiser, Step>;
    case 5:
      return diffuse_row_fixed<Atkinson, Quantiser, Step>;
    default:
      return diffuse_row_general<Quantiser, Step>;
  }
}

template <int Step>
RowFn row_function(int fixed_index, int levels, bool linear_light) {
  if (levels == 2) return row_function<TwoLevels, Step>(fixed_index);
  if (linear_light) return row_function<SearchedLevels, Step>(fixed_index);
  return row_function<BinnedLevels, Step>(fixed_index);
}

// One channel's diffusion: the row functions for both directions and a ring of three
// error rows, padded by kMaxReach on each side so taps past the left and right edges land
// in cells that are never read.
class ChannelDiffuser {
 public:
  ChannelDiffuser(const DiffusionKernel& kernel, const DiffusionOptions& options,
                  const LevelSet& levels, int width)
      : kernel_(kernel),
        levels_(levels),
        width_(width),
        serpentine_(options.serpentine),
        padded_(std::size_t(width) + 2 * kMaxReach),
        errors_(std::size_t(kRows) * padded_, 0) {
    const int fixed = fixed_kernel_index(kernel);
    forward_ = row_function<1>(fixed, options.levels, options.linear_light);
    backward_ = row_function<-1>(fixed, options.levels, options.linear_light);
  }

  // Quantises one row of codes in place; scan rows come in order 0, 1, 2, ...
  void diffuse(std::uint8_t* pixels, int scan_row) {
    std::array<Tone*, kRows> rows{};
    for (int r = 0; r < kRows; ++r)
      rows[std::size_t(r)] =
          errors_.data() + std::size_t((scan_row + r) % kRows) * padded_ + kMaxReach;
    const bool reversed = serpentine_ && scan_row % 2 == 1;
    (reversed ? backward_ : forward_)(pixels, width_, rows.data(), levels_, kernel_);
    // The row just finished becomes the ring's row two ahead: clear it for reuse.
    std::fill_n(rows[0] - kMaxReach, padded_, Tone(0));
  }

 private:
  const DiffusionKernel& kernel_;
  const LevelSet& levels_;
  int width_;
  bool serpentine_;
  std::size_t padded_;
  std::vector<Tone> errors_;
  RowFn forward_ = nullptr;
  RowFn backward_ = nullptr;
};

Status check_diffusion(const DiffusionKernel& kernel, const DiffusionOptions& options) {
  if (Status s = detail::check_levels(options.levels); !s) return s;
  return check_kernel(kernel);
}

}  // namespace

const DiffusionKernel& diffusion_kernel(KernelId id) {
  return kKernels[std::size_t(id)];
}

std::span<const DiffusionKernel> diffusion_kernels() {
  return kKernels;
}

Status error_diffuse(GrayImage& image, const DiffusionKernel& kernel,
                     const DiffusionOptions& options) {
  if (Status s = check_diffusion(kernel, options); !s) return s;
  const LevelSet levels = make_level_set(options.levels, options.linear_light);
  ChannelDiffuser diffuser(kernel, options, levels, image.width());
  for (int scan_row = 0; scan_row < image.height(); ++scan_row)
    diffuser.diffuse(image.row(image.height() - 1 - scan_row).data(), scan_row);
  return {};
}

Status error_diffuse(Image& image, const DiffusionKernel& kernel, const DiffusionOptions& options) {
  if (Status s = check_diffusion(kernel, options); !s) return s;
  const LevelSet levels = make_level_set(options.levels, options.linear_light);
  const int width = image.width();
  // Each channel is diffused on its own, exactly as a grey image of that channel would be.
  std::array<ChannelDiffuser, 3> channels{ChannelDiffuser(kernel, options, levels, width),
                                          ChannelDiffuser(kernel, options, levels, width),
                                          ChannelDiffuser(kernel, options, levels, width)};
  std::vector<std::uint8_t> codes(static_cast<std::size_t>(width));
  for (int scan_row = 0; scan_row < image.height(); ++scan_row) {
    auto row = image.row(image.height() - 1 - scan_row);
    for (int c = 0; c < 3; ++c) {
      for (int i = 0; i < width; ++i)
        codes[std::size_t(i)] = detail::channel(row[std::size_t(i)], c);
      channels[std::size_t(c)].diffuse(codes.data(), scan_row);
      for (int i = 0; i < width; ++i)
        detail::channel(row[std::size_t(i)], c) = codes[std::size_t(i)];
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
