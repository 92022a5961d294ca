#include "rastrum/fractal/hausdorff.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

namespace rastrum::fractal {
namespace {

using i64 = std::int64_t;
using i32 = std::int32_t;
// Squared distances are below 2 * 16384^2 = 2^29, so 32 bits hold them (half the memory
// traffic of 64); arithmetic on them is in 64 bits.
constexpr i32 kFar = std::numeric_limits<i32>::max();

i64 floor_div(i64 n, i64 d) {  // d > 0
  const i64 q = n / d;
  return (n % d != 0 && n < 0) ? q - 1 : q;
}
i64 ceil_div(i64 n, i64 d) {
  return -floor_div(-n, d);
}

// The lower envelope of the parabolas (x - q)^2 + f[q] over the q with f[q] finite, sampled
// at the integers 0..n-1 into `out`. A parabola further right is at least as low from the
// ceiling of the two parabolas' crossing on, so with integer crossings each site keeps
// the integers where it is lowest, exactly. Scratch arrays are the caller's.
void lower_envelope(std::span<const i32> f, std::span<i32> out, std::vector<i64>& sites,
                    std::vector<i64>& starts) {
  const i64 n = i64(f.size());
  sites.clear();
  starts.clear();
  for (i64 q = 0; q < n; ++q) {
    const i64 fq = f[std::size_t(q)];
    if (fq == kFar) continue;
    // q is at least as low as site v from ceil(numerator / (2 (q - v))) on; v keeps no
    // integer of its own when that is at or before v's start s, i.e. when
    // numerator <= s * 2 (q - v) (one multiplication; the division only for the site kept).
    i64 numerator = 0, denominator = 1;
    while (!sites.empty()) {
      const i64 v = sites.back();
      numerator = (fq + q * q) - (i64(f[std::size_t(v)]) + v * v);
      denominator = 2 * (q - v);
      if (numerator > starts.back() * denominator) break;
      sites.pop_back();
      starts.pop_back();
    }
    starts.push_back(sites.empty() ? 0 : std::max<i64>(0, ceil_div(numerator, denominator)));
    sites.push_back(q);
  }
  std::size_t k = 0;
  for (i64 x = 0; x < n; ++x) {
    if (sites.empty()) {
      out[std::size_t(x)] = kFar;
      continue;
    }
    while (k + 1 < sites.size() && starts[k + 1] <= x)
      ++k;
    const i64 dx = x - sites[k];
    out[std::size_t(x)] = i32(dx * dx + f[std::size_t(sites[k])]);
  }
}

bool any_pixel(const GrayImage& image) {
  for (std::uint8_t v : image.pixels())
    if (v != 0) return true;
  return false;
}

// Squared distance as both point-set methods compute it.
double squared(Point2d a, Point2d b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

Status check_points(std::span<const Point2d> points, const char* name) {
  if (points.empty())
    return make_error(std::string("Hausdorff distance: set ") + name +
                      " is empty (the distance is defined for non-empty sets)");
  for (std::size_t k = 0; k < points.size(); ++k)
    if (!std::isfinite(points[k].x) || !std::isfinite(points[k].y))
      return make_error(std::string("Hausdorff distance: point ") + std::to_string(k) + " of set " +
                        name + " has a non-finite coordinate");
  return {};
}

double directed_brute_force(std::span<const Point2d> from, std::span<const Point2d> to) {
  double worst = 0;
  for (const Point2d a : from) {
    double nearest = std::numeric_limits<double>::infinity();
    for (const Point2d b : to)
      nearest = std::min(nearest, squared(a, b));
    worst = std::max(worst, nearest);
  }
  return worst;
}

// Points bucketed into a uniform grid of cells of side `cell`, about one point per cell.
class PointGrid {
 public:
  // False when the set's extent does not fit the arithmetic (the caller falls back to
  // every pair).
  bool build(std::span<const Point2d> points) {
    double x1 = points[0].x, y1 = points[0].y;
    x0_ = x1;
    y0_ = y1;
    for (const Point2d p : points) {
      x0_ = std::min(x0_, p.x);
      y0_ = std::min(y0_, p.y);
      x1 = std::max(x1, p.x);
      y1 = std::max(y1, p.y);
    }
    const double w = x1 - x0_, h = y1 - y0_;
    if (!std::isfinite(w) || !std::isfinite(h)) return false;
    const double n = double(points.size());
    cell_ = std::max(std::sqrt(w * h / n), std::max(w, h) / n);
    if (!(cell_ > 0) || !std::isfinite(cell_)) {
      cell_ = 1;  // one point repeated: one cell
      nx_ = ny_ = 1;
    } else {
      nx_ = i64(std::min(w / cell_, n)) + 1;
      ny_ = i64(std::min(h / cell_, n)) + 1;
    }
    // Counting sort of the points by cell.
    starts_.assign(std::size_t(nx_ * ny_) + 1, 0);
    for (const Point2d p : points)
      ++starts_[std::size_t(index(p)) + 1];
    for (std::size_t c = 1; c < starts_.size(); ++c)
      starts_[c] += starts_[c - 1];
    sorted_.resize(points.size());
    std::vector<std::size_t> fill(starts_.begin(), starts_.end() - 1);
    for (const Point2d p : points)
      sorted_[fill[std::size_t(index(p))]++] = p;
    return true;
  }

  // The squared distance from q to the nearest point, or any value <= stop_at once one is
  // found that near (the caller only needs to know it is no larger).
  double nearest(Point2d q, double stop_at) const {
    const i64 ci = column(q.x), cj = row(q.y);
    const i64 last_ring = std::max({ci, nx_ - 1 - ci, cj, ny_ - 1 - cj});
    double best = std::numeric_limits<double>::infinity();
    for (i64 r = 0; r <= last_ring; ++r) {
      for (i64 j = std::max<i64>(0, cj - r); j <= std::min(ny_ - 1, cj + r); ++j) {
        const bool edge_row = j == cj - r || j == cj + r;
        const i64 step = edge_row ? 1 : 2 * r;
        for (i64 i = ci - r; i <= ci + r; i += std::max<i64>(step, 1)) {
          if (i < 0 || i >= nx_) continue;
          const std::size_t c = std::size_t(j * nx_ + i);
          for (std::size_t k = starts_[c]; k < starts_[c + 1]; ++k)
            best = std::min(best, squared(q, sorted_[k]));
        }
      }
      if (best <= stop_at) return best;
      // A point in ring r + 1 or beyond is at least r cells away; one cell of slack covers
      // a point put in a neighbouring cell by rounding.
      const double bound = double(r - 1) * cell_;
      if (r >= 1 && best <= bound * bound) return best;
    }
    return best;
  }

 private:
  i64 column(double x) const {
    return i64(std::clamp(std::floor((x - x0_) / cell_), 0.0, double(nx_ - 1)));
  }
  i64 row(double y) const {
    return i64(std::clamp(std::floor((y - y0_) / cell_), 0.0, double(ny_ - 1)));
  }
  i64 index(Point2d p) const { return row(p.y) * nx_ + column(p.x); }

  double x0_ = 0, y0_ = 0, cell_ = 1;
  i64 nx_ = 1, ny_ = 1;
  std::vector<std::size_t> starts_;
  std::vector<Point2d> sorted_;
};

// max over `from` of the squared distance to the nearest point of `to`.
double directed_grid(std::span<const Point2d> from, std::span<const Point2d> to) {
  PointGrid grid;
  if (!grid.build(to)) return directed_brute_force(from, to);
  double worst = 0;
  for (const Point2d a : from)
    worst = std::max(worst, grid.nearest(a, worst));
  return worst;
}

}  // namespace

Result<DistanceField> squared_distance_transform(const GrayImage& features) {
  const int w = features.width(), h = features.height();
  if (w < 1 || h < 1 || !any_pixel(features))
    return make_error("distance transform: the feature image has no nonzero pixel");
  DistanceField field;
  field.width = w;
  field.height = h;
  field.squared.assign(std::size_t(w) * std::size_t(h), kFar);
  // Columns: the features are 0 or infinite, so the envelope along a column is the squared
  // distance to the nearest feature above or below, found by one sweep up and one down
  // over whole rows (memory order). Rows then take the envelope of those parabolas.
  const i32 none = w + h;  // beyond any distance within the image
  std::vector<i32> up(std::size_t(w), none);
  for (int j = 0; j < h; ++j) {
    const auto features_row = features.row(j);
    i32* out = field.squared.data() + std::size_t(j) * std::size_t(w);
    for (std::size_t i = 0; i < std::size_t(w); ++i) {
      up[i] = features_row[i] != 0 ? 0 : std::min<i32>(none, up[i] + 1);
      out[i] = up[i];
    }
  }
  std::vector<i32> down(std::size_t(w), none);
  for (int j = h - 1; j >= 0; --j) {
    const auto features_row = features.row(j);
    i32* out = field.squared.data() + std::size_t(j) * std::size_t(w);
    for (std::size_t i = 0; i < std::size_t(w); ++i) {
      down[i] = features_row[i] != 0 ? 0 : std::min<i32>(none, down[i] + 1);
      const i32 d = std::min(out[i], down[i]);
      out[i] = d == none ? kFar : d * d;
    }
  }
  std::vector<i64> sites, starts;
  std::vector<i32> line(static_cast<std::size_t>(w));
  for (int j = 0; j < h; ++j) {
    const std::span<i32> row(field.squared.data() + std::size_t(j) * std::size_t(w),
                             std::size_t(w));
    std::copy(row.begin(), row.end(), line.begin());
    lower_envelope(line, row, sites, starts);
  }
  return field;
}

Result<std::int64_t> squared_directed_hausdorff(const GrayImage& from, const GrayImage& to) {
  if (from.width() != to.width() || from.height() != to.height())
    return make_error("Hausdorff distance: images of different sizes (" +
                      std::to_string(from.width()) + "x" + std::to_string(from.height()) + " and " +
                      std::to_string(to.width()) + "x" + std::to_string(to.height()) + ")");
  if (!any_pixel(from)) return make_error("Hausdorff distance: the first set is empty");
  auto field = squared_distance_transform(to);
  if (!field) return make_error("Hausdorff distance: the second set is empty");
  i64 worst = 0;
  const auto pixels = from.pixels();
  for (std::size_t k = 0; k < pixels.size(); ++k)
    if (pixels[k] != 0) worst = std::max(worst, i64(field->squared[k]));
  return worst;
}

Result<std::int64_t> squared_hausdorff_distance(const GrayImage& a, const GrayImage& b) {
  auto ab = squared_directed_hausdorff(a, b);
  if (!ab) return ab;
  auto ba = squared_directed_hausdorff(b, a);
  if (!ba) return ba;
  return std::max(*ab, *ba);
}

Result<double> hausdorff_distance(const GrayImage& a, const GrayImage& b) {
  auto d = squared_hausdorff_distance(a, b);
  if (!d) return d.error();
  // Below 2^53, so the integer converts exactly and sqrt rounds correctly.
  return std::sqrt(double(*d));
}

Result<double> hausdorff_distance_brute_force(std::span<const Point2d> a,
                                              std::span<const Point2d> b) {
  if (Status s = check_points(a, "A"); !s) return s.error();
  if (Status s = check_points(b, "B"); !s) return s.error();
  return std::sqrt(std::max(directed_brute_force(a, b), directed_brute_force(b, a)));
}

Result<double> hausdorff_distance_grid(std::span<const Point2d> a, std::span<const Point2d> b) {
  if (Status s = check_points(a, "A"); !s) return s.error();
  if (Status s = check_points(b, "B"); !s) return s.error();
  return std::sqrt(std::max(directed_grid(a, b), directed_grid(b, a)));
}

Result<double> hausdorff_distance(std::span<const Point2d> a, std::span<const Point2d> b) {
  // Every pair is quicker than building grids for small sets.
  constexpr std::size_t kBruteForcePairs = std::size_t(1) << 14;
  if (a.size() * b.size() <= kBruteForcePairs || a.size() < 8 || b.size() < 8)
    return hausdorff_distance_brute_force(a, b);
  return hausdorff_distance_grid(a, b);
}

}  // namespace rastrum::fractal
