// The half-space rasterizer: polygons filled the way a GPU fills triangles, by evaluating
// edge functions over the bounding box in tiles, with no state carried from one pixel or
// scanline to the next (the course notes: incremental updates do not suit massively
// parallel hardware).
//
// Every edge (piece) is a half-plane test. For the lower end (xl, yl) and the upper end
// (xh, yh) of its supporting segment,
//   E(i, j) = (i - xl)(yh - yl) - (j - yl)(xh - xl)
// is >= 0 exactly when the edge crosses scanline j at or left of pixel i, so the polygon's
// winding number at pixel (i, j), the "stencil", is the sum of the edges' directions over
// the edges whose rows hold j and whose E(i, j) >= 0. The fill rule then "covers" the
// pixels whose count is odd (even-odd) or non-zero (nonzero). This is the rule of
// polygon.hpp written per pixel, so both algorithms fill the same pixels.
//
// Work is done one band of kBandRows rows at a time, in tiles kTileWidth wide. An edge
// trivially rejects the tiles left of its crossings in the band (no pixel has E >= 0),
// trivially accepts the tiles right of them (every pixel has E >= 0: one step of the
// winding count at the tile's first column) and leaves the few tiles in between partial:
// there E is evaluated per pixel. The classification is exact because it comes from the
// crossing's ceiling at the band's two extreme rows (E is affine, so its extremes over a
// tile lie at corners). An edge so flat that its crossings sweep more than kMaxEdgeTiles
// tiles in one band is classified row by row instead, which bounds the per-pixel work by
// the edge's rows times two tiles whatever the slope.
//
// Exactness: E is evaluated in doubles; its rounding error is at most
// (3 + 16u) u (|t1| + |t2|), u = 2^-53, t1 and t2 the two rounded products (Shewchuk's
// orient2d bound, which covers the rounding of the four differences too), plus a tiny
// absolute term for underflow. Over a tile, |t1| and |t2| are largest at the tile's
// corners because rounding is monotone, so one threshold per edge and tile serves every
// pixel; a pixel whose value is within it is decided by the exact predicate. Edges with
// coordinates beyond 2^480 (where the products could overflow) and the exact_only
// reference path locate each crossing by binary search with the exact predicate.
//
// ScanStats: crossings counts edge-function evaluations (one per pixel of a partial tile,
// one per crossing located on a row); exact_calls and rational_calls count the exact
// predicate's calls as the scanline path does.
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "raster/edge_rows_p.hpp"
#include "raster/half_space_p.hpp"
#include "rastrum/core/predicates.hpp"

namespace rastrum::raster::detail {
namespace {

constexpr int kTileWidth = 8;  // columns per tile
constexpr int kBandRows = 8;   // rows per band: the tiles' height
// Partial tiles an edge may leave in a band before it is classified row by row.
constexpr std::int64_t kMaxEdgeTiles = 2;
// Tiles held in the band buffers at once; wider bands are processed in windows of this
// many tiles (skipping the stretches where nothing changes), so memory stays bounded
// whatever the clip rectangle.
constexpr std::int64_t kWindowTiles = 512;

// Error bound of the rounded edge function relative to |t1| + |t2| (see above), and the
// absolute slack that covers products in the subnormal range.
constexpr double kErrorBound = (3.0 + 16.0 * 0x1p-53) * 0x1p-53;
constexpr double kAbsoluteSlack = 0x1p-1000;
// Coordinates up to this magnitude keep every product of the edge function finite.
constexpr double kFastRange = 0x1p480;

struct Edge {
  double xl, yl, xh, yh;  // the supporting segment's lower and upper end
  double dx, dy;          // rounded xh - xl and yh - yl (dy > 0)
  double inverse_slope;   // dx / dy, for first guesses of a crossing only
  int dir;                // +1 for an upward piece, -1 for a downward one
  int j_first, j_last;    // the piece's rows inside the clip, inclusive
  bool fast;              // the rounded edge function and its bound are valid
};

enum class OpKind : std::uint8_t {
  step,       // rows r0..r1: the winding count changes by dir from the tile's first column
  fill,       // row r0: it changes by dir from `column`, inside the tile
  edge_tile,  // rows r0..r1: the edge is evaluated at every pixel of the tile
};

// One piece of work for the current band, in global tile coordinates (tile t holds the
// columns x_begin + t * kTileWidth onwards).
struct Op {
  std::int64_t tile;
  std::int64_t column;  // fill only
  std::uint32_t edge;   // edge_tile only
  std::int16_t r0, r1;  // rows relative to the band's first row
  std::int8_t dir;
  OpKind kind;
};

class HalfSpaceScanner {
 public:
  // Starts a new polygon. The buffers keep their capacity from earlier polygons (many
  // small polygons, such as a mesh's triangles, would otherwise pay an allocation each);
  // the band buffers are zero between uses, so only the lists are cleared.
  void reset(PixelRect clip, const PolygonOptions& options, ScanStats* stats) {
    x_begin_ = clip.xmin;
    x_end_ = clip.xmax + 1;
    y_begin_ = int(clip.ymin);
    y_end_ = int(clip.ymax) + 1;
    tile_count_ = (x_end_ - x_begin_ + kTileWidth - 1) / kTileWidth;
    options_ = options;
    stats_ = stats;
    edges_.clear();
    order_.clear();
    active_.clear();
    ops_.clear();
    for (std::vector<Span>& spans : row_spans_)
      spans.clear();
  }

  void add_piece(const EdgePiece& piece) {
    detail::PieceRows rows;
    if (!detail::piece_rows(piece, y_begin_, y_end_, rows)) return;
    Edge e{};
    e.dir = rows.dir;
    e.xl = rows.lower.x, e.yl = rows.lower.y, e.xh = rows.upper.x, e.yh = rows.upper.y;
    e.dx = e.xh - e.xl;
    e.dy = e.yh - e.yl;
    e.inverse_slope = e.dx / e.dy;
    e.fast = std::max({std::fabs(e.xl), std::fabs(e.xh), std::fabs(e.yl), std::fabs(e.yh)}) <=
             kFastRange;
    e.j_first = rows.j_first, e.j_last = rows.j_last;
    edges_.push_back(e);
  }

  void run(const std::function<void(Span)>& emit) {
    if (edges_.empty()) return;
    sort_by_first_row();
    std::size_t next_edge = 0;
    int band_first = edges_[order_.front()].j_first;
    while (true) {
      // Drop the edges that ended below this band; jump over bands without edges.
      std::erase_if(active_, [&](std::uint32_t k) { return edges_[k].j_last < band_first; });
      if (active_.empty()) {
        if (next_edge == order_.size()) break;
        band_first = std::max(band_first, edges_[order_[next_edge]].j_first);
      }
      const int band_last = int(std::min<std::int64_t>(std::int64_t(band_first) + kBandRows - 1,
                                                       std::int64_t(y_end_) - 1));
      while (next_edge < order_.size() && edges_[order_[next_edge]].j_first <= band_last) {
        active_.push_back(order_[next_edge++]);
      }
      scan_band(band_first, band_last);
      for (int r = 0; r <= band_last - band_first; ++r) {
        for (const Span& s : row_spans_[std::size_t(r)])
          emit(s);
        row_spans_[std::size_t(r)].clear();
      }
      if (band_last >= y_end_ - 1) break;
      band_first = band_last + 1;
    }
  }

 private:
  // order_: the edge indices by first row. A counting sort (the scanline path's edge
  // table) when the rows are not many more than the edges, else a comparison sort.
  void sort_by_first_row() {
    int lowest = edges_.front().j_first, highest = lowest;
    for (const Edge& e : edges_) {
      lowest = std::min(lowest, e.j_first);
      highest = std::max(highest, e.j_first);
    }
    const auto n = std::uint32_t(edges_.size());
    order_.resize(n);
    const std::int64_t rows = std::int64_t(highest) - lowest + 1;
    if (rows > 4 * std::int64_t(n) + 4096) {
      for (std::uint32_t k = 0; k < n; ++k)
        order_[k] = k;
      std::sort(order_.begin(), order_.end(), [&](std::uint32_t a, std::uint32_t b) {
        return edges_[a].j_first < edges_[b].j_first;
      });
      return;
    }
    std::vector<std::uint32_t>& start = row_starts_;
    start.assign(std::size_t(rows) + 1, 0);
    for (const Edge& e : edges_)
      ++start[std::size_t(e.j_first - lowest) + 1];
    for (std::size_t r = 0; r + 1 < start.size(); ++r)
      start[r + 1] += start[r];
    for (std::uint32_t k = 0; k < n; ++k)
      order_[start[std::size_t(edges_[k].j_first - lowest)]++] = k;
  }

  // --- Decisions on one pixel --------------------------------------------------------

  // Exact: is E(i, j) >= 0, i.e. does the edge cross row j at or left of column i?
  bool exact_at_or_left(const Edge& e, std::int64_t i, int j) const {
    bool rational = false;
    const int s = sign_of_product_difference(double(i), e.xl, e.yh, e.yl, double(j), e.yl, e.xh,
                                             e.xl, &rational);
    if (stats_) {
      ++stats_->exact_calls;
      stats_->rational_calls += rational;
    }
    return s >= 0;
  }

  // The same decision, from the rounded edge function when its error bound settles it.
  bool at_or_left(const Edge& e, std::int64_t i, int j) const {
    if (e.fast) {
      const double t1 = (double(i) - e.xl) * e.dy, t2 = (double(j) - e.yl) * e.dx;
      const double det = t1 - t2;
      if (std::fabs(det) > kErrorBound * (std::fabs(t1) + std::fabs(t2)) + kAbsoluteSlack) {
        return det > 0;
      }
    }
    return exact_at_or_left(e, i, j);
  }

  // --- Crossings -------------------------------------------------------------------------

  // The smallest i in [lo, hi) with E(i, j) >= 0, or hi when there is none, by binary
  // search (E grows with i). `filtered` allows the rounded edge function.
  std::int64_t search_crossing(const Edge& e, int j, std::int64_t lo, std::int64_t hi,
                               bool filtered) const {
    while (lo < hi) {
      const std::int64_t mid = lo + (hi - lo) / 2;
      if (filtered ? at_or_left(e, mid, j) : exact_at_or_left(e, mid, j)) {
        hi = mid;
      } else {
        lo = mid + 1;
      }
    }
    return lo;
  }

  // The first column of row j at or right of the crossing, clamped to [x_begin, x_end].
  std::int64_t locate_crossing(const Edge& e, int j) const {
    if (stats_) ++stats_->crossings;
    return search_crossing(e, j, x_begin_, x_end_, !options_.exact_only);
  }

  // An interval [lo, hi] that holds the crossing X(j): the rounded crossing widened by
  // its error bound. With s = fl(j - yl) and p = fl(s * fl(dx / dy)), the rounded
  // X = fl(xl + p) is within u |xl| + 6.01 u |p| of the exact one (six roundings, one of
  // them on the sum); 8 u (|xl| + |p|) also covers the rounding of lo and hi themselves,
  // and the last term any quotient or product in the subnormal range.
  // False when the rounded values are not finite.
  static bool crossing_bounds(const Edge& e, int j, double& lo, double& hi) {
    const double s = double(j) - e.yl;
    const double p = s * e.inverse_slope;
    const double x = e.xl + p;
    const double margin =
        8 * 0x1p-53 * (std::fabs(e.xl) + std::fabs(p)) + 0x1p-1000 * (1 + std::fabs(s));
    lo = x - margin;
    hi = x + margin;
    return std::isfinite(lo) && std::isfinite(hi);
  }

  // ceil(v) clamped to [x_begin, x_end].
  std::int64_t clamped_ceiling(double v) const {
    if (v <= double(x_begin_)) return x_begin_;
    if (v >= double(x_end_)) return x_end_;
    return std::int64_t(std::ceil(v));
  }

  // --- One band --------------------------------------------------------------------------

  // Ops for a crossing of row r (band-relative) located exactly at `column`.
  void add_crossing(int r, std::int64_t column, int dir) {
    if (column >= x_end_) return;  // right of the clip: no pixel of the row counts it
    const std::int64_t offset = column - x_begin_;
    const std::int64_t tile = offset / kTileWidth;
    const auto r16 = std::int16_t(r);
    const auto d8 = std::int8_t(dir);
    if (offset % kTileWidth == 0) {
      ops_.push_back({tile, 0, 0, r16, r16, d8, OpKind::step});
      return;
    }
    ops_.push_back({tile, column, 0, r16, r16, d8, OpKind::fill});
    if (tile + 1 < tile_count_) ops_.push_back({tile + 1, 0, 0, r16, r16, d8, OpKind::step});
  }

  // Trivial reject and accept for the rows [ja, jb] of an edge in this band: every tile
  // left of the crossings' interval rejects all its pixels, every tile right of it accepts
  // them; the tiles in between are partial. False when that leaves more than
  // kMaxEdgeTiles partial tiles (or the bounds are not finite): no ops are added then.
  bool classify_rows(std::uint32_t edge_index, int ja, int jb, int band_first) {
    const Edge& e = edges_[edge_index];
    // X(j) is affine in j: smallest on one extreme row, largest on the other.
    const int j_min = e.dx > 0 ? ja : jb, j_max = e.dx > 0 ? jb : ja;
    double lo, hi, unused;
    if (!crossing_bounds(e, j_min, lo, unused) || !crossing_bounds(e, j_max, unused, hi)) {
      return false;
    }
    const std::int64_t first_partial = (clamped_ceiling(lo) - x_begin_) / kTileWidth;
    const std::int64_t first_accepted =
        (clamped_ceiling(hi) - x_begin_ + kTileWidth - 1) / kTileWidth;
    if (first_accepted - first_partial > kMaxEdgeTiles) return false;
    const auto r0 = std::int16_t(ja - band_first), r1 = std::int16_t(jb - band_first);
    const auto d8 = std::int8_t(e.dir);
    for (std::int64_t t = first_partial; t < first_accepted; ++t)
      ops_.push_back({t, 0, edge_index, r0, r1, d8, OpKind::edge_tile});
    if (first_accepted < tile_count_) {
      ops_.push_back({first_accepted, 0, 0, r0, r1, d8, OpKind::step});
    }
    return true;
  }

  void classify(std::uint32_t edge_index, int band_first, int band_last) {
    const Edge& e = edges_[edge_index];
    const int ja = std::max(e.j_first, band_first), jb = std::min(e.j_last, band_last);
    if (!options_.exact_only && e.fast) {
      if (classify_rows(edge_index, ja, jb, band_first)) return;
      // Too flat for one classification over the band: one per row, each of which
      // leaves at most two partial tiles unless the error bound is wide (huge
      // coordinates); such a row is located exactly.
      for (int j = ja; j <= jb; ++j) {
        if (!classify_rows(edge_index, j, j, band_first)) {
          add_crossing(j - band_first, locate_crossing(e, j), e.dir);
        }
      }
      return;
    }
    // The exact reference path, and edges whose rounded values are unusable: each
    // crossing located by binary search with the exact predicate.
    for (int j = ja; j <= jb; ++j)
      add_crossing(j - band_first, locate_crossing(e, j), e.dir);
  }

  void scan_band(int band_first, int band_last) {
    current_band_first_ = band_first;
    ops_.clear();
    for (std::uint32_t k : active_)
      classify(k, band_first, band_last);
    if (ops_.empty()) return;  // every crossing is right of the clip
    const int rows = band_last - band_first + 1;
    std::int64_t lowest = ops_.front().tile, highest = lowest;
    for (const Op& op : ops_) {
      lowest = std::min(lowest, op.tile);
      highest = std::max(highest, op.tile);
    }
    const bool windowed = highest - lowest >= kWindowTiles;
    if (windowed) {
      std::sort(ops_.begin(), ops_.end(), [](const Op& a, const Op& b) { return a.tile < b.tile; });
    }
    carry_.assign(std::size_t(rows), 0);
    std::size_t first = 0;
    while (first < ops_.size()) {
      // A window: the ops within kWindowTiles tiles of the first one not yet applied.
      const std::int64_t window_begin = windowed ? ops_[first].tile : lowest;
      std::size_t last = ops_.size();
      std::int64_t window_end = highest + 1;
      if (windowed) {
        last = first;
        while (last < ops_.size() && ops_[last].tile < window_begin + kWindowTiles)
          ++last;
        window_end = ops_[last - 1].tile + 1;
      }
      reserve_window(window_end - window_begin);
      for (std::size_t k = first; k < last; ++k)
        apply(ops_[k], window_begin, band_first);
      if (options_.rule == FillRule::nonzero) {
        cover<true>(rows, window_begin, window_end);
      } else {
        cover<false>(rows, window_begin, window_end);
      }
      // Up to the next window (or the clip's right edge) the count stays as it is.
      const std::int64_t gap_end = last < ops_.size() ? ops_[last].tile : tile_count_;
      for (int r = 0; r < rows; ++r) {
        if (inside(carry_[std::size_t(r)])) add_span(r, window_end, gap_end);
      }
      first = last;
    }
  }

  void reserve_window(std::int64_t tiles) {
    const auto need = std::size_t(tiles);
    if (need <= window_tiles_) return;
    window_tiles_ = need;
    // Buffers are kept zero between uses: cover() clears what apply() wrote.
    delta_.assign(std::size_t(kBandRows) * need, 0);
    partial_.assign(std::size_t(kBandRows) * need, 0);
    pixels_.assign(std::size_t(kBandRows) * need * kTileWidth, 0);
  }

  void apply(const Op& op, std::int64_t window_begin, int band_first) {
    const auto t = std::size_t(op.tile - window_begin);
    switch (op.kind) {
      case OpKind::step:
        for (int r = op.r0; r <= op.r1; ++r)
          delta_[std::size_t(r) * window_tiles_ + t] += op.dir;
        return;
      case OpKind::fill: {
        const std::size_t r = std::size_t(op.r0);
        const auto from = std::size_t((op.column - x_begin_) % kTileWidth);
        pixels_[(r * window_tiles_ + t) * kTileWidth + from] += op.dir;
        partial_[r * window_tiles_ + t] = 1;
        return;
      }
      case OpKind::edge_tile:
        evaluate_tile(edges_[op.edge], op, t, band_first);
        return;
    }
  }

  // How many of the tile row's rounded edge-function values t1[k] - t2 are >= 0, and
  // whether any is within `threshold` of zero (then only the exact predicate can tell).
  static int count_at_or_left(const std::array<double, kTileWidth>& t1, double t2, double threshold,
                              bool& unsure) {
#if defined(__SSE2__)
    const __m128d row = _mm_set1_pd(t2), bound = _mm_set1_pd(threshold);
    const __m128d zero = _mm_setzero_pd();
    const __m128d magnitude = _mm_castsi128_pd(_mm_set1_epi64x(0x7fffffffffffffff));
    unsigned at_or_left = 0;
    __m128d near = _mm_setzero_pd();
    for (int k = 0; k < kTileWidth; k += 2) {
      const __m128d det = _mm_sub_pd(_mm_load_pd(&t1[std::size_t(k)]), row);
      at_or_left |= unsigned(_mm_movemask_pd(_mm_cmpge_pd(det, zero))) << k;
      near = _mm_or_pd(near, _mm_cmple_pd(_mm_and_pd(det, magnitude), bound));
    }
    unsure = _mm_movemask_pd(near) != 0;
    // The values grow with k, so the set bits are the high ones.
    return kTileWidth - std::countr_zero(at_or_left | (1u << kTileWidth));
#else
    int count = 0;
    for (std::size_t k = 0; k < kTileWidth; ++k) {
      const double det = t1[k] - t2;
      count += det >= 0;
      unsure |= std::fabs(det) <= threshold;
    }
    return count;
#endif
  }

  // The edge function at every pixel of the tile, rows r0..r1: the stencil update.
  // E grows with i, and so does its rounded value (rounding is monotone), so the pixels
  // of a tile row with E >= 0 are always its last `count` ones: the row's update is one
  // step of the pixel counts, at column kTileWidth - count.
  void evaluate_tile(const Edge& e, const Op& op, std::size_t t, int band_first) {
    const std::int64_t i0 = x_begin_ + op.tile * kTileWidth;
    // t1 depends on the column only, t2 on the row only.
    alignas(16) std::array<double, kTileWidth> t1;
    for (int k = 0; k < kTileWidth; ++k)
      t1[std::size_t(k)] = (double(i0 + k) - e.xl) * e.dy;
    const int j0 = band_first + op.r0, j1 = band_first + op.r1;
    const double t2_first = (double(j0) - e.yl) * e.dx, t2_last = (double(j1) - e.yl) * e.dx;
    const double m1 = std::max(std::fabs(t1.front()), std::fabs(t1.back()));
    const double m2 = std::max(std::fabs(t2_first), std::fabs(t2_last));
    const double threshold = kErrorBound * (m1 + m2) * (1 + 0x1p-40) + kAbsoluteSlack;
    // Local copies: the stores below may alias the members as far as the compiler knows.
    std::int32_t* const pixels = pixels_.data();
    std::uint8_t* const partial = partial_.data();
    const std::size_t stride = window_tiles_;
    for (int r = op.r0; r <= op.r1; ++r) {
      const int j = band_first + r;
      const double t2 = (double(j) - e.yl) * e.dx;
      int count = 0;
      if (t1.front() - t2 > threshold) {
        count = kTileWidth;  // the smallest value is surely >= 0: the whole tile row
      } else if (t1.back() - t2 >= -threshold) {
        bool unsure = false;
        count = count_at_or_left(t1, t2, threshold, unsure);
        if (unsure) [[unlikely]] {
          count = 0;
          for (int k = 0; k < kTileWidth; ++k) {
            const double det = t1[std::size_t(k)] - t2;
            count += std::fabs(det) > threshold ? det >= 0 : exact_at_or_left(e, i0 + k, j);
          }
        }
      }
      if (count == 0) continue;
      const std::size_t cell = std::size_t(r) * stride + t;
      pixels[cell * kTileWidth + std::size_t(kTileWidth - count)] += op.dir;
      partial[cell] = 1;
    }
    if (stats_) stats_->crossings += std::uint64_t(kTileWidth) * std::uint64_t(op.r1 - op.r0 + 1);
  }

  bool inside(std::int32_t winding) const {
    return options_.rule == FillRule::nonzero ? winding != 0 : (winding & 1) != 0;
  }

  // The fill rule over the window, row by row: the running count of the tile steps plus,
  // in partial tiles, the column steps inside the tile. Clears the buffers behind it.
  template <bool kNonzero>
  void cover(int rows, std::int64_t window_begin, std::int64_t window_end) {
    const auto tiles = std::size_t(window_end - window_begin);
    for (int r = 0; r < rows; ++r) {
      const std::size_t row = std::size_t(r) * window_tiles_;
      std::int32_t running = carry_[std::size_t(r)];
      for (std::size_t t = 0; t < tiles; ++t) {
        running += delta_[row + t];
        delta_[row + t] = 0;
        const std::int64_t tile = window_begin + std::int64_t(t);
        if (!partial_[row + t]) {
          if (kNonzero ? running != 0 : (running & 1) != 0) add_span(r, tile, tile + 1);
          continue;
        }
        partial_[row + t] = 0;
        std::int32_t* px = &pixels_[(row + t) * kTileWidth];
        unsigned mask = 0;
        std::int32_t w = running;
        for (int k = 0; k < kTileWidth; ++k) {
          w += px[k];
          mask |= unsigned(kNonzero ? w != 0 : (w & 1) != 0) << k;
          px[k] = 0;
        }
        const std::int64_t x0 = x_begin_ + tile * kTileWidth;
        while (mask != 0) {
          const int start = std::countr_zero(mask);
          const int length = std::countr_one(mask >> start);
          add_pixels(r, x0 + start, x0 + start + length);
          mask &= ~(((1u << length) - 1) << start);
        }
      }
      carry_[std::size_t(r)] = running;
    }
  }

  void add_span(int r, std::int64_t tile_begin, std::int64_t tile_end) {
    add_pixels(r, x_begin_ + tile_begin * kTileWidth, x_begin_ + tile_end * kTileWidth);
  }

  // Appends columns [x0, x1) to row r's spans, joining a span that it touches.
  void add_pixels(int r, std::int64_t x0, std::int64_t x1) {
    x1 = std::min(x1, x_end_);
    if (x0 >= x1) return;
    std::vector<Span>& spans = row_spans_[std::size_t(r)];
    if (!spans.empty() && spans.back().x1 == int(x0)) {
      spans.back().x1 = int(x1);
      return;
    }
    spans.push_back({band_first_row(r), int(x0), int(x1)});
  }

  int band_first_row(int r) const {
    return current_band_first_ + r;
  }

  std::int64_t x_begin_ = 0, x_end_ = 0;
  int y_begin_ = 0, y_end_ = 0;
  std::int64_t tile_count_ = 0;
  PolygonOptions options_;
  ScanStats* stats_ = nullptr;
  std::vector<Edge> edges_;
  std::vector<std::uint32_t> order_;       // edge indices by first row
  std::vector<std::uint32_t> row_starts_;  // the counting sort's buckets
  std::vector<std::uint32_t> active_;      // edges whose rows meet the current band
  std::vector<Op> ops_;
  std::vector<std::int32_t> carry_;  // per row: the count left of the current window
  // Band buffers, kBandRows x window_tiles_ tiles: steps at tile starts, partial flags, and
  // in partial tiles steps at single columns that hold for the rest of the tile only.
  std::size_t window_tiles_ = 0;
  std::vector<std::int32_t> delta_;
  std::vector<std::uint8_t> partial_;
  std::vector<std::int32_t> pixels_;
  std::array<std::vector<Span>, kBandRows> row_spans_;
  int current_band_first_ = 0;
};

}  // namespace

void scan_half_space(std::span<const EdgePiece> pieces, PixelRect clip,
                     const PolygonOptions& options, const std::function<void(Span)>& emit,
                     ScanStats* stats) {
  // One scanner per thread, reused: its buffers are scratch, so output does not depend on it.
  thread_local HalfSpaceScanner scanner;
  scanner.reset(clip, options, stats);
  for (const EdgePiece& piece : pieces)
    scanner.add_piece(piece);
  scanner.run(emit);
}

}  // namespace rastrum::raster::detail
