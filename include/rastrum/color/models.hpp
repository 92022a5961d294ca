// Colour models and conversions in double precision. Every conversion goes through one
// hub, linear-light RGB with the sRGB primaries and the D65 white: model -> hub -> model.
//
// Conventions (docs/color-models.md states them with their constants):
// - sRGB is gamma-encoded with the IEC 61966-2-1 transfer function; linear RGB is its
//   decoded form. Values outside [0, 1] are allowed (extended range): the transfer
//   function is extended by odd symmetry, matrices apply as they are.
// - XYZ is relative to the D65 white with white Y = 1; the RGB -> XYZ matrix is derived from
//   the primaries' chromaticities and the white (x, y) = (0.3127, 0.3290), and Lab and Luv
//   use exactly that matrix's white, XYZ of RGB (1, 1, 1).
// - HSV, HSL, CMY, CMYK, YIQ and YUV act on encoded sRGB. Hue is in degrees [0, 360); a grey
//   (no chroma) has hue 0 and saturation 0.
#pragma once

#include <array>
#include <optional>
#include <string_view>

#include "rastrum/core/result.hpp"

namespace rastrum::color {

// Three channels of one model (which one is given by the function or by a Model).
using Triple = std::array<double, 3>;
using Matrix3 = std::array<std::array<double, 3>, 3>;

// Matrix times column vector.
constexpr Triple multiply(const Matrix3& m, const Triple& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2],
          m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}
constexpr double determinant(const Matrix3& m) {
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) +
         m[0][1] * (m[1][2] * m[2][0] - m[1][0] * m[2][2]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}
// Inverse by cofactors (callers check the determinant when the matrix may be singular).
constexpr Matrix3 inverse(const Matrix3& m) {
  const double det = determinant(m);
  return {{{(m[1][1] * m[2][2] - m[1][2] * m[2][1]) / det,
            (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det,
            (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det},
           {(m[1][2] * m[2][0] - m[1][0] * m[2][2]) / det,
            (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det,
            (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det},
           {(m[1][0] * m[2][1] - m[1][1] * m[2][0]) / det,
            (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det,
            (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det}}};
}

// Chromaticity of the D65 white used throughout.
inline constexpr double kWhiteX = 0.3127;
inline constexpr double kWhiteY = 0.3290;

// The derived matrices (rows times column vectors): XYZ = M * linear RGB.
const Matrix3& linear_rgb_to_xyz_matrix();
const Matrix3& xyz_to_linear_rgb_matrix();
// XYZ of linear RGB (1, 1, 1): the reference white of Lab and Luv (Y = 1).
Triple white_xyz();

// The IEC 61966-2-1 transfer function, per channel, odd-symmetric outside [0, 1].
double srgb_encode(double linear);
double srgb_decode(double encoded);

Triple srgb_to_linear_rgb(const Triple& srgb);
Triple linear_rgb_to_srgb(const Triple& linear);
Triple linear_rgb_to_xyz(const Triple& linear);
Triple xyz_to_linear_rgb(const Triple& xyz);
// xyY: chromaticity x, y and luminance Y. Black (X + Y + Z = 0) takes the white's
// chromaticity. xyY with y = 0 has no XYZ but black: it gives (0, 0, 0).
Triple xyz_to_xyy(const Triple& xyz);
Triple xyy_to_xyz(const Triple& xyy);
// CIE 1976 L*a*b* and L*u*v* relative to white_xyz(), with the CIE constants
// epsilon = 216/24389 and kappa = 24389/27.
Triple xyz_to_lab(const Triple& xyz);
Triple lab_to_xyz(const Triple& lab);
Triple xyz_to_luv(const Triple& xyz);
Triple luv_to_xyz(const Triple& luv);
// Hexcone models on encoded sRGB: (hue degrees, saturation, value or lightness).
Triple srgb_to_hsv(const Triple& srgb);
Triple hsv_to_srgb(const Triple& hsv);
Triple srgb_to_hsl(const Triple& srgb);
Triple hsl_to_srgb(const Triple& hsl);
// CMY = 1 - encoded sRGB.
Triple srgb_to_cmy(const Triple& srgb);
Triple cmy_to_srgb(const Triple& cmy);
// The notes' rule: K = min(C, M, Y), then C - K, M - K, Y - K (not rescaled by 1 - K).
std::array<double, 4> cmy_to_cmyk(const Triple& cmy);
Triple cmyk_to_cmy(const std::array<double, 4>& cmyk);
// NTSC YIQ (three-decimal FCC 1953 matrix) and analog BT.601 YUV, on encoded sRGB.
Triple srgb_to_yiq(const Triple& srgb);
Triple yiq_to_srgb(const Triple& yiq);
Triple srgb_to_yuv(const Triple& srgb);
Triple yuv_to_srgb(const Triple& yuv);

enum class Model { srgb, linear_rgb, xyz, xyy, lab, luv, hsv, hsl, cmy, cmyk, yiq, yuv };
inline constexpr std::array kAllModels = {Model::srgb, Model::linear_rgb, Model::xyz, Model::xyy,
                                          Model::lab,  Model::luv,        Model::hsv, Model::hsl,
                                          Model::cmy,  Model::cmyk,       Model::yiq, Model::yuv};

// The command-line names: "srgb", "linear-rgb", "xyz", ... "yuv".
std::string_view model_name(Model model);
std::optional<Model> parse_model(std::string_view name);
// 3, or 4 for CMYK.
int channel_count(Model model);

// Channels of any model; only the first channel_count(model) are used, the rest are 0.
using Channels = std::array<double, 4>;

// Any model to the hub and back. Non-finite input channels are errors.
Result<Triple> to_linear_rgb(Model from, const Channels& value);
Channels from_linear_rgb(Model to, const Triple& linear);
Result<Channels> convert(Model from, Model to, const Channels& value);

}  // namespace rastrum::color
