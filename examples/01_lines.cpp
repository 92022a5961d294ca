// Chapter "scan conversion of lines": the same lines by the notes' two algorithms.
// Draws a fan of lines in every octant, DDA in the left half and midpoint in the right,
// writes lines.png, and counts where the two disagree over a whole octant of lines.
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "rastrum/io/png.hpp"
#include "rastrum/raster/line.hpp"

using namespace rastrum;

int main() {
  auto image = Image::create(512, 256, {16, 20, 30, 255});
  if (!image) return 1;
  int differ = 0, total = 0;
  for (int k = 0; k < 48; ++k) {
    const double angle = 2 * M_PI * k / 48;
    const std::int64_t dx = std::llround(110 * std::cos(angle));
    const std::int64_t dy = std::llround(110 * std::sin(angle));
    const Rgba8 color{std::uint8_t(120 + 2 * k), std::uint8_t(200 - 3 * k), 255, 255};
    for (int half = 0; half < 2; ++half) {
      const Point2i centre{128 + 256 * half, 128};
      const auto algorithm =
          half == 0 ? raster::LineAlgorithm::dda : raster::LineAlgorithm::midpoint;
      if (!raster::draw_line(*image, centre, {centre.x + dx, centre.y + dy}, color, {algorithm}))
        return 1;
    }
  }
  // Every line of the first octant with dx <= 40: where do the two algorithms disagree?
  // Only where the ideal line passes (nearly) half-way between two pixels: midpoint
  // breaks exact ties downward, DDA's rounded sum lands on either side.
  for (std::int64_t dx = 1; dx <= 40; ++dx) {
    for (std::int64_t dy = 0; dy <= dx; ++dy) {
      auto a = raster::line_pixels({0, 0}, {dx, dy}, {0, 0, 40, 40}, {raster::LineAlgorithm::dda});
      auto b = raster::line_pixels({0, 0}, {dx, dy}, {0, 0, 40, 40});
      if (!a || !b || a->size() != b->size()) return 1;
      for (std::size_t i = 0; i < a->size(); ++i) {
        differ += (*a)[i] != (*b)[i];
        if (std::llabs((*a)[i].y - (*b)[i].y) > 1) return 1;
      }
      total += int(a->size());
    }
  }
  std::printf("first-octant lines with dx <= 40: %d pixels, DDA and midpoint differ at %d\n", total,
              differ);
  return io::write_png(*image, "lines.png") ? 0 : 1;
}
