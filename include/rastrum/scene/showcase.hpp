// The built-in showcase: a poster of what rastrum draws, made of scene shapes (so it
// renders through the same path as any scene file) and, in its last panel, of pictures
// drawn through the OpenGL 1.x front end. Each panel is a function that adds its shapes
// inside its area; later capabilities add panels to the list.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "rastrum/core/image.hpp"
#include "rastrum/scene/scene.hpp"

namespace rastrum::scene {

inline constexpr int kShowcaseWidth = 1024;
inline constexpr int kShowcaseHeight = 2920;

struct ShowcasePanel {
  std::string_view name;
  // Where the panel draws, in canvas pixels (inclusive bounds).
  PixelRect area;
  void (*build)(std::vector<Shape>& shapes, const PixelRect& area);
};

// The panels, in drawing order.
std::span<const ShowcasePanel> showcase_panels();

// The poster's scene shapes: every panel, the OpenGL one as its empty card.
Scene showcase_scene();

// The whole poster: the scene rendered, then the OpenGL panel's pictures drawn in.
Result<Image> render_showcase(const RenderOptions& options = {});

}  // namespace rastrum::scene
