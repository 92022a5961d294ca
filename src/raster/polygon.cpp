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
// Fast path: x is stepped incrementally, x += inc with inc = fl(dx / dy) (one division per
// edge, none per scanline), and each active edge carries a bound `err` with
// |x - X(j)| <= err. With u = 2^-53, s = fl(j_first - yl), X_b = max(|xl|, |xh|) and n
// the number of steps the edge makes in the clip rectangle,
//   err = 4u ((n + 2)(X_b + |inc|) + 2 |s inc|)
// covers the rounding of inc (relative error <= 3u + O(u^2)), of the start value, of every
// addition (each <= u |x|, and |x| stays near [xl, xh]), and of forming x -/+ err; the
// derivation is in docs/polygons.md. When [x - err, x + err] holds no integer, c follows
// from x alone; otherwise the exact predicate decides (detail::sign_of_product_difference).
// Cost: two adds, a compare and a truncation per crossing; the exact test runs only where
// a crossing is within ~1e-9 pixel of a sample point, which for generic real coordinates
// is almost never and for integer-aligned vertical edges is every row (then the cheap
// exact-double stage of the predicate settles it).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "raster/exact_predicate_p.hpp"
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

struct ActiveEdge {
  double x;    // crossing at the current scanline (floating point)
  double inc;  // x step per scanline
  double err;  // bound on |x - X(j)| over the edge's whole life
  int j_last;
  int edge;  // index into the edge list, for the exact predicate
  std::int8_t dir;
  bool exact_only;  // the fast path is unusable (overflow) or switched off
};

struct Crossing {
  int c;
  int dir;
};

int ceil_small(double v) {  // v within int range
  int t = int(v);
  return t + (v > double(t));
}

// Is X(j) <= i for edge e?
bool crossing_at_or_left_of(const Edge& e, int i, int j, ScanStats* stats) {
  bool rational = false;
  int s = detail::sign_of_product_difference(double(i), e.xl, e.yh, e.yl, double(j), e.yl, e.xh,
                                             e.xl, &rational);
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
      Point2d a = contour[k], b = contour[(k + 1) % n];
      if (a.y == b.y) continue;  // horizontal edges take no part
      Edge e{};
      e.dir = a.y < b.y ? 1 : -1;
      if (b.y < a.y) std::swap(a, b);
      e.xl = a.x, e.yl = a.y, e.xh = b.x, e.yh = b.y;
      // Scanlines j with yl <= j < yh, inside [y_begin_, y_end_).
      if (e.yl >= double(y_end_) || e.yh <= double(y_begin_)) continue;
      e.j_first = e.yl <= double(y_begin_) ? y_begin_ : ceil_small(e.yl);
      e.j_last = (e.yh > double(y_end_) ? y_end_ : ceil_small(e.yh)) - 1;
      if (e.j_first > e.j_last) continue;
      edges_.push_back(e);
    }
  }

  template <class Sink>
  void run(Sink&& sink) {
    build_edge_table();
    std::vector<std::uint32_t> incoming;
    for (int j = y_begin_; j < y_end_; ++j) {
      if (active_.empty() && next_edge_ == order_.size()) break;
      restore_order();
      incoming.clear();
      while (next_edge_ < order_.size() && edges_[order_[next_edge_]].j_first == j) {
        incoming.push_back(activate(order_[next_edge_++], j));
      }
      if (!incoming.empty()) merge_incoming(incoming);
      if (active_.empty()) continue;
      compute_crossings(j);
      emit_spans(j, sink);
    }
  }

 private:
  void build_edge_table() {
    // The edge table: edges bucketed by their first scanline (a counting sort).
    const int rows = y_end_ - y_begin_;
    std::vector<std::uint32_t> start(std::size_t(rows) + 1, 0);
    for (const Edge& e : edges_)
      ++start[std::size_t(e.j_first - y_begin_) + 1];
    for (int r = 0; r < rows; ++r)
      start[r + 1] += start[r];
    order_.resize(edges_.size());
    for (std::uint32_t k = 0; k < edges_.size(); ++k) {
      order_[start[std::size_t(edges_[k].j_first - y_begin_)]++] = k;
    }
  }

  std::uint32_t activate(std::uint32_t edge_index, int j) {
    const Edge& e = edges_[edge_index];
    ActiveEdge a{};
    a.j_last = e.j_last;
    a.edge = int(edge_index);
    a.dir = std::int8_t(e.dir);
    const double inc = (e.xh - e.xl) / (e.yh - e.yl);
    const double s = double(j) - e.yl;
    const double x = e.xl + s * inc;
    const double steps = double(e.j_last - e.j_first);
    const double x_bound = std::max(std::fabs(e.xl), std::fabs(e.xh));
    const double err =
        4 * kUnitRoundoff * ((steps + 2) * (x_bound + std::fabs(inc)) + 2 * std::fabs(s * inc));
    a.exact_only =
        options_.exact_only || !std::isfinite(inc) || !std::isfinite(x) || !std::isfinite(err);
    a.x = a.exact_only ? 0 : x;
    a.inc = a.exact_only ? 0 : inc;
    a.err = a.exact_only ? 0 : err;
    std::uint32_t slot;
    if (!free_slots_.empty()) {
      slot = free_slots_.back();
      free_slots_.pop_back();
      pool_[slot] = a;
    } else {
      slot = std::uint32_t(pool_.size());
      pool_.push_back(a);
    }
    return slot;
  }

  // After stepping, edges that cross each other (self-intersections) swap places: an
  // insertion sort restores the order by x, in linear time when nothing moved.
  void restore_order() {
    for (std::size_t k = 1; k < active_.size(); ++k) {
      std::uint32_t id = active_[k];
      double x = pool_[id].x;
      std::size_t m = k;
      while (m > 0 && pool_[active_[m - 1]].x > x) {
        active_[m] = active_[m - 1];
        --m;
      }
      active_[m] = id;
    }
  }

  void merge_incoming(std::vector<std::uint32_t>& incoming) {
    auto by_x = [this](std::uint32_t a, std::uint32_t b) { return pool_[a].x < pool_[b].x; };
    std::sort(incoming.begin(), incoming.end(), by_x);
    std::size_t old_size = active_.size();
    active_.resize(old_size + incoming.size());
    // Merge from the back so that only the tail after the first insertion moves.
    std::size_t a = old_size, b = incoming.size(), out = active_.size();
    while (b > 0) {
      if (a > 0 && by_x(incoming[b - 1], active_[a - 1])) {
        active_[--out] = active_[--a];
      } else {
        active_[--out] = incoming[--b];
      }
    }
  }

  // One pass over the active edge list: each edge's crossing c (clamped to the clip
  // columns), then the step to the next scanline or the edge's removal.
  void compute_crossings(int j) {
    crossings_.resize(active_.size());
    const double xb = double(x_begin_), xe = double(x_end_);
    bool sorted = true;
    int previous = std::numeric_limits<int>::min();
    std::size_t kept = 0;
    for (std::size_t k = 0; k < active_.size(); ++k) {
      const std::uint32_t id = active_[k];
      ActiveEdge& a = pool_[id];
      int c;
      if (a.exact_only) {
        c = exact_ceiling(edges_[std::size_t(a.edge)], j, x_begin_, x_end_, stats_);
      } else {
        const double lo = a.x - a.err, hi = a.x + a.err;
        if (hi <= xb) {
          c = x_begin_;
        } else if (lo > xe - 1) {
          c = x_end_;
        } else {
          const int cl = ceil_small(std::max(lo, xb - 1));
          const int ch = ceil_small(std::min(hi, xe));
          if (cl == ch) {
            c = cl;
          } else {
            c = exact_ceiling(edges_[std::size_t(a.edge)], j, std::max(cl, x_begin_),
                              std::min(ch, x_end_), stats_);
          }
          c = std::clamp(c, x_begin_, x_end_);
        }
      }
      sorted &= c >= previous;
      previous = c;
      crossings_[k] = {c, a.dir};
      if (a.j_last == j) {
        free_slots_.push_back(id);
      } else {
        a.x += a.inc;
        active_[kept++] = id;
      }
    }
    if (stats_) stats_->crossings += crossings_.size();
    active_.resize(kept);
    if (!sorted) {
      // Float order and exact order disagree only for crossings within err of each other.
      std::sort(crossings_.begin(), crossings_.end(),
                [](Crossing a, Crossing b) { return a.c < b.c; });
    }
  }

  template <class Sink>
  void emit_spans(int j, Sink& sink) {
    const std::size_t n = crossings_.size();
    if (options_.rule == FillRule::even_odd) {
      for (std::size_t k = 0; k + 1 < n; k += 2) {
        if (crossings_[k].c < crossings_[k + 1].c) sink(j, crossings_[k].c, crossings_[k + 1].c);
      }
      return;
    }
    int winding = 0;
    int start = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const int before = winding;
      winding += crossings_[k].dir;
      if (before == 0 && winding != 0) {
        start = crossings_[k].c;
      } else if (before != 0 && winding == 0 && start < crossings_[k].c) {
        sink(j, start, crossings_[k].c);
      }
    }
  }

  int x_begin_, x_end_, y_begin_, y_end_;
  PolygonOptions options_;
  ScanStats* stats_;
  std::vector<Edge> edges_;
  std::vector<std::uint32_t> order_;  // edge indices sorted by first scanline
  std::size_t next_edge_ = 0;
  std::vector<ActiveEdge> pool_;
  std::vector<std::uint32_t> free_slots_;
  std::vector<std::uint32_t> active_;  // the active edge list: pool slots sorted by x
  std::vector<Crossing> crossings_;
};

Status check_clip(PixelRect clip) {
  if (clip.xmin < -kMaxClipCoordinate || clip.ymin < -kMaxClipCoordinate ||
      clip.xmax >= kMaxClipCoordinate || clip.ymax >= kMaxClipCoordinate) {
    return make_error("clip rectangle exceeds +-2^30");
  }
  return {};
}

template <class Sink>
Status scan(std::span<const Contour> contours, PixelRect clip, const PolygonOptions& options,
            Sink&& sink, ScanStats* stats) {
  if (Status s = check_polygon(contours); !s) return s;
  if (Status s = check_clip(clip); !s) return s;
  if (clip.empty()) return {};
  Scanner scanner(clip, options, stats);
  for (Contour c : contours)
    scanner.add_contour(c);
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

Status scan_polygon(std::span<const Contour> contours, PixelRect clip,
                    const PolygonOptions& options, const std::function<void(Span)>& emit,
                    ScanStats* stats) {
  return scan(
      contours, clip, options,
      [&](int j, int x0, int x1) {
        emit(Span{j, x0, x1});
      },
      stats);
}

Status fill_polygon(Image& image, std::span<const Contour> contours, Rgba8 color,
                    const PolygonOptions& options, ScanStats* stats) {
  if (color.opaque()) {
    return scan(
        contours, image.bounds(), options,
        [&](int j, int x0, int x1) {
          std::fill(image.row(j).begin() + x0, image.row(j).begin() + x1, color);
        },
        stats);
  }
  return scan(
      contours, image.bounds(), options,
      [&](int j, int x0, int x1) {
        for (Rgba8& p : image.row(j).subspan(std::size_t(x0), std::size_t(x1 - x0)))
          put_pixel(p, color);
      },
      stats);
}

}  // namespace rastrum::raster
