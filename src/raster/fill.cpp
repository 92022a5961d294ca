// Scanline seed fill (Heckbert's span algorithm, with the parent's extent skipped).
//
// The region is described by a predicate "inside" on pixels that only ever turns false:
// either the written colour is itself outside the region (a flood fill that changes the
// colour, a boundary fill with the boundary colour), or a visited mask removes filled
// pixels. Every filled run is maximal (its left and right neighbours are not inside) and is
// filled as soon as it is found, then queued once; taken from the queue, it explores the
// row beyond it and the parts of the row behind it that its parent run did not cover. So
// the work list holds filled runs, at most one entry (12 bytes) per span of the region.
#include "rastrum/raster/fill.hpp"

#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <new>
#include <string>
#include <utility>
#include <vector>

#if defined(__SSE2__) && !defined(RASTRUM_FILL_PORTABLE)
#include <emmintrin.h>
#define RASTRUM_FILL_SSE2 1
#endif

namespace rastrum::raster {
namespace {

using Word = std::uint32_t;

Word word_of(Rgba8 c) {
  return std::bit_cast<Word>(c);
}

// ---------------------------------------------------------------------------------------
// Run scanning on 32-bit pixels. kStopOnEqual selects what ends the scan: a pixel equal to
// `key` (true) or one that differs from it (false).

// First i in [x, end) where (row[i] == key) == kStopOnEqual; `end` when there is none.
template <bool kStopOnEqual>
int scan_right(const Rgba8* row, int x, int end, Word key) {
#ifdef RASTRUM_FILL_SSE2
  const __m128i keys = _mm_set1_epi32(static_cast<int>(key));
  for (; end - x >= 4; x += 4) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + x));
    unsigned equal = unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(v, keys))));
    const unsigned stop = kStopOnEqual ? equal : equal ^ 0xFu;
    if (stop != 0) return x + std::countr_zero(stop);
  }
#endif
  for (; x < end; ++x) {
    if ((word_of(row[x]) == key) == kStopOnEqual) return x;
  }
  return end;
}

// Largest i in [begin, x] where (row[i] == key) == kStopOnEqual; `begin - 1` when none.
template <bool kStopOnEqual>
int scan_left(const Rgba8* row, int x, int begin, Word key) {
#ifdef RASTRUM_FILL_SSE2
  const __m128i keys = _mm_set1_epi32(static_cast<int>(key));
  for (; x - begin >= 3; x -= 4) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + x - 3));
    unsigned equal = unsigned(_mm_movemask_ps(_mm_castsi128_ps(_mm_cmpeq_epi32(v, keys))));
    const unsigned stop = kStopOnEqual ? equal : equal ^ 0xFu;
    if (stop != 0) return x - 3 + (31 - std::countl_zero(stop));
  }
#endif
  for (; x >= begin; --x) {
    if ((word_of(row[x]) == key) == kStopOnEqual) return x;
  }
  return begin - 1;
}

// ---------------------------------------------------------------------------------------
// Bit scanning in one row of the visited mask (bit b stands for pixel xmin + b).

using MaskWord = std::uint64_t;

// First b in [from, to) whose bit equals `value`; `to` when there is none.
int find_bit(const MaskWord* words, int from, int to, bool value) {
  while (from < to) {
    MaskWord w = words[from >> 6];
    if (!value) w = ~w;
    w &= ~MaskWord(0) << (from & 63);
    if (w != 0) return std::min(to, (from & ~63) + std::countr_zero(w));
    from = (from & ~63) + 64;
  }
  return to;
}

// Largest b in [lower, from] whose bit equals `value`; `lower - 1` when there is none.
int find_bit_left(const MaskWord* words, int from, int lower, bool value) {
  while (from >= lower) {
    MaskWord w = words[from >> 6];
    if (!value) w = ~w;
    w &= ~MaskWord(0) >> (63 - (from & 63));
    if (w != 0) return std::max(lower - 1, (from & ~63) + 63 - std::countl_zero(w));
    from = (from & ~63) - 1;
  }
  return lower - 1;
}

void set_bits(MaskWord* words, int from, int to) {
  for (; from < to && (from & 63) != 0; ++from)
    words[from >> 6] |= MaskWord(1) << (from & 63);
  for (; to - from >= 64; from += 64)
    words[from >> 6] = ~MaskWord(0);
  for (; from < to; ++from)
    words[from >> 6] |= MaskWord(1) << (from & 63);
}

// ---------------------------------------------------------------------------------------
// Regions. Each answers, on row y and half-open ranges of x:
//   find_inside(y, x, end): first inside pixel in [x, end), else end;
//   run_end(y, x, end):     first pixel in [x, end) that is not inside, else end;
//   run_begin(y, x, begin): smallest l >= begin with [l, x] all inside (x is inside);
//   fill(y, l, r):          writes [l, r), after which those pixels are not inside.

// The written colour is outside the region, so the pixels themselves record the visit.
// Inside: the pixel equals `key` (kInsideEqual) or differs from it.
template <bool kInsideEqual>
class KeyedRegion {
 public:
  KeyedRegion(Image& image, Word key, Rgba8 out)
      : base_(image.pixels().data()), stride_(image.stride()), key_(key), out_(out) {}

  int find_inside(int y, int x, int end) const {
    return scan_right<kInsideEqual>(row(y), x, end, key_);
  }
  int run_end(int y, int x, int end) const {
    return scan_right<!kInsideEqual>(row(y), x, end, key_);
  }
  int run_begin(int y, int x, int begin) const {
    return scan_left<!kInsideEqual>(row(y), x, begin, key_) + 1;
  }
  void fill(int y, int l, int r) { std::fill(row(y) + l, row(y) + r, out_); }

 private:
  Rgba8* row(int y) const { return base_ + std::ptrdiff_t(y) * stride_; }
  Rgba8* base_;
  std::ptrdiff_t stride_;
  Word key_;
  Rgba8 out_;
};

// The written colour may still look inside, so a mask of visited pixels (one bit each,
// over the limit rectangle) removes them. Inside: not visited, and the pixel equals `key`
// (kInsideEqual) or differs from it. Each pixel is written once, by put_pixel.
template <bool kInsideEqual>
class MaskedRegion {
 public:
  MaskedRegion(Image& image, Word key, Rgba8 color, int xmin, int ymin, int width, int height)
      : base_(image.pixels().data()),
        stride_(image.stride()),
        key_(key),
        color_(color),
        xmin_(xmin),
        ymin_(ymin),
        words_per_row_((std::size_t(width) + 63) / 64),
        mask_(words_per_row_ * std::size_t(height), 0) {}

  int find_inside(int y, int x, int end) const {
    const MaskWord* m = mask_row(y);
    int b = x - xmin_;
    const int b_end = end - xmin_;
    while (b < b_end) {
      b = find_bit(m, b, b_end, false);  // an unvisited stretch starts here
      if (b >= b_end) break;
      const int stretch_end = find_bit(m, b, b_end, true);
      const int found =
          scan_right<kInsideEqual>(row(y), b + xmin_, stretch_end + xmin_, key_) - xmin_;
      if (found < stretch_end) return found + xmin_;
      b = stretch_end;
    }
    return end;
  }
  int run_end(int y, int x, int end) const {
    const int unvisited_end = find_bit(mask_row(y), x - xmin_, end - xmin_, true) + xmin_;
    return scan_right<!kInsideEqual>(row(y), x, unvisited_end, key_);
  }
  int run_begin(int y, int x, int begin) const {
    const int unvisited_begin =
        find_bit_left(mask_row(y), x - xmin_, begin - xmin_, true) + 1 + xmin_;
    return scan_left<!kInsideEqual>(row(y), x, unvisited_begin, key_) + 1;
  }
  void fill(int y, int l, int r) {
    Rgba8* p = row(y);
    for (int x = l; x < r; ++x)
      put_pixel(p[x], color_);
    set_bits(mask_row(y), l - xmin_, r - xmin_);
  }

 private:
  Rgba8* row(int y) const { return base_ + std::ptrdiff_t(y) * stride_; }
  const MaskWord* mask_row(int y) const {
    return mask_.data() + std::size_t(y - ymin_) * words_per_row_;
  }
  MaskWord* mask_row(int y) { return mask_.data() + std::size_t(y - ymin_) * words_per_row_; }

  Rgba8* base_;
  std::ptrdiff_t stride_;
  Word key_;
  Rgba8 color_;
  int xmin_, ymin_;
  std::size_t words_per_row_;
  std::vector<MaskWord> mask_;
};

// ---------------------------------------------------------------------------------------
// The span fill itself.

// Limit rectangle clipped to the image, half-open: xbegin <= x < xend, ybegin <= y < yend.
struct Bounds {
  int xbegin, xend, ybegin, yend;
};

// A filled run [begin, end) of row `row`, found from the run [parent_begin, parent_end) of
// row `row - dir`; its neighbours in the rows above and below are yet to be explored.
// 12 bytes, so that the list stays small and dense: columns fit 16 bits (kMaxImageSide is
// 2^14, windows reach one pixel past the image), the direction takes the row's low bit.
class FilledSpan {
 public:
  FilledSpan(int row, int dir, int begin, int end, int parent_begin, int parent_end)
      : row_and_dir_(std::uint32_t(row) << 1 | std::uint32_t(dir > 0)),
        begin_(std::int16_t(begin)),
        end_(std::int16_t(end)),
        parent_begin_(std::int16_t(parent_begin)),
        parent_end_(std::int16_t(parent_end)) {}
  int row() const { return int(row_and_dir_ >> 1); }
  int dir() const { return (row_and_dir_ & 1) ? 1 : -1; }
  int begin() const { return begin_; }
  int end() const { return end_; }
  int parent_begin() const { return parent_begin_; }
  int parent_end() const { return parent_end_; }

 private:
  std::uint32_t row_and_dir_;
  std::int16_t begin_, end_, parent_begin_, parent_end_;
};
static_assert(sizeof(FilledSpan) == 12);
static_assert(kMaxImageSide < (1 << 15));

template <class Region>
void span_fill(Region& region, const Bounds& bounds, int seed_x, int seed_y,
               Connectivity connectivity, FillStats& stats) {
  // 8-connectivity reaches one pixel further on each side in the rows above and below.
  const int reach = connectivity == Connectivity::eight ? 1 : 0;
  std::vector<FilledSpan> pending;

  // Fills every run of row `row` that meets [window_begin, window_end) and queues it.
  auto explore = [&](int row, int window_begin, int window_end, int dir, int parent_begin,
                     int parent_end) {
    window_begin = std::max(window_begin, bounds.xbegin);
    window_end = std::min(window_end, bounds.xend);
    int x = window_begin;
    while (x < window_end) {
      x = region.find_inside(row, x, window_end);
      if (x >= window_end) break;
      // Only the first run can reach left of the window: elsewhere pixel x - 1 was seen
      // not to be inside.
      const int l = x == window_begin ? region.run_begin(row, x, bounds.xbegin) : x;
      const int r = region.run_end(row, x + 1, bounds.xend);
      region.fill(row, l, r);
      stats.pixels += std::uint64_t(r - l);
      ++stats.spans;
      pending.emplace_back(row, dir, l, r, parent_begin, parent_end);
      x = r + 1;  // pixel r is not inside
    }
    stats.peak_pending = std::max<std::uint64_t>(stats.peak_pending, pending.size());
  };

  const int seed_begin = region.run_begin(seed_y, seed_x, bounds.xbegin);
  const int seed_end = region.run_end(seed_y, seed_x + 1, bounds.xend);
  region.fill(seed_y, seed_begin, seed_end);
  stats.pixels += std::uint64_t(seed_end - seed_begin);
  ++stats.spans;
  for (const int dir : {1, -1}) {
    const int next = seed_y + dir;
    if (next >= bounds.ybegin && next < bounds.yend) {
      explore(next, seed_begin - reach, seed_end + reach, dir, seed_begin, seed_end);
    }
  }

  while (!pending.empty()) {
    const FilledSpan s = pending.back();
    pending.pop_back();
    const int row = s.row(), dir = s.dir(), begin = s.begin(), end = s.end();
    const int next = row + dir;
    if (next >= bounds.ybegin && next < bounds.yend) {
      explore(next, begin - reach, end + reach, dir, begin, end);
    }
    // Behind: the neighbours [begin - reach, end + reach) of row - dir, less the parent run
    // (filled) and the pixels just outside it (not inside, since runs are maximal).
    const int back = row - dir;
    if (begin - reach < s.parent_begin() - 1) {
      explore(back, begin - reach, s.parent_begin() - 1, -dir, begin, end);
    }
    if (end + reach > s.parent_end() + 1) {
      explore(back, s.parent_end() + 1, end + reach, -dir, begin, end);
    }
  }
}

std::string describe_rect(std::int64_t xmin, std::int64_t xmax, std::int64_t ymin,
                          std::int64_t ymax) {
  return std::to_string(xmin) + " <= i <= " + std::to_string(xmax) + ", " + std::to_string(ymin) +
         " <= j <= " + std::to_string(ymax);
}

// Clips the limit to the image and checks that the seed lies in both.
Result<Bounds> fill_bounds(const char* function, const Image& image, Point2i seed,
                           PixelRect limit) {
  const std::string at = std::string(function) + ": seed (" + std::to_string(seed.x) + ", " +
                         std::to_string(seed.y) + ")";
  if (!image.bounds().contains(seed.x, seed.y)) {
    const PixelRect b = image.bounds();
    return make_error(at + " lies outside the " + std::to_string(image.width()) + " x " +
                      std::to_string(image.height()) + " image (" +
                      describe_rect(b.xmin, b.xmax, b.ymin, b.ymax) + ")");
  }
  const PixelRect b = image.bounds();
  const PixelRect clipped{std::max(limit.xmin, b.xmin), std::max(limit.ymin, b.ymin),
                          std::min(limit.xmax, b.xmax), std::min(limit.ymax, b.ymax)};
  if (!clipped.contains(seed.x, seed.y)) {
    return make_error(at + " lies outside the limit rectangle (" +
                      describe_rect(limit.xmin, limit.xmax, limit.ymin, limit.ymax) + ")");
  }
  return Bounds{int(clipped.xmin), int(clipped.xmax) + 1, int(clipped.ymin), int(clipped.ymax) + 1};
}

template <class Region, class... Args>
Status run_fill(const char* function, const Bounds& bounds, Point2i seed, Connectivity connectivity,
                FillStats& stats, Args&&... region_args) {
  try {
    Region region(std::forward<Args>(region_args)...);
    span_fill(region, bounds, int(seed.x), int(seed.y), connectivity, stats);
  } catch (const std::bad_alloc&) {
    return make_error(std::string(function) +
                      ": out of memory for the work list or the visited mask (the image may "
                      "be partly filled)");
  }
  return {};
}

Status check_connectivity(const char* function, Connectivity connectivity) {
  if (connectivity == Connectivity::four || connectivity == Connectivity::eight) return {};
  return make_error(std::string(function) + ": connectivity " +
                    std::to_string(static_cast<int>(connectivity)) + " is neither 4 nor 8");
}

}  // namespace

Status flood_fill(Image& image, Point2i seed, Rgba8 color, Connectivity connectivity,
                  FillStats* stats) {
  return flood_fill(image, seed, color, connectivity, image.bounds(), stats);
}

Status flood_fill(Image& image, Point2i seed, Rgba8 color, Connectivity connectivity,
                  PixelRect limit, FillStats* stats) {
  constexpr const char* kName = "flood_fill";
  FillStats local;
  FillStats& st = stats ? *stats : local;
  st = {};
  if (Status s = check_connectivity(kName, connectivity); !s) return s;
  Result<Bounds> bounds = fill_bounds(kName, image, seed, limit);
  if (!bounds) return bounds.error();

  const Rgba8 target = image.at(int(seed.x), int(seed.y));
  // Every pixel of the region has the target colour, so all become the same colour.
  Rgba8 written = target;
  put_pixel(written, color);
  if (written != target) {
    return run_fill<KeyedRegion<true>>(kName, *bounds, seed, connectivity, st, image,
                                       word_of(target), written);
  }
  // The image will not change; only the statistics need the region.
  if (!stats) return {};
  st.used_visited_mask = true;
  const Bounds& b = *bounds;
  return run_fill<MaskedRegion<true>>(kName, b, seed, connectivity, st, image, word_of(target),
                                      color, b.xbegin, b.ybegin, b.xend - b.xbegin,
                                      b.yend - b.ybegin);
}

Status boundary_fill(Image& image, Point2i seed, Rgba8 boundary, Rgba8 color,
                     Connectivity connectivity, FillStats* stats) {
  return boundary_fill(image, seed, boundary, color, connectivity, image.bounds(), stats);
}

Status boundary_fill(Image& image, Point2i seed, Rgba8 boundary, Rgba8 color,
                     Connectivity connectivity, PixelRect limit, FillStats* stats) {
  constexpr const char* kName = "boundary_fill";
  FillStats local;
  FillStats& st = stats ? *stats : local;
  st = {};
  if (Status s = check_connectivity(kName, connectivity); !s) return s;
  Result<Bounds> bounds = fill_bounds(kName, image, seed, limit);
  if (!bounds) return bounds.error();

  if (image.at(int(seed.x), int(seed.y)) == boundary) return {};  // the seed is on the boundary
  if (color == boundary && color.opaque()) {
    // Filled pixels take the boundary colour and so leave the region by themselves.
    return run_fill<KeyedRegion<false>>(kName, *bounds, seed, connectivity, st, image,
                                        word_of(boundary), boundary);
  }
  st.used_visited_mask = true;
  const Bounds& b = *bounds;
  return run_fill<MaskedRegion<false>>(kName, b, seed, connectivity, st, image, word_of(boundary),
                                       color, b.xbegin, b.ybegin, b.xend - b.xbegin,
                                       b.yend - b.ybegin);
}

}  // namespace rastrum::raster
