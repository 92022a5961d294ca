// Textured spans eight pixels at a time, private to render3d: the general path's textured
// triangle, for the draws whose only per-fragment work is a modulate or replace texture
// and the depth test (one RGB or RGBA level, repeat over power-of-two sizes or clamp to
// edge). Its pixels equal the general path's, which tests check.
#pragma once

#include <cstdint>

#include "render3d/raster3d_p.hpp"

namespace rastrum::render3d::detail {

// For tests: false makes every draw take the general path, to compare the two.
void use_textured_span_kernel(bool on);
// Whether a draw's textured triangles can take the kernel.
bool textured_span_suits(const FragmentState& s);
// Whether this processor runs it (AVX2).
bool textured_span_kernel_available();
// Pixels i0..i1 of row j of triangle t (inside it), their planes at `planes`; returns the
// fragments written.
std::uint64_t textured_span_avx2(const FragmentState& s, const TriangleRecord& t,
                                 const float* planes, std::int64_t j, std::int64_t i0,
                                 std::int64_t i1);

}  // namespace rastrum::render3d::detail
