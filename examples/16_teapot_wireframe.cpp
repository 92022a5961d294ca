// Chapter "3D viewing": the Utah teapot from render3d::make_teapot (Newell's 32 Bezier
// patches, 6 x 6 quads each) seen through gluLookAt and gluPerspective, its triangle edges
// projected to the window and drawn with the 2D line rasterizer. Edges of triangles that
// face the eye (counter-clockwise in the window) are drawn in their patch group's colour
// (rim, body, handle, spout, lid, bottom), the hidden side's in light grey beneath them.
// Writes teapot_wireframe.png, or the path given.
#include <array>
#include <cstdio>
#include <string>
#include <vector>

#include "rastrum/io/png.hpp"
#include "rastrum/raster/line.hpp"
#include "rastrum/render3d/mesh.hpp"
#include "rastrum/render3d/transform3d.hpp"

using namespace rastrum;
namespace r3 = rastrum::render3d;

namespace {

constexpr int kWidth = 720, kHeight = 480, kGrid = 6;

// Patch groups in the data's order: rim 0-3, body 4-11, handle 12-15, spout 16-19, lid
// 20-27, bottom 28-31.
Rgba8 group_colour(std::size_t patch) {
  constexpr std::array<Rgba8, 6> colours{{{200, 60, 40, 255},
                                          {30, 90, 170, 255},
                                          {40, 140, 60, 255},
                                          {190, 120, 20, 255},
                                          {130, 50, 150, 255},
                                          {90, 90, 90, 255}}};
  constexpr std::array<std::size_t, 6> first{0, 4, 12, 16, 20, 28};
  std::size_t group = 0;
  while (group + 1 < first.size() && patch >= first[group + 1])
    ++group;
  return colours[group];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string path = argc > 1 ? argv[1] : "teapot_wireframe.png";
  Result<r3::Mesh> teapot = r3::make_teapot(1.0, kGrid);
  if (!teapot) {
    std::fprintf(stderr, "%s\n", teapot.error().message.c_str());
    return 1;
  }
  const r3::Mesh& mesh = *teapot;
  const Mat4 view = *r3::glu_look_at({2.6, 1.8, 3.4}, {0.1, 0.0, 0.0}, {0, 1, 0});
  const Mat4 projection = *r3::glu_perspective(30.0, double(kWidth) / kHeight, 1.0, 20.0);
  const Mat4 transform = projection * view;
  const r3::Viewport viewport{0, 0, kWidth, kHeight};

  // Window coordinates of every vertex (the image's y grows up, as the window's does).
  std::vector<Point2i> window(mesh.vertex_count());
  for (std::size_t v = 0; v < mesh.vertex_count(); ++v) {
    const Point3d p{mesh.positions[3 * v], mesh.positions[3 * v + 1], mesh.positions[3 * v + 2]};
    const Point3d ndc = r3::project(r3::apply(transform, r3::homogeneous(p)));
    const Point3d w = r3::ndc_to_window(ndc, viewport, {});
    window[v] = {std::int64_t(w.x + 0.5), std::int64_t(w.y + 0.5)};
  }

  Image image = *Image::create(kWidth, kHeight, {255, 255, 255, 255});
  const std::size_t per_patch = std::size_t(kGrid + 1) * std::size_t(kGrid + 1);
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      const std::array<std::uint32_t, 3> c{mesh.indices[3 * t], mesh.indices[3 * t + 1],
                                           mesh.indices[3 * t + 2]};
      const Point2i a = window[c[0]], b = window[c[1]], d = window[c[2]];
      const std::int64_t twice_area = (b.x - a.x) * (d.y - a.y) - (b.y - a.y) * (d.x - a.x);
      const bool front = twice_area > 0;  // counter-clockwise on screen
      if (front != (pass == 1)) continue;
      const Rgba8 colour = front ? group_colour(c[0] / per_patch) : Rgba8{215, 215, 215, 255};
      for (int k = 0; k < 3; ++k)
        if (Status s = raster::draw_line(image, window[c[k]], window[c[(k + 1) % 3]], colour); !s) {
          std::fprintf(stderr, "%s\n", s.message().c_str());
          return 1;
        }
    }
  }
  if (Status s = io::write_png(image, path); !s) {
    std::fprintf(stderr, "%s\n", s.message().c_str());
    return 1;
  }
  std::printf("teapot: %zu vertices, %zu triangles -> %s\n", mesh.vertex_count(),
              mesh.triangle_count(), path.c_str());
  return 0;
}
