// The CIE 1931 chromaticity diagram as a picture: the horseshoe (spectral locus and line
// of purples) filled with a displayable colour for each chromaticity, a grid every 0.1,
// wavelength ticks along the locus, gamut triangles and the white point.
//
// Pixel convention of core/image.hpp: pixel (i, j) is the sample point (i, j), y up, so
// the diagram's x and y axes run along i and j. docs/cie.md shows the picture and says
// which tick is which.
#pragma once

#include <cstddef>
#include <vector>

#include "rastrum/color/cie.hpp"
#include "rastrum/core/color.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::plot {

// The part of the xy plane shown: x in [-0.04, 0.84], y in [-0.04, 0.95].
inline constexpr double kViewXMin = -0.04, kViewXMax = 0.84;
inline constexpr double kViewYMin = -0.04, kViewYMax = 0.95;

// Uniform map from chromaticity to pixel coordinates.
struct DiagramFrame {
  double scale = 1;                   // pixels per unit of x and of y
  double origin_i = 0, origin_j = 0;  // pixel coordinates of xy (0, 0)
  Point2d to_pixel(Point2d xy) const { return {origin_i + scale * xy.x, origin_j + scale * xy.y}; }
  Point2d to_xy(int i, int j) const { return {(i - origin_i) / scale, (j - origin_j) / scale}; }
};

// The view fitted into a width x height image at one scale for both axes, centred.
// Fails unless 1 <= width, height <= kMaxImageSide.
Result<DiagramFrame> diagram_frame(int width, int height);

// The fill colour of a chromaticity: XYZ = (x / y, 1, (1 - x - y) / y) to linear sRGB,
// negative channels clipped to 0, scaled so that the largest channel is 1, sRGB-encoded.
// Opaque. Points with y <= 0 (no such light) are black.
Rgba8 displayable_colour(Point2d xy);

inline constexpr Rgba8 kDiagramBackground{40, 40, 40, 255};
// Outline colour of the k-th gamut triangle drawn (the palette repeats after six).
Rgba8 gamut_outline_colour(std::size_t k);

struct DiagramOptions {
  int width = 800;
  int height = 900;
  // Drawn in order, each in gamut_outline_colour(its index), two pixels wide with a
  // contrasting border.
  std::vector<color::Gamut> gamuts;
  // Marked with a black ring around a white disc with a black centre pixel.
  Point2d white = color::kD65White;
  // Everything outside the horseshoe.
  Rgba8 background = kDiagramBackground;
};

// Fails for sizes outside 1..kMaxImageSide and non-finite white or gamut coordinates.
Result<Image> chromaticity_diagram(const DiagramOptions& options = {});

}  // namespace rastrum::plot
