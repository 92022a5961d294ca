// rastrum's own target in the benchmarks: a workload-sized image, and the pixels set in it.
#pragma once

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <utility>

#include "rastrum/core/image.hpp"
#include "workloads.hpp"

namespace rastrum_bench {

inline rastrum::Image make_image() {
  auto img = rastrum::Image::create(kTargetSize, kTargetSize);
  if (!img) {
    std::fprintf(stderr, "rastrum_bench: %s\n", img.error().message.c_str());
    std::abort();
  }
  return std::move(img).value();
}

// Pixels that are not black (alpha aside).
inline std::uint64_t count_set(const rastrum::Image& img) {
  std::uint64_t n = 0;
  for (rastrum::Rgba8 p : img.pixels())
    n += (p.r | p.g | p.b) != 0;
  return n;
}

}  // namespace rastrum_bench
