// The two ways the three-point map is computed, exposed for testing one against the other.
#pragma once

#include <optional>
#include <span>

#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::geometry::detail {

// The map in doubles when every operation of Cramer's rule is provably exact, nullopt
// otherwise. Integer coordinates up to 2^16 in magnitude always qualify (the largest
// numerator, t0 D - ..., stays below 3 * 2^51), and so do coarser grids of the same span. Valid
// input assumed: finite points, `from` not collinear.
std::optional<Mat3> affine_from_points_in_doubles(std::span<const Point2d, 3> from,
                                                  std::span<const Point2d, 3> to);

// The map from the exact rational solution, each coefficient rounded to nearest (ties to
// even). Checks its input like affine_from_points.
Result<Mat3> affine_from_points_rational(std::span<const Point2d, 3> from,
                                         std::span<const Point2d, 3> to);

}  // namespace rastrum::geometry::detail
