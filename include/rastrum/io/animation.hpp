// Animated images that browsers show: animated WebP (lossless, through libwebp's mux
// library) and GIF (through giflib, with one palette per frame). Frames are added one at a
// time, so a long animation never holds all of its frames in memory at once.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>
#include <vector>

#include "rastrum/core/image.hpp"
#include "rastrum/core/result.hpp"

namespace rastrum::io {

enum class AnimationFormat {
  webp,  // lossless, keeps alpha: decoding gives the frames back exactly
  gif,   // at most 256 colours a frame (more are reduced by a palette of the frame's
         // colours and error diffusion); alpha below 128 becomes transparent
};

// The format a file name asks for by its extension (".webp", ".gif", any case).
Result<AnimationFormat> animation_format_for(std::string_view file_name);

struct AnimationOptions {
  double fps = 24;     // frames per second, 0.01..1000; GIF rounds frame times to 1/100 s
  int loop_count = 0;  // how many times the animation is shown, 1..65535; 0: loop forever
};

class AnimationEncoder {
 public:
  // Every frame must be width x height (1..16384 each).
  static Result<AnimationEncoder> create(AnimationFormat format, int width, int height,
                                         const AnimationOptions& options = {});
  AnimationEncoder(AnimationEncoder&&) noexcept;
  AnimationEncoder& operator=(AnimationEncoder&&) noexcept;
  ~AnimationEncoder();

  Status add_frame(const Image& frame);
  // The file's bytes; the encoder is spent afterwards. At least one frame is needed.
  Result<std::vector<std::uint8_t>> finish();

 private:
  struct State;
  explicit AnimationEncoder(std::unique_ptr<State> state);
  std::unique_ptr<State> state_;
};

// The frames of an animated WebP or GIF (composited, full size), for tests and round trips.
Result<std::vector<Image>> decode_animation(std::span<const std::uint8_t> bytes);

}  // namespace rastrum::io
