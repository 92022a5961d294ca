// rastrum_w7_input DIR: writes the W7 picture (4096 x 4096 grey, workloads.hpp) as
// DIR/w7.pgm (binary PGM, for ImageMagick) and DIR/w7.png (8-bit grey, for rastrum), both
// with buffer row 0 as the file's first row, so every program sees the same picture.
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "rastrum/core/gray_image.hpp"
#include "rastrum/io/png.hpp"
#include "workloads.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: rastrum_w7_input DIR\n");
    return 2;
  }
  const std::string dir = argv[1];
  const std::vector<std::uint8_t> pixels = rastrum_bench::w7_gray();
  const int side = rastrum_bench::kW7Side;

  const std::string header = "P5\n" + std::to_string(side) + " " + std::to_string(side) + "\n255\n";
  std::vector<std::uint8_t> pgm(header.begin(), header.end());
  pgm.insert(pgm.end(), pixels.begin(), pixels.end());
  if (auto s = rastrum::io::write_file_atomic(dir + "/w7.pgm", pgm); !s) {
    std::fprintf(stderr, "rastrum_w7_input: %s\n", s.message().c_str());
    return 1;
  }

  // rastrum stores rows bottom to top; the PNG encoder writes the top row first.
  rastrum::GrayImage image = rastrum::GrayImage::create(side, side).value();
  for (int y = 0; y < side; ++y) {
    for (int x = 0; x < side; ++x)
      image.at(x, side - 1 - y) = pixels[std::size_t(y) * std::size_t(side) + std::size_t(x)];
  }
  auto png = rastrum::io::encode_png_gray(image);
  if (!png) {
    std::fprintf(stderr, "rastrum_w7_input: %s\n", png.error().message.c_str());
    return 1;
  }
  if (auto s = rastrum::io::write_file_atomic(dir + "/w7.png", *png); !s) {
    std::fprintf(stderr, "rastrum_w7_input: %s\n", s.message().c_str());
    return 1;
  }
  return 0;
}
