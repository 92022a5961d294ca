// Fast bulk conversion of 8-bit sRGB pixels to CIE L*a*b* in single precision, with the
// D65 white and the constants of models.hpp. Each channel's code selects a precomputed
// contribution to X/Xn, Y/Yn and Z/Zn, so a pixel costs three table reads, two vector adds
// and three cube roots (a bit-level first guess refined by one step in float and one in
// double, no division).
//
// Accuracy: over all 2^24 colours, every channel is within 1e-4 of the double-precision
// path (convert(Model::srgb, Model::lab, code / 255)); the error left is essentially the
// final rounding to float (about 4e-6, see docs/color-models.md).
//
// Determinism: every pixel goes through the same arithmetic whatever the thread count,
// the vector unit (AVX2 or the SSE2 baseline) or its position in the buffer, so the output
// bits depend on the input alone.
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum::color {

// Which vector unit runs the conversion. Both give the same bits.
enum class LabSimd {
  best,      // AVX2 when the CPU has it, else the baseline
  baseline,  // SSE2, present on every x86-64 CPU (the only path on other CPUs)
};

struct LabConvertOptions {
  // Worker threads; 0 means std::thread::hardware_concurrency(). Small inputs use fewer,
  // so that each thread has enough pixels to pay for its start.
  int threads = 1;
  LabSimd simd = LabSimd::best;
};

// The most worker threads a conversion uses, whatever it is asked for.
inline constexpr int kLabMaxThreads = 256;

// Packed RGB8 (3 bytes per pixel, sRGB-encoded) to packed Lab (3 floats per pixel, L* then
// a* then b*). Fails, writing nothing, unless lab.size() == rgb.size() and that size is a
// multiple of 3, or when options.threads is negative.
Status srgb8_to_lab(std::span<const std::uint8_t> rgb, std::span<float> lab,
                    const LabConvertOptions& options = {});

// The pixels of an image in storage order (image.pixels(), bottom row first), alpha
// ignored. Fails unless lab.size() == 3 * width * height.
Status srgb8_to_lab(const Image& image, std::span<float> lab,
                    const LabConvertOptions& options = {});

// The vector unit that `simd` selects on this CPU: "avx2" or "sse2" (or "generic" off
// x86-64).
std::string_view lab_simd_name(LabSimd simd);

}  // namespace rastrum::color
