// Small affine helpers shared by the renderers.
#pragma once

#include "rastrum/core/vec.hpp"

namespace rastrum::fractal::detail {

// Inverse of an affine map (bottom row 0 0 1) with a non-zero linear determinant.
inline Mat3 affine_inverse(const Mat3& t) {
  const double a = t(0, 0), b = t(0, 1), c = t(1, 0), d = t(1, 1);
  const double det = a * d - b * c;
  const double ia = d / det, ib = -b / det, ic = -c / det, id = a / det;
  return Mat3::affine(ia, ib, -(ia * t(0, 2) + ib * t(1, 2)), ic, id,
                      -(ic * t(0, 2) + id * t(1, 2)));
}

// The map `m` seen in the coordinates that `to` produces: to * m * to^-1.
inline Mat3 conjugate(const Mat3& m, const Mat3& to) {
  return to * m * affine_inverse(to);
}

inline std::uint64_t splitmix_mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

}  // namespace rastrum::fractal::detail
