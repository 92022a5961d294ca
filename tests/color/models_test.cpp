// Colour models: the derived matrix against exact rationals, published reference values,
// closed forms for each model, and round trips through every pair of models.
#include <gmpxx.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>

#include "rastrum/color/models.hpp"
#include "support/splitmix.hpp"

namespace {

using namespace rastrum::color;

using SplitMix = rastrum::test_support::Rng;

void expect_near3(const Triple& got, const Triple& want, double tolerance) {
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(got[i], want[i], tolerance) << "channel " << i;
}

Triple to_triple(const Channels& c) {
  return {c[0], c[1], c[2]};
}

// The matrix derived again in exact rationals from the same decimal chromaticities.
TEST(ColorMatrix, MatchesTheExactRationalDerivation) {
  auto q = [](const char* s) { return mpq_class(s); };
  const mpq_class xs[3] = {q("64/100"), q("30/100"), q("15/100")};
  const mpq_class ys[3] = {q("33/100"), q("60/100"), q("6/100")};
  mpq_class p[3][3];
  for (int j = 0; j < 3; ++j) {
    p[0][j] = xs[j] / ys[j];
    p[1][j] = 1;
    p[2][j] = (1 - xs[j] - ys[j]) / ys[j];
  }
  const mpq_class xw = q("3127/10000"), yw = q("3290/10000");
  const mpq_class w[3] = {xw / yw, 1, (1 - xw - yw) / yw};
  // Solve p * s = w by Cramer's rule.
  auto det = [](mpq_class m[3][3]) {
    return mpq_class(m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                     m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                     m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]));
  };
  const mpq_class d = det(p);
  const Matrix3& m = linear_rgb_to_xyz_matrix();
  for (int j = 0; j < 3; ++j) {
    mpq_class pj[3][3];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c)
        pj[r][c] = c == j ? w[r] : p[r][c];
    const mpq_class s = det(pj) / d;
    for (int i = 0; i < 3; ++i)
      EXPECT_NEAR(m[i][j], mpq_class(p[i][j] * s).get_d(), 1e-15) << i << "," << j;
  }
  // The white is exactly the chromaticity's XYZ, and the inverse inverts.
  const Triple white = white_xyz();
  EXPECT_NEAR(white[0], mpq_class(w[0]).get_d(), 1e-15);
  EXPECT_NEAR(white[1], 1.0, 1e-15);
  EXPECT_NEAR(white[2], mpq_class(w[2]).get_d(), 1e-15);
  const Matrix3& inv = xyz_to_linear_rgb_matrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      double sum = 0;
      for (int k = 0; k < 3; ++k)
        sum += inv[i][k] * m[k][j];
      EXPECT_NEAR(sum, i == j ? 1.0 : 0.0, 1e-15);
    }
}

// IEC 61966-2-1 publishes the matrix rounded to four decimals and the D65 white as
// (0.9505, 1, 1.0890); the commonly quoted (0.95047, 1, 1.08883) differs in the fourth
// decimal of Z because it comes from slightly different chromaticities.
TEST(ColorMatrix, AgreesWithThePublishedFourDecimalMatrix) {
  const Matrix3 published = {
      {{0.4124, 0.3576, 0.1805}, {0.2126, 0.7152, 0.0722}, {0.0193, 0.1192, 0.9505}}};
  const Matrix3& m = linear_rgb_to_xyz_matrix();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(m[i][j], published[i][j], 6e-5) << i << "," << j;
  expect_near3(white_xyz(), {0.95047, 1.0, 1.08883}, 3e-4);
}

TEST(ColorTransfer, IsTheIecPiecewiseFunctionAndContinuous) {
  EXPECT_EQ(srgb_encode(0.0), 0.0);
  EXPECT_DOUBLE_EQ(srgb_encode(1.0), 1.0);
  EXPECT_DOUBLE_EQ(srgb_decode(1.0), 1.0);
  EXPECT_DOUBLE_EQ(srgb_encode(0.002), 12.92 * 0.002);
  EXPECT_DOUBLE_EQ(srgb_decode(0.5), std::pow(0.555 / 1.055, 2.4));
  // The two pieces meet at the threshold to within the standard's rounding.
  EXPECT_NEAR(12.92 * 0.0031308, 1.055 * std::pow(0.0031308, 1 / 2.4) - 0.055, 1e-7);
  // Odd extension outside [0, 1].
  EXPECT_DOUBLE_EQ(srgb_encode(-0.25), -srgb_encode(0.25));
  SplitMix rng{7};
  for (int i = 0; i < 10000; ++i) {
    const double v = rng.unit() * 1.4 - 0.2;
    EXPECT_NEAR(srgb_decode(srgb_encode(v)), v, 1e-15);
  }
}

// Lab of the sRGB primaries and secondaries. Sources: the `lab` crate's documented
// rgbs_to_labs example (red, magenta, cyan) and the commonly cited red (53.2408, 80.0925,
// 67.2032). Those use the white (0.95047, 1, 1.08883) and a matrix derived from it; the
// matrix here comes from (0.3127, 0.3290) itself, which moves them by up to 4e-3.
TEST(ColorLab, MatchesPublishedValues) {
  auto lab_of = [](Triple srgb) { return xyz_to_lab(linear_rgb_to_xyz(srgb_to_linear_rgb(srgb))); };
  expect_near3(lab_of({1, 0, 0}), {53.2408, 80.0925, 67.2032}, 5e-3);
  expect_near3(lab_of({1, 0, 1}), {60.322693, 98.23698, -60.827957}, 5e-3);
  expect_near3(lab_of({0, 1, 1}), {91.11428, -48.08274, -14.12958}, 5e-3);
  expect_near3(lab_of({1, 1, 1}), {100, 0, 0}, 1e-12);
  expect_near3(lab_of({0, 0, 0}), {0, 0, 0}, 1e-12);
  // MATLAB's lab2rgb documentation: Lab (70, 5, 10) is sRGB (0.7359, 0.6566, 0.6010).
  const Triple back = linear_rgb_to_srgb(xyz_to_linear_rgb(lab_to_xyz({70, 5, 10})));
  expect_near3(back, {0.7359, 0.6566, 0.6010}, 6e-5);
}

TEST(ColorLab, UsesTheCieConstantsAndIsContinuousAtTheKnee) {
  const double epsilon = 216.0 / 24389.0, kappa = 24389.0 / 27.0;
  const Triple w = white_xyz();
  // Below the knee L = kappa * Y exactly; above, 116 cbrt(Y) - 16.
  EXPECT_NEAR(xyz_to_lab({w[0] * 0.001, 0.001, w[2] * 0.001})[0], kappa * 0.001, 1e-12);
  EXPECT_NEAR(xyz_to_lab({w[0] * 0.2, 0.2, w[2] * 0.2})[0], 116 * std::cbrt(0.2) - 16, 1e-12);
  const double below = xyz_to_lab({0, epsilon * (1 - 1e-12), 0})[0];
  const double above = xyz_to_lab({0, epsilon * (1 + 1e-12), 0})[0];
  EXPECT_NEAR(below, 8.0, 1e-9);
  EXPECT_NEAR(above, 8.0, 1e-9);
}

TEST(ColorLuv, WhiteAndGreysHaveNoChromaAndRedIsPublished) {
  expect_near3(xyz_to_luv(white_xyz()), {100, 0, 0}, 1e-12);
  const Triple w = white_xyz();
  expect_near3(xyz_to_luv({w[0] * 0.3, 0.3, w[2] * 0.3}), {116 * std::cbrt(0.3) - 16, 0, 0}, 1e-12);
  expect_near3(xyz_to_luv({0, 0, 0}), {0, 0, 0}, 0);
  expect_near3(luv_to_xyz({0, 12, -7}), {0, 0, 0}, 0);
  // Luv of sRGB red, commonly cited as (53.2408, 175.0151, 37.7564) with the same white as
  // the Lab references above (hence the looser tolerance).
  expect_near3(xyz_to_luv(linear_rgb_to_xyz({1, 0, 0})), {53.2408, 175.0151, 37.7564}, 1.2e-2);
}

TEST(ColorXyy, ChromaticityOfWhiteAndBlack) {
  expect_near3(xyz_to_xyy(white_xyz()), {kWhiteX, kWhiteY, 1.0}, 1e-15);
  expect_near3(xyz_to_xyy({0, 0, 0}), {kWhiteX, kWhiteY, 0.0}, 0);
  expect_near3(xyy_to_xyz({0.3, 0.0, 0.5}), {0, 0, 0}, 0);
  // The primaries' chromaticities come back.
  expect_near3(xyz_to_xyy(linear_rgb_to_xyz({1, 0, 0})), {0.64, 0.33, 0.2126}, 1e-4);
  expect_near3(xyz_to_xyy(linear_rgb_to_xyz({0, 0, 2})), {0.15, 0.06, 2 * 0.0722}, 1e-4);
}

TEST(ColorHexcone, HsvAndHslClosedForms) {
  expect_near3(srgb_to_hsv({0.2, 0.4, 0.6}), {210, 2.0 / 3.0, 0.6}, 1e-12);
  expect_near3(srgb_to_hsl({0.2, 0.4, 0.6}), {210, 0.5, 0.4}, 1e-12);
  expect_near3(srgb_to_hsv({1, 0, 0}), {0, 1, 1}, 0);
  expect_near3(srgb_to_hsv({1, 1, 0}), {60, 1, 1}, 0);
  expect_near3(srgb_to_hsv({0, 1, 0}), {120, 1, 1}, 0);
  expect_near3(srgb_to_hsv({0, 0, 1}), {240, 1, 1}, 0);
  expect_near3(srgb_to_hsv({1, 0, 1}), {300, 1, 1}, 0);
  expect_near3(srgb_to_hsv({1, 0, 1e-9}), {360 - 6e-8, 1, 1}, 1e-9);
  // Greys: hue 0, saturation 0.
  expect_near3(srgb_to_hsv({0.3, 0.3, 0.3}), {0, 0, 0.3}, 0);
  expect_near3(srgb_to_hsl({0.3, 0.3, 0.3}), {0, 0, 0.3}, 0);
  expect_near3(srgb_to_hsl({1, 1, 1}), {0, 0, 1}, 0);
  // Hue wraps: 360 and -120 are 0 and 240.
  expect_near3(hsv_to_srgb({360, 1, 1}), {1, 0, 0}, 1e-15);
  expect_near3(hsv_to_srgb({-120, 1, 1}), {0, 0, 1}, 1e-15);
  expect_near3(hsl_to_srgb({120, 1, 0.5}), {0, 1, 0}, 1e-15);
}

TEST(ColorPrinting, CmyAndTheNotesCmykRule) {
  expect_near3(srgb_to_cmy({0.8, 0.5, 0.2}), {0.2, 0.5, 0.8}, 1e-15);
  const auto cmyk = cmy_to_cmyk({0.2, 0.5, 0.8});
  EXPECT_DOUBLE_EQ(cmyk[3], 0.2);
  EXPECT_DOUBLE_EQ(cmyk[0], 0.0);
  EXPECT_DOUBLE_EQ(cmyk[1], 0.3);
  EXPECT_DOUBLE_EQ(cmyk[2], 0.8 - 0.2);
  // Black is all K.
  const auto black = cmy_to_cmyk(srgb_to_cmy({0, 0, 0}));
  EXPECT_EQ(black, (std::array<double, 4>{0, 0, 0, 1}));
  expect_near3(cmyk_to_cmy({0, 0.3, 0.6, 0.2}), {0.2, 0.5, 0.8}, 1e-15);
}

TEST(ColorVideo, YiqAndYuvClosedForms) {
  expect_near3(srgb_to_yiq({1, 0, 0}), {0.299, 0.596, 0.211}, 1e-15);
  expect_near3(srgb_to_yiq({0, 1, 0}), {0.587, -0.274, -0.523}, 1e-15);
  expect_near3(srgb_to_yiq({0.4, 0.4, 0.4}), {0.4, 0, 0}, 1e-15);
  expect_near3(srgb_to_yuv({1, 1, 1}), {1, 0, 0}, 1e-15);
  expect_near3(srgb_to_yuv({1, 0, 0}), {0.299, -0.492 * 0.299, 0.877 * 0.701}, 1e-15);
  expect_near3(srgb_to_yuv({0, 0, 1}), {0.114, 0.492 * 0.886, -0.877 * 0.114}, 1e-15);
  SplitMix rng{11};
  for (int i = 0; i < 1000; ++i) {
    const Triple s{rng.unit(), rng.unit(), rng.unit()};
    expect_near3(yiq_to_srgb(srgb_to_yiq(s)), s, 1e-14);
    expect_near3(yuv_to_srgb(srgb_to_yuv(s)), s, 1e-14);
  }
}

TEST(ColorModels, NamesParseBack) {
  for (Model m : kAllModels) {
    ASSERT_TRUE(parse_model(model_name(m)).has_value());
    EXPECT_EQ(*parse_model(model_name(m)), m);
    EXPECT_EQ(channel_count(m), m == Model::cmyk ? 4 : 3);
  }
  EXPECT_FALSE(parse_model("rgb").has_value());
  EXPECT_FALSE(parse_model("").has_value());
}

// Every ordered pair: sRGB -> A -> B -> sRGB returns the colour, over seeded samples of the
// cube plus its corners and greys (where hue is undefined).
TEST(ColorConvert, EveryPairRoundTrips) {
  SplitMix rng{2024};
  std::vector<Triple> samples;
  for (int corner = 0; corner < 8; ++corner)
    samples.push_back({double(corner & 1), double((corner >> 1) & 1), double(corner >> 2)});
  for (double g : {0.0, 0.001, 0.5, 1.0})
    samples.push_back({g, g, g});
  for (int i = 0; i < 1500; ++i)
    samples.push_back({rng.unit(), rng.unit(), rng.unit()});
  int checked = 0;
  for (const Triple& s : samples)
    for (Model a : kAllModels) {
      auto in_a = convert(Model::srgb, a, {s[0], s[1], s[2], 0});
      ASSERT_TRUE(in_a.ok());
      for (Model b : kAllModels) {
        auto in_b = convert(a, b, *in_a);
        ASSERT_TRUE(in_b.ok()) << model_name(a) << "->" << model_name(b);
        auto back = convert(b, Model::srgb, *in_b);
        ASSERT_TRUE(back.ok());
        for (int i = 0; i < 3; ++i)
          ASSERT_NEAR((*back)[i], s[i], 1e-9)
              << model_name(a) << "->" << model_name(b) << " channel " << i;
        ++checked;
      }
    }
  EXPECT_EQ(checked, int(samples.size()) * 144);
}

TEST(ColorConvert, ExtendedRangeIsAllowed) {
  auto lin = convert(Model::srgb, Model::linear_rgb, {1.2, -0.1, 0.5, 0});
  ASSERT_TRUE(lin.ok());
  EXPECT_GT((*lin)[0], 1.0);
  EXPECT_LT((*lin)[1], 0.0);
  auto back = convert(Model::linear_rgb, Model::srgb, *lin);
  ASSERT_TRUE(back.ok());
  expect_near3(to_triple(*back), {1.2, -0.1, 0.5}, 1e-14);
}

TEST(ColorConvert, NonFiniteInputIsAnError) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (Model m : kAllModels) {
    EXPECT_FALSE(convert(m, Model::lab, {nan, 0, 0, 0}).ok());
    EXPECT_FALSE(convert(m, Model::lab, {0, 0, inf, 0}).ok());
  }
  auto e = convert(Model::cmyk, Model::srgb, {0, 0, 0, nan});
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("channel 4"), std::string::npos);
  // The fourth channel is ignored for three-channel models.
  EXPECT_TRUE(convert(Model::srgb, Model::lab, {0, 0, 0, nan}).ok());
  // Luv with v' = 0 (u, v far from the white) has no finite XYZ.
  const Triple w = white_xyz();
  const double vn = 9 * w[1] / (w[0] + 15 * w[1] + 3 * w[2]);
  EXPECT_FALSE(convert(Model::luv, Model::xyz, {50, 0, -13 * 50 * vn, 0}).ok());
}

}  // namespace
