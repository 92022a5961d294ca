// libFuzzer target for the animation reader: any bytes give frames or an error, never a
// crash, a sanitizer report or a hang. The bounds are smaller than decode_animation's so
// that a run stays within the fuzzer's memory limit. Whatever decodes must be consistent
// (every frame the same size, within the bounds), and small results must come back
// exactly through a lossless WebP round trip. (libwebp and giflib themselves are the
// system's, not instrumented: the sanitizers watch this project's code around them.)
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "io/animation_decode.hpp"
#include "rastrum/io/animation.hpp"

namespace {

using namespace rastrum;

constexpr io::detail::AnimationLimits kLimits{kMaxImageSide, 1000, std::int64_t(1) << 22};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto frames = io::detail::decode_animation(std::span<const std::uint8_t>(data, size), kLimits);
  if (!frames) {
    if (frames.error().message.empty()) __builtin_trap();
    return 0;
  }
  if (frames->empty() || std::int64_t(frames->size()) > kLimits.max_frames) __builtin_trap();
  const int w = (*frames)[0].width(), h = (*frames)[0].height();
  for (const Image& frame : *frames)
    if (frame.width() != w || frame.height() != h) __builtin_trap();
  if (std::int64_t(w) * h * std::int64_t(frames->size()) > kLimits.max_total_pixels)
    __builtin_trap();
  if (std::int64_t(w) * h > 4096 || frames->size() > 4) return 0;
  auto encoder = io::AnimationEncoder::create(io::AnimationFormat::webp, w, h);
  if (!encoder) __builtin_trap();
  for (const Image& frame : *frames)
    if (!encoder->add_frame(frame)) __builtin_trap();
  auto bytes = encoder->finish();
  if (!bytes) __builtin_trap();
  auto back = io::decode_animation(*bytes);
  // The encoder may merge identical consecutive frames into one longer frame.
  if (!back || back->empty() || back->size() > frames->size()) __builtin_trap();
  if (!((*back)[0] == (*frames)[0])) __builtin_trap();
  return 0;
}
