// Mesa's GLU over OSMesa: reads quadric cases, one a line, from standard input and writes,
// for each, the error code as four little-endian bytes and then the kPictureSize squared
// RGBA8 picture of render_case.
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>

#include "render_scene.hpp"

int main() {
  std::string error;
  auto context =
      glu_test::OffscreenContext::create(glu_test::kPictureSize, glu_test::kPictureSize, error);
  if (!context) {
    std::fprintf(stderr, "%s\n", error.c_str());
    return 1;
  }
  std::string line;
  while (std::getline(std::cin, line)) {
    glu_test::QuadricCase q;
    if (!glu_test::from_line(line, q)) return 2;
    const std::uint32_t code = static_cast<std::uint32_t>(glu_test::render_case(q));
    const unsigned char bytes[4] = {
        static_cast<unsigned char>(code), static_cast<unsigned char>(code >> 8),
        static_cast<unsigned char>(code >> 16), static_cast<unsigned char>(code >> 24)};
    std::fwrite(bytes, 1, 4, stdout);
    const auto pixels = context->read_pixels();
    std::fwrite(pixels.data(), 1, pixels.size(), stdout);
  }
  return std::fflush(stdout) == 0 ? 0 : 3;
}
