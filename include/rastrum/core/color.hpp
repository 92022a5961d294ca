// Colours as stored in an image (8 bits per channel, sRGB-encoded, straight alpha) and as
// floats. No gamma conversion happens here: the scene format writes colours as given.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace rastrum {

struct Rgba8 {
  std::uint8_t r = 0, g = 0, b = 0, a = 255;
  friend constexpr bool operator==(Rgba8, Rgba8) = default;
  constexpr bool opaque() const { return a == 255; }
};
static_assert(sizeof(Rgba8) == 4);

// Float colour, 0..1 per channel, same encoding as Rgba8 (conversions are plain scaling).
struct RgbaF {
  float r = 0, g = 0, b = 0, a = 1;
  friend constexpr bool operator==(RgbaF, RgbaF) = default;
};

constexpr RgbaF to_float(Rgba8 c) {
  return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, c.a / 255.0f};
}
// Nearest 8-bit value, halves upward; out-of-range values saturate.
inline Rgba8 to_rgba8(RgbaF c) {
  auto q = [](float v) {
    return static_cast<std::uint8_t>(std::clamp(std::floor(v * 255.0f + 0.5f), 0.0f, 255.0f));
  };
  return {q(c.r), q(c.g), q(c.b), q(c.a)};
}

// "Source over" with straight alpha on 8-bit channels, rounded to nearest:
// out = (src * a + dst * (255 - a)) / 255, and out alpha = a + dst_a * (255 - a) / 255.
constexpr std::uint8_t mul_div_255(unsigned v) {
  return static_cast<std::uint8_t>((v + 127) / 255);
}
constexpr Rgba8 blend_over(Rgba8 src, Rgba8 dst) {
  if (src.a == 255) return src;
  if (src.a == 0) return dst;
  unsigned a = src.a, ia = 255u - a;
  unsigned out_a = a * 255u + dst.a * ia;  // alpha times 255
  if (out_a == 0) return {0, 0, 0, 0};
  auto ch = [&](unsigned s, unsigned d) {
    // Straight alpha: weight colours by their alphas, divide by the result's alpha.
    unsigned num = s * a * 255u + d * dst.a * ia;
    return static_cast<std::uint8_t>((num + out_a / 2) / out_a);
  };
  return {ch(src.r, dst.r), ch(src.g, dst.g), ch(src.b, dst.b), mul_div_255(out_a)};
}

}  // namespace rastrum
