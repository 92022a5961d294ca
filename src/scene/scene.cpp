// Rendering a validated scene with the raster module.
#include "rastrum/scene/scene.hpp"

#include <span>
#include <string>
#include <type_traits>

namespace rastrum::scene {

Status draw_shape(Image& image, const Shape& shape) {
  return std::visit(
      [&image](const auto& s) -> Status {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, LineShape>) {
          raster::LineOptions options;
          options.algorithm = s.algorithm;
          return raster::draw_line(image, s.from, s.to, s.color, options);
        } else if constexpr (std::is_same_v<T, PolylineShape>) {
          return raster::draw_polyline(image, s.points, s.closed, s.color, s.algorithm);
        } else {
          static_assert(std::is_same_v<T, PolygonShape>);
          if (s.algorithm == PolygonAlgorithm::half_space)
            return make_error(
                "the half-space rasterizer is not available in this version of rastrum");
          raster::PolygonOptions options;
          options.rule = s.fill_rule;
          return raster::fill_polygon(image, std::span<const Point2d>(s.points), s.color, options);
        }
      },
      shape);
}

Result<Image> render_scene(const Scene& scene, const RenderOptions& options) {
  auto image = Image::create(scene.canvas.width, scene.canvas.height, scene.canvas.background);
  if (!image) return make_error("canvas: " + image.error().message);
  const std::size_t total = scene.shapes.size();
  for (std::size_t i = 0; i < total; ++i) {
    if (auto status = draw_shape(*image, scene.shapes[i]); !status)
      return make_error("shapes[" + std::to_string(i) + "]: " + status.message());
    if (options.progress) options.progress(i + 1, total);
  }
  return image;
}

}  // namespace rastrum::scene
