// The model: presets, contraction factors against closed forms and numeric eigenvalues,
// the checks, the weights and the selection table, bounds, fitting and the JSON form.
#include "rastrum/fractal/ifs.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numeric>

#include "rastrum/raster/polygon.hpp"
#include "support/splitmix.hpp"

namespace rastrum::fractal {
namespace {

using test_support::Rng;

// sqrt of the largest eigenvalue of A^T A, from the characteristic polynomial.
double largest_singular_value(double a, double b, double c, double d) {
  const double p = a * a + c * c, q = a * b + c * d, r = b * b + d * d;  // A^T A = [[p q][q r]]
  const double mean = 0.5 * (p + r);
  const double radius = std::sqrt(0.25 * (p - r) * (p - r) + q * q);
  return std::sqrt(mean + radius);
}

TEST(ContractionFactor, RotationTimesScaleIsTheScale) {
  Rng rng{7};
  for (int n = 0; n < 5000; ++n) {
    const double s = rng.uniform(0, 3), angle = rng.uniform(-10, 10);
    const double c = s * std::cos(angle), t = s * std::sin(angle);
    EXPECT_NEAR(contraction_factor(Mat3::affine(c, -t, rng.uniform(-5, 5), t, c, 1)), s,
                1e-12 * (1 + s));
    // A reflection keeps it too.
    EXPECT_NEAR(contraction_factor(Mat3::affine(c, t, 0, t, -c, 0)), s, 1e-12 * (1 + s));
  }
}

TEST(ContractionFactor, MatchesEigenvaluesOfATransposeA) {
  Rng rng{8};
  for (int n = 0; n < 20000; ++n) {
    const double a = rng.uniform(-2, 2), b = rng.uniform(-2, 2), c = rng.uniform(-2, 2),
                 d = rng.uniform(-2, 2);
    const double expected = largest_singular_value(a, b, c, d);
    EXPECT_NEAR(contraction_factor(Mat3::affine(a, b, 0, c, d, 0)), expected,
                1e-12 * (1 + expected));
  }
}

TEST(ContractionFactor, ShearsAndDiagonals) {
  // Shear [[1 k][0 1]]: the largest singular value is (k + sqrt(k^2 + 4)) / 2.
  for (double k : {0.0, 0.1, 0.5, 1.0, 3.0})
    EXPECT_NEAR(contraction_factor(Mat3::affine(1, k, 0, 0, 1, 0)), (k + std::sqrt(k * k + 4)) / 2,
                1e-14);
  EXPECT_DOUBLE_EQ(contraction_factor(Mat3::affine(0.3, 0, 0, 0, -0.7, 0)), 0.7);
  EXPECT_DOUBLE_EQ(contraction_factor(Mat3::affine(0, 0, 5, 0, 0, 5)), 0.0);
  // A map onto a line (the fern's stem) still contracts.
  EXPECT_DOUBLE_EQ(contraction_factor(Mat3::affine(0, 0, 0, 0, 0.16, 0)), 0.16);
}

TEST(Presets, LoadAndAreContractive) {
  const std::vector<std::string> names = ifs_preset_names();
  EXPECT_EQ(names.size(), 6u);
  for (const std::string& name : names) {
    auto ifs = ifs_preset(name);
    ASSERT_TRUE(ifs.ok()) << name;
    EXPECT_TRUE(check_contractive(*ifs).ok()) << name << ": " << check_contractive(*ifs).message();
  }
  const Ifs koch = *ifs_preset("koch");
  EXPECT_EQ(koch.maps.size(), 4u);
  for (const IfsMap& m : koch.maps)
    EXPECT_NEAR(contraction_factor(m.transform), 1.0 / 3, 1e-15);
  for (const char* name : {"dragon", "levy"}) {
    const Ifs curve = *ifs_preset(name);
    ASSERT_EQ(curve.maps.size(), 2u);
    for (const IfsMap& m : curve.maps)
      EXPECT_NEAR(contraction_factor(m.transform), std::sqrt(0.5), 1e-15);
  }
  auto fern = ifs_preset("fern");
  ASSERT_EQ(fern->maps.size(), 4u);
  EXPECT_EQ(*fern->maps[0].probability, 0.01);
  EXPECT_EQ(*fern->maps[1].probability, 0.85);
  auto unknown = ifs_preset("mandelbrot");
  ASSERT_FALSE(unknown.ok());
  EXPECT_NE(unknown.error().message.find("unknown preset 'mandelbrot'"), std::string::npos);
}

TEST(Presets, CurvesJoinTheirEnds) {
  // The dragon, Levy and Koch curves run from (0, 0) to (1, 0): the first map fixes the start,
  // the last the end.
  for (const char* name : {"dragon", "levy", "koch"}) {
    const Ifs ifs = *ifs_preset(name);
    const Point2d start = fixed_point(ifs.maps.front().transform);
    EXPECT_NEAR(start.x, 0, 1e-15) << name;
    EXPECT_NEAR(start.y, 0, 1e-15) << name;
    const Point2d end = ifs.maps.back().transform.apply(Point2d{1, 0});
    EXPECT_NEAR(std::fabs(end.x - 1) + std::fabs(end.y), name == std::string("dragon") ? 1 : 0,
                1e-15)
        << name;
  }
}

TEST(Check, RejectsNonContractiveMapsByNumber) {
  Ifs ifs = *ifs_preset("sierpinski");
  ifs.maps[2].transform = Mat3::affine(1.25, 0, 0, 0, 0.5, 0);
  const Status s = check_contractive(ifs);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "map 2 is not contractive: it stretches distances by up to 1.25");
  ifs.maps[2].transform = Mat3::affine(0, -1, 0, 1, 0, 0);  // a rotation: factor exactly 1
  EXPECT_FALSE(check_contractive(ifs).ok());
}

TEST(Check, RejectsEmptyNonFiniteAndBadProbabilities) {
  EXPECT_EQ(check_contractive(Ifs{}).message(), "the system has no maps");
  Ifs ifs = *ifs_preset("sierpinski");
  ifs.maps[1].transform.m[0][2] = std::nan("");
  EXPECT_EQ(check_contractive(ifs).message(), "map 1 has a non-finite entry");
  ifs = *ifs_preset("sierpinski");
  ifs.maps[0].probability = -0.5;
  EXPECT_NE(check_contractive(ifs).message().find("map 0 has probability -0.5"), std::string::npos);
  for (IfsMap& m : ifs.maps)
    m.probability = 0;
  EXPECT_EQ(check_contractive(ifs).message(), "the probabilities sum to 0");
  ifs = *ifs_preset("sierpinski");
  ifs.condensation.push_back({{0, 0}, {1, 1}});
  EXPECT_EQ(check_contractive(ifs).message(), "condensation polygon 0 has fewer than 3 points");
}

TEST(Weights, AreaIsDeterminantWithAFloorAndProbabilitiesWin) {
  const Ifs tree = *ifs_preset("tree");
  const auto p = map_probabilities(tree, MapWeights::area);
  ASSERT_TRUE(p.ok());
  const double dets[] = {0, 2 * 0.42 * 0.42, 2 * 0.42 * 0.42, 0.01};
  const double mean = (dets[0] + dets[1] + dets[2] + dets[3]) / 4;
  double w[4], total = 0;
  for (int k = 0; k < 4; ++k)
    total += w[k] = std::max(dets[k], kAreaWeightFloor * mean);
  for (int k = 0; k < 4; ++k)
    EXPECT_NEAR((*p)[k], w[k] / total, 1e-15);
  const auto equal = map_probabilities(tree, MapWeights::equal);
  for (double v : *equal)
    EXPECT_DOUBLE_EQ(v, 0.25);
  const auto fern = map_probabilities(*ifs_preset("fern"), MapWeights::equal);
  EXPECT_NEAR((*fern)[1], 0.85, 1e-15);
}

// Pixels of a scan-converted polygon (the raster module's fill).
std::int64_t pixel_count(const std::vector<Point2d>& polygon) {
  std::int64_t n = 0;
  const raster::Contour contour = polygon;
  const Status s = raster::scan_polygon(
      std::span<const raster::Contour>(&contour, 1), PixelRect{-2000, -2000, 2000, 2000},
      raster::PolygonOptions{}, [&n](raster::Span span) { n += span.x1 - span.x0; });
  EXPECT_TRUE(s.ok());
  return n;
}

TEST(Weights, DeterminantIsTheAreaFactor) {
  // The area weight's premise, measured: a 300 x 300 square and its image under a random
  // affine map, both filled; the pixel counts differ by the factor |det|, up to the
  // boundary pixels (at most the perimeter plus a few).
  Rng rng{21};
  constexpr double kSide = 300;
  const std::vector<Point2d> square = {{0, 0}, {kSide, 0}, {kSide, kSide}, {0, kSide}};
  const double square_pixels = double(pixel_count(square));
  EXPECT_NEAR(square_pixels, kSide * kSide, 4 * kSide + 4);
  for (int n = 0; n < 200; ++n) {
    const Mat3 m = Mat3::affine(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-50, 50),
                                rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-50, 50));
    const double det = std::fabs(m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0));
    std::vector<Point2d> image;
    for (Point2d p : square)
      image.push_back(m.apply(p));
    const double perimeter =
        2 * kSide * (std::hypot(m(0, 0), m(1, 0)) + std::hypot(m(0, 1), m(1, 1)));
    EXPECT_NEAR(double(pixel_count(image)), det * square_pixels, perimeter + det * (4 * kSide) + 8);
  }
}

// Chi-square over many draws: the selection table picks map k with its probability.
void expect_frequencies(const std::vector<double>& p, std::uint64_t seed) {
  auto selector = make_selector(p);
  ASSERT_TRUE(selector.ok());
  std::vector<double> seen(p.size(), 0);
  Rng rng{seed};
  constexpr int kDraws = 400000;
  for (int n = 0; n < kDraws; ++n)
    ++seen[selector->select(std::uint32_t(rng.next()))];
  double chi2 = 0;
  int dof = -1;
  for (std::size_t k = 0; k < p.size(); ++k) {
    if (p[k] == 0) {
      EXPECT_EQ(seen[k], 0);
      continue;
    }
    const double expected = p[k] * kDraws;
    chi2 += (seen[k] - expected) * (seen[k] - expected) / expected;
    ++dof;
  }
  // Far above the 99.99th percentile for these few degrees of freedom.
  EXPECT_LT(chi2, 25.0 + 4.0 * std::max(dof, 1));
}

TEST(Selector, FrequenciesMatchProbabilities) {
  expect_frequencies(*map_probabilities(*ifs_preset("fern"), MapWeights::area), 1);
  expect_frequencies(*map_probabilities(*ifs_preset("tree"), MapWeights::area), 2);
  expect_frequencies(*map_probabilities(*ifs_preset("koch"), MapWeights::equal), 3);
  expect_frequencies({0.2, 0, 0.8}, 4);
}

TEST(Selector, ThresholdsAreExactIntervals) {
  auto s = make_selector(std::vector<double>{0.25, 0.25, 0.5});
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->thresholds,
            (std::vector<std::uint64_t>{1u << 30, 1u << 31, std::uint64_t(1) << 32}));
  EXPECT_EQ(s->select(0), 0u);
  EXPECT_EQ(s->select((1u << 30) - 1), 0u);
  EXPECT_EQ(s->select(1u << 30), 1u);
  EXPECT_EQ(s->select(1u << 31), 2u);
  EXPECT_EQ(s->select(0xFFFFFFFFu), 2u);
  EXPECT_FALSE(make_selector(std::vector<double>{0, 0}).ok());
}

TEST(Bounds, HoldAndHugAnOrbit) {
  // An orbit of the chaos game, run here with its own generator, lies in the box and
  // reaches close to each of its sides.
  Rng rng{11};
  for (const std::string& name : ifs_preset_names()) {
    const Ifs ifs = *ifs_preset(name);
    auto box = attractor_bounds(ifs);
    ASSERT_TRUE(box.ok());
    const double size = std::max(box->width(), box->height());
    const std::vector<double> weights = *map_probabilities(ifs, MapWeights::equal);
    Point2d p = fixed_point(ifs.maps[0].transform);
    std::vector<Point2d> orbit;
    for (int n = 0; n < 300000; ++n) {
      double u = rng.unit();
      std::size_t k = 0;
      while (k + 1 < weights.size() && u >= weights[k])
        u -= weights[k++];
      p = ifs.maps[k].transform.apply(p);
      orbit.push_back(p);
      EXPECT_GE(p.x, box->xmin - 1e-12 * size);
      EXPECT_LE(p.x, box->xmax + 1e-12 * size);
      EXPECT_GE(p.y, box->ymin - 1e-12 * size);
      EXPECT_LE(p.y, box->ymax + 1e-12 * size);
    }
    const Box seen = sample_bounds(orbit, 0);
    EXPECT_LT(seen.xmin - box->xmin, 0.01 * size) << name;
    EXPECT_LT(box->xmax - seen.xmax, 0.01 * size) << name;
    EXPECT_LT(seen.ymin - box->ymin, 0.01 * size) << name;
    EXPECT_LT(box->ymax - seen.ymax, 0.01 * size) << name;
  }
  // The Sierpinski triangle's box is exactly its own.
  auto box = attractor_bounds(*ifs_preset("sierpinski"));
  EXPECT_NEAR(box->xmin, 0, 1e-12);
  EXPECT_NEAR(box->xmax, 1, 1e-12);
  EXPECT_NEAR(box->ymin, 0, 1e-12);
  EXPECT_NEAR(box->ymax, std::sqrt(3.0) / 2, 1e-12);
}

TEST(Fit, KeepsAspectAndCentres) {
  auto r = fit(Box{0, 0, 2, 1}, 100, 100, {0, 0, 99, 99});
  ASSERT_TRUE(r.ok());
  const Point2d lo = r->to_pixel.apply(Point2d{0, 0}), hi = r->to_pixel.apply(Point2d{2, 1});
  EXPECT_DOUBLE_EQ(lo.x, 0);
  EXPECT_DOUBLE_EQ(hi.x, 99);
  EXPECT_DOUBLE_EQ(0.5 * (lo.y + hi.y), 49.5);
  EXPECT_DOUBLE_EQ(hi.y - lo.y, 49.5);
  EXPECT_FALSE(fit(Box{0, 0, 1, 1}, 0, 10, {0, 0, 9, 9}).ok());
  EXPECT_FALSE(fit(Box{0, 0, 1, 1}, 10, 10, {5, 0, 5, 9}).ok());
}

TEST(Json, MapsPresetAndRenderingKeys) {
  auto spec = parse_ifs_spec(R"({"maps": [{"matrix": [0.5, 0, 0, 0, 0.5, 0], "probability": 0.3},
      {"matrix": [0.5, 0, 0.5, 0, 0.5, 0]}], "points": 1000, "method": "deterministic",
      "weights": "equal", "color": "#ff000080", "region": [1, 2, 30, 40], "seed": 9})");
  ASSERT_TRUE(spec.ok()) << spec.error().message;
  EXPECT_EQ(spec->ifs.maps.size(), 2u);
  EXPECT_EQ(*spec->ifs.maps[0].probability, 0.3);
  EXPECT_FALSE(spec->ifs.maps[1].probability.has_value());
  EXPECT_EQ(spec->ifs.maps[1].transform, Mat3::affine(0.5, 0, 0.5, 0, 0.5, 0));
  EXPECT_EQ(*spec->points, 1000u);
  EXPECT_EQ(*spec->method, "deterministic");
  EXPECT_EQ(*spec->weights, MapWeights::equal);
  EXPECT_EQ(*spec->color, (std::array<std::uint8_t, 4>{255, 0, 0, 128}));
  EXPECT_EQ(*spec->seed, 9u);
  auto fern = parse_ifs_json(R"({"preset": "fern"})");
  ASSERT_TRUE(fern.ok());
  EXPECT_EQ(fern->maps.size(), 4u);
}

TEST(Json, ErrorsNameThePlace) {
  auto message = [](const char* text) {
    auto r = parse_ifs_json(text);
    return r.ok() ? std::string("(accepted)") : r.error().message;
  };
  EXPECT_EQ(message(R"({"maps": [{"matrix": [0.5,0,0,0,0.5,0]}, {"matrix": [0.5,0,0,0,0.5,0]},
      {"matrix": [1,2,3,4,5]}]})"),
            "maps[2].matrix: expected 6 numbers, got [1,2,3,4,5]");
  // A number beyond the range of a double is an error, not an exception.
  EXPECT_NE(message(R"({"maps": [{"matrix": [0.5,0,0,1e9995,0.5,0]}]})").find("too large"),
            std::string::npos);
  EXPECT_EQ(message(R"({"maps": [{"matrix": [0.5,0,0,0,"x",0]}]})"),
            "maps[0].matrix[4]: expected a number, got \"x\"");
  EXPECT_EQ(message(R"({"maps": [{"matrix": [2,0,0,0,0.5,0]}]})"),
            "maps[0].matrix: not contractive: it stretches distances by up to 2");
  EXPECT_EQ(message(R"({"maps": [{"matrix": [0.5,0,0,0,0.5,0], "probability": -1}]})"),
            "maps[0].probability: expected a number >= 0, got -1");
  EXPECT_EQ(message(R"({"maps": [{"matrix": [0.5,0,0,0,0.5,0], "weight": 1}]})"),
            "maps[0].weight: unknown key (known: matrix, probability)");
  EXPECT_EQ(message(R"({"maps": []})"), "maps: expected a non-empty array of maps");
  EXPECT_EQ(message(R"({"preset": "fern", "speed": 1})").substr(0, 20), "speed: unknown key (");
  EXPECT_EQ(message(R"({"preset": "ferns"})").substr(0, 32), "preset: unknown preset 'ferns' (");
  EXPECT_EQ(message(R"({"maps": [{"matrix": [0.5,0,0,0,0.5,0], "probability": 0}]})"),
            "the probabilities sum to 0");
  EXPECT_EQ(message("{\"maps\": ["), "invalid JSON at byte 11");
  EXPECT_EQ(
      message(
          R"({"preset": "fern", "condensation": [{"type": "polygon", "points": [[0,0],[1,0],[1]]}]})"),
      "condensation[0].points[2]: expected 2 numbers, got [1]");
}

}  // namespace
}  // namespace rastrum::fractal
