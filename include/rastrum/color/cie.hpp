// CIE 1931 colorimetry (course notes, "color/light"): the 2 degree colour-matching
// functions, spectra to XYZ, chromaticity, the spectral locus and the line of purples,
// dominant wavelength and excitation purity, complementary colours, gamut triangles and
// additive mixtures. docs/cie.md states every rule with its reasons.
//
// Conventions:
// - The colour-matching functions are the CIE 018:2019 table (1 nm, 360..830 nm),
//   embedded at build time. Between table wavelengths they are interpolated linearly;
//   outside 360..830 nm they are 0.
// - Chromaticities are points of the xy plane (Point2d). The default white is the D65 white
//   of models.hpp, (kWhiteX, kWhiteY).
// - The horseshoe is the closed region bounded by the spectral locus from 360 nm to
//   kLocusRedEndNm and the line of purples joining those two ends. Beyond kLocusRedEndNm
//   the table's chromaticity no longer moves (all points up to 830 nm lie within 2e-6 of
//   it, the table's rounding), so those wavelengths add no boundary; they are still in the
//   table and in spectral_locus_xy. A ray that meets the line of purples within 2e-6 of
//   either end counts as meeting that end of the locus.
#pragma once

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "rastrum/color/models.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::color {

// ---- Colour-matching functions ------------------------------------------------------

inline constexpr int kCmfFirstNm = 360;
inline constexpr int kCmfLastNm = 830;
inline constexpr int kCmfSamples = kCmfLastNm - kCmfFirstNm + 1;
// The last wavelength at which the spectral locus still moves (see above).
inline constexpr int kLocusRedEndNm = 699;
// Maximum luminous efficacy of radiation for photopic vision, lm/W.
inline constexpr double kMaxLuminousEfficacy = 683.0;

// (x̄, ȳ, z̄) at kCmfFirstNm + i, for i in [0, kCmfSamples).
std::span<const Triple> cmf_table();
// (x̄, ȳ, z̄) at any wavelength: linear between the 1 nm samples, 0 outside 360..830 nm
// and for NaN.
Triple cmf(double wavelength_nm);

// ---- Spectra ------------------------------------------------------------------------

struct SpectralSample {
  double wavelength_nm = 0;
  double value = 0;
};

// How XYZ = k * sum(S(l) * cmf(l)) is scaled.
enum class SpectrumScale {
  unit_luminance,     // k chosen so that Y = 1 (the default)
  absolute,           // k = 683 lm/W: radiance in W/(sr m^2 nm) gives XYZ in cd/m^2
  raw,                // k = 1: the plain sum
  relative_to_white,  // k = 1 / sum(W(l) * ybar(l)) for a white spectrum W
};

struct SpectrumOptions {
  SpectrumScale scale = SpectrumScale::unit_luminance;
  // The white's spectrum, used by SpectrumScale::relative_to_white only.
  std::span<const SpectralSample> white;
};

// XYZ of a sampled spectrum. Rule: the spectrum is interpolated linearly between its
// samples onto the 1 nm grid 360..830, is 0 outside [first, last sample], and the grid
// values are summed times the CMFs at 1 nm (rectangle rule, as CIE 015 prescribes;
// sum(cmf) over the table is then the equal-energy white). One sample alone is a spectral
// line: XYZ = k * value * cmf(wavelength). Samples may have any spacing; wavelengths must be
// finite and strictly increasing, values finite. Errors: no samples, a non-finite number,
// wavelengths not increasing, no positive value (zero or negative-only spectra), a
// spectrum with nothing between 360 and 830 nm, and a result with X + Y + Z <= 0 (or
// Y <= 0 where k divides by a luminance).
Result<Triple> spectrum_to_xyz(std::span<const SpectralSample> spectrum,
                               const SpectrumOptions& options = {});

// ---- Chromaticity -------------------------------------------------------------------

// (X / (X + Y + Z), Y / (X + Y + Z)); an error when X + Y + Z <= 0 or a channel is not
// finite (black has no chromaticity).
Result<Point2d> xyz_to_xy(const Triple& xyz);
// XYZ with chromaticity xy and X + Y + Z = sum: (x s, y s, (1 - x - y) s). Unlike
// xyY, it needs no division by y, so it also serves points with y = 0.
Triple xy_to_xyz_with_sum(Point2d xy, double sum);

inline constexpr Point2d kD65White{kWhiteX, kWhiteY};

// Chromaticity of monochromatic light (the spectral locus) at any wavelength in 360..830;
// an error outside. Between table wavelengths it lies on the straight segment joining the
// table points (an interpolated CMF is a mixture of its two neighbours).
Result<Point2d> spectral_locus_xy(double wavelength_nm);
// The horseshoe's vertices in order: the locus at 360, 361, ..., kLocusRedEndNm nm. The
// closing edge from the last back to the first is the line of purples.
std::span<const Point2d> horseshoe_boundary();
// Whether xy is in the closed horseshoe (boundary points are inside), decided with exact
// orientation tests; false for non-finite input.
bool inside_horseshoe(Point2d xy);

// ---- Dominant wavelength and purity -------------------------------------------------

struct DominantWavelength {
  // The wavelength where the ray from the white through the colour meets the locus; when
  // it meets the line of purples instead, `complementary` is set and this is the
  // wavelength the opposite ray meets (the complementary wavelength).
  double wavelength_nm = 0;
  bool complementary = false;
  // Excitation purity |white -> colour| / |white -> boundary|: 0 at the white, 1 on the
  // boundary, above 1 outside the horseshoe.
  double purity = 0;
  // Where the ray from the white through the colour meets the boundary (on the locus, or
  // on the line of purples when `complementary`).
  Point2d boundary_point;
  // The locus point of `wavelength_nm` (equals boundary_point unless complementary).
  Point2d locus_point;
};

// Errors: non-finite input, a white outside the horseshoe or on its boundary, and the
// white itself (it has no dominant wavelength).
Result<DominantWavelength> dominant_wavelength(Point2d xy, Point2d white = kD65White);

// The wavelength whose locus point lies opposite wavelength_nm through the white. An error
// when that side of the white is the line of purples (roughly 493..567 nm from D65: their
// complements are purples, with no wavelength), and outside 360..830 nm.
Result<double> complementary_wavelength(double wavelength_nm, Point2d white = kD65White);

// The complementary colour: the chromaticity reflected through the white, 2 w - c, with
// the same X + Y + Z, so the two add up to the white (the white is halfway between them
// on the diagram). Errors: X + Y + Z <= 0, non-finite input.
Result<Triple> complementary_xyz(const Triple& xyz, Point2d white = kD65White);

// ---- Gamuts -------------------------------------------------------------------------

struct Gamut {
  std::string name;
  Point2d red, green, blue, white;
};

// sRGB (Rec. 709 primaries), Adobe RGB (1998) and Rec. 2020, all with the D65 white.
const Gamut& srgb_gamut();
const Gamut& adobe_rgb_gamut();
const Gamut& rec2020_gamut();
// The names of the named gamuts ("srgb", "adobe-rgb", "rec2020") and the lookup.
std::vector<std::string> gamut_names();
std::optional<Gamut> find_gamut(std::string_view name);
// A gamut from user primaries and white. Errors: non-finite coordinates, y <= 0 for any of
// the four points, collinear primaries, a white outside the triangle or on its edge.
Result<Gamut> make_gamut(std::string name, Point2d red, Point2d green, Point2d blue,
                         Point2d white = kD65White);

// Whether xy lies in the closed triangle of the primaries (edges and corners count as
// inside), by exact orientation tests in either winding.
bool in_gamut(const Gamut& gamut, Point2d xy);

// XYZ = M * linear RGB of the gamut: columns are the primaries' XYZ scaled so that RGB
// (1, 1, 1) is the white with Y = 1. For srgb_gamut() it is linear_rgb_to_xyz_matrix().
// Errors as for make_gamut.
Result<Matrix3> gamut_rgb_to_xyz_matrix(const Gamut& gamut);

// ---- Additive mixtures --------------------------------------------------------------

// The mixture of lights is the sum of their XYZ: its chromaticity is the average of the
// parts' chromaticities weighted by their X + Y + Z, so it lies on the segment (two parts)
// or in the triangle (three) of their chromaticities.
Triple mix(std::span<const Triple> xyz);
// The same with the parts given as xyY (chromaticity and luminance); the result is xyY.
// Errors: a part with Y != 0 and y <= 0, non-finite input, a mixture with X + Y + Z <= 0.
Result<Triple> mix_xyy(std::span<const Triple> xyy);

// The inverse: the luminances Y_i of 2 or 3 primaries (chromaticities) whose mixture has
// chromaticity `target` and luminance `luminance`. Three primaries: target must be in the
// closed triangle (exact test). Two: target must be within 1e-9 of the segment (a point
// computed as a mixture is rarely exactly on it); it is projected onto it. Errors: other
// counts, non-finite input, y <= 0, degenerate primaries, target outside.
Result<std::vector<double>> unmix(std::span<const Point2d> primaries, Point2d target,
                                  double luminance = 1.0);

}  // namespace rastrum::color
