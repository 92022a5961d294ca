// A renderer in a child process, driven over two pipes, for anchors (and rastrum's own GL
// library) that must own their process: Mesa reads its driver and thread count once per
// process, and two OpenGL libraries cannot share one.
//
// Protocol: the child gets requests on descriptor 3 and answers on descriptor 4. After
// set-up it sends 'k' and a string (its renderer's name), or 'e' and an error message.
// Then 'r' renders one frame (answer 'd', or 'e' and a message), 'i' sends the colour
// image (width * height RGBA8 pixels, bottom row first), 'q' ends it.
#pragma once

#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "rastrum/core/image.hpp"

namespace rastrum_bench {

inline constexpr int kChildIn = 3, kChildOut = 4;  // the child's ends of the two pipes

bool write_all(int fd, const void* data, std::size_t n);
bool read_all(int fd, void* data, std::size_t n);
bool write_string(int fd, const std::string& s);
bool read_string(int fd, std::string& s);

class FrameChild {
 public:
  // Starts `argv[0]` with `argv`, the parent's environment without the variables named in
  // `unset`, plus `extra_env` ("NAME=value" each). Its images are width x height.
  FrameChild(std::vector<std::string> argv, const std::vector<std::string>& unset,
             const std::vector<std::string>& extra_env, int width, int height);
  ~FrameChild();
  FrameChild(const FrameChild&) = delete;
  FrameChild& operator=(const FrameChild&) = delete;

  const std::string& error() const { return error_; }
  const std::string& renderer() const { return renderer_; }
  // One frame, rendered and finished by the child.
  bool frame();
  std::optional<rastrum::Image> image();

 private:
  pid_t pid_ = -1;
  int to_ = -1, from_ = -1;
  int width_ = 0, height_ = 0;
  std::string error_, renderer_;
};

// The child's side of the protocol: `setup` once (returns an error message or empty),
// then `frame` per 'r' (error message or empty) and `pixels` per 'i'. `renderer` is read
// after `setup` succeeds, so set-up may fill it in.
template <typename Setup, typename Frame, typename Pixels>
int serve_frames(const std::string& renderer, Setup setup, Frame frame, Pixels pixels) {
  const auto fail = [](const std::string& message) {
    write_all(kChildOut, "e", 1);
    write_string(kChildOut, message);
    return 1;
  };
  if (std::string e = setup(); !e.empty()) return fail(e);
  write_all(kChildOut, "k", 1);
  write_string(kChildOut, renderer);
  for (char request = 0; read_all(kChildIn, &request, 1) && request != 'q';) {
    if (request == 'r') {
      if (std::string e = frame(); !e.empty()) return fail(e);
      write_all(kChildOut, "d", 1);
    } else if (request == 'i') {
      const std::vector<std::uint8_t> bytes = pixels();
      write_all(kChildOut, bytes.data(), bytes.size());
    }
  }
  return 0;
}

}  // namespace rastrum_bench
