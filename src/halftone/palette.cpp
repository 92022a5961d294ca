#include "rastrum/halftone/palette.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <string>

#include "rastrum/color/models.hpp"

namespace rastrum::halftone {
namespace {

constexpr int kCellBits = 3;  // a cell spans 8 codes per channel
constexpr int kCellsPerSide = 256 >> kCellBits;

// Metric coordinates of each 8-bit code, per metric; increasing in the code.
struct Tones {
  std::array<std::int32_t, 256> srgb{};
  std::array<std::int32_t, 256> linear{};
};

const Tones& tones() {
  static const Tones t = [] {
    Tones out;
    for (int v = 0; v < 256; ++v) {
      out.srgb[std::size_t(v)] = v;
      out.linear[std::size_t(v)] =
          std::int32_t(std::lround(65535.0 * color::srgb_decode(v / 255.0)));
    }
    return out;
  }();
  return t;
}

const std::array<std::int32_t, 256>& tone_of(PaletteMetric metric) {
  return metric == PaletteMetric::linear_light ? tones().linear : tones().srgb;
}

// The code whose tone is nearest `value` (ties to the lower code).
std::uint8_t code_of_tone(const std::array<std::int32_t, 256>& tone, double value) {
  auto above = std::lower_bound(tone.begin(), tone.end(), value,
                                [](std::int32_t t, double v) { return double(t) < v; });
  std::size_t k = std::size_t(above - tone.begin());
  if (k == tone.size()) return 255;
  if (k > 0 && value - double(tone[k - 1]) <= double(tone[k]) - value) --k;
  return std::uint8_t(k);
}

Status check_palette(std::span<const Rgba8> palette) {
  if (palette.empty() || palette.size() > std::size_t(kMaxPaletteColors)) {
    return make_error("a palette needs 1..256 colours, got " + std::to_string(palette.size()));
  }
  return {};
}

std::int64_t square(std::int64_t v) {
  return v * v;
}

int hex_digit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::uint32_t pack(Rgba8 c) {
  return std::uint32_t(c.r) << 16 | std::uint32_t(c.g) << 8 | c.b;
}

Rgba8 unpack(std::uint32_t v) {
  return {std::uint8_t(v >> 16), std::uint8_t(v >> 8), std::uint8_t(v), 255};
}

}  // namespace

Result<std::vector<Rgba8>> parse_palette(std::string_view text) {
  std::vector<Rgba8> palette;
  int line_number = 0;
  while (!text.empty()) {
    ++line_number;
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    text = end == std::string_view::npos ? std::string_view{} : text.substr(end + 1);
    if (std::size_t comment = line.find(';'); comment != std::string_view::npos)
      line = line.substr(0, comment);
    const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r'; };
    while (!line.empty() && blank(line.front()))
      line.remove_prefix(1);
    while (!line.empty() && blank(line.back()))
      line.remove_suffix(1);
    if (line.empty()) continue;
    const std::string where = "palette line " + std::to_string(line_number) + ": ";
    if (line.front() != '#' || (line.size() != 7 && line.size() != 9)) {
      return make_error(where + "expected #rrggbb or #rrggbbaa, got \"" + std::string(line) + "\"");
    }
    std::array<std::uint8_t, 4> channels{0, 0, 0, 255};
    for (std::size_t k = 0; 1 + 2 * k < line.size(); ++k) {
      const int hi = hex_digit(line[1 + 2 * k]), lo = hex_digit(line[2 + 2 * k]);
      if (hi < 0 || lo < 0) {
        return make_error(where + "\"" + std::string(line) + "\" is not a hexadecimal colour");
      }
      channels[k] = std::uint8_t(hi * 16 + lo);
    }
    if (palette.size() == std::size_t(kMaxPaletteColors)) {
      return make_error(where + "more than 256 colours");
    }
    palette.push_back({channels[0], channels[1], channels[2], channels[3]});
  }
  if (palette.empty()) return make_error("palette: no colours");
  return palette;
}

std::string format_palette(std::span<const Rgba8> palette) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out;
  for (Rgba8 c : palette) {
    out += '#';
    for (std::uint8_t v : {c.r, c.g, c.b}) {
      out += kHex[v >> 4];
      out += kHex[v & 15];
    }
    if (!c.opaque()) {
      out += kHex[c.a >> 4];
      out += kHex[c.a & 15];
    }
    out += '\n';
  }
  return out;
}

Result<PaletteMatcher> PaletteMatcher::create(std::span<const Rgba8> palette,
                                              PaletteMetric metric) {
  if (Status s = check_palette(palette); !s) return s.error();
  PaletteMatcher m;
  m.palette_.assign(palette.begin(), palette.end());
  m.metric_ = metric;
  const auto& tone = tone_of(metric);
  const std::size_t n = palette.size();
  m.coords_.resize(3 * n);
  for (std::size_t k = 0; k < n; ++k) {
    m.coords_[3 * k] = tone[palette[k].r];
    m.coords_[3 * k + 1] = tone[palette[k].g];
    m.coords_[3 * k + 2] = tone[palette[k].b];
  }
  // Per cell, an entry is a candidate when its least distance to the cell's box is at most
  // the smallest largest distance of any entry: beyond that it is strictly farther than that
  // entry from every colour of the cell. Integer arithmetic, so the pruning is exact.
  constexpr int kCells = kCellsPerSide * kCellsPerSide * kCellsPerSide;
  m.cell_begin_.resize(std::size_t(kCells) + 1);
  std::vector<std::int64_t> least(n);
  for (int cell = 0; cell < kCells; ++cell) {
    const int cr = cell / (kCellsPerSide * kCellsPerSide),
              cg = (cell / kCellsPerSide) % kCellsPerSide, cb = cell % kCellsPerSide;
    std::array<std::int32_t, 3> lo{}, hi{};
    const std::array<int, 3> index{cr, cg, cb};
    for (int c = 0; c < 3; ++c) {
      lo[std::size_t(c)] = tone[std::size_t(index[std::size_t(c)] << kCellBits)];
      hi[std::size_t(c)] = tone[std::size_t((index[std::size_t(c)] << kCellBits) + 7)];
    }
    std::int64_t bound = std::numeric_limits<std::int64_t>::max();
    for (std::size_t k = 0; k < n; ++k) {
      std::int64_t near = 0, far = 0;
      for (std::size_t c = 0; c < 3; ++c) {
        const std::int64_t p = m.coords_[3 * k + c];
        if (p < lo[c]) near += square(lo[c] - p);
        if (p > hi[c]) near += square(p - hi[c]);
        far += std::max(square(p - lo[c]), square(p - hi[c]));
      }
      least[k] = near;
      bound = std::min(bound, far);
    }
    m.cell_begin_[std::size_t(cell)] = std::uint32_t(m.cell_entries_.size());
    for (std::size_t k = 0; k < n; ++k)
      if (least[k] <= bound) m.cell_entries_.push_back(std::uint8_t(k));
  }
  m.cell_begin_[std::size_t(kCells)] = std::uint32_t(m.cell_entries_.size());
  return m;
}

int PaletteMatcher::nearest(std::uint8_t r, std::uint8_t g, std::uint8_t b) const {
  const auto& tone = tone_of(metric_);
  const std::int64_t x = tone[r], y = tone[g], z = tone[b];
  const std::size_t cell =
      (std::size_t(r >> kCellBits) * kCellsPerSide + (g >> kCellBits)) * kCellsPerSide +
      (b >> kCellBits);
  const std::uint32_t begin = cell_begin_[cell], end = cell_begin_[cell + 1];
  int best = cell_entries_[begin];
  std::int64_t best_distance = std::numeric_limits<std::int64_t>::max();
  for (std::uint32_t e = begin; e < end; ++e) {
    const std::size_t k = cell_entries_[e];
    const std::int64_t d = square(coords_[3 * k] - x) + square(coords_[3 * k + 1] - y) +
                           square(coords_[3 * k + 2] - z);
    if (d < best_distance) {  // strict: an equal distance keeps the lower index
      best_distance = d;
      best = int(k);
    }
  }
  return best;
}

int PaletteMatcher::nearest_exhaustive(Rgba8 c) const {
  int best = 0;
  std::int64_t best_distance = distance(c, palette_[0]);
  for (std::size_t k = 1; k < palette_.size(); ++k) {
    const std::int64_t d = distance(c, palette_[k]);
    if (d < best_distance) {
      best_distance = d;
      best = int(k);
    }
  }
  return best;
}

std::int64_t PaletteMatcher::distance(Rgba8 a, Rgba8 b) const {
  const auto& tone = tone_of(metric_);
  return square(tone[a.r] - tone[b.r]) + square(tone[a.g] - tone[b.g]) +
         square(tone[a.b] - tone[b.b]);
}

namespace {

struct Bin {
  std::uint32_t color;  // packed r, g, b
  std::uint32_t count;
};

// The exact histogram, ascending by colour: one bin per distinct colour. The packed colours
// are sorted by an LSD radix sort (three byte passes), linear in the pixel count and with
// memory twice the image's.
std::vector<Bin> histogram(const Image& image) {
  std::vector<std::uint32_t> keys, scratch(image.pixels().size());
  keys.reserve(image.pixels().size());
  for (Rgba8 p : image.pixels())
    keys.push_back(pack(p));
  for (int shift = 0; shift < 24; shift += 8) {
    std::array<std::size_t, 257> start{};
    for (std::uint32_t k : keys)
      ++start[((k >> shift) & 255u) + 1];
    for (std::size_t d = 1; d < start.size(); ++d)
      start[d] += start[d - 1];
    for (std::uint32_t k : keys)
      scratch[start[(k >> shift) & 255u]++] = k;
    keys.swap(scratch);
  }
  std::vector<Bin> bins;
  for (std::size_t k = 0; k < keys.size();) {
    std::size_t run = k;
    while (run < keys.size() && keys[run] == keys[k])
      ++run;
    bins.push_back({keys[k], std::uint32_t(run - k)});
    k = run;
  }
  return bins;
}

int channel_of(std::uint32_t color, int axis) {
  return int((color >> (16 - 8 * axis)) & 255u);
}

struct Box {
  std::size_t begin, end;  // bins [begin, end)
  std::uint64_t pixels;
  int longest_axis;
  int extent;  // max - min along longest_axis
};

Box make_box(const std::vector<Bin>& bins, std::size_t begin, std::size_t end) {
  std::array<int, 3> lo{255, 255, 255}, hi{0, 0, 0};
  std::uint64_t pixels = 0;
  for (std::size_t k = begin; k < end; ++k) {
    for (int a = 0; a < 3; ++a) {
      const int v = channel_of(bins[k].color, a);
      lo[std::size_t(a)] = std::min(lo[std::size_t(a)], v);
      hi[std::size_t(a)] = std::max(hi[std::size_t(a)], v);
    }
    pixels += bins[k].count;
  }
  Box box{begin, end, pixels, 0, hi[0] - lo[0]};
  for (int a = 1; a < 3; ++a) {
    if (hi[std::size_t(a)] - lo[std::size_t(a)] > box.extent) {
      box.extent = hi[std::size_t(a)] - lo[std::size_t(a)];
      box.longest_axis = a;
    }
  }
  return box;
}

// Pixel-weighted mean of a set of bins in the metric's coordinates, as the nearest code.
struct Accumulator {
  std::array<double, 3> sum{};
  double pixels = 0;
  void add(std::uint32_t color, std::uint32_t count, const std::array<std::int32_t, 256>& tone) {
    for (int a = 0; a < 3; ++a)
      sum[std::size_t(a)] += double(count) * double(tone[std::size_t(channel_of(color, a))]);
    pixels += double(count);
  }
  Rgba8 mean(const std::array<std::int32_t, 256>& tone) const {
    std::array<std::uint8_t, 3> c{};
    for (std::size_t a = 0; a < 3; ++a)
      c[a] = code_of_tone(tone, sum[a] / pixels);
    return {c[0], c[1], c[2], 255};
  }
};

// Makes the entries distinct: an entry equal to an earlier one becomes the image colour
// nearest to it (ties to the smaller packed value) that the palette does not hold yet.
// There always is one, since the palette is smaller than the number of distinct colours.
void make_distinct(std::vector<Rgba8>& palette, const std::vector<Bin>& bins,
                   PaletteMetric metric) {
  const auto& tone = tone_of(metric);
  std::vector<std::uint32_t> used;
  for (Rgba8& entry : palette) {
    const std::uint32_t packed = pack(entry);
    if (std::find(used.begin(), used.end(), packed) != used.end()) {
      std::int64_t best = std::numeric_limits<std::int64_t>::max();
      std::uint32_t choice = 0;
      for (const Bin& bin : bins) {
        if (std::find(used.begin(), used.end(), bin.color) != used.end()) continue;
        const Rgba8 c = unpack(bin.color);
        const std::int64_t d = square(tone[c.r] - tone[entry.r]) +
                               square(tone[c.g] - tone[entry.g]) +
                               square(tone[c.b] - tone[entry.b]);
        if (d < best) {
          best = d;
          choice = bin.color;
        }
      }
      entry = unpack(choice);
    }
    used.push_back(pack(entry));
  }
}

// The entries of one k-means round in metric coordinates. Small histograms compare every
// entry (cheaper than building a matcher's grid for each round); large ones use the grid.
// Both give the nearest entry with ties to the lowest index.
class RoundMatcher {
 public:
  RoundMatcher(const std::vector<Rgba8>& palette, PaletteMetric metric, bool use_grid)
      : palette_(palette), tone_(tone_of(metric)) {
    if (use_grid) grid_ = *PaletteMatcher::create(palette, metric);
  }
  int nearest(Rgba8 c) const {
    if (!grid_.palette().empty()) return grid_.nearest(c);
    int best = 0;
    std::int64_t best_distance = std::numeric_limits<std::int64_t>::max();
    for (std::size_t k = 0; k < palette_.size(); ++k) {
      const std::int64_t d = distance(c, palette_[k]);
      if (d < best_distance) {
        best_distance = d;
        best = int(k);
      }
    }
    return best;
  }
  std::int64_t distance(Rgba8 a, Rgba8 b) const {
    return square(tone_[a.r] - tone_[b.r]) + square(tone_[a.g] - tone_[b.g]) +
           square(tone_[a.b] - tone_[b.b]);
  }
  const std::vector<Rgba8>& palette() const { return palette_; }

 private:
  const std::vector<Rgba8>& palette_;
  const std::array<std::int32_t, 256>& tone_;
  PaletteMatcher grid_;
};

// Histograms with more bins than this use the matcher's grid in k-means rounds.
constexpr std::size_t kGridBins = 1 << 16;

// Total error of a palette over the histogram and each bin's nearest entry.
std::int64_t assign(const std::vector<Bin>& bins, const RoundMatcher& matcher,
                    std::vector<std::uint8_t>& nearest) {
  std::int64_t total = 0;
  nearest.resize(bins.size());
  for (std::size_t k = 0; k < bins.size(); ++k) {
    const Rgba8 c = unpack(bins[k].color);
    const int e = matcher.nearest(c);
    nearest[k] = std::uint8_t(e);
    total += std::int64_t(bins[k].count) * matcher.distance(c, matcher.palette()[std::size_t(e)]);
  }
  return total;
}

std::vector<Rgba8> median_cut(std::vector<Bin>& bins, int colors,
                              const std::array<std::int32_t, 256>& tone) {
  std::vector<Box> boxes{make_box(bins, 0, bins.size())};
  while (int(boxes.size()) < colors) {
    std::size_t pick = boxes.size();
    std::uint64_t best_key = 0;
    for (std::size_t b = 0; b < boxes.size(); ++b) {
      if (boxes[b].end - boxes[b].begin < 2) continue;
      // +1: a box of distinct colours always has a positive key, so it can be picked.
      const std::uint64_t key = std::uint64_t(boxes[b].extent + 1) * boxes[b].pixels;
      if (pick == boxes.size() || key > best_key) {
        pick = b;
        best_key = key;
      }
    }
    const Box box = boxes[pick];
    const int axis = box.longest_axis;
    std::sort(bins.begin() + std::ptrdiff_t(box.begin), bins.begin() + std::ptrdiff_t(box.end),
              [axis](const Bin& x, const Bin& y) {
                const int vx = channel_of(x.color, axis), vy = channel_of(y.color, axis);
                return vx != vy ? vx < vy : x.color < y.color;
              });
    // The weighted median: the first bin where half the box's pixels are reached; both
    // halves keep at least one bin.
    std::uint64_t seen = 0;
    std::size_t split = box.begin + 1;
    for (std::size_t k = box.begin; k < box.end; ++k) {
      seen += bins[k].count;
      if (2 * seen >= box.pixels) {
        split = k + 1;
        break;
      }
    }
    split = std::clamp(split, box.begin + 1, box.end - 1);
    boxes[pick] = make_box(bins, box.begin, split);
    boxes.push_back(make_box(bins, split, box.end));
  }
  std::vector<Rgba8> palette;
  for (const Box& box : boxes) {
    Accumulator acc;
    for (std::size_t k = box.begin; k < box.end; ++k)
      acc.add(bins[k].color, bins[k].count, tone);
    palette.push_back(acc.mean(tone));
  }
  return palette;
}

}  // namespace

Result<std::vector<Rgba8>> choose_palette(const Image& image, int colors,
                                          const PaletteOptions& options) {
  if (colors < 1 || colors > kMaxPaletteColors) {
    return make_error("palette size must be in 1..256, got " + std::to_string(colors));
  }
  if (options.kmeans_iterations < 0) {
    return make_error("k-means iterations must not be negative, got " +
                      std::to_string(options.kmeans_iterations));
  }
  const std::vector<Bin> bins = histogram(image);
  std::vector<Rgba8> palette;
  if (bins.size() <= std::size_t(colors)) {
    for (const Bin& bin : bins)
      palette.push_back(unpack(bin.color));
    return palette;  // ascending packed order is (r, g, b) order
  }
  const auto& tone = tone_of(options.metric);
  std::vector<Bin> work = bins;
  palette = median_cut(work, colors, tone);
  make_distinct(palette, bins, options.metric);

  const bool use_grid = bins.size() > kGridBins;
  std::vector<std::uint8_t> nearest, next_nearest;
  std::int64_t best_error = assign(bins, RoundMatcher(palette, options.metric, use_grid), nearest);
  std::vector<Rgba8> best = palette;
  for (int iteration = 0; iteration < options.kmeans_iterations; ++iteration) {
    std::vector<Accumulator> clusters(palette.size());
    for (std::size_t k = 0; k < bins.size(); ++k)
      clusters[nearest[k]].add(bins[k].color, bins[k].count, tone);
    for (std::size_t e = 0; e < palette.size(); ++e)
      if (clusters[e].pixels > 0) palette[e] = clusters[e].mean(tone);  // empty ones stay
    make_distinct(palette, bins, options.metric);
    const std::int64_t error =
        assign(bins, RoundMatcher(palette, options.metric, use_grid), next_nearest);
    if (error < best_error) {
      best_error = error;
      best = palette;
    }
    if (next_nearest == nearest) break;
    nearest.swap(next_nearest);
  }
  std::sort(best.begin(), best.end(), [](Rgba8 a, Rgba8 b) { return pack(a) < pack(b); });
  return best;
}

Result<GrayImage> quantize(const Image& image, std::span<const Rgba8> palette,
                           PaletteMetric metric) {
  auto matcher = PaletteMatcher::create(palette, metric);
  if (!matcher) return matcher.error();
  GrayImage out = *GrayImage::create(image.width(), image.height());
  std::span<const Rgba8> src = image.pixels();
  std::span<std::uint8_t> dst = out.pixels();
  for (std::size_t k = 0; k < src.size(); ++k)
    dst[k] = std::uint8_t(matcher->nearest(src[k]));
  return out;
}

namespace {

Status check_kernel_taps(const DiffusionKernel& kernel) {
  if (kernel.divisor < 1) return make_error("diffusion kernel divisor must be positive");
  long total = 0;
  for (const DiffusionTap& t : kernel.taps) {
    if (t.dy < 0 || t.dy > 2 || t.dx < -2 || t.dx > 2 || (t.dy == 0 && t.dx <= 0) || t.weight < 0) {
      return make_error("diffusion taps must reach only unvisited pixels within 2, weights >= 0");
    }
    total += t.weight;
  }
  if (total > kernel.divisor) {
    return make_error("diffusion kernel weights must not sum past the divisor");
  }
  return {};
}

}  // namespace

Result<GrayImage> quantize_diffused(const Image& image, std::span<const Rgba8> palette,
                                    const DiffusionKernel& kernel,
                                    const PaletteDiffusionOptions& options) {
  if (Status s = check_kernel_taps(kernel); !s) return s.error();
  auto matcher = PaletteMatcher::create(palette, options.metric);
  if (!matcher) return matcher.error();
  const auto& tone = tone_of(options.metric);
  const float lowest = float(tone[0]), highest = float(tone[255]);
  std::vector<std::array<float, 3>> entry_tone(palette.size());
  for (std::size_t e = 0; e < palette.size(); ++e)
    entry_tone[e] = {float(tone[palette[e].r]), float(tone[palette[e].g]),
                     float(tone[palette[e].b])};
  struct Share {
    int dx, dy;
    float fraction;
  };
  std::vector<Share> shares;
  for (const DiffusionTap& t : kernel.taps)
    if (t.weight > 0) shares.push_back({t.dx, t.dy, float(t.weight) / float(kernel.divisor)});

  const int width = image.width(), height = image.height();
  constexpr int kReach = 2, kRows = 3;
  // Three error rows of three channels, padded so taps past the sides land in dropped cells.
  const std::size_t padded = std::size_t(width + 2 * kReach);
  std::vector<std::array<float, 3>> errors(std::size_t(kRows) * padded, {0, 0, 0});
  auto error_row = [&](int scan_row) {
    return errors.data() + std::size_t(scan_row % kRows) * padded + kReach;
  };
  GrayImage out = *GrayImage::create(width, height);
  for (int scan_row = 0; scan_row < height; ++scan_row) {
    const int j = height - 1 - scan_row;
    const bool reversed = options.serpentine && scan_row % 2 == 1;
    const int step = reversed ? -1 : 1;
    std::array<std::array<float, 3>*, kRows> err{};
    for (int r = 0; r < kRows; ++r)
      err[std::size_t(r)] = error_row(scan_row + r);
    std::span<const Rgba8> row = image.row(j);
    std::span<std::uint8_t> out_row = out.row(j);
    for (int n = 0; n < width; ++n) {
      const int i = reversed ? width - 1 - n : n;
      const Rgba8 p = row[std::size_t(i)];
      const std::array<std::uint8_t, 3> codes{p.r, p.g, p.b};
      std::array<float, 3> wanted{};
      std::array<std::uint8_t, 3> rounded{};
      for (std::size_t c = 0; c < 3; ++c) {
        wanted[c] = std::clamp(float(tone[codes[c]]) + err[0][i][c], lowest, highest);
        rounded[c] = code_of_tone(tone, wanted[c]);
      }
      const int e = matcher->nearest(rounded[0], rounded[1], rounded[2]);
      out_row[std::size_t(i)] = std::uint8_t(e);
      for (std::size_t c = 0; c < 3; ++c) {
        const float residual = wanted[c] - entry_tone[std::size_t(e)][c];
        for (const Share& s : shares)
          err[std::size_t(s.dy)][i + step * s.dx][c] += residual * s.fraction;
      }
    }
    // The finished row becomes the ring's row two ahead: clear it for reuse.
    std::fill_n(err[0] - kReach, padded, std::array<float, 3>{0, 0, 0});
  }
  return out;
}

Result<GrayImage> quantize_ordered(const Image& image, std::span<const Rgba8> palette,
                                   const ThresholdMap& map, PaletteMetric metric) {
  const std::size_t cells =
      std::size_t(std::max(map.width, 0)) * std::size_t(std::max(map.height, 0));
  if (map.width < 1 || map.height < 1 || map.rank.size() != cells) {
    return make_error("threshold map must be at least 1 x 1 with one rank per cell");
  }
  std::vector<bool> seen(cells, false);
  for (std::uint32_t r : map.rank) {
    if (r >= cells || seen[r]) return make_error("threshold map ranks must be a permutation");
    seen[r] = true;
  }
  auto matcher = PaletteMatcher::create(palette, metric);
  if (!matcher) return matcher.error();
  // The spread: mean nearest-neighbour distance in codes, per channel.
  double spread = 0;
  if (palette.size() > 1) {
    for (std::size_t a = 0; a < palette.size(); ++a) {
      std::int64_t least = std::numeric_limits<std::int64_t>::max();
      for (std::size_t b = 0; b < palette.size(); ++b) {
        if (a == b) continue;
        least = std::min(least, square(palette[a].r - palette[b].r) +
                                    square(palette[a].g - palette[b].g) +
                                    square(palette[a].b - palette[b].b));
      }
      spread += std::sqrt(double(least));
    }
    spread /= double(palette.size()) * std::sqrt(3.0);
  }
  // One offset per map cell, rounded to whole codes.
  std::vector<int> offset(cells);
  for (std::size_t k = 0; k < cells; ++k)
    offset[k] = int(std::lround(((double(map.rank[k]) + 0.5) / double(cells) - 0.5) * spread));
  GrayImage out = *GrayImage::create(image.width(), image.height());
  for (int j = 0; j < image.height(); ++j) {
    std::span<const Rgba8> row = image.row(j);
    std::span<std::uint8_t> out_row = out.row(j);
    const std::size_t map_row = std::size_t(j % map.height) * std::size_t(map.width);
    for (int i = 0; i < image.width(); ++i) {
      const int o = offset[map_row + std::size_t(i % map.width)];
      const Rgba8 p = row[std::size_t(i)];
      const auto shift = [o](std::uint8_t v) { return std::uint8_t(std::clamp(v + o, 0, 255)); };
      out_row[std::size_t(i)] = std::uint8_t(matcher->nearest(shift(p.r), shift(p.g), shift(p.b)));
    }
  }
  return out;
}

Result<Image> apply_palette(const GrayImage& indices, std::span<const Rgba8> palette) {
  if (Status s = check_palette(palette); !s) return s.error();
  Image out = *Image::create(indices.width(), indices.height());
  for (int j = 0; j < indices.height(); ++j) {
    for (int i = 0; i < indices.width(); ++i) {
      const std::uint8_t k = indices.at(i, j);
      if (k >= palette.size()) {
        return make_error("pixel (" + std::to_string(i) + ", " + std::to_string(j) +
                          ") has index " + std::to_string(k) + ", the palette has " +
                          std::to_string(palette.size()) + " colours");
      }
      out.at(i, j) = palette[k];
    }
  }
  return out;
}

}  // namespace rastrum::halftone
