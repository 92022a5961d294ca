// A program outside the project that uses the installed library.
#include <rastrum/io/png.hpp>
#include <rastrum/raster/line.hpp>
#include <rastrum/raster/polygon.hpp>

#include <cstdio>
#include <vector>

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  auto image = rastrum::Image::create(32, 32);
  if (!image) return 1;
  std::vector<rastrum::Point2d> tri{{2, 2}, {30, 4}, {10, 28}};
  if (!rastrum::raster::fill_polygon(*image, tri, {255, 128, 0, 255})) return 1;
  if (!rastrum::raster::draw_line(*image, {0, 31}, {31, 0}, {0, 255, 0, 255})) return 1;
  if (!rastrum::io::write_png(*image, argv[1])) return 1;
  auto back = rastrum::io::read_png(argv[1]);
  if (!back || !(*back == *image)) return 1;
  std::printf("consumer ok\n");
  return 0;
}
