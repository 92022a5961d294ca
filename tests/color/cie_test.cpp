// CIE colorimetry: the embedded table against the published rows and sums, published
// chromaticities, the integration rule against an independent evaluation, dominant
// wavelength and purity by geometry, gamut tests against rational barycentric
// coordinates, matrices against published ones, and mix/unmix round trips.
#include "rastrum/color/cie.hpp"

#include <gmpxx.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "rastrum/color/models.hpp"
#include "rastrum/core/predicates.hpp"
#include "support/splitmix.hpp"

namespace {

using namespace rastrum;
using namespace rastrum::color;
using Rng = rastrum::test_support::Rng;

double distance(Point2d a, Point2d b) {
  return std::hypot(a.x - b.x, a.y - b.y);
}
double cross(Vec2d a, Vec2d b) {
  return a.x * b.y - a.y * b.x;
}
// Distance from p to the line through a and b.
double line_distance(Point2d a, Point2d b, Point2d p) {
  return std::fabs(cross(b - a, p - a)) / distance(a, b);
}

Point2d xy_of(const Triple& xyz) {
  auto xy = xyz_to_xy(xyz);
  EXPECT_TRUE(xy.ok());
  return xy.ok() ? *xy : Point2d{};
}

Point2d random_inside_horseshoe(Rng& rng) {
  for (;;) {
    const Point2d p{rng.uniform(0.0, 0.75), rng.uniform(0.0, 0.85)};
    if (inside_horseshoe(p)) return p;
  }
}

// ---- The table ----

TEST(CieTable, HasThePublishedRows) {
  const auto t = cmf_table();
  ASSERT_EQ(t.size(), 471u);
  EXPECT_EQ(t[0][0], 0.0001299);
  EXPECT_EQ(t[0][1], 0.000003917);
  EXPECT_EQ(t[0][2], 0.0006061);
  EXPECT_EQ(t[555 - 360][1], 1.0);
  EXPECT_EQ(t[470][0], 1.25114E-06);
  EXPECT_EQ(t[470][1], 4.5181E-07);
  EXPECT_EQ(t[470][2], 0.0);
  for (const Triple& c : t)
    for (double v : c)
      EXPECT_GE(v, 0.0);
}

TEST(CieTable, SumsAtOneNanometre) {
  long double sum[3] = {0, 0, 0};
  for (const Triple& c : cmf_table())
    for (int i = 0; i < 3; ++i)
      sum[i] += c[static_cast<std::size_t>(i)];
  EXPECT_NEAR(static_cast<double>(sum[0]), 106.865469493, 1e-8);
  EXPECT_NEAR(static_cast<double>(sum[1]), 106.856917105, 1e-8);
  EXPECT_NEAR(static_cast<double>(sum[2]), 106.892251278, 1e-8);
}

TEST(CieTable, InterpolatesLinearlyAndIsZeroOutside) {
  const auto t = cmf_table();
  for (int i = 0; i < 3; ++i) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_EQ(cmf(520)[k], t[160][k]);
    EXPECT_NEAR(cmf(520.25)[k], 0.75 * t[160][k] + 0.25 * t[161][k], 1e-16);
    EXPECT_EQ(cmf(830)[k], t[470][k]);
    EXPECT_EQ(cmf(359.999)[k], 0.0);
    EXPECT_EQ(cmf(830.001)[k], 0.0);
    EXPECT_EQ(cmf(std::nan(""))[k], 0.0);
  }
}

// ---- Spectra ----

TEST(CieSpectrum, EqualEnergyIsAThirdAThird) {
  const SpectralSample flat[] = {{360, 1}, {830, 1}};
  auto xyz = spectrum_to_xyz(flat);
  ASSERT_TRUE(xyz.ok()) << xyz.error().message;
  EXPECT_NEAR((*xyz)[1], 1.0, 1e-15);
  const Point2d xy = xy_of(*xyz);
  EXPECT_NEAR(xy.x, 1.0 / 3.0, 1e-4);
  EXPECT_NEAR(xy.y, 1.0 / 3.0, 1e-4);
  // The rule's exact value: the table's sums.
  EXPECT_NEAR(xy.x, 0.333314381, 1e-9);
  EXPECT_NEAR(xy.y, 0.333287706, 1e-9);
}

TEST(CieSpectrum, MonochromaticMatchesPublishedChromaticities) {
  const SpectralSample line[] = {{520, 2.5}};
  const Point2d xy = xy_of(*spectrum_to_xyz(line));
  EXPECT_NEAR(xy.x, 0.07430, 5e-6);
  EXPECT_NEAR(xy.y, 0.83380, 5e-6);
  auto locus = spectral_locus_xy(520);
  ASSERT_TRUE(locus.ok());
  EXPECT_NEAR(locus->x, xy.x, 1e-15);
  // 700 nm, the red end of the usual diagrams.
  EXPECT_NEAR(spectral_locus_xy(700)->x, 0.73469, 5e-6);
  EXPECT_NEAR(spectral_locus_xy(700)->y, 0.26531, 5e-6);
}

TEST(CieSpectrum, ScalesAsStated) {
  const SpectralSample s[] = {{400, 0.5}, {550, 2}, {700, 1}};
  SpectrumOptions raw{SpectrumScale::raw, {}};
  SpectrumOptions absolute{SpectrumScale::absolute, {}};
  const Triple r = *spectrum_to_xyz(s, raw);
  const Triple a = *spectrum_to_xyz(s, absolute);
  const Triple u = *spectrum_to_xyz(s);
  EXPECT_NEAR(u[1], 1.0, 1e-15);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_NEAR(a[i], 683.0 * r[i], 1e-12 * a[i]);
    EXPECT_NEAR(u[i], r[i] / r[1], 1e-15);
  }
  // Relative to a white: a reflectance of 0.5 under the white has Y = 0.5.
  const SpectralSample white[] = {{380, 1}, {780, 1}};
  const SpectralSample half[] = {{380, 0.5}, {780, 0.5}};
  SpectrumOptions rel{SpectrumScale::relative_to_white, white};
  EXPECT_NEAR((*spectrum_to_xyz(half, rel))[1], 0.5, 1e-15);
}

// An independent evaluation of the rule: binary search for each grid wavelength, sums in
// long double.
Triple oracle_integral(const std::vector<SpectralSample>& s) {
  long double sum[3] = {0, 0, 0};
  const auto t = cmf_table();
  for (int nm = 360; nm <= 830; ++nm) {
    if (nm < s.front().wavelength_nm || nm > s.back().wavelength_nm) continue;
    auto hi =
        std::lower_bound(s.begin(), s.end(), double(nm),
                         [](const SpectralSample& a, double w) { return a.wavelength_nm < w; });
    long double v;
    if (hi->wavelength_nm == nm) {
      v = hi->value;
    } else {
      auto lo = hi - 1;
      const long double f =
          (nm - lo->wavelength_nm) / (long double)(hi->wavelength_nm - lo->wavelength_nm);
      v = lo->value + f * ((long double)hi->value - lo->value);
    }
    for (int i = 0; i < 3; ++i)
      sum[i] += v * t[static_cast<std::size_t>(nm - 360)][static_cast<std::size_t>(i)];
  }
  return {double(sum[0]), double(sum[1]), double(sum[2])};
}

TEST(CieSpectrum, IntegrationRuleMatchesAnIndependentEvaluation) {
  Rng rng{0xc1e1931};
  const SpectrumOptions raw{SpectrumScale::raw, {}};
  for (int trial = 0; trial < 2000; ++trial) {
    std::vector<SpectralSample> s;
    double w = rng.uniform(300, 600);
    const int n = 2 + int(rng.below(40));
    for (int i = 0; i < n; ++i) {
      s.push_back({w, rng.uniform(-0.2, 3.0)});
      w += rng.unit() < 0.3 ? 1.0 : rng.uniform(0.01, 40);
    }
    s[rng.below(s.size())].value = 1.5;  // at least one positive value
    auto got = spectrum_to_xyz(s, raw);
    if (!got.ok()) {
      // Only spectra without a whole nanometre in 360..830, or without visible light, fail.
      const Triple want = oracle_integral(s);
      EXPECT_LE(want[0] + want[1] + want[2], 1e-12) << got.error().message;
      continue;
    }
    const Triple want = oracle_integral(s);
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_NEAR((*got)[i], want[i], 1e-12 * (1 + std::fabs(want[i])));
  }
}

TEST(CieSpectrum, IsLinear) {
  Rng rng{77};
  const SpectrumOptions raw{SpectrumScale::raw, {}};
  for (int trial = 0; trial < 500; ++trial) {
    std::vector<SpectralSample> a, b, sum;
    for (double w = 360; w <= 830; w += 5) {
      const double u = rng.unit(), v = rng.unit();
      a.push_back({w, u});
      b.push_back({w, v});
      sum.push_back({w, u + v});
    }
    const Triple xa = *spectrum_to_xyz(a, raw), xb = *spectrum_to_xyz(b, raw);
    const Triple xs = *spectrum_to_xyz(sum, raw);
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_NEAR(xs[i], xa[i] + xb[i], 1e-12 * xs[i]);
  }
}

TEST(CieSpectrum, RejectsBadSpectra) {
  const double nan = std::nan(""), inf = std::numeric_limits<double>::infinity();
  auto fails = [](std::vector<SpectralSample> s) { return !spectrum_to_xyz(s).ok(); };
  EXPECT_TRUE(fails({}));
  EXPECT_TRUE(fails({{500, 1}, {400, 1}}));
  EXPECT_TRUE(fails({{500, 1}, {500, 2}}));
  EXPECT_TRUE(fails({{500, nan}, {510, 1}}));
  EXPECT_TRUE(fails({{nan, 1}, {510, 1}}));
  EXPECT_TRUE(fails({{500, inf}, {510, 1}}));
  EXPECT_TRUE(fails({{500, 0}, {510, 0}}));
  EXPECT_TRUE(fails({{500, -1}, {510, -2}}));
  EXPECT_TRUE(fails({{900, 1}, {1000, 1}}));
  EXPECT_TRUE(fails({{200, 1}, {300, 1}}));
  EXPECT_TRUE(fails({{520.2, 1}, {520.7, 1}}));
  EXPECT_TRUE(fails({{1000, 1}}));
  // Negative values are allowed where the result is still light.
  EXPECT_TRUE(spectrum_to_xyz(std::vector<SpectralSample>{{400, -0.1}, {600, 1}}).ok());
  const SpectralSample black[] = {{400, 1}, {401, 1}};
  const SpectralSample s[] = {{500, 1}, {510, 1}};
  SpectrumOptions rel{SpectrumScale::relative_to_white, {}};
  EXPECT_FALSE(spectrum_to_xyz(s, rel).ok());  // no white given
  rel.white = black;
  EXPECT_TRUE(spectrum_to_xyz(s, rel).ok());
}

// ---- Chromaticity and the locus ----

TEST(CieChromaticity, XyAndBack) {
  EXPECT_FALSE(xyz_to_xy({0, 0, 0}).ok());
  EXPECT_FALSE(xyz_to_xy({-1, 0, 0}).ok());
  EXPECT_FALSE(xyz_to_xy({std::nan(""), 1, 1}).ok());
  const Point2d xy = *xyz_to_xy({0.2, 0.3, 0.5});
  EXPECT_DOUBLE_EQ(xy.x, 0.2);
  EXPECT_DOUBLE_EQ(xy.y, 0.3);
  const Triple back = xy_to_xyz_with_sum(xy, 1.0);
  EXPECT_NEAR(back[2], 0.5, 1e-15);
  // Consistent with models.hpp's xyY.
  const Triple xyy = xyz_to_xyy({0.2, 0.3, 0.5});
  EXPECT_NEAR(xyy[0], xy.x, 1e-16);
  EXPECT_NEAR(xyy[1], xy.y, 1e-16);
  EXPECT_EQ(kD65White.x, kWhiteX);
  EXPECT_EQ(kD65White.y, kWhiteY);
}

TEST(CieLocus, BetweenTableWavelengthsLiesOnTheSegment) {
  for (double nm = 360; nm < 830; nm += 0.37) {
    const int lo = int(std::floor(nm));
    const Point2d a = *spectral_locus_xy(lo), b = *spectral_locus_xy(lo + 1);
    const Point2d p = *spectral_locus_xy(nm);
    if (distance(a, b) > 1e-9) {
      EXPECT_LE(line_distance(a, b, p), 1e-15) << nm;
    }
  }
  EXPECT_FALSE(spectral_locus_xy(359).ok());
  EXPECT_FALSE(spectral_locus_xy(831).ok());
}

TEST(CieLocus, RedEndIsWhereTheLocusStopsMoving) {
  const Point2d end = *spectral_locus_xy(kLocusRedEndNm);
  for (int nm = kLocusRedEndNm; nm <= 830; ++nm)
    EXPECT_LE(distance(*spectral_locus_xy(nm), end), 2e-6) << nm;
  EXPECT_GT(distance(*spectral_locus_xy(kLocusRedEndNm - 1), end), 1e-5);
  const auto v = horseshoe_boundary();
  ASSERT_EQ(v.size(), std::size_t(kLocusRedEndNm - 360 + 1));
  EXPECT_EQ(v.front(), *spectral_locus_xy(360));
  EXPECT_EQ(v.back(), end);
}

TEST(CieLocus, BoundaryIsStarShapedFromTheWhite) {
  // Strictly decreasing angle seen from D65: a simple polygon, met once by every ray.
  const auto v = horseshoe_boundary();
  for (std::size_t i = 0; i < v.size(); ++i)
    EXPECT_EQ(orient2d(kD65White, v[i], v[(i + 1) % v.size()]), -1) << 360 + i;
}

// Crossing number entirely in rationals: the oracle for inside_horseshoe.
bool rational_inside(std::span<const Point2d> v, Point2d p) {
  const mpq_class px(p.x), py(p.y);
  bool inside = false;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Point2d a = v[i], b = v[(i + 1) % v.size()];
    const mpq_class ax(a.x), ay(a.y), bx(b.x), by(b.y);
    const mpq_class o = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
    if (o == 0 && std::min(a.x, b.x) <= p.x && p.x <= std::max(a.x, b.x) &&
        std::min(a.y, b.y) <= p.y && p.y <= std::max(a.y, b.y))
      return true;
    if ((ay > py) == (by > py)) continue;
    // x of the crossing > px ?
    const mpq_class xc = ax + (py - ay) * (bx - ax) / (by - ay);
    if (xc > px) inside = !inside;
  }
  return inside;
}

TEST(CieLocus, InsideAgreesWithRationalCrossingNumber) {
  Rng rng{1931};
  const auto v = horseshoe_boundary();
  for (int trial = 0; trial < 1500; ++trial) {
    const Point2d p{rng.uniform(-0.05, 0.8), rng.uniform(-0.05, 0.9)};
    EXPECT_EQ(inside_horseshoe(p), rational_inside(v, p)) << p.x << " " << p.y;
  }
  // Boundary vertices, and points on axis-parallel lines through them.
  for (std::size_t i = 0; i < v.size(); i += 7) {
    EXPECT_TRUE(inside_horseshoe(v[i]));
    const Point2d near{v[i].x + 1e-12, v[i].y};
    EXPECT_EQ(inside_horseshoe(near), rational_inside(v, near));
  }
  EXPECT_FALSE(inside_horseshoe({std::nan(""), 0.3}));
  EXPECT_TRUE(inside_horseshoe(kD65White));
  EXPECT_FALSE(inside_horseshoe({0.7, 0.7}));
}

// ---- Dominant wavelength and purity ----

TEST(CieDominant, MonochromaticLightGivesBackItsWavelength) {
  for (double nm = 360; nm <= kLocusRedEndNm; nm += 0.25) {
    const SpectralSample line[] = {{nm, 1}};
    auto d = dominant_wavelength(xy_of(*spectrum_to_xyz(line)));
    ASSERT_TRUE(d.ok()) << nm << ": " << d.error().message;
    EXPECT_FALSE(d->complementary);
    EXPECT_NEAR(d->wavelength_nm, nm, 1e-6) << nm;
    EXPECT_NEAR(d->purity, 1.0, 1e-9) << nm;
  }
  // Beyond the red end the chromaticity is the red end's.
  for (int nm = 700; nm <= 830; nm += 10) {
    auto d = dominant_wavelength(*spectral_locus_xy(nm));
    ASSERT_TRUE(d.ok());
    EXPECT_NEAR(d->wavelength_nm, kLocusRedEndNm, 1.0) << nm;
    EXPECT_NEAR(d->purity, 1.0, 1e-5);
  }
}

TEST(CieDominant, MixtureWithWhiteHasItsPurity) {
  Rng rng{42};
  for (int trial = 0; trial < 3000; ++trial) {
    const double nm = rng.uniform(360, kLocusRedEndNm);
    const double p = rng.uniform(0.001, 1.0);
    const Point2d l = *spectral_locus_xy(nm);
    const Point2d c = kD65White + p * (l - kD65White);
    auto d = dominant_wavelength(c);
    ASSERT_TRUE(d.ok());
    EXPECT_NEAR(d->purity, p, 1e-9);
    EXPECT_NEAR(d->wavelength_nm, nm, 1e-5);
  }
}

TEST(CieDominant, RayPassesThroughColourAndBoundary) {
  Rng rng{5};
  const auto v = horseshoe_boundary();
  int complementary = 0;
  for (int trial = 0; trial < 5000; ++trial) {
    const Point2d c = random_inside_horseshoe(rng);
    auto d = dominant_wavelength(c);
    ASSERT_TRUE(d.ok()) << d.error().message;
    const Point2d w = kD65White, p = d->boundary_point;
    // Collinear, same side of the white, colour between white and boundary.
    EXPECT_LE(line_distance(w, p, c), 1e-13);
    EXPECT_GT(dot(p - w, c - w), 0);
    EXPECT_GE(d->purity, 0.0);
    EXPECT_LE(d->purity, 1.0 + 1e-12);
    EXPECT_NEAR(d->purity, distance(w, c) / distance(w, p), 1e-12);
    if (d->complementary) {
      ++complementary;
      EXPECT_LE(line_distance(v.front(), v.back(), p), 1e-15);
      EXPECT_LT(dot(d->locus_point - w, c - w), 0);
      EXPECT_LE(line_distance(w, d->locus_point, c), 1e-12);
    } else {
      EXPECT_EQ(d->locus_point, p);
    }
    EXPECT_LE(distance(*spectral_locus_xy(d->wavelength_nm), d->locus_point), 1e-12);
  }
  EXPECT_GT(complementary, 100);
}

TEST(CieDominant, OutsideTheHorseshoePurityExceedsOne) {
  Rng rng{6};
  for (int trial = 0; trial < 3000; ++trial) {
    const Point2d c{rng.uniform(-0.3, 1.0), rng.uniform(-0.3, 1.0)};
    if (inside_horseshoe(c)) continue;
    auto d = dominant_wavelength(c);
    ASSERT_TRUE(d.ok());
    EXPECT_GE(d->purity, 1.0 - 1e-12);
  }
}

TEST(CieDominant, DegenerateCases) {
  const auto v = horseshoe_boundary();
  EXPECT_FALSE(dominant_wavelength(kD65White).ok());
  EXPECT_FALSE(dominant_wavelength({std::nan(""), 0.3}).ok());
  EXPECT_FALSE(dominant_wavelength({0.3, 0.3}, {0.9, 0.9}).ok());  // white outside
  EXPECT_FALSE(dominant_wavelength({0.3, 0.3}, v[100]).ok());      // white on the locus
  // The two ends of the locus.
  auto violet = dominant_wavelength(v.front());
  ASSERT_TRUE(violet.ok());
  EXPECT_NEAR(violet->wavelength_nm, 360, 1e-9);
  EXPECT_NEAR(violet->purity, 1, 1e-12);
  auto red = dominant_wavelength(v.back());
  ASSERT_TRUE(red.ok());
  EXPECT_NEAR(red->wavelength_nm, kLocusRedEndNm, 1e-9);
  // The middle of the line of purples: complementary, purity 1.
  const Point2d purple{(v.front().x + v.back().x) / 2, (v.front().y + v.back().y) / 2};
  auto m = dominant_wavelength(purple);
  ASSERT_TRUE(m.ok());
  EXPECT_TRUE(m->complementary);
  EXPECT_NEAR(m->purity, 1, 1e-12);
  EXPECT_GT(m->wavelength_nm, 493);
  EXPECT_LT(m->wavelength_nm, 567);
  // A colour a hair away from the white still has a direction.
  auto tiny = dominant_wavelength({kWhiteX + 1e-15, kWhiteY});
  ASSERT_TRUE(tiny.ok());
  EXPECT_LT(tiny->purity, 1e-13);
  EXPECT_TRUE(std::isfinite(tiny->wavelength_nm));
}

TEST(CieComplement, WavelengthsPairUpThroughTheWhite) {
  int defined = 0;
  for (double nm = 380; nm <= 699; nm += 0.5) {
    auto c = complementary_wavelength(nm);
    if (!c.ok()) {
      EXPECT_GT(nm, 490);
      EXPECT_LT(nm, 570);
      continue;
    }
    ++defined;
    const Point2d a = *spectral_locus_xy(nm), b = *spectral_locus_xy(*c);
    EXPECT_LE(line_distance(a, b, kD65White), 1e-12) << nm;
    EXPECT_LT(dot(a - kD65White, b - kD65White), 0);
    auto back = complementary_wavelength(*c);
    if (*c <= kLocusRedEndNm - 1 && back.ok()) {
      EXPECT_NEAR(*back, nm, 1e-5) << nm;
    }
  }
  EXPECT_GT(defined, 400);
  EXPECT_FALSE(complementary_wavelength(520).ok());
  EXPECT_FALSE(complementary_wavelength(300).ok());
}

TEST(CieComplement, ColourAndComplementAddUpToWhite) {
  Rng rng{9};
  for (int trial = 0; trial < 2000; ++trial) {
    const Point2d c = random_inside_horseshoe(rng);
    const double sum = rng.uniform(0.1, 3);
    const Triple xyz = xy_to_xyz_with_sum(c, sum);
    auto comp = complementary_xyz(xyz);
    ASSERT_TRUE(comp.ok());
    const Triple parts[] = {xyz, *comp};
    const Point2d m = xy_of(mix(parts));
    EXPECT_NEAR(m.x, kWhiteX, 1e-14);
    EXPECT_NEAR(m.y, kWhiteY, 1e-14);
  }
  EXPECT_FALSE(complementary_xyz({0, 0, 0}).ok());
}

// ---- Gamuts ----

void expect_matrix_near(const Matrix3& got, const Matrix3& want, double tolerance) {
  for (std::size_t i = 0; i < 3; ++i)
    for (std::size_t j = 0; j < 3; ++j)
      EXPECT_NEAR(got[i][j], want[i][j], tolerance) << i << "," << j;
}

TEST(CieGamut, SrgbMatrixIsTheModelsMatrix) {
  const Matrix3 m = *gamut_rgb_to_xyz_matrix(srgb_gamut());
  expect_matrix_near(m, linear_rgb_to_xyz_matrix(), 1e-15);
  // IEC 61966-2-1 publishes the matrix to four decimals.
  const Matrix3 published = {
      {{0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}}};
  expect_matrix_near(m, published, 6e-5);
}

TEST(CieGamut, PublishedMatricesOfAdobeRgbAndRec2020) {
  // Adobe RGB (1998) specification, section 4.3.4.3 (five decimals).
  const Matrix3 adobe = {
      {{0.57667, 0.18556, 0.18823}, {0.29734, 0.62736, 0.07529}, {0.02703, 0.07069, 0.99134}}};
  expect_matrix_near(*gamut_rgb_to_xyz_matrix(adobe_rgb_gamut()), adobe, 1e-5);
  // ITU-R BT.2087 (four decimals).
  const Matrix3 rec2020 = {
      {{0.6370, 0.1446, 0.1689}, {0.2627, 0.6780, 0.0593}, {0.0000, 0.0281, 1.0610}}};
  expect_matrix_near(*gamut_rgb_to_xyz_matrix(rec2020_gamut()), rec2020, 1e-4);
}

TEST(CieGamut, MatrixMapsPrimariesAndWhite) {
  for (const std::string& name : gamut_names()) {
    const Gamut g = *find_gamut(name);
    const Matrix3 m = *gamut_rgb_to_xyz_matrix(g);
    const Point2d prim[3] = {g.red, g.green, g.blue};
    for (std::size_t j = 0; j < 3; ++j) {
      const Point2d xy = xy_of({m[0][j], m[1][j], m[2][j]});
      EXPECT_NEAR(xy.x, prim[j].x, 1e-15);
      EXPECT_NEAR(xy.y, prim[j].y, 1e-15);
    }
    const Point2d w = xy_of(
        {m[0][0] + m[0][1] + m[0][2], m[1][0] + m[1][1] + m[1][2], m[2][0] + m[2][1] + m[2][2]});
    EXPECT_NEAR(w.x, kWhiteX, 1e-15);
    EXPECT_NEAR(w.y, kWhiteY, 1e-15);
    EXPECT_NEAR(m[1][0] + m[1][1] + m[1][2], 1.0, 1e-15);
    EXPECT_TRUE(in_gamut(g, g.white));
  }
  EXPECT_FALSE(find_gamut("p3").has_value());
}

// Closed-triangle membership by rational barycentric coordinates.
bool rational_in_triangle(Point2d a, Point2d b, Point2d c, Point2d p) {
  auto q = [](double v) { return mpq_class(v); };
  const mpq_class det =
      (q(b.x) - q(a.x)) * (q(c.y) - q(a.y)) - (q(c.x) - q(a.x)) * (q(b.y) - q(a.y));
  const mpq_class l1 =
      ((q(b.x) - q(p.x)) * (q(c.y) - q(p.y)) - (q(c.x) - q(p.x)) * (q(b.y) - q(p.y))) / det;
  const mpq_class l2 =
      ((q(c.x) - q(p.x)) * (q(a.y) - q(p.y)) - (q(a.x) - q(p.x)) * (q(c.y) - q(p.y))) / det;
  const mpq_class l3 = 1 - l1 - l2;
  return l1 >= 0 && l2 >= 0 && l3 >= 0;
}

TEST(CieGamut, InGamutAgreesWithRationalBarycentricCoordinates) {
  Rng rng{2020};
  std::vector<Gamut> gamuts = {srgb_gamut(), adobe_rgb_gamut(), rec2020_gamut()};
  // Dyadic corners, so points on the edges are exact doubles; both windings.
  gamuts.push_back(*make_gamut("dyadic", {0.5, 0.25}, {0.25, 0.5}, {0.125, 0.125}, {0.3, 0.3}));
  gamuts.push_back(*make_gamut("reversed", {0.125, 0.125}, {0.25, 0.5}, {0.5, 0.25}, {0.3, 0.3}));
  for (const Gamut& g : gamuts) {
    for (int trial = 0; trial < 2000; ++trial) {
      const Point2d p{rng.uniform(0, 0.8), rng.uniform(0, 0.9)};
      EXPECT_EQ(in_gamut(g, p), rational_in_triangle(g.red, g.green, g.blue, p));
    }
    const Point2d corners[3] = {g.red, g.green, g.blue};
    for (int k = 0; k < 3; ++k) {
      const Point2d a = corners[k], b = corners[(k + 1) % 3];
      for (int step = 0; step <= 64; ++step) {
        const double t = step / 64.0;
        const Point2d p{a.x + t * (b.x - a.x), a.y + t * (b.y - a.y)};
        EXPECT_EQ(in_gamut(g, p), rational_in_triangle(g.red, g.green, g.blue, p))
            << g.name << " edge " << k << " t " << t;
        const Point2d off{std::nextafter(p.x, 1.0), std::nextafter(p.y, 1.0)};
        EXPECT_EQ(in_gamut(g, off), rational_in_triangle(g.red, g.green, g.blue, off));
      }
    }
  }
  // Edge points of the dyadic gamut are exactly on the edge: inside, consistently.
  EXPECT_TRUE(in_gamut(gamuts[3], {0.375, 0.375}));
  EXPECT_TRUE(in_gamut(gamuts[4], {0.375, 0.375}));
}

TEST(CieGamut, MakeGamutRejectsBadPrimaries) {
  EXPECT_FALSE(make_gamut("c", {0.1, 0.1}, {0.2, 0.2}, {0.3, 0.3}).ok());
  EXPECT_FALSE(make_gamut("c", {0.64, 0.33}, {0.3, 0.6}, {0.15, 0.0}).ok());
  EXPECT_FALSE(make_gamut("c", {0.64, 0.33}, {0.3, 0.6}, {0.15, 0.06}, {0.7, 0.2}).ok());
  EXPECT_FALSE(make_gamut("c", {std::nan(""), 0.33}, {0.3, 0.6}, {0.15, 0.06}).ok());
  EXPECT_TRUE(make_gamut("c", {0.64, 0.33}, {0.3, 0.6}, {0.15, 0.06}).ok());
}

// ---- Mixtures ----

TEST(CieMix, MixtureLiesInTheTriangleAndUnmixRoundTrips) {
  Rng rng{3};
  const Gamut g = rec2020_gamut();
  const Point2d prim[3] = {g.red, g.green, g.blue};
  for (int trial = 0; trial < 3000; ++trial) {
    const Triple parts[3] = {{prim[0].x, prim[0].y, rng.uniform(0.01, 2)},
                             {prim[1].x, prim[1].y, rng.uniform(0.01, 2)},
                             {prim[2].x, prim[2].y, rng.uniform(0.01, 2)}};
    auto mixed = mix_xyy(parts);
    ASSERT_TRUE(mixed.ok());
    const Point2d target{(*mixed)[0], (*mixed)[1]};
    EXPECT_TRUE(in_gamut(g, target));
    EXPECT_NEAR((*mixed)[2], parts[0][2] + parts[1][2] + parts[2][2], 1e-14);
    auto lum = unmix(prim, target, (*mixed)[2]);
    ASSERT_TRUE(lum.ok()) << lum.error().message;
    for (std::size_t i = 0; i < 3; ++i)
      EXPECT_NEAR((*lum)[i], parts[i][2], 1e-12 * (*mixed)[2]);
  }
  // A target outside the triangle.
  EXPECT_FALSE(unmix(prim, {0.05, 0.05}).ok());
  EXPECT_FALSE(unmix(std::span<const Point2d>(prim, 1), {0.3, 0.3}).ok());
}

TEST(CieMix, TwoColoursMixOnTheirSegment) {
  Rng rng{4};
  for (int trial = 0; trial < 3000; ++trial) {
    const Point2d a = random_inside_horseshoe(rng), b = random_inside_horseshoe(rng);
    const Triple parts[2] = {{a.x, a.y, rng.uniform(0.01, 1)}, {b.x, b.y, rng.uniform(0.01, 1)}};
    const Triple m = *mix_xyy(parts);
    const Point2d t{m[0], m[1]};
    EXPECT_LE(line_distance(a, b, t), 1e-14);
    EXPECT_GE(dot(t - a, b - a), -1e-15);
    EXPECT_GE(dot(t - b, a - b), -1e-15);
    const Point2d prim[2] = {a, b};
    auto lum = unmix(prim, t, m[2]);
    ASSERT_TRUE(lum.ok()) << lum.error().message;
    EXPECT_NEAR((*lum)[0], parts[0][2], 1e-8);
    EXPECT_NEAR((*lum)[1], parts[1][2], 1e-8);
  }
  const Point2d prim[2] = {{0.2, 0.2}, {0.4, 0.4}};
  EXPECT_FALSE(unmix(prim, {0.3, 0.31}).ok());
  EXPECT_FALSE(unmix(prim, {0.5, 0.5}).ok());
  auto mid = unmix(prim, {0.3, 0.3}, 1.0);
  ASSERT_TRUE(mid.ok());
  // Equal X + Y + Z shares: luminances in the ratio of the y's.
  EXPECT_NEAR((*mid)[1] / (*mid)[0], 2.0, 1e-12);
  // Sums of XYZ are the mixture.
  const Triple a{0.1, 0.2, 0.3}, b{0.4, 0.5, 0.6};
  const Triple both[] = {a, b};
  const Triple s = mix(both);
  EXPECT_DOUBLE_EQ(s[0], 0.5);
  EXPECT_DOUBLE_EQ(s[2], 0.8999999999999999);
  EXPECT_FALSE(mix_xyy(std::vector<Triple>{{0.3, 0.0, 1.0}}).ok());
}

}  // namespace
