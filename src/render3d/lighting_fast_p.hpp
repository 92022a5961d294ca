// Single-precision helpers of the batched lighting path, written as plain arithmetic on
// floats and their bit patterns so that a loop calling them vectorises (no libm calls, no
// branches) and gives the same bits at every SIMD width.
#pragma once

#include <algorithm>
#include <bit>
#include <cstdint>

#include "rastrum/render3d/lighting.hpp"

namespace rastrum::render3d::lighting_fast {

// 1 / sqrt(x) for x > 0, to about 2e-7 relative: the bit-pattern estimate (relative error
// under 3.5e-2) and three Newton steps, each of which squares the error. x = 0 gives a large
// finite value, so that a zero vector times it stays zero. std::sqrt would not vectorise
// without -fno-math-errno.
[[gnu::always_inline]] inline float inverse_sqrt(float x) {
  float y = std::bit_cast<float>(0x5f375a86u - (std::bit_cast<std::uint32_t>(x) >> 1));
  const float half_x = 0.5f * x;
  y = y * (1.5f - half_x * y * y);
  y = y * (1.5f - half_x * y * y);
  y = y * (1.5f - half_x * y * y);
  return y;
}

// log2(x) for normal x > 0. With x = 2^e m and m in [sqrt(1/2), sqrt(2)), log2(m) is the odd
// series (2 / ln 2)(t + t^3/3 + t^5/5 + t^7/7 + t^9/9) in t = (m - 1) / (m + 1), |t| < 0.1716;
// the first term left out is below 6e-9. Any other x (zero, subnormal, negative, NaN) gives
// some finite number in [-127, 256], which `power` discards.
[[gnu::always_inline]] inline float log2_normal(float x) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
  const std::uint32_t mantissa = bits & 0x007fffffu;
  // Halving is done on the exponent bits: a floating-point multiply under a condition
  // would be a branch to the vectoriser (it may trap), an integer select is not.
  const bool upper = mantissa > 0x003504f3u;  // m > sqrt(2), whose bits are 0x3fb504f3
  const float m = std::bit_cast<float>(mantissa | (upper ? 0x3f000000u : 0x3f800000u));
  const float e = float(int(bits >> 23) - (upper ? 126 : 127));
  const float t = (m - 1.0f) / (m + 1.0f);
  const float t2 = t * t;
  constexpr float c1 = 2.8853900817779268f;  // 2 / ln 2
  constexpr float c3 = c1 / 3, c5 = c1 / 5, c7 = c1 / 7, c9 = c1 / 9;
  return e + t * (c1 + t2 * (c3 + t2 * (c5 + t2 * (c7 + t2 * c9))));
}

// The ceiling on powers and attenuations (2^100): large enough to saturate any colour,
// small enough that products with colours stay finite, so clamping never meets a NaN.
inline constexpr float kCeiling = 0x1p100f;

// 2^y for |y| < 2^22, saturating: y = k + f with k the nearest integer (by the 1.5 * 2^23
// rounding trick) and |f| <= 1/2; 2^f = e^(f ln 2) by its Taylor series to the seventh
// power, whose remainder is below 3e-9 relative; 2^k goes into the exponent bits with k
// held to [-126, 100], so results lie between 2^-126.5 (for y below -126; nothing visible)
// and 2^100.5. The clamp is an integer min and max, which never become branches.
[[gnu::always_inline]] inline float exp2_saturating(float y) {
  constexpr float kRound = 12582912.0f;  // 1.5 * 2^23
  const float k = (y + kRound) - kRound;
  const float f = y - k;
  constexpr float l1 = 0.69314718055994531f, l2 = 0.24022650695910071f, l3 = 0.055504108664821580f,
                  l4 = 0.0096181291076284772f, l5 = 0.0013333558146428443f,
                  l6 = 1.5403530393381609e-4f,
                  l7 = 1.5252733804059840e-5f;  // (ln 2)^n / n!
  const float p = 1.0f + f * (l1 + f * (l2 + f * (l3 + f * (l4 + f * (l5 + f * (l6 + f * l7))))));
  const int exponent = std::min(std::max(int(k), -126), 100);
  return p * std::bit_cast<float>(std::uint32_t(exponent + 127) << 23);
}

// `condition ? a : b`, as bit masks. Written as a conditional expression on floats, the
// compiler may thread jumps through a constant arm, and the loop no longer vectorises.
[[gnu::always_inline]] inline float select(bool condition, float a, float b) {
  const std::uint32_t mask = 0u - std::uint32_t(condition);
  return std::bit_cast<float>((std::bit_cast<std::uint32_t>(a) & mask) |
                              (std::bit_cast<std::uint32_t>(b) & ~mask));
}

// x^s for s in [0, 128] with GL's clamped base: x <= 0 gives 0, except that 0^0 is 1 (the
// limit of x^0 as x falls to 0, and what pow gives). Relative error about 1e-5 at s = 128
// for x in (0, 1], where rounding x itself to float already costs 128 * 6e-8; positive x
// below 2^-126 count as 0. `enabled` false gives 0: a condition on the power belongs here,
// in its one select, because nested selects make the compiler branch again.
[[gnu::always_inline]] inline float power(float x, float s, bool enabled = true) {
  const float raised = exp2_saturating(s * log2_normal(x));
  constexpr float kMinNormal = 0x1p-126f;
  const bool positive = x >= kMinNormal;
  // | and &, not || and &&: no short circuits.
  return select(positive & enabled, raised, select((s == 0.0f) & enabled, 1.0f, 0.0f));
}

// [0, 1], with NaN going to 0 (comparisons with NaN are false).
[[gnu::always_inline]] inline float clamp_unit(float v) {
  return select(v > 0.0f, select(v < 1.0f, v, 1.0f), 0.0f);
}

// The batched path with a chosen instruction set, for tests that compare the two: the
// baseline build of the kernel, or the best the processor offers (AVX2 where present).
// Both give the same bits.
enum class Simd { baseline, best };
void light_vertices_with(Simd simd, const LightingState& state, bool back,
                         const LightingBatch& batch);
// Whether `Simd::best` runs a wider kernel than the baseline on this processor.
bool has_wider_kernel();

}  // namespace rastrum::render3d::lighting_fast
