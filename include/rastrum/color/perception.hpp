// Perception and intensity helpers from the notes: gamma encoding, mixing in linear light
// (combining encoded colours is not linear), the equal-looking intensity series, dynamic
// range and contrast.
#pragma once

#include <cstddef>
#include <vector>

#include "rastrum/color/models.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum::color {

// Power-law encoding v^(1/gamma) and decoding v^gamma, odd-symmetric for negative v. Fails
// for a non-finite value or a gamma that is not finite and positive.
Result<double> gamma_encode(double value, double gamma);
Result<double> gamma_decode(double value, double gamma);

// Mixes two encoded sRGB colours, (1 - t) a + t b, in linear light and encodes the result.
Triple mix_linear(const Triple& srgb_a, const Triple& srgb_b, double t);
// The same weights on the encoded values (what naive code does; darker in the middle).
Triple mix_encoded(const Triple& srgb_a, const Triple& srgb_b, double t);

// Most levels an intensity series may have (bounds the memory a caller can ask for).
inline constexpr std::size_t kMaxIntensitySteps = 1u << 20;

// Steps n so that consecutive levels of I0 .. 1 differ by at most the eye's 1 %:
// n = ceil(-log_1.01(I0)). Fails unless 0 < I0 < 1.
Result<std::size_t> just_noticeable_steps(double minimum_intensity);
// The n + 1 levels I0, r I0, ..., r^n I0 = 1 with r = (1 / I0)^(1 / n); the last is exactly 1.
// Fails unless 0 < I0 < 1 and 1 <= n <= kMaxIntensitySteps.
Result<std::vector<double>> intensity_series(double minimum_intensity, std::size_t steps);
// The series with n = just_noticeable_steps(I0).
Result<std::vector<double>> intensity_series(double minimum_intensity);
// The ratio r of a series from I0 to 1 in n steps.
Result<double> intensity_ratio(double minimum_intensity, std::size_t steps);

// Dynamic range max / min (the notes' 1 / I0 when the maximum is 1). Fails unless
// 0 < min <= max, both finite.
Result<double> dynamic_range(double minimum_intensity, double maximum_intensity);
// Weber contrast (I - Ib) / Ib of a target on a background; fails unless Ib > 0.
Result<double> weber_contrast(double target, double background);
// Michelson contrast (Imax - Imin) / (Imax + Imin); fails unless 0 <= Imin <= Imax, Imax > 0.
Result<double> michelson_contrast(double maximum_intensity, double minimum_intensity);

}  // namespace rastrum::color
