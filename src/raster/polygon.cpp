// Polygon scan conversion: edge table, active edge list, exact crossing decisions.
//
// For scanline j an edge from (xl, yl) (lower end) to (xh, yh) crosses at
//   X(j) = xl + (j - yl) (xh - xl) / (yh - yl),
// and all the fill rule needs is c = ceil(X(j)), the first pixel with X <= i: pixel i of
// the row is inside when the parity (even-odd) or the winding sum (nonzero) over crossings
// with c <= i says so. So every decision is "is X(j) <= i?", which is the sign of
//   (i - xl)(yh - yl) - (j - yl)(xh - xl)   (yh > yl),
// a 2D orientation test on doubles.
//
// Fast path: each active edge steps x incrementally in 32.32 fixed point (x += inc, one
// integer add per scanline; one division per edge, none per scanline) and carries a
// proven bound E on |x - X(j)|, in the same units. The start value comes from doubles
// (error <= 4u (2 (X_b + |inc|) + 2 |s inc|), u = 2^-53, X_b = max(|xl|, |xh|),
// s = j_first - yl), rounding it and inc to fixed point adds 2^-33 each, and every step
// adds at most 2^-33 + 3u |inc| more; E is that sum over the edge's steps, rounded up
// (docs/polygons.md has the derivation). When no integer lies in [x - E, x + E), c
// follows from x with a shift and a compare; otherwise the exact predicate decides
// (sign_of_product_difference: exact doubles where provably exact, else GMP).
// Edges entirely left or right of the clip rectangle get a constant crossing; edges
// whose coordinates or slope exceed the fixed-point range (|x| >= 2^30, |inc| >= 2^30)
// are decided exactly on every scanline, by binary search over the row.
// Cost: about 35 instructions per edge and scanline, spans included; the exact test runs only where
// a crossing is within E (1e-8 to 1e-7 pixel) of a sample point, which for generic coordinates is
// almost never and for integer-aligned edges is common (then the cheap exact-double stage
// settles it).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "raster/edge_rows_p.hpp"
#include "raster/half_space_p.hpp"
#include "rastrum/core/predicates.hpp"
#include "rastrum/raster/polygon.hpp"

namespace rastrum::raster {
namespace {

constexpr double kUnitRoundoff = 0x1p-53;
// Clip rectangles are kept well inside int range so that integer sample coordinates and
// their neighbours convert to double and int without loss.
constexpr std::int64_t kMaxClipCoordinate = std::int64_t(1) << 30;

struct Edge {
  double xl, yl, xh, yh;  // lower and upper end point
  int dir;                // +1 when the contour runs upward along the edge
  int j_first, j_last;    // scanlines in the clip rectangle, inclusive
};

// Fixed point: 32 fractional bits.
constexpr int kFractionBits = 32;
constexpr double kFixedOne = 0x1p32;
constexpr std::int64_t kFixedCeil = (std::int64_t(1) << kFractionBits) - 1;
// An error bound that sends every crossing of the edge to the exact path.
constexpr std::int64_t kExactOnly = std::int64_t(1) << 61;
constexpr int kTagUp = 1, kTagExact = 2;
constexpr double kFixedRange = 0x1p30;  // |x| and |inc| limits of the fixed-point path

// X(j) lies in [x - err, x + err]; the entry keeps both ends, stepping them together.
struct ActiveEdge {
  std::int64_t lo;   // x - err + (2^32 - 1): lo >> 32 is ceil(x - err)
  std::int64_t hi;   // x + err; also the key the active edge list is sorted by
  std::int64_t inc;  // x step per scanline, 32.32 fixed point
  int j_last;
  int tag;  // edge index * 4, + 2 for an edge on the exact path only, + 1 for upward
};
static_assert(sizeof(ActiveEdge) == 32);
static_assert(offsetof(ActiveEdge, inc) == 16);

// out = a stepped to the next scanline (lo and hi advanced by inc). On x86-64 the two
// halves of the entry move as two 16-byte vectors, lo and hi advancing in one add.
inline void step_into(const ActiveEdge& a, ActiveEdge& out) {
#if defined(__SSE2__)
  const __m128i ends = _mm_loadu_si128(reinterpret_cast<const __m128i*>(&a.lo));
  const __m128i rest = _mm_loadu_si128(reinterpret_cast<const __m128i*>(&a.inc));
  const __m128i inc = _mm_unpacklo_epi64(rest, rest);
  _mm_storeu_si128(reinterpret_cast<__m128i*>(&out.lo), _mm_add_epi64(ends, inc));
  _mm_storeu_si128(reinterpret_cast<__m128i*>(&out.inc), rest);
#else
  out = a;
  out.lo += a.inc;
  out.hi += a.inc;
#endif
}

struct Crossing {
  int c;
  int up;  // 1 for an upward edge, 0 for a downward one
};

// Is X(j) <= i for edge e?
bool crossing_at_or_left_of(const Edge& e, int i, int j, ScanStats* stats) {
  bool rational = false;
  int s = sign_of_product_difference(double(i), e.xl, e.yh, e.yl, double(j), e.yl, e.xh, e.xl,
                                     &rational);
  if (stats) {
    ++stats->exact_calls;
    stats->rational_calls += rational;
  }
  return s >= 0;
}

// The smallest i in [lo, hi) with X(j) <= i, or hi when there is none. X(j) <= i is
// monotone in i, so binary search.
int exact_ceiling(const Edge& e, int j, int lo, int hi, ScanStats* stats) {
  while (lo < hi) {
    int mid = lo + (hi - lo) / 2;
    if (crossing_at_or_left_of(e, mid, j, stats)) {
      hi = mid;
    } else {
      lo = mid + 1;
    }
  }
  return lo;
}

class Scanner {
 public:
  Scanner(PixelRect clip, const PolygonOptions& options, ScanStats* stats)
      : x_begin_(int(clip.xmin)),
        x_end_(int(clip.xmax) + 1),
        y_begin_(int(clip.ymin)),
        y_end_(int(clip.ymax) + 1),
        options_(options),
        stats_(stats) {}

  void add_contour(Contour contour) {
    const std::size_t n = contour.size();
    for (std::size_t k = 0; k < n; ++k) {
      const Point2d a = contour[k], b = contour[(k + 1) % n];
      add_piece({a, b, a, b});
    }
  }

  void add_piece(const EdgePiece& piece) {
    detail::PieceRows rows;
    if (!detail::piece_rows(piece, y_begin_, y_end_, rows)) return;
    Edge e{};
    e.dir = rows.dir;
    e.xl = rows.lower.x, e.yl = rows.lower.y, e.xh = rows.upper.x, e.yh = rows.upper.y;
    e.j_first = rows.j_first, e.j_last = rows.j_last;
    edges_.push_back(e);
    x_min_ = std::min({x_min_, e.xl, e.xh});
    x_max_ = std::max({x_max_, e.xl, e.xh});
  }

  template <class Sink>
  void run(Sink&& sink) {
    build_edge_table();
    for (int j = y_begin_; j < y_end_; ++j) {
      if (active_.empty()) {
        if (next_edge_ == order_.size()) break;
        // Nothing is active: go straight to the next edge's first scanline, so rows
        // without edges cost nothing however tall the clip rectangle is.
        j = std::max(j, edges_[order_[next_edge_]].j_first);
      }
      restore_order();
      incoming_.clear();
      while (next_edge_ < order_.size() && edges_[order_[next_edge_]].j_first == j) {
        incoming_.push_back(activate(order_[next_edge_++], j));
      }
      if (active_.empty() && incoming_.empty()) continue;
      if (options_.rule == FillRule::nonzero) {
        step_scanline<true>(j);
      } else {
        step_scanline<false>(j);
      }
      emit_spans(j, sink);
    }
  }

 private:
  void build_edge_table() {
    // The edge table: edges bucketed by their first scanline, by a counting sort over the
    // rows the edges start in, or by a comparison sort when those rows are many more than
    // the edges (a tall clip rectangle with a few far-apart edges).
    order_.resize(edges_.size());
    int first_row = y_end_, last_row = y_begin_;
    for (const Edge& e : edges_) {
      first_row = std::min(first_row, e.j_first);
      last_row = std::max(last_row, e.j_first);
    }
    if (edges_.empty()) return;
    const std::int64_t span = std::int64_t(last_row) - first_row + 1;
    if (span > 4 * std::int64_t(edges_.size()) + 4096) {
      for (std::uint32_t k = 0; k < edges_.size(); ++k)
        order_[k] = k;
      std::stable_sort(order_.begin(), order_.end(), [this](std::uint32_t a, std::uint32_t b) {
        return edges_[a].j_first < edges_[b].j_first;
      });
      return;
    }
    const int rows = int(span);
    const int base = first_row;
    std::vector<std::uint32_t> start(std::size_t(rows) + 1, 0);
    for (const Edge& e : edges_)
      ++start[std::size_t(e.j_first - base) + 1];
    for (int r = 0; r < rows; ++r)
      start[r + 1] += start[r];
    for (std::uint32_t k = 0; k < edges_.size(); ++k) {
      order_[start[std::size_t(edges_[k].j_first - base)]++] = k;
    }
  }

  ActiveEdge activate(std::uint32_t edge_index, int j) const {
    const Edge& e = edges_[edge_index];
    auto fixed = [](double v) { return std::int64_t(std::nearbyint(v * kFixedOne)); };
    std::int64_t x = 0, inc = 0, err = kExactOnly;
    if (options_.exact_only) {
      // err stays kExactOnly
    } else if (std::max(e.xl, e.xh) <= double(x_begin_)) {
      x = fixed(x_begin_), err = 0;  // X <= x_begin: the crossing clamps to the left column
    } else if (std::min(e.xl, e.xh) > double(x_end_) - 1) {
      x = fixed(x_end_), err = 0;  // X > x_end - 1: it clamps to x_end
    } else {
      const double inc_d = (e.xh - e.xl) / (e.yh - e.yl);
      const double s = double(j) - e.yl;
      const double x_d = e.xl + s * inc_d;
      const double x_bound = std::max(std::fabs(e.xl), std::fabs(e.xh));
      const double steps = double(e.j_last - e.j_first);
      // Start error (doubles), fixed-point rounding of x and of inc, and the per-step
      // error of inc; then a margin for the rounding of this very formula.
      const double start =
          4 * kUnitRoundoff * (2 * (x_bound + std::fabs(inc_d)) + 2 * std::fabs(s * inc_d));
      const double per_step = 0x1p-33 + 4 * kUnitRoundoff * std::fabs(inc_d);
      const double bound = (start + 0x1p-33 + (steps + 1) * per_step) * (1 + 0x1p-20);
      if (x_bound < kFixedRange && std::fabs(inc_d) < kFixedRange && std::fabs(x_d) < kFixedRange &&
          bound < 0.25) {
        x = fixed(x_d);
        inc = fixed(inc_d);
        err = std::int64_t(std::ceil(bound * kFixedOne)) + 2;
      }
    }
    ActiveEdge a;
    a.lo = x - err + kFixedCeil;
    a.hi = x + err;
    a.inc = inc;
    a.j_last = e.j_last;
    a.tag = int(edge_index) * 4 + (err == kExactOnly ? kTagExact : 0) + (e.dir > 0 ? kTagUp : 0);
    return a;
  }

  // After stepping, edges that cross each other (self-intersections) swap places: an
  // insertion sort restores the order by x. step_scanline() notices whether any pair is
  // out of order, so a simple polygon never pays for this pass.
  void restore_order() {
    if (!out_of_order_) return;
    out_of_order_ = false;
    for (std::size_t k = 1; k < active_.size(); ++k) {
      ActiveEdge e = active_[k];
      std::size_t m = k;
      while (m > 0 && active_[m - 1].hi > e.hi) {
        active_[m] = active_[m - 1];
        --m;
      }
      active_[m] = e;
    }
  }

  // One pass per scanline over the active edge list (sorted by x) merged with the edges
  // that start on this scanline (sorted likewise): each edge's crossing c, then its step
  // to the next scanline, written to the next list unless the edge ends here. Merging
  // during the pass keeps the list sorted without moving it. Crossings are not clamped
  // here; emit_spans() clamps the spans.
  template <bool kWinding>
  void step_scanline(int j) {
    auto by_key = [](const ActiveEdge& a, const ActiveEdge& b) { return a.hi < b.hi; };
    std::sort(incoming_.begin(), incoming_.end(), by_key);
    const std::size_t n = active_.size() + incoming_.size();
    crossings_.resize(n);
    next_.resize(n);
    Crossing* out = crossings_.data();
    ActiveEdge* next = next_.data();
    std::int64_t previous_key = std::numeric_limits<std::int64_t>::min();
    bool order_broken = false, exact_used = false;

    auto process = [&](const ActiveEdge& a) {
      // With no integer in [x - err, x + err), ceil(x - err) is the crossing's ceiling.
      std::int64_t c = a.lo >> kFractionBits;
      if (a.hi > (c << kFractionBits)) [[unlikely]] {
        c = slow_ceiling(a, j);
        exact_used = true;
      }
      out->c = int(c);
      if constexpr (kWinding) out->up = a.tag & kTagUp;
      ++out;
      if (a.j_last != j) {
        const std::int64_t key = a.hi + a.inc;
        step_into(a, *next++);
        order_broken |= key < previous_key;
        previous_key = key;
      }
    };

    // Merge: each incoming edge finds its place by binary search; the runs of active edges
    // between those places are processed without further comparisons.
    const ActiveEdge* cur = active_.data();
    const ActiveEdge* const end = cur + active_.size();
    for (const ActiveEdge& in : incoming_) {
      const ActiveEdge* const at = std::upper_bound(cur, end, in, by_key);
      for (; cur != at; ++cur)
        process(*cur);
      process(in);
    }
    for (; cur != end; ++cur)
      process(*cur);

    if (stats_) stats_->crossings += n;
    next_.resize(std::size_t(next - next_.data()));
    std::swap(active_, next_);
    out_of_order_ = order_broken;
    // The list is sorted by x + err, and a crossing decided on the fast path has
    // c = ceil(x + err), so those come out in order. A crossing decided exactly may lie
    // anywhere in its interval, so then the order is checked.
    auto by_c = [](Crossing a, Crossing b) { return a.c < b.c; };
    if (exact_used && !std::is_sorted(crossings_.begin(), crossings_.end(), by_c)) {
      std::sort(crossings_.begin(), crossings_.end(), by_c);
    }
  }

  // The crossing's ceiling, clamped to [x_begin_, x_end_], by the exact predicate.
  [[gnu::noinline]] int slow_ceiling(const ActiveEdge& a, int j) {
    const Edge& e = edges_[std::size_t(a.tag >> 2)];
    if (a.tag & kTagExact) return exact_ceiling(e, j, x_begin_, x_end_, stats_);
    // ceil(X) lies in [ceil(x - err), ceil(x + err)].
    const std::int64_t lo = a.lo >> kFractionBits;
    const std::int64_t hi = (a.hi + kFixedCeil) >> kFractionBits;
    const int cl = int(std::clamp<std::int64_t>(lo, x_begin_, x_end_));
    const int ch = int(std::clamp<std::int64_t>(hi, x_begin_, x_end_));
    return exact_ceiling(e, j, cl, ch, stats_);
  }

  template <class Sink>
  void emit_spans(int j, Sink& sink) {
    auto row = sink(j);  // the row's writer, set up once per scanline
    const std::size_t n = crossings_.size();
    const Crossing* cr = crossings_.data();
    const int x_begin = x_begin_, x_end = x_end_;
    auto emit = [&](int x0, int x1) {
      x0 = std::max(x0, x_begin);
      x1 = std::min(x1, x_end);
      if (x0 < x1) row(x0, x1);
    };
    // With every vertex at least half a pixel inside the clip columns, every crossing is
    // inside them too (err < 1/4): no clamping needed.
    const bool inside = x_min_ >= double(x_begin) - 0.5 && x_max_ <= double(x_end) - 0.5;
    if (options_.rule == FillRule::even_odd && inside) {
      // Most pairs of a polygon with sub-pixel features are empty; the writers accept
      // empty spans, so there is no unpredictable branch here.
      for (std::size_t k = 0; k + 1 < n; k += 2)
        row(cr[k].c, cr[k + 1].c);
      return;
    }
    if (options_.rule == FillRule::even_odd) {
      for (std::size_t k = 0; k + 1 < n; k += 2)
        emit(cr[k].c, cr[k + 1].c);
      return;
    }
    int winding = 0;
    int start = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const int before = winding;
      winding += 2 * cr[k].up - 1;
      if (before == 0) {
        start = cr[k].c;
      } else if (winding == 0) {
        emit(start, cr[k].c);
      }
    }
  }

  int x_begin_, x_end_, y_begin_, y_end_;
  PolygonOptions options_;
  ScanStats* stats_;
  std::vector<Edge> edges_;
  double x_min_ = std::numeric_limits<double>::infinity();  // over the edges kept
  double x_max_ = -std::numeric_limits<double>::infinity();
  std::vector<std::uint32_t> order_;  // the edge table: edge indices by first scanline
  std::size_t next_edge_ = 0;
  std::vector<ActiveEdge> active_;  // the active edge list, sorted by x
  std::vector<ActiveEdge> next_;    // the list being built for the next scanline
  std::vector<ActiveEdge> incoming_;
  std::vector<Crossing> crossings_;
  bool out_of_order_ = false;
};

Status check_clip(PixelRect clip) {
  if (clip.xmin < -kMaxClipCoordinate || clip.ymin < -kMaxClipCoordinate ||
      clip.xmax >= kMaxClipCoordinate || clip.ymax >= kMaxClipCoordinate) {
    return make_error("clip rectangle exceeds +-2^30");
  }
  return {};
}

// What a scan converts: closed contours, edge pieces, or both (their crossings add up).
struct PolygonInput {
  std::span<const Contour> contours;
  std::span<const EdgePiece> pieces;
};

template <class Sink>
Status scan(const PolygonInput& input, PixelRect clip, const PolygonOptions& options, Sink&& sink,
            ScanStats* stats) {
  if (Status s = check_polygon(input.contours); !s) return s;
  if (Status s = check_edge_pieces(input.pieces); !s) return s;
  if (Status s = check_clip(clip); !s) return s;
  if (clip.empty()) return {};
  if (options.algorithm == PolygonAlgorithm::half_space) {
    // Reused per thread: small polygons (a mesh's triangles) would otherwise pay an
    // allocation each.
    thread_local std::vector<EdgePiece> pieces;
    pieces.assign(input.pieces.begin(), input.pieces.end());
    for (Contour c : input.contours)
      for (std::size_t k = 0; k < c.size(); ++k)
        pieces.push_back({c[k], c[(k + 1) % c.size()], c[k], c[(k + 1) % c.size()]});
    detail::scan_half_space(
        pieces, clip, options,
        [&sink](Span span) {
          auto write = sink(span.y);
          write(span.x0, span.x1);
        },
        stats);
    return {};
  }
  Scanner scanner(clip, options, stats);
  for (Contour c : input.contours)
    scanner.add_contour(c);
  for (const EdgePiece& piece : input.pieces)
    scanner.add_piece(piece);
  scanner.run(sink);
  return {};
}

}  // namespace

Status check_polygon(std::span<const Contour> contours) {
  for (std::size_t c = 0; c < contours.size(); ++c) {
    if (contours[c].size() < 3) {
      return make_error("contour " + std::to_string(c) + " has " +
                        std::to_string(contours[c].size()) + " points; a polygon needs 3");
    }
    for (std::size_t k = 0; k < contours[c].size(); ++k) {
      Point2d p = contours[c][k];
      if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
        return make_error("contour " + std::to_string(c) + " point " + std::to_string(k) +
                          " is not finite");
      }
    }
  }
  return {};
}

Status check_edge_pieces(std::span<const EdgePiece> pieces) {
  for (std::size_t k = 0; k < pieces.size(); ++k) {
    const EdgePiece& e = pieces[k];
    for (double v : {e.from.x, e.from.y, e.to.x, e.to.y, e.line_from.x, e.line_from.y, e.line_to.x,
                     e.line_to.y}) {
      if (!std::isfinite(v))
        return make_error("edge piece " + std::to_string(k) +
                          " has a coordinate that is not finite");
    }
    if (e.from.y != e.to.y && e.line_from.y == e.line_to.y)
      return make_error("edge piece " + std::to_string(k) +
                        " is not horizontal but its supporting segment is");
  }
  return {};
}

// The sinks give, for each scanline, a row writer for spans [x0, x1) inside the clip
// columns; a writer must accept empty spans (x0 >= x1) and write nothing for them.
// Reports the spans of one row, joining spans that touch, so that the list is the same
// whichever way the crossings were decided (equal columns may come in either order).
class SpanRowWriter {
 public:
  SpanRowWriter(const std::function<void(Span)>& emit, int j) : emit_(emit), span_{j, 0, 0} {}
  SpanRowWriter(const SpanRowWriter&) = delete;
  SpanRowWriter& operator=(const SpanRowWriter&) = delete;
  ~SpanRowWriter() {
    if (span_.x0 < span_.x1) emit_(span_);
  }
  void operator()(int x0, int x1) {
    if (x0 >= x1) return;
    if (span_.x0 < span_.x1 && x0 == span_.x1) {
      span_.x1 = x1;
      return;
    }
    if (span_.x0 < span_.x1) emit_(span_);
    span_.x0 = x0, span_.x1 = x1;
  }

 private:
  const std::function<void(Span)>& emit_;
  Span span_;
};

namespace {

Status scan_input(const PolygonInput& input, PixelRect clip, const PolygonOptions& options,
                  const std::function<void(Span)>& emit, ScanStats* stats) {
  return scan(
      input, clip, options, [&](int j) { return SpanRowWriter(emit, j); }, stats);
}

Status fill_input(Image& image, const PolygonInput& input, Rgba8 color,
                  const PolygonOptions& options, ScanStats* stats) {
  // The sinks hold the pixel base and stride by value: pixel stores are byte stores,
  // which may alias anything, and would otherwise force a reload of the image's fields
  // after every span.
  Rgba8* const base = image.pixels().data();
  const std::size_t stride = std::size_t(image.stride());
  if (color.opaque()) {
    std::uint32_t packed;
    std::memcpy(&packed, &color, sizeof packed);
    const int last = image.width() - 1;
    return scan(
        input, image.bounds(), options,
        [base, stride, packed, last](int j) {
          auto* row = reinterpret_cast<unsigned char*>(base + std::size_t(j) * stride);
          return [row, packed, last](int x0, int x1) {
            // The first pixel without a branch: an empty span writes back what is there
            // (at a column inside the row even when x0 is one past the end).
            unsigned char* first = row + 4 * std::size_t(std::min(x0, last));
            std::uint32_t value;
            std::memcpy(&value, first, 4);
            value = x0 < x1 ? packed : value;
            std::memcpy(first, &value, 4);
            for (int i = x0 + 1; i < x1; ++i)
              std::memcpy(row + 4 * std::size_t(i), &packed, 4);
          };
        },
        stats);
  }
  return scan(
      input, image.bounds(), options,
      [base, stride, color](int j) {
        Rgba8* row = base + std::size_t(j) * stride;
        return [row, color](int x0, int x1) {
          for (int i = x0; i < x1; ++i)
            put_pixel(row[i], color);
        };
      },
      stats);
}

}  // namespace

Status scan_polygon(std::span<const Contour> contours, PixelRect clip,
                    const PolygonOptions& options, const std::function<void(Span)>& emit,
                    ScanStats* stats) {
  return scan_input({contours, {}}, clip, options, emit, stats);
}

Status scan_edges(std::span<const EdgePiece> pieces, PixelRect clip, const PolygonOptions& options,
                  const std::function<void(Span)>& emit, ScanStats* stats) {
  return scan_input({{}, pieces}, clip, options, emit, stats);
}

Status fill_polygon(Image& image, std::span<const Contour> contours, Rgba8 color,
                    const PolygonOptions& options, ScanStats* stats) {
  return fill_input(image, {contours, {}}, color, options, stats);
}

Status fill_edges(Image& image, std::span<const EdgePiece> pieces, Rgba8 color,
                  const PolygonOptions& options, ScanStats* stats) {
  return fill_input(image, {{}, pieces}, color, options, stats);
}

}  // namespace rastrum::raster
