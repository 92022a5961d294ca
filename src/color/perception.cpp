#include "rastrum/color/perception.hpp"

#include <cmath>
#include <string>

namespace rastrum::color {
namespace {

bool valid_gamma(double gamma) {
  return std::isfinite(gamma) && gamma > 0.0;
}

Result<double> signed_power(double value, double exponent, const char* what) {
  if (!std::isfinite(value)) return make_error(std::string(what) + ": value is not finite");
  return std::copysign(std::pow(std::fabs(value), exponent), value);
}

Status check_minimum(double minimum_intensity) {
  if (!(minimum_intensity > 0.0 && minimum_intensity < 1.0))
    return make_error("minimum intensity " + std::to_string(minimum_intensity) +
                      " is not in (0, 1)");
  return {};
}

Status check_steps(std::size_t steps) {
  if (steps < 1 || steps > kMaxIntensitySteps)
    return make_error("intensity series needs 1 to " + std::to_string(kMaxIntensitySteps) +
                      " steps, got " + std::to_string(steps));
  return {};
}

Triple weighted(const Triple& a, const Triple& b, double t) {
  return {(1.0 - t) * a[0] + t * b[0], (1.0 - t) * a[1] + t * b[1], (1.0 - t) * a[2] + t * b[2]};
}

}  // namespace

Result<double> gamma_encode(double value, double gamma) {
  if (!valid_gamma(gamma)) return make_error("gamma must be finite and positive");
  return signed_power(value, 1.0 / gamma, "gamma_encode");
}
Result<double> gamma_decode(double value, double gamma) {
  if (!valid_gamma(gamma)) return make_error("gamma must be finite and positive");
  return signed_power(value, gamma, "gamma_decode");
}

Triple mix_linear(const Triple& srgb_a, const Triple& srgb_b, double t) {
  return linear_rgb_to_srgb(weighted(srgb_to_linear_rgb(srgb_a), srgb_to_linear_rgb(srgb_b), t));
}
Triple mix_encoded(const Triple& srgb_a, const Triple& srgb_b, double t) {
  return weighted(srgb_a, srgb_b, t);
}

Result<std::size_t> just_noticeable_steps(double minimum_intensity) {
  if (Status s = check_minimum(minimum_intensity); !s) return s.error();
  // At most about 74,900 steps, for the smallest positive double.
  const double n = std::ceil(-std::log(minimum_intensity) / std::log(1.01));
  return static_cast<std::size_t>(std::max(1.0, n));
}

Result<double> intensity_ratio(double minimum_intensity, std::size_t steps) {
  if (Status s = check_minimum(minimum_intensity); !s) return s.error();
  if (Status s = check_steps(steps); !s) return s.error();
  return std::pow(1.0 / minimum_intensity, 1.0 / double(steps));
}

Result<std::vector<double>> intensity_series(double minimum_intensity, std::size_t steps) {
  auto ratio = intensity_ratio(minimum_intensity, steps);
  if (!ratio) return ratio.error();
  std::vector<double> levels(steps + 1);
  // Each level from I0 directly (not by repeated products) so errors do not accumulate.
  for (std::size_t k = 0; k < steps; ++k)
    levels[k] = minimum_intensity * std::pow(*ratio, double(k));
  levels[steps] = 1.0;
  return levels;
}

Result<std::vector<double>> intensity_series(double minimum_intensity) {
  auto steps = just_noticeable_steps(minimum_intensity);
  if (!steps) return steps.error();
  return intensity_series(minimum_intensity, *steps);
}

Result<double> dynamic_range(double minimum_intensity, double maximum_intensity) {
  if (!std::isfinite(minimum_intensity) || !std::isfinite(maximum_intensity) ||
      !(minimum_intensity > 0.0) || maximum_intensity < minimum_intensity)
    return make_error("dynamic range needs finite 0 < min <= max");
  return maximum_intensity / minimum_intensity;
}

Result<double> weber_contrast(double target, double background) {
  if (!std::isfinite(target) || !std::isfinite(background) || !(background > 0.0))
    return make_error("Weber contrast needs a finite target and a positive background");
  return (target - background) / background;
}

Result<double> michelson_contrast(double maximum_intensity, double minimum_intensity) {
  if (!std::isfinite(maximum_intensity) || !std::isfinite(minimum_intensity) ||
      minimum_intensity < 0.0 || maximum_intensity < minimum_intensity ||
      !(maximum_intensity > 0.0))
    return make_error("Michelson contrast needs finite 0 <= min <= max, max > 0");
  return (maximum_intensity - minimum_intensity) / (maximum_intensity + minimum_intensity);
}

}  // namespace rastrum::color
