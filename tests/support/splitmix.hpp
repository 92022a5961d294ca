// splitmix64: a small seeded generator whose sequence is the same on every platform, for
// tests' random inputs.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace rastrum::test_support {

struct Rng {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // [0, 1) with 53 random bits.
  double unit() { return double(next() >> 11) * 0x1p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * unit(); }
  std::size_t below(std::size_t n) { return std::size_t(next() % n); }
  // Any finite double, from every binade: random bit patterns, non-finite ones redrawn.
  double any_finite() {
    for (;;) {
      const double d = std::bit_cast<double>(next());
      if (std::isfinite(d)) return d;
    }
  }
};

}  // namespace rastrum::test_support
