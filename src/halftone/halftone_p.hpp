// Helpers shared by the halftone sources.
#pragma once

#include <cmath>
#include <cstdint>
#include <string>

#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum::halftone::detail {

inline Status check_levels(int levels) {
  if (levels < 2 || levels > 256) {
    return make_error("levels must be in 2..256, got " + std::to_string(levels));
  }
  return {};
}

// splitmix64 finaliser: a cheap, well-mixed hash of one 64-bit word.
inline std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

// Colour channel c (0 red, 1 green, 2 blue) of a pixel.
inline std::uint8_t& channel(Rgba8& p, int c) {
  return c == 0 ? p.r : (c == 1 ? p.g : p.b);
}

}  // namespace rastrum::halftone::detail
