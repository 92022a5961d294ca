// Exact predicates on doubles, private to the raster module.
#pragma once

namespace rastrum::raster::detail {

// Exact sign (-1, 0, +1) of (a - b) * (c - d) - (e - f) * (g - h) for any finite doubles.
// `used_rationals`, when given, is set to whether the GMP path was needed.
int sign_of_product_difference(double a, double b, double c, double d, double e, double f, double g,
                               double h, bool* used_rationals = nullptr);

}  // namespace rastrum::raster::detail
