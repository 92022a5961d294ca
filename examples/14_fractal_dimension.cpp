// Chapter "fractals and iterated function systems", fractal dimension: box counting on
// three sets drawn exactly, a Sierpinski gasket (Pascal's triangle mod 2 on a 2048 grid),
// a Koch curve (seven subdivisions, drawn as a polyline) and a filled square. The plot shows
// log N(s) against log(1/s) for every box size s, one colour per set (gasket red, Koch
// blue, square green); filled markers are the sizes in the fitted window, hollow ones the
// sizes left out, and the line is the fit, whose slope is the dimension. Grey ticks on the
// x axis mark the powers of 2, on the y axis every unit of log N. Prints each estimate
// beside the similarity dimension. Writes fractal-dimension.png, or the path given.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "rastrum/fractal/dimension.hpp"
#include "rastrum/io/png.hpp"
#include "rastrum/raster/line.hpp"
#include "rastrum/raster/polygon.hpp"

using namespace rastrum;
namespace fr = rastrum::fractal;

namespace {

constexpr int kWidth = 720, kHeight = 540, kMargin = 40;

GrayImage gasket() {
  GrayImage image = *GrayImage::create(2048, 2048);
  for (int j = 0; j < 2048; ++j)
    for (int i = 0; i < 2048; ++i)
      image.at(i, j) = (i & j) == 0 ? 1 : 0;
  return image;
}

GrayImage koch() {
  std::vector<Point2d> points{{20, 20}, {4076, 20}};
  for (int level = 0; level < 7; ++level) {
    std::vector<Point2d> next;
    for (std::size_t k = 0; k + 1 < points.size(); ++k) {
      const Point2d a = points[k];
      const Vec2d d = points[k + 1] - a;
      next.insert(next.end(), {a, a + (1.0 / 3) * d, a + 0.5 * d + (std::sqrt(3.0) / 6) * perp(d),
                               a + (2.0 / 3) * d});
    }
    next.push_back(points.back());
    points = std::move(next);
  }
  std::vector<Point2i> pixels;
  for (const Point2d p : points)
    pixels.push_back({std::llround(p.x), std::llround(p.y)});
  Image image = *Image::create(4096, 1280, {0, 0, 0, 255});
  (void)raster::draw_polyline(image, pixels, false, {255, 255, 255, 255});
  return to_gray(image);
}

GrayImage square() {
  GrayImage image = *GrayImage::create(1500, 1200);
  for (int j = 100; j < 1124; ++j)
    for (int i = 200; i < 1224; ++i)
      image.at(i, j) = 1;
  return image;
}

// Plot coordinates: x = log(1/s) in [-8.5, 0.5], y = log N in [-0.5, 15].
constexpr double kXMin = -8.5, kXMax = 0.5, kYMin = -0.5, kYMax = 15;
Point2d to_pixel(double x, double y) {
  return {kMargin + (x - kXMin) / (kXMax - kXMin) * (kWidth - 2 * kMargin),
          kMargin + (y - kYMin) / (kYMax - kYMin) * (kHeight - 2 * kMargin)};
}
Point2i rounded(Point2d p) {
  return {std::llround(p.x), std::llround(p.y)};
}

void line(Image& image, Point2d a, Point2d b, Rgba8 color) {
  (void)raster::draw_line(image, rounded(a), rounded(b), color);
}

void marker(Image& image, Point2d c, Rgba8 color, bool filled) {
  const double r = 4;
  const std::vector<Point2d> box{
      {c.x - r, c.y - r}, {c.x + r, c.y - r}, {c.x + r, c.y + r}, {c.x - r, c.y + r}};
  if (filled) {
    (void)raster::fill_polygon(image, box, color);
  } else {
    std::vector<Point2i> outline;
    for (const Point2d p : box)
      outline.push_back(rounded(p));
    (void)raster::draw_polyline(image, outline, true, color);
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "fractal-dimension.png";
  Image plot = *Image::create(kWidth, kHeight, {255, 255, 255, 255});
  const Rgba8 axis{0, 0, 0, 255}, tick{150, 150, 150, 255};
  // Axes through the plot's lower-left corner; ticks every power of 2 and every unit.
  line(plot, to_pixel(kXMin, kYMin), to_pixel(kXMax, kYMin), axis);
  line(plot, to_pixel(kXMin, kYMin), to_pixel(kXMin, kYMax), axis);
  for (int k = 0; k <= 12; ++k) {
    const Point2d p = to_pixel(-k * std::log(2.0), kYMin);
    line(plot, p, {p.x, p.y - 8}, tick);
  }
  for (int y = 0; y <= 15; ++y) {
    const Point2d p = to_pixel(kXMin, y);
    line(plot, p, {p.x - 8, p.y}, tick);
  }

  struct Set {
    const char* name;
    GrayImage image;
    double similarity_dimension;
    Rgba8 color;
  };
  const std::vector<Set> sets{
      {"Sierpinski gasket", gasket(), std::log(3.0) / std::log(2.0), {200, 30, 30, 255}},
      {"Koch curve", koch(), std::log(4.0) / std::log(3.0), {30, 60, 200, 255}},
      {"filled square", square(), 2.0, {20, 140, 50, 255}}};
  for (const Set& set : sets) {
    auto result = fr::box_count(set.image);
    if (!result) {
      std::fprintf(stderr, "%s: %s\n", set.name, result.error().message.c_str());
      return 1;
    }
    std::printf("%-18s box counting %.4f (R^2 %.5f, sizes %d..%d), similarity %.4f\n", set.name,
                result->dimension, result->r_squared, result->min_box, result->max_box,
                set.similarity_dimension);
    // The fitted line over its window, half a step of sqrt 2 beyond each end.
    const double x0 = std::log(1.0 / result->max_box) - 0.17;
    const double x1 = std::log(1.0 / result->min_box) + 0.17;
    auto fitted = [&](double x) { return result->dimension * x + result->intercept; };
    for (int offset : {0, 1})
      line(plot, to_pixel(x0, fitted(x0)) + Vec2d{0, double(offset)},
           to_pixel(x1, fitted(x1)) + Vec2d{0, double(offset)}, set.color);
    for (std::size_t k = 0; k < result->points.size(); ++k) {
      const int s = result->sizes[k];
      const bool fitted_size = s >= result->min_box && s <= result->max_box;
      marker(plot, to_pixel(result->points[k].first, result->points[k].second), set.color,
             fitted_size);
    }
  }
  if (Status s = io::write_png(plot, path); !s) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  std::printf("wrote %s\n", path.c_str());
  return 0;
}
