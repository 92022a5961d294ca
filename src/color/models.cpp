#include "rastrum/color/models.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace rastrum::color {
namespace {

// XYZ (with Y = 1) of chromaticity (x, y).
constexpr Triple xyz_of_chromaticity(double x, double y) {
  return {x / y, 1.0, (1.0 - x - y) / y};
}

// Columns are the primaries' XYZ, scaled so that RGB (1, 1, 1) lands on the white.
constexpr Matrix3 derive_rgb_to_xyz() {
  const Triple r = xyz_of_chromaticity(0.64, 0.33);
  const Triple g = xyz_of_chromaticity(0.30, 0.60);
  const Triple b = xyz_of_chromaticity(0.15, 0.06);
  const Matrix3 primaries = {{{r[0], g[0], b[0]}, {r[1], g[1], b[1]}, {r[2], g[2], b[2]}}};
  const Triple scale = multiply(inverse(primaries), xyz_of_chromaticity(kWhiteX, kWhiteY));
  Matrix3 m{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      m[i][j] = primaries[i][j] * scale[j];
  return m;
}

constexpr Matrix3 kRgbToXyz = derive_rgb_to_xyz();
constexpr Matrix3 kXyzToRgb = inverse(kRgbToXyz);
constexpr Triple kWhite = multiply(kRgbToXyz, {1.0, 1.0, 1.0});

// CIE 1976 constants, exact rationals as the CIE now states them.
constexpr double kEpsilon = 216.0 / 24389.0;
constexpr double kKappa = 24389.0 / 27.0;

constexpr Matrix3 kRgbToYiq = {
    {{0.299, 0.587, 0.114}, {0.596, -0.274, -0.322}, {0.211, -0.523, 0.312}}};
constexpr Matrix3 kYiqToRgb = inverse(kRgbToYiq);

constexpr double kLumaR = 0.299, kLumaG = 0.587, kLumaB = 0.114;
constexpr double kUScale = 0.492, kVScale = 0.877;

double lab_f(double t) {
  return t > kEpsilon ? std::cbrt(t) : (kKappa * t + 16.0) / 116.0;
}
double lab_f_inverse(double f) {
  const double cube = f * f * f;
  return cube > kEpsilon ? cube : (116.0 * f - 16.0) / kKappa;
}
double lightness_of(double relative_y) {
  return 116.0 * lab_f(relative_y) - 16.0;
}
double relative_y_of(double lightness) {
  if (lightness > kKappa * kEpsilon) {
    const double f = (lightness + 16.0) / 116.0;
    return f * f * f;
  }
  return lightness / kKappa;
}

// u', v' of CIE 1976 UCS; false for black (zero denominator).
bool uv_prime(const Triple& xyz, double& u, double& v) {
  const double d = xyz[0] + 15.0 * xyz[1] + 3.0 * xyz[2];
  if (d == 0.0) return false;
  u = 4.0 * xyz[0] / d;
  v = 9.0 * xyz[1] / d;
  return true;
}

double normalized_hue(double h) {
  h = std::fmod(h, 360.0);
  if (h < 0.0) h += 360.0;
  return h >= 360.0 ? 0.0 : h;
}

// Hue (degrees) of an RGB triple with the given max and chroma (> 0).
double hue_of(const Triple& c, double max, double chroma) {
  double h;
  if (max == c[0])
    h = (c[1] - c[2]) / chroma;
  else if (max == c[1])
    h = (c[2] - c[0]) / chroma + 2.0;
  else
    h = (c[0] - c[1]) / chroma + 4.0;
  return normalized_hue(60.0 * h);
}

// RGB of hue h with chroma c, before adding the grey offset m.
Triple hue_chroma_to_rgb(double hue, double chroma, double offset) {
  const double hp = normalized_hue(hue) / 60.0;
  const double x = chroma * (1.0 - std::fabs(std::fmod(hp, 2.0) - 1.0));
  const int sector = std::min(5, static_cast<int>(hp));
  Triple rgb{};
  switch (sector) {
    case 0:
      rgb = {chroma, x, 0.0};
      break;
    case 1:
      rgb = {x, chroma, 0.0};
      break;
    case 2:
      rgb = {0.0, chroma, x};
      break;
    case 3:
      rgb = {0.0, x, chroma};
      break;
    case 4:
      rgb = {x, 0.0, chroma};
      break;
    default:
      rgb = {chroma, 0.0, x};
      break;
  }
  return {rgb[0] + offset, rgb[1] + offset, rgb[2] + offset};
}

Triple first_three(const Channels& c) {
  return {c[0], c[1], c[2]};
}

}  // namespace

const Matrix3& linear_rgb_to_xyz_matrix() {
  return kRgbToXyz;
}
const Matrix3& xyz_to_linear_rgb_matrix() {
  return kXyzToRgb;
}
Triple white_xyz() {
  return kWhite;
}

double srgb_encode(double linear) {
  const double a = std::fabs(linear);
  const double e = a <= 0.0031308 ? 12.92 * a : 1.055 * std::pow(a, 1.0 / 2.4) - 0.055;
  return std::copysign(e, linear);
}
double srgb_decode(double encoded) {
  const double a = std::fabs(encoded);
  const double l = a <= 0.04045 ? a / 12.92 : std::pow((a + 0.055) / 1.055, 2.4);
  return std::copysign(l, encoded);
}

Triple srgb_to_linear_rgb(const Triple& s) {
  return {srgb_decode(s[0]), srgb_decode(s[1]), srgb_decode(s[2])};
}
Triple linear_rgb_to_srgb(const Triple& l) {
  return {srgb_encode(l[0]), srgb_encode(l[1]), srgb_encode(l[2])};
}
Triple linear_rgb_to_xyz(const Triple& linear) {
  return multiply(kRgbToXyz, linear);
}
Triple xyz_to_linear_rgb(const Triple& xyz) {
  return multiply(kXyzToRgb, xyz);
}

Triple xyz_to_xyy(const Triple& xyz) {
  const double sum = xyz[0] + xyz[1] + xyz[2];
  if (sum == 0.0) return {kWhiteX, kWhiteY, xyz[1]};
  return {xyz[0] / sum, xyz[1] / sum, xyz[1]};
}
Triple xyy_to_xyz(const Triple& xyy) {
  if (xyy[1] == 0.0) return {0.0, 0.0, 0.0};
  const double scale = xyy[2] / xyy[1];
  return {xyy[0] * scale, xyy[2], (1.0 - xyy[0] - xyy[1]) * scale};
}

Triple xyz_to_lab(const Triple& xyz) {
  const double fx = lab_f(xyz[0] / kWhite[0]);
  const double fy = lab_f(xyz[1] / kWhite[1]);
  const double fz = lab_f(xyz[2] / kWhite[2]);
  return {116.0 * fy - 16.0, 500.0 * (fx - fy), 200.0 * (fy - fz)};
}
Triple lab_to_xyz(const Triple& lab) {
  const double fy = (lab[0] + 16.0) / 116.0;
  const double fx = fy + lab[1] / 500.0;
  const double fz = fy - lab[2] / 200.0;
  return {kWhite[0] * lab_f_inverse(fx), kWhite[1] * relative_y_of(lab[0]),
          kWhite[2] * lab_f_inverse(fz)};
}

Triple xyz_to_luv(const Triple& xyz) {
  const double lightness = lightness_of(xyz[1] / kWhite[1]);
  double u = 0, v = 0, un = 0, vn = 0;
  uv_prime(kWhite, un, vn);
  if (!uv_prime(xyz, u, v)) return {lightness, 0.0, 0.0};
  return {lightness, 13.0 * lightness * (u - un), 13.0 * lightness * (v - vn)};
}
Triple luv_to_xyz(const Triple& luv) {
  if (luv[0] == 0.0) return {0.0, 0.0, 0.0};
  double un = 0, vn = 0;
  uv_prime(kWhite, un, vn);
  const double u = luv[1] / (13.0 * luv[0]) + un;
  const double v = luv[2] / (13.0 * luv[0]) + vn;
  const double y = kWhite[1] * relative_y_of(luv[0]);
  return {y * 9.0 * u / (4.0 * v), y, y * (12.0 - 3.0 * u - 20.0 * v) / (4.0 * v)};
}

Triple srgb_to_hsv(const Triple& s) {
  const double max = std::max({s[0], s[1], s[2]});
  const double chroma = max - std::min({s[0], s[1], s[2]});
  if (chroma == 0.0) return {0.0, 0.0, max};
  return {hue_of(s, max, chroma), chroma / max, max};
}
Triple hsv_to_srgb(const Triple& hsv) {
  const double chroma = hsv[2] * hsv[1];
  return hue_chroma_to_rgb(hsv[0], chroma, hsv[2] - chroma);
}
Triple srgb_to_hsl(const Triple& s) {
  const double max = std::max({s[0], s[1], s[2]});
  const double min = std::min({s[0], s[1], s[2]});
  const double chroma = max - min;
  const double lightness = (max + min) / 2.0;
  if (chroma == 0.0) return {0.0, 0.0, lightness};
  return {hue_of(s, max, chroma), chroma / (1.0 - std::fabs(2.0 * lightness - 1.0)), lightness};
}
Triple hsl_to_srgb(const Triple& hsl) {
  const double chroma = (1.0 - std::fabs(2.0 * hsl[2] - 1.0)) * hsl[1];
  return hue_chroma_to_rgb(hsl[0], chroma, hsl[2] - chroma / 2.0);
}

Triple srgb_to_cmy(const Triple& s) {
  return {1.0 - s[0], 1.0 - s[1], 1.0 - s[2]};
}
Triple cmy_to_srgb(const Triple& cmy) {
  return {1.0 - cmy[0], 1.0 - cmy[1], 1.0 - cmy[2]};
}
std::array<double, 4> cmy_to_cmyk(const Triple& cmy) {
  const double k = std::min({cmy[0], cmy[1], cmy[2]});
  return {cmy[0] - k, cmy[1] - k, cmy[2] - k, k};
}
Triple cmyk_to_cmy(const std::array<double, 4>& cmyk) {
  return {cmyk[0] + cmyk[3], cmyk[1] + cmyk[3], cmyk[2] + cmyk[3]};
}

Triple srgb_to_yiq(const Triple& s) {
  return multiply(kRgbToYiq, s);
}
Triple yiq_to_srgb(const Triple& yiq) {
  return multiply(kYiqToRgb, yiq);
}
Triple srgb_to_yuv(const Triple& s) {
  const double y = kLumaR * s[0] + kLumaG * s[1] + kLumaB * s[2];
  return {y, kUScale * (s[2] - y), kVScale * (s[0] - y)};
}
Triple yuv_to_srgb(const Triple& yuv) {
  const double r = yuv[0] + yuv[2] / kVScale;
  const double b = yuv[0] + yuv[1] / kUScale;
  return {r, (yuv[0] - kLumaR * r - kLumaB * b) / kLumaG, b};
}

std::string_view model_name(Model model) {
  switch (model) {
    case Model::srgb:
      return "srgb";
    case Model::linear_rgb:
      return "linear-rgb";
    case Model::xyz:
      return "xyz";
    case Model::xyy:
      return "xyy";
    case Model::lab:
      return "lab";
    case Model::luv:
      return "luv";
    case Model::hsv:
      return "hsv";
    case Model::hsl:
      return "hsl";
    case Model::cmy:
      return "cmy";
    case Model::cmyk:
      return "cmyk";
    case Model::yiq:
      return "yiq";
    case Model::yuv:
      return "yuv";
  }
  return "";
}

std::optional<Model> parse_model(std::string_view name) {
  for (Model m : kAllModels)
    if (model_name(m) == name) return m;
  return std::nullopt;
}

int channel_count(Model model) {
  return model == Model::cmyk ? 4 : 3;
}

Result<Triple> to_linear_rgb(Model from, const Channels& value) {
  for (int i = 0; i < channel_count(from); ++i)
    if (!std::isfinite(value[i]))
      return make_error(std::string(model_name(from)) + " channel " + std::to_string(i + 1) +
                        " is not a finite number");
  const Triple v = first_three(value);
  switch (from) {
    case Model::srgb:
      return srgb_to_linear_rgb(v);
    case Model::linear_rgb:
      return v;
    case Model::xyz:
      return xyz_to_linear_rgb(v);
    case Model::xyy:
      return xyz_to_linear_rgb(xyy_to_xyz(v));
    case Model::lab:
      return xyz_to_linear_rgb(lab_to_xyz(v));
    case Model::luv:
      return xyz_to_linear_rgb(luv_to_xyz(v));
    case Model::hsv:
      return srgb_to_linear_rgb(hsv_to_srgb(v));
    case Model::hsl:
      return srgb_to_linear_rgb(hsl_to_srgb(v));
    case Model::cmy:
      return srgb_to_linear_rgb(cmy_to_srgb(v));
    case Model::cmyk:
      return srgb_to_linear_rgb(cmy_to_srgb(cmyk_to_cmy(value)));
    case Model::yiq:
      return srgb_to_linear_rgb(yiq_to_srgb(v));
    case Model::yuv:
      return srgb_to_linear_rgb(yuv_to_srgb(v));
  }
  return make_error("unknown colour model");
}

Channels from_linear_rgb(Model to, const Triple& linear) {
  auto pad = [](const Triple& t) { return Channels{t[0], t[1], t[2], 0.0}; };
  switch (to) {
    case Model::srgb:
      return pad(linear_rgb_to_srgb(linear));
    case Model::linear_rgb:
      return pad(linear);
    case Model::xyz:
      return pad(linear_rgb_to_xyz(linear));
    case Model::xyy:
      return pad(xyz_to_xyy(linear_rgb_to_xyz(linear)));
    case Model::lab:
      return pad(xyz_to_lab(linear_rgb_to_xyz(linear)));
    case Model::luv:
      return pad(xyz_to_luv(linear_rgb_to_xyz(linear)));
    case Model::hsv:
      return pad(srgb_to_hsv(linear_rgb_to_srgb(linear)));
    case Model::hsl:
      return pad(srgb_to_hsl(linear_rgb_to_srgb(linear)));
    case Model::cmy:
      return pad(srgb_to_cmy(linear_rgb_to_srgb(linear)));
    case Model::cmyk:
      return cmy_to_cmyk(srgb_to_cmy(linear_rgb_to_srgb(linear)));
    case Model::yiq:
      return pad(srgb_to_yiq(linear_rgb_to_srgb(linear)));
    case Model::yuv:
      return pad(srgb_to_yuv(linear_rgb_to_srgb(linear)));
  }
  return {};
}

Result<Channels> convert(Model from, Model to, const Channels& value) {
  auto linear = to_linear_rgb(from, value);
  if (!linear) return linear.error();
  const Channels out = from_linear_rgb(to, *linear);
  for (int i = 0; i < channel_count(to); ++i)
    if (!std::isfinite(out[i]))
      return make_error("the " + std::string(model_name(from)) +
                        " value has no finite representation in " + std::string(model_name(to)));
  return out;
}

}  // namespace rastrum::color
