#include "rastrum/color/cie.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <string>
#include <utility>

#include "rastrum/core/predicates.hpp"

namespace rastrum::color {

namespace detail {
// Generated at build time from data/cie1931_2deg_1nm.csv (cmake/embed_csv.cmake checks the
// row count against this size).
extern const double kCie1931Cmf[kCmfSamples][3];
}  // namespace detail

namespace {

bool finite(Point2d p) {
  return std::isfinite(p.x) && std::isfinite(p.y);
}
bool finite(const Triple& t) {
  return std::isfinite(t[0]) && std::isfinite(t[1]) && std::isfinite(t[2]);
}

std::string number(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}
std::string point_text(Point2d p) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "(%.9g, %.9g)", p.x, p.y);
  return buffer;
}

double cross(Vec2d a, Vec2d b) {
  return a.x * b.y - a.y * b.x;
}

// Whether p lies on the closed segment a-b (exact).
bool on_segment(Point2d a, Point2d b, Point2d p) {
  return orient2d(a, b, p) == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
         std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y);
}

// Crossing-number test of the closed polygon: points on an edge are inside; otherwise
// each edge with one end above p.y and one at or below counts when it crosses the
// horizontal ray to the right of p, decided by the exact orientation of p.
bool inside_closed_polygon(std::span<const Point2d> v, Point2d p) {
  const std::size_t n = v.size();
  for (std::size_t i = 0; i < n; ++i)
    if (on_segment(v[i], v[(i + 1) % n], p)) return true;
  bool inside = false;
  for (std::size_t i = 0; i < n; ++i) {
    const Point2d a = v[i], b = v[(i + 1) % n];
    if ((a.y > p.y) == (b.y > p.y)) continue;
    const int side = a.y < b.y ? orient2d(a, b, p) : orient2d(b, a, p);
    if (side > 0) inside = !inside;
  }
  return inside;
}

bool on_closed_polygon_boundary(std::span<const Point2d> v, Point2d p) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (on_segment(v[i], v[(i + 1) % v.size()], p)) return true;
  return false;
}

// Sum of S(l) * cmf(l) over the 1 nm grid (k = 1), S interpolated linearly between samples.
Result<Triple> raw_integral(std::span<const SpectralSample> s, const char* what) {
  const std::string name = what;
  if (s.empty()) return make_error(name + " has no samples");
  bool any_positive = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (!std::isfinite(s[i].wavelength_nm) || !std::isfinite(s[i].value))
      return make_error(name + " sample " + std::to_string(i + 1) + " is not finite");
    if (i > 0 && !(s[i].wavelength_nm > s[i - 1].wavelength_nm))
      return make_error(name + " sample " + std::to_string(i + 1) + ": wavelength " +
                        number(s[i].wavelength_nm) + " nm does not increase (previous " +
                        number(s[i - 1].wavelength_nm) + " nm)");
    any_positive = any_positive || s[i].value > 0;
  }
  if (!any_positive) return make_error(name + " has no positive value");
  const double first = s.front().wavelength_nm, last = s.back().wavelength_nm;
  if (last < kCmfFirstNm || first > kCmfLastNm)
    return make_error(name + " (" + number(first) + ".." + number(last) +
                      " nm) has nothing between 360 and 830 nm");
  if (s.size() == 1) {
    const Triple c = cmf(first);
    return Triple{s[0].value * c[0], s[0].value * c[1], s[0].value * c[2]};
  }
  const int lo = std::max(kCmfFirstNm, static_cast<int>(std::ceil(first)));
  const int hi = std::min(kCmfLastNm, static_cast<int>(std::floor(last)));
  if (lo > hi)
    return make_error(name + " (" + number(first) + ".." + number(last) +
                      " nm) covers no whole nanometre between 360 and 830 nm");
  const auto table = cmf_table();
  Triple sum{0, 0, 0};
  std::size_t k = 0;  // s[k].wavelength_nm <= nm <= s[k + 1].wavelength_nm
  for (int nm = lo; nm <= hi; ++nm) {
    while (k + 2 < s.size() && s[k + 1].wavelength_nm < nm)
      ++k;
    const SpectralSample a = s[k], b = s[k + 1];
    const double f = (nm - a.wavelength_nm) / (b.wavelength_nm - a.wavelength_nm);
    const double value = a.value + f * (b.value - a.value);
    const Triple& c = table[static_cast<std::size_t>(nm - kCmfFirstNm)];
    for (int i = 0; i < 3; ++i)
      sum[static_cast<std::size_t>(i)] += value * c[static_cast<std::size_t>(i)];
  }
  return sum;
}

struct BoundaryHit {
  std::size_t edge = 0;  // edge i joins vertex i and vertex i + 1 (the last: purples)
  double s = 0;          // position along the edge, 0..1
  Point2d point;
};

// The first point where the ray from white in direction sign * (c - white) meets the
// horseshoe boundary. Which edges the ray crosses, and on which side of white, is decided
// exactly; only the crossing point itself is rounded.
std::optional<BoundaryHit> first_boundary_hit(Point2d white, Point2d c, int sign) {
  const auto v = horseshoe_boundary();
  const std::size_t n = v.size();
  const Vec2d d = sign * (c - white);
  std::optional<BoundaryHit> best;
  double best_t = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Point2d a = v[i], b = v[(i + 1) % n];
    const int side_a = sign * orient2d(white, c, a), side_b = sign * orient2d(white, c, b);
    if (side_a * side_b > 0 || (side_a == 0 && side_b == 0)) continue;
    // White on one side of line a-b, the direction pointing across it.
    const int white_side = orient2d(a, b, white);
    const int heading =
        sign * sign_of_product_difference(b.x, a.x, c.y, white.y, b.y, a.y, c.x, white.x);
    if (white_side == 0 || heading == 0 || white_side == heading) continue;
    const Vec2d edge = b - a;
    const double den = cross(edge, d);
    const double t = -cross(edge, white - a) / den;
    double s = side_a == 0 ? 0.0 : side_b == 0 ? 1.0 : cross(white - a, d) / den;
    s = std::clamp(std::isfinite(s) ? s : 0.0, 0.0, 1.0);
    const double rank = std::isfinite(t) ? t : std::numeric_limits<double>::max();
    if (!best || rank < best_t) {
      best_t = rank;
      const Point2d p = side_a == 0 ? a : side_b == 0 ? b : a + s * edge;
      best = BoundaryHit{i, s, p};
    }
  }
  return best;
}

// Wavelength of a point on locus edge i: the chromaticity of (1 - f) c_a + f c_b sits at
// s = f S_b / ((1 - f) S_a + f S_b) along the edge (S = X + Y + Z), so f is recovered
// from s.
double wavelength_on_edge(std::size_t i, double s) {
  const auto table = cmf_table();
  const Triple& ca = table[i];
  const Triple& cb = table[i + 1];
  const double sa = ca[0] + ca[1] + ca[2], sb = cb[0] + cb[1] + cb[2];
  const double den = s * sa + (1 - s) * sb;
  const double f = den > 0 ? std::clamp(s * sa / den, 0.0, 1.0) : s;
  return kCmfFirstNm + static_cast<double>(i) + f;
}

// Chromaticities up to this far from an end of the line of purples count as that end of
// the locus: the table's own rounding scatters 699..830 nm over 2e-6 around the red end, so
// such a hit cannot be told from spectral light.
constexpr double kPurpleEndSnap = 2e-6;

// A hit on the line of purples next to one of its ends becomes the locus end.
BoundaryHit snap_purple_ends(BoundaryHit hit) {
  const auto v = horseshoe_boundary();
  const std::size_t n = v.size();
  if (hit.edge != n - 1) return hit;
  if (std::hypot(hit.point.x - v[n - 1].x, hit.point.y - v[n - 1].y) <= kPurpleEndSnap)
    return BoundaryHit{n - 2, 1.0, v[n - 1]};
  if (std::hypot(hit.point.x - v[0].x, hit.point.y - v[0].y) <= kPurpleEndSnap)
    return BoundaryHit{0, 0.0, v[0]};
  return hit;
}

Status check_white(Point2d white) {
  if (!finite(white)) return make_error("white point " + point_text(white) + " is not finite");
  if (!inside_horseshoe(white) || on_closed_polygon_boundary(horseshoe_boundary(), white))
    return make_error("white point " + point_text(white) +
                      " is not strictly inside the spectral locus");
  return {};
}

Gamut named(const char* name, Point2d r, Point2d g, Point2d b) {
  return Gamut{name, r, g, b, kD65White};
}

}  // namespace

std::span<const Triple> cmf_table() {
  static const std::array<Triple, kCmfSamples> table = [] {
    std::array<Triple, kCmfSamples> t{};
    for (std::size_t i = 0; i < t.size(); ++i)
      t[i] = {detail::kCie1931Cmf[i][0], detail::kCie1931Cmf[i][1], detail::kCie1931Cmf[i][2]};
    return t;
  }();
  return table;
}

Triple cmf(double wavelength_nm) {
  if (!(wavelength_nm >= kCmfFirstNm && wavelength_nm <= kCmfLastNm)) return {0, 0, 0};
  const auto table = cmf_table();
  const double offset = wavelength_nm - kCmfFirstNm;
  const auto i = std::min(static_cast<std::size_t>(offset), table.size() - 2);
  const double f = offset - static_cast<double>(i);
  const Triple& a = table[i];
  const Triple& b = table[i + 1];
  return {a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2])};
}

Result<Triple> spectrum_to_xyz(std::span<const SpectralSample> spectrum,
                               const SpectrumOptions& options) {
  auto raw = raw_integral(spectrum, "the spectrum");
  if (!raw) return raw.error();
  Triple xyz = *raw;
  if (!(xyz[0] + xyz[1] + xyz[2] > 0))
    return make_error("the spectrum's X + Y + Z is not positive (no visible light)");
  double k = 1;
  switch (options.scale) {
    case SpectrumScale::unit_luminance:
      if (!(xyz[1] > 0)) return make_error("the spectrum's luminance Y is not positive");
      k = 1 / xyz[1];
      break;
    case SpectrumScale::absolute:
      k = kMaxLuminousEfficacy;
      break;
    case SpectrumScale::raw:
      break;
    case SpectrumScale::relative_to_white: {
      auto white = raw_integral(options.white, "the white spectrum");
      if (!white) return white.error();
      if (!((*white)[1] > 0)) return make_error("the white spectrum's luminance Y is not positive");
      k = 1 / (*white)[1];
      break;
    }
  }
  for (double& c : xyz)
    c *= k;
  if (!finite(xyz)) return make_error("the spectrum's XYZ is not finite");
  return xyz;
}

Result<Point2d> xyz_to_xy(const Triple& xyz) {
  if (!finite(xyz)) return make_error("XYZ is not finite");
  const double sum = xyz[0] + xyz[1] + xyz[2];
  if (!(sum > 0)) return make_error("X + Y + Z is not positive: no chromaticity");
  return Point2d{xyz[0] / sum, xyz[1] / sum};
}

Triple xy_to_xyz_with_sum(Point2d xy, double sum) {
  return {xy.x * sum, xy.y * sum, (1 - xy.x - xy.y) * sum};
}

Result<Point2d> spectral_locus_xy(double wavelength_nm) {
  if (!(wavelength_nm >= kCmfFirstNm && wavelength_nm <= kCmfLastNm))
    return make_error("wavelength " + number(wavelength_nm) + " nm is outside 360..830 nm");
  return xyz_to_xy(cmf(wavelength_nm));
}

std::span<const Point2d> horseshoe_boundary() {
  static const std::vector<Point2d> boundary = [] {
    std::vector<Point2d> v;
    const auto table = cmf_table();
    for (int nm = kCmfFirstNm; nm <= kLocusRedEndNm; ++nm) {
      const Triple& c = table[static_cast<std::size_t>(nm - kCmfFirstNm)];
      const double sum = c[0] + c[1] + c[2];
      v.push_back({c[0] / sum, c[1] / sum});
    }
    return v;
  }();
  return boundary;
}

bool inside_horseshoe(Point2d xy) {
  return finite(xy) && inside_closed_polygon(horseshoe_boundary(), xy);
}

Result<DominantWavelength> dominant_wavelength(Point2d xy, Point2d white) {
  if (!finite(xy)) return make_error("chromaticity " + point_text(xy) + " is not finite");
  if (auto ok = check_white(white); !ok) return ok.error();
  if (xy == white)
    return make_error("chromaticity " + point_text(xy) +
                      " is the white point: it has no dominant wavelength");
  auto forward = first_boundary_hit(white, xy, +1);
  if (forward) forward = snap_purple_ends(*forward);
  if (!forward)
    return make_error("no boundary point found from the white through " + point_text(xy));
  const std::size_t purple_edge = horseshoe_boundary().size() - 1;
  DominantWavelength r;
  r.boundary_point = forward->point;
  r.purity = std::hypot(xy.x - white.x, xy.y - white.y) /
             std::hypot(forward->point.x - white.x, forward->point.y - white.y);
  BoundaryHit locus_hit = *forward;
  if (forward->edge == purple_edge) {
    auto backward = first_boundary_hit(white, xy, -1);
    if (backward) backward = snap_purple_ends(*backward);
    if (!backward || backward->edge == purple_edge)
      return make_error("the line through the white and " + point_text(xy) +
                        " meets no spectral colour");
    r.complementary = true;
    locus_hit = *backward;
  }
  r.locus_point = locus_hit.point;
  r.wavelength_nm = wavelength_on_edge(locus_hit.edge, locus_hit.s);
  if (!std::isfinite(r.purity)) return make_error("purity of " + point_text(xy) + " overflows");
  return r;
}

Result<double> complementary_wavelength(double wavelength_nm, Point2d white) {
  auto locus = spectral_locus_xy(wavelength_nm);
  if (!locus) return locus.error();
  if (auto ok = check_white(white); !ok) return ok.error();
  auto backward = first_boundary_hit(white, *locus, -1);
  if (backward) backward = snap_purple_ends(*backward);
  if (!backward) return make_error("no boundary point opposite " + number(wavelength_nm) + " nm");
  if (backward->edge == horseshoe_boundary().size() - 1)
    return make_error("the complement of " + number(wavelength_nm) +
                      " nm is a purple (on the line of purples): it has no wavelength");
  return wavelength_on_edge(backward->edge, backward->s);
}

Result<Triple> complementary_xyz(const Triple& xyz, Point2d white) {
  if (!finite(white)) return make_error("white point " + point_text(white) + " is not finite");
  auto xy = xyz_to_xy(xyz);
  if (!xy) return xy.error();
  const Point2d opposite{2 * white.x - xy->x, 2 * white.y - xy->y};
  return xy_to_xyz_with_sum(opposite, xyz[0] + xyz[1] + xyz[2]);
}

const Gamut& srgb_gamut() {
  static const Gamut g = named("srgb", {0.64, 0.33}, {0.30, 0.60}, {0.15, 0.06});
  return g;
}
const Gamut& adobe_rgb_gamut() {
  static const Gamut g = named("adobe-rgb", {0.64, 0.33}, {0.21, 0.71}, {0.15, 0.06});
  return g;
}
const Gamut& rec2020_gamut() {
  static const Gamut g = named("rec2020", {0.708, 0.292}, {0.170, 0.797}, {0.131, 0.046});
  return g;
}

std::vector<std::string> gamut_names() {
  return {srgb_gamut().name, adobe_rgb_gamut().name, rec2020_gamut().name};
}

std::optional<Gamut> find_gamut(std::string_view name) {
  for (const Gamut* g : {&srgb_gamut(), &adobe_rgb_gamut(), &rec2020_gamut()})
    if (g->name == name) return *g;
  return std::nullopt;
}

Result<Gamut> make_gamut(std::string name, Point2d red, Point2d green, Point2d blue,
                         Point2d white) {
  const std::pair<const char*, Point2d> points[] = {
      {"red", red}, {"green", green}, {"blue", blue}, {"white", white}};
  for (const auto& [what, p] : points) {
    if (!finite(p)) return make_error(std::string(what) + " " + point_text(p) + " is not finite");
    if (!(p.y > 0)) return make_error(std::string(what) + " " + point_text(p) + " has y <= 0");
  }
  const int winding = orient2d(red, green, blue);
  if (winding == 0) return make_error("the primaries are collinear");
  if (orient2d(red, green, white) != winding || orient2d(green, blue, white) != winding ||
      orient2d(blue, red, white) != winding)
    return make_error("white " + point_text(white) + " is not strictly inside the primaries");
  return Gamut{std::move(name), red, green, blue, white};
}

bool in_gamut(const Gamut& gamut, Point2d xy) {
  if (!finite(xy)) return false;
  const int winding = orient2d(gamut.red, gamut.green, gamut.blue);
  if (winding == 0) return false;
  return orient2d(gamut.red, gamut.green, xy) != -winding &&
         orient2d(gamut.green, gamut.blue, xy) != -winding &&
         orient2d(gamut.blue, gamut.red, xy) != -winding;
}

Result<Matrix3> gamut_rgb_to_xyz_matrix(const Gamut& gamut) {
  auto checked = make_gamut(gamut.name, gamut.red, gamut.green, gamut.blue, gamut.white);
  if (!checked) return checked.error();
  auto unit_y = [](Point2d p) { return Triple{p.x / p.y, 1.0, (1 - p.x - p.y) / p.y}; };
  const Triple r = unit_y(gamut.red), g = unit_y(gamut.green), b = unit_y(gamut.blue);
  const Matrix3 primaries = {{{r[0], g[0], b[0]}, {r[1], g[1], b[1]}, {r[2], g[2], b[2]}}};
  const double det = determinant(primaries);
  if (!(std::fabs(det) > 0) || !std::isfinite(det))
    return make_error("the primaries of " + gamut.name + " give a singular matrix");
  const Triple scale = multiply(inverse(primaries), unit_y(gamut.white));
  Matrix3 m{};
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      m[i][j] = primaries[i][j] * scale[j];
  return m;
}

Triple mix(std::span<const Triple> xyz) {
  Triple sum{0, 0, 0};
  for (const Triple& c : xyz)
    for (std::size_t i = 0; i < 3; ++i)
      sum[i] += c[i];
  return sum;
}

Result<Triple> mix_xyy(std::span<const Triple> xyy) {
  Triple sum{0, 0, 0};
  for (std::size_t k = 0; k < xyy.size(); ++k) {
    const Triple& c = xyy[k];
    if (!finite(c)) return make_error("part " + std::to_string(k + 1) + " is not finite");
    if (c[2] == 0) continue;
    if (!(c[1] > 0))
      return make_error("part " + std::to_string(k + 1) + " has luminance but y <= 0");
    const double s = c[2] / c[1];
    const Triple part = xy_to_xyz_with_sum({c[0], c[1]}, s);
    for (std::size_t i = 0; i < 3; ++i)
      sum[i] += part[i];
  }
  auto xy = xyz_to_xy(sum);
  if (!xy) return make_error("the mixture has no chromaticity (X + Y + Z is not positive)");
  return Triple{xy->x, xy->y, sum[1]};
}

Result<std::vector<double>> unmix(std::span<const Point2d> primaries, Point2d target,
                                  double luminance) {
  const std::size_t n = primaries.size();
  if (n != 2 && n != 3)
    return make_error("unmixing needs 2 or 3 primaries, got " + std::to_string(n));
  if (!finite(target)) return make_error("target " + point_text(target) + " is not finite");
  if (!std::isfinite(luminance)) return make_error("luminance is not finite");
  for (std::size_t i = 0; i < n; ++i) {
    if (!finite(primaries[i]))
      return make_error("primary " + std::to_string(i + 1) + " is not finite");
    if (!(primaries[i].y > 0))
      return make_error("primary " + std::to_string(i + 1) + " has y <= 0");
  }
  // Barycentric coordinates in xy are the parts' shares of X + Y + Z.
  std::vector<double> share(n);
  if (n == 3) {
    const Point2d a = primaries[0], b = primaries[1], c = primaries[2];
    const int winding = orient2d(a, b, c);
    if (winding == 0) return make_error("the three primaries are collinear");
    if (orient2d(a, b, target) == -winding || orient2d(b, c, target) == -winding ||
        orient2d(c, a, target) == -winding)
      return make_error("target " + point_text(target) + " is outside the primaries' triangle");
    const double area = cross(b - a, c - a);
    share[0] = std::max(0.0, cross(b - target, c - target) / area);
    share[1] = std::max(0.0, cross(c - target, a - target) / area);
    share[2] = std::max(0.0, cross(a - target, b - target) / area);
  } else {
    const Point2d a = primaries[0], b = primaries[1];
    if (a == b) return make_error("the two primaries are the same point");
    const Vec2d u = b - a;
    const double length = std::hypot(u.x, u.y);
    const double along = dot(target - a, u) / (length * length);
    const double off = std::fabs(cross(u, target - a)) / length;
    constexpr double kTolerance = 1e-9;
    if (!(off <= kTolerance) || along < -kTolerance / length || along > 1 + kTolerance / length)
      return make_error("target " + point_text(target) + " is not on the segment of the primaries");
    share[1] = std::clamp(along, 0.0, 1.0);
    share[0] = 1 - share[1];
  }
  double total = 0, weighted_y = 0;
  for (std::size_t i = 0; i < n; ++i) {
    total += share[i];
    weighted_y += share[i] * primaries[i].y;
  }
  if (!(total > 0) || !(weighted_y > 0)) return make_error("degenerate mixture");
  // Y_i = S_i y_i with S_i proportional to the share; k makes the luminances add up.
  const double k = luminance / weighted_y;
  std::vector<double> luminances(n);
  for (std::size_t i = 0; i < n; ++i)
    luminances[i] = k * share[i] * primaries[i].y;
  return luminances;
}

}  // namespace rastrum::color
