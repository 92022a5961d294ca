#include "rastrum/fractal/ifs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rastrum::fractal {
namespace {

std::string number_text(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

Ifs maps_of(std::initializer_list<Mat3> transforms) {
  Ifs ifs;
  for (const Mat3& t : transforms)
    ifs.maps.push_back({t, std::nullopt});
  return ifs;
}

// Rotation by `degrees` and uniform scaling by `scale`, then a translation.
Mat3 similarity(double scale, double degrees, double tx, double ty) {
  const double r = degrees * (std::acos(-1.0) / 180.0);
  const double c = scale * std::cos(r), s = scale * std::sin(r);
  return Mat3::affine(c, -s, tx, s, c, ty);
}

// Andrew's monotone chain; collinear points are dropped. Sorting makes it iterative and
// O(n log n).
std::vector<Point2d> convex_hull(std::vector<Point2d> points) {
  std::sort(points.begin(), points.end(),
            [](Point2d a, Point2d b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Point2d> hull(2 * points.size());
  std::size_t k = 0;
  auto turn = [](Point2d o, Point2d a, Point2d b) { return cross(a - o, b - o); };
  for (std::size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && turn(hull[k - 2], hull[k - 1], points[i]) <= 0)
      --k;
    hull[k++] = points[i];
  }
  for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && turn(hull[k - 2], hull[k - 1], points[i]) <= 0)
      --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

}  // namespace

std::vector<std::string> ifs_preset_names() {
  return {"sierpinski", "fern", "koch", "dragon", "levy", "tree"};
}

Result<Ifs> ifs_preset(std::string_view name) {
  const double h = std::sqrt(3.0) / 2.0;
  if (name == "sierpinski")
    return maps_of({Mat3::affine(0.5, 0, 0, 0, 0.5, 0), Mat3::affine(0.5, 0, 0.5, 0, 0.5, 0),
                    Mat3::affine(0.5, 0, 0.25, 0, 0.5, h / 2)});
  if (name == "fern") {
    // Barnsley's coefficients: stem, successively smaller leaflets, left and right leaflet.
    Ifs ifs =
        maps_of({Mat3::affine(0, 0, 0, 0, 0.16, 0), Mat3::affine(0.85, 0.04, 0, -0.04, 0.85, 1.6),
                 Mat3::affine(0.2, -0.26, 0, 0.23, 0.22, 1.6),
                 Mat3::affine(-0.15, 0.28, 0, 0.26, 0.24, 0.44)});
    const double p[] = {0.01, 0.85, 0.07, 0.07};
    for (std::size_t k = 0; k < 4; ++k)
      ifs.maps[k].probability = p[k];
    return ifs;
  }
  if (name == "koch")
    // The unit segment replaced by four thirds, the middle two raised into a tent.
    return maps_of({similarity(1.0 / 3, 0, 0, 0), similarity(1.0 / 3, 60, 1.0 / 3, 0),
                    similarity(1.0 / 3, -60, 0.5, h / 3), similarity(1.0 / 3, 0, 2.0 / 3, 0)});
  if (name == "dragon")
    // Heighway: z -> (1 + i) z / 2 and z -> 1 - (1 - i) z / 2.
    return maps_of({similarity(std::sqrt(0.5), 45, 0, 0), similarity(std::sqrt(0.5), 135, 1, 0)});
  if (name == "levy")
    // Levy C curve: z -> (1 + i) z / 2 and z -> (1 + i) / 2 + (1 - i) z / 2.
    return maps_of(
        {similarity(std::sqrt(0.5), 45, 0, 0), similarity(std::sqrt(0.5), -45, 0.5, 0.5)});
  if (name == "tree")
    // A trunk, two branches turned 45 degrees either way, and a small crown in the middle.
    return maps_of({Mat3::affine(0, 0, 0, 0, 0.5, 0), Mat3::affine(0.42, -0.42, 0, 0.42, 0.42, 0.2),
                    Mat3::affine(0.42, 0.42, 0, -0.42, 0.42, 0.2),
                    Mat3::affine(0.1, 0, 0, 0, 0.1, 0.2)});
  std::string known;
  for (const std::string& n : ifs_preset_names())
    known += (known.empty() ? "" : ", ") + n;
  return make_error("unknown preset '" + std::string(name) + "' (known: " + known + ")");
}

double contraction_factor(const Mat3& t) {
  // A = [[a, b], [c, d]] = rotation-scaling part + reflection-scaling part; the singular
  // values are (|p| + |q|) / 2 and ||p| - |q|| / 2 with p = (a + d, c - b), q = (a - d, b + c).
  const double a = t(0, 0), b = t(0, 1), c = t(1, 0), d = t(1, 1);
  return 0.5 * (std::hypot(a + d, c - b) + std::hypot(a - d, b + c));
}

Status check_contractive(const Ifs& ifs) {
  if (ifs.maps.empty()) return make_error("the system has no maps");
  if (ifs.maps.size() > kMaxMaps)
    return make_error("the system has " + std::to_string(ifs.maps.size()) +
                      " maps, more than the " + std::to_string(kMaxMaps) + " allowed");
  bool any_positive = false, all_given = true;
  for (std::size_t k = 0; k < ifs.maps.size(); ++k) {
    const Mat3& t = ifs.maps[k].transform;
    const std::string name = "map " + std::to_string(k);
    for (int r = 0; r < 2; ++r)
      for (int c = 0; c < 3; ++c)
        if (!std::isfinite(t(r, c))) return make_error(name + " has a non-finite entry");
    if (t(2, 0) != 0 || t(2, 1) != 0 || t(2, 2) != 1)
      return make_error(name + " is not affine (its bottom row is not 0 0 1)");
    const double factor = contraction_factor(t);
    if (!(factor < 1))
      return make_error(name + " is not contractive: it stretches distances by up to " +
                        number_text(factor));
    if (const auto& p = ifs.maps[k].probability) {
      if (!std::isfinite(*p) || *p < 0)
        return make_error(name + " has probability " + number_text(*p) +
                          ", expected a finite number >= 0");
      any_positive = any_positive || *p > 0;
    } else {
      all_given = false;
    }
  }
  if (all_given && !any_positive) return make_error("the probabilities sum to 0");
  for (std::size_t k = 0; k < ifs.condensation.size(); ++k) {
    const auto& polygon = ifs.condensation[k];
    const std::string name = "condensation polygon " + std::to_string(k);
    if (polygon.size() < 3) return make_error(name + " has fewer than 3 points");
    for (Point2d p : polygon)
      if (!std::isfinite(p.x) || !std::isfinite(p.y))
        return make_error(name + " has a non-finite coordinate");
  }
  return {};
}

Result<std::vector<double>> map_probabilities(const Ifs& ifs, MapWeights weights) {
  if (Status s = check_contractive(ifs); !s) return s.error();
  const std::size_t n = ifs.maps.size();
  std::vector<double> base(n, 1.0);
  if (weights == MapWeights::area) {
    double mean = 0;
    for (const IfsMap& m : ifs.maps)
      mean +=
          std::fabs(m.transform(0, 0) * m.transform(1, 1) - m.transform(0, 1) * m.transform(1, 0));
    mean /= double(n);
    if (mean > 0)
      for (std::size_t k = 0; k < n; ++k) {
        const Mat3& t = ifs.maps[k].transform;
        base[k] =
            std::max(std::fabs(t(0, 0) * t(1, 1) - t(0, 1) * t(1, 0)), kAreaWeightFloor * mean);
      }
  }
  // Maps with explicit probabilities keep them (as a share of the total); the others share
  // what is left, or, when the given ones already sum to 1 or more, the same mean weight.
  double given = 0, free_base = 0;
  std::size_t free_count = 0;
  for (std::size_t k = 0; k < n; ++k) {
    if (ifs.maps[k].probability) {
      given += *ifs.maps[k].probability;
    } else {
      free_base += base[k];
      ++free_count;
    }
  }
  std::vector<double> p(n);
  const double free_share =
      free_count == 0 ? 0 : (given < 1 ? 1 - given : given * double(free_count) / double(n));
  for (std::size_t k = 0; k < n; ++k)
    p[k] = ifs.maps[k].probability ? *ifs.maps[k].probability : free_share * base[k] / free_base;
  double total = 0;
  for (double v : p)
    total += v;
  if (!(total > 0)) return make_error("the probabilities sum to 0");
  for (double& v : p)
    v /= total;
  return p;
}

Result<MapSelector> make_selector(std::span<const double> probabilities) {
  if (probabilities.empty() || probabilities.size() > kMaxMaps)
    return make_error("expected 1 to " + std::to_string(kMaxMaps) + " probabilities");
  double total = 0;
  for (double p : probabilities) {
    if (!std::isfinite(p) || p < 0) return make_error("a probability is negative or not finite");
    total += p;
  }
  if (!(total > 0)) return make_error("the probabilities sum to 0");
  MapSelector s;
  constexpr double kScale = 4294967296.0;  // 2^32
  double cumulative = 0;
  for (std::size_t k = 0; k < probabilities.size(); ++k) {
    cumulative += probabilities[k];
    const double scaled = std::nearbyint(kScale * std::min(1.0, cumulative / total));
    std::uint64_t t = std::uint64_t(scaled);
    if (!s.thresholds.empty()) t = std::max(t, s.thresholds.back());
    s.thresholds.push_back(t);
  }
  s.thresholds.back() = std::uint64_t(1) << 32;
  return s;
}

Point2d fixed_point(const Mat3& t) {
  // Solve (I - A) x = t by Cramer's rule; I - A is invertible because |A| < 1.
  const double a = 1 - t(0, 0), b = -t(0, 1), c = -t(1, 0), d = 1 - t(1, 1);
  const double det = a * d - b * c;
  return {(t(0, 2) * d - b * t(1, 2)) / det, (a * t(1, 2) - c * t(0, 2)) / det};
}

Result<Box> attractor_bounds(const Ifs& ifs) {
  if (Status s = check_contractive(ifs); !s) return s.error();
  // A disc around the mean fixed point that every map takes into itself, and that holds
  // the condensation set, holds the attractor: |W(z) - z| + c R <= R.
  Point2d centre{0, 0};
  for (const IfsMap& m : ifs.maps) {
    const Point2d f = fixed_point(m.transform);
    centre.x += f.x / double(ifs.maps.size());
    centre.y += f.y / double(ifs.maps.size());
  }
  double radius = 0;
  for (const IfsMap& m : ifs.maps)
    radius = std::max(
        radius, length(m.transform.apply(centre) - centre) / (1 - contraction_factor(m.transform)));
  for (const auto& polygon : ifs.condensation)
    for (Point2d p : polygon)
      radius = std::max(radius, length(p - centre));
  radius = radius * (1 + 1e-9) + 1e-300;
  if (!std::isfinite(radius)) return make_error("the attractor's bounds are not finite");
  // Start from a 16-gon around the disc; H <- hull(C u W1(H) u ... u Wn(H)) keeps holding
  // the attractor (affine maps take hulls to hulls) and shrinks towards its hull.
  constexpr int kSides = 16;
  const double pi = std::acos(-1.0);
  std::vector<Point2d> hull;
  for (int k = 0; k < kSides; ++k) {
    const double a = 2 * pi * k / kSides;
    const double r = radius / std::cos(pi / kSides);
    hull.push_back({centre.x + r * std::cos(a), centre.y + r * std::sin(a)});
  }
  auto box_of = [](const std::vector<Point2d>& points) {
    Box b{points[0].x, points[0].y, points[0].x, points[0].y};
    for (Point2d p : points) {
      b.xmin = std::min(b.xmin, p.x);
      b.ymin = std::min(b.ymin, p.y);
      b.xmax = std::max(b.xmax, p.x);
      b.ymax = std::max(b.ymax, p.y);
    }
    return b;
  };
  Box box = box_of(hull);
  constexpr int kMaxRounds = 400;
  constexpr std::size_t kMaxHullPoints = 4096;
  std::vector<Point2d> images;
  for (int round = 0; round < kMaxRounds && hull.size() <= kMaxHullPoints; ++round) {
    images.clear();
    for (const IfsMap& m : ifs.maps)
      for (Point2d p : hull)
        images.push_back(m.transform.apply(p));
    for (const auto& polygon : ifs.condensation)
      images.insert(images.end(), polygon.begin(), polygon.end());
    hull = convex_hull(images);
    const Box next = box_of(hull);
    const double change =
        std::max({std::fabs(next.xmin - box.xmin), std::fabs(next.ymin - box.ymin),
                  std::fabs(next.xmax - box.xmax), std::fabs(next.ymax - box.ymax)});
    box = next;
    if (change <= 1e-13 * std::max({box.width(), box.height(), 1e-300})) break;
  }
  return box;
}

Box sample_bounds(std::span<const Point2d> points, double margin) {
  if (points.empty()) return {};
  Box box{points[0].x, points[0].y, points[0].x, points[0].y};
  for (Point2d p : points) {
    box.xmin = std::min(box.xmin, p.x);
    box.ymin = std::min(box.ymin, p.y);
    box.xmax = std::max(box.xmax, p.x);
    box.ymax = std::max(box.ymax, p.y);
  }
  const double dx = margin * box.width(), dy = margin * box.height();
  return {box.xmin - dx, box.ymin - dy, box.xmax + dx, box.ymax + dy};
}

std::array<double, 4> default_region(int width, int height) {
  const double margin = 2 + 0.03 * std::min(width, height);
  return {margin, margin, width - 1 - margin, height - 1 - margin};
}

Result<RenderRegion> fit(const Box& bounds, int width, int height,
                         const std::array<double, 4>& region) {
  constexpr int kMaxSide = 16384;
  if (width < 1 || height < 1 || width > kMaxSide || height > kMaxSide)
    return make_error("size " + std::to_string(width) + "x" + std::to_string(height) +
                      " is out of range (1 to 16384 a side)");
  for (double v : region)
    if (!std::isfinite(v)) return make_error("the region has a non-finite coordinate");
  if (!(region[2] > region[0]) || !(region[3] > region[1]))
    return make_error("the region [xmin, ymin, xmax, ymax] is empty");
  if (!std::isfinite(bounds.width()) || !std::isfinite(bounds.height()) || bounds.width() < 0 ||
      bounds.height() < 0)
    return make_error("the attractor's bounds are not finite");
  const double rw = region[2] - region[0], rh = region[3] - region[1];
  // A box of zero width or height (a segment or a point) is scaled by its other side.
  double scale = std::numeric_limits<double>::infinity();
  if (bounds.width() > 0) scale = std::min(scale, rw / bounds.width());
  if (bounds.height() > 0) scale = std::min(scale, rh / bounds.height());
  if (!std::isfinite(scale)) scale = 1;
  const double cx = 0.5 * (region[0] + region[2]), cy = 0.5 * (region[1] + region[3]);
  const double bx = 0.5 * (bounds.xmin + bounds.xmax), by = 0.5 * (bounds.ymin + bounds.ymax);
  RenderRegion r;
  r.width = width;
  r.height = height;
  r.to_pixel = Mat3::affine(scale, 0, cx - scale * bx, 0, scale, cy - scale * by);
  return r;
}

}  // namespace rastrum::fractal
