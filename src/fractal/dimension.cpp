#include "rastrum/fractal/dimension.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

namespace rastrum::fractal {
namespace {

std::string number(double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

// sum_i r_i^D - 1 and its derivative in D.
struct MoranValue {
  double f, df;
};
MoranValue moran(std::span<const double> ratios, double d) {
  double f = -1, df = 0;
  for (double r : ratios) {
    const double p = std::pow(r, d);
    f += p;
    df += p * std::log(r);
  }
  return {f, df};
}

struct LineFit {
  double slope = 0, intercept = 0, r_squared = 0;
};

// Least squares y = slope x + intercept over points [first, last).
LineFit fit_line(const std::vector<std::pair<double, double>>& points, std::size_t first,
                 std::size_t last) {
  const double n = double(last - first);
  double mx = 0, my = 0;
  for (std::size_t k = first; k < last; ++k) {
    mx += points[k].first;
    my += points[k].second;
  }
  mx /= n;
  my /= n;
  double sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = first; k < last; ++k) {
    const double dx = points[k].first - mx, dy = points[k].second - my;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  LineFit fit;
  fit.slope = sxx > 0 ? sxy / sxx : 0;
  fit.intercept = my - fit.slope * mx;
  // A perfectly flat run (syy == 0) is fitted exactly.
  fit.r_squared = syy > 0 ? (sxy * sxy) / (sxx * syy) : 1;
  return fit;
}

// Box sizes 1 and round(sqrt(2)^k), distinct, up to `limit`.
std::vector<int> box_sizes(int limit) {
  std::vector<int> sizes;
  for (int k = 0;; ++k) {
    const int s = int(std::lround(std::pow(2.0, 0.5 * k)));
    if (s > limit) break;
    if (sizes.empty() || sizes.back() != s) sizes.push_back(s);
  }
  return sizes;
}

}  // namespace

bool is_similarity(const Mat3& map, double tol) {
  if (map(2, 0) != 0 || map(2, 1) != 0 || map(2, 2) != 1) return false;
  const double a = map(0, 0), b = map(0, 1), d = map(1, 0), e = map(1, 1);
  for (double v : {a, b, d, e, map(0, 2), map(1, 2)})
    if (!std::isfinite(v)) return false;
  // Columns (a, d) and (b, e): equal squared lengths and a zero dot product.
  const double first = a * a + d * d, second = b * b + e * e;
  const double scale = first + second;
  return std::abs(first - second) <= tol * scale && std::abs(a * b + d * e) <= tol * scale;
}

Result<double> similarity_ratio(const Mat3& map, double tol) {
  if (!is_similarity(map, tol))
    return make_error(
        "map is not a similarity (its linear part is not r times a rotation or "
        "reflection)");
  const double a = map(0, 0), b = map(0, 1), d = map(1, 0), e = map(1, 1);
  return std::sqrt(std::abs(a * e - b * d));
}

Result<double> similarity_dimension(std::span<const double> ratios) {
  if (ratios.empty()) return make_error("similarity dimension needs at least one ratio");
  double r_min = 1, r_max = 0;
  for (std::size_t k = 0; k < ratios.size(); ++k) {
    const double r = ratios[k];
    if (!(r > 0 && r < 1))
      return make_error("ratio " + std::to_string(k) + " is " + number(r) +
                        ", not in (0, 1): the map does not contract");
    r_min = std::min(r_min, r);
    r_max = std::max(r_max, r);
  }
  const double n = double(ratios.size());
  if (r_min == r_max) return std::log(n) / std::log(1 / r_min);
  // Every r_i^D lies between r_min^D and r_max^D, so the root lies between the closed forms
  // for N maps of ratio r_min and of ratio r_max.
  double lo = std::log(n) / std::log(1 / r_min), hi = std::log(n) / std::log(1 / r_max);
  double d = 0.5 * (lo + hi), best_d = d, best_f = HUGE_VAL;
  // Newton's step where it stays inside the bracket, else bisection; it stops at a fixed
  // point, where f is rounding noise (a few ulps of 1), so sum r_i^D = 1 to about 1e-15.
  for (int iteration = 0; iteration < 200; ++iteration) {
    const MoranValue v = moran(ratios, d);
    if (std::abs(v.f) < best_f) {
      best_f = std::abs(v.f);
      best_d = d;
    }
    if (v.f == 0) break;
    // f falls with D: a positive value means the root is above d.
    if (v.f > 0)
      lo = d;
    else
      hi = d;
    const double newton = d - v.f / v.df;
    const double next = (newton > lo && newton < hi) ? newton : 0.5 * (lo + hi);
    if (next == d) break;
    d = next;
  }
  return best_d;
}

Result<double> similarity_dimension(std::span<const Mat3> maps, double tol) {
  if (maps.empty()) return make_error("similarity dimension needs at least one map");
  std::vector<double> ratios;
  ratios.reserve(maps.size());
  for (std::size_t k = 0; k < maps.size(); ++k) {
    auto r = similarity_ratio(maps[k], tol);
    if (!r)
      return make_error("map " + std::to_string(k) + " is not a similarity: " +
                        "the similarity dimension is defined only for maps r times a rotation "
                        "or reflection plus a translation");
    ratios.push_back(*r);
  }
  auto d = similarity_dimension(ratios);
  if (!d) return make_error("maps: " + d.error().message);
  return d;
}

Result<BoxCountResult> box_count(const GrayImage& set, const BoxCountOptions& options) {
  if (options.offsets_per_axis < 1 || options.offsets_per_axis > 16)
    return make_error("offsets_per_axis must be in [1, 16]");
  if (options.min_box_floor < 1 || options.max_box_divisor < 1 || options.min_fit_sizes < 2)
    return make_error("min_box_floor and max_box_divisor must be >= 1, min_fit_sizes >= 2");
  const int w = set.width(), h = set.height();
  if (w < 1 || h < 1) return make_error("box counting needs a non-empty image");
  // Summed-area table of occupancy, (w + 1) x (h + 1): any box's count in four reads, so a
  // size costs its number of boxes, not the number of pixels.
  const std::size_t stride = std::size_t(w) + 1;
  std::vector<std::uint32_t> sums(stride * (std::size_t(h) + 1), 0);
  int xmin = w, xmax = -1, ymin = h, ymax = -1;
  for (int j = 0; j < h; ++j) {
    std::uint32_t row_sum = 0;
    const auto row = set.row(j);
    for (int i = 0; i < w; ++i) {
      if (row[std::size_t(i)] != 0) {
        ++row_sum;
        xmin = std::min(xmin, i);
        xmax = std::max(xmax, i);
        ymin = std::min(ymin, j);
        ymax = std::max(ymax, j);
      }
      sums[(std::size_t(j) + 1) * stride + std::size_t(i) + 1] =
          sums[std::size_t(j) * stride + std::size_t(i) + 1] + row_sum;
    }
  }
  if (xmax < 0) return make_error("box counting needs a set with at least one pixel");
  auto occupied = [&](int x0, int y0, int x1, int y1) {  // half-open, clamped to the image
    x0 = std::max(x0, 0);
    y0 = std::max(y0, 0);
    x1 = std::min(x1, w);
    y1 = std::min(y1, h);
    if (x0 >= x1 || y0 >= y1) return false;
    const auto at = [&](int i, int j) { return sums[std::size_t(j) * stride + std::size_t(i)]; };
    return at(x1, y1) - at(x0, y1) - at(x1, y0) + at(x0, y0) != 0;
  };

  const int extent = std::max(xmax - xmin, ymax - ymin) + 1;
  BoxCountResult result;
  for (int s : box_sizes(std::max(w, h))) {
    std::int64_t best = -1;
    const int offsets = s == 1 ? 1 : std::min(options.offsets_per_axis, s);
    for (int ty = 0; ty < offsets; ++ty) {
      for (int tx = 0; tx < offsets; ++tx) {
        // The grid's lines sit at xmin - ox + k s, so the set starts inside the first box.
        const int ox = tx * s / offsets, oy = ty * s / offsets;
        std::int64_t count = 0;
        for (int y0 = ymin - oy; y0 <= ymax; y0 += s)
          for (int x0 = xmin - ox; x0 <= xmax; x0 += s)
            count += occupied(x0, y0, x0 + s, y0 + s) ? 1 : 0;
        if (best < 0 || count < best) best = count;
      }
    }
    result.sizes.push_back(s);
    result.points.emplace_back(std::log(1.0 / s), std::log(double(best)));
  }

  // Candidate sizes: not near the pixel scale, not near the whole set.
  std::size_t first = result.sizes.size(), last = 0;
  for (std::size_t k = 0; k < result.sizes.size(); ++k) {
    const int s = result.sizes[k];
    if (s >= options.min_box_floor && std::int64_t(s) * options.max_box_divisor <= extent) {
      first = std::min(first, k);
      last = k + 1;
    }
  }
  const std::size_t window_min = std::size_t(options.min_fit_sizes);
  if (first >= last || last - first < window_min)
    return make_error("box counting: the set spans " + std::to_string(extent) +
                      " pixels, too few box sizes between " +
                      std::to_string(options.min_box_floor) + " and extent / " +
                      std::to_string(options.max_box_divisor) + " for a fit over " +
                      std::to_string(options.min_fit_sizes) + " sizes");
  // The largest R^2 of any window, then the longest window within r_squared_tie of it
  // (the higher R^2 between windows of one length).
  double top_r_squared = -1;
  for (std::size_t a = first; a < last; ++a)
    for (std::size_t b = a + window_min; b <= last; ++b)
      top_r_squared = std::max(top_r_squared, fit_line(result.points, a, b).r_squared);
  LineFit best_fit;
  std::size_t best_first = 0, best_last = 0;
  for (std::size_t a = first; a < last; ++a) {
    for (std::size_t b = a + window_min; b <= last; ++b) {
      const LineFit fit = fit_line(result.points, a, b);
      if (fit.r_squared < top_r_squared - options.r_squared_tie) continue;
      const bool better = best_last == 0 || b - a > best_last - best_first ||
                          (b - a == best_last - best_first && fit.r_squared > best_fit.r_squared);
      if (better) {
        best_fit = fit;
        best_first = a;
        best_last = b;
      }
    }
  }
  // The x axis is log(1/s): the slope is the dimension.
  result.dimension = best_fit.slope;
  result.intercept = best_fit.intercept;
  result.r_squared = best_fit.r_squared;
  result.min_box = result.sizes[best_first];
  result.max_box = result.sizes[best_last - 1];
  return result;
}

Result<BoxCountResult> box_count(std::span<const Point2d> points, int resolution,
                                 const BoxCountOptions& options) {
  if (points.empty()) return make_error("box counting needs at least one point");
  if (resolution < 16 || resolution > kMaxImageSide)
    return make_error("box counting resolution " + std::to_string(resolution) +
                      " is outside [16, " + std::to_string(kMaxImageSide) + "]");
  double x0 = points[0].x, y0 = points[0].y, x1 = x0, y1 = y0;
  for (std::size_t k = 0; k < points.size(); ++k) {
    const Point2d p = points[k];
    if (!std::isfinite(p.x) || !std::isfinite(p.y))
      return make_error("point " + std::to_string(k) + " has a non-finite coordinate");
    x0 = std::min(x0, p.x);
    x1 = std::max(x1, p.x);
    y0 = std::min(y0, p.y);
    y1 = std::max(y1, p.y);
  }
  const double side = std::max(x1 - x0, y1 - y0);
  if (!std::isfinite(side)) return make_error("box counting: the points span more than a double");
  auto grid = GrayImage::create(resolution, resolution);
  if (!grid) return grid.error();
  const double scale = side > 0 ? resolution / side : 0;
  for (const Point2d p : points) {
    const int i = std::min(resolution - 1, int((p.x - x0) * scale));
    const int j = std::min(resolution - 1, int((p.y - y0) * scale));
    grid->at(i, j) = 1;
  }
  return box_count(*grid, options);
}

}  // namespace rastrum::fractal
