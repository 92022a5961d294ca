// Pictures of quadric cases through OSMesa: a small off-screen context, and a fixed scene
// (a tilted view, a light when the quadric has normals, a checkerboard texture when it has
// texture coordinates) that both the tests and the Mesa reference program draw.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "quadric_case.hpp"

namespace glu_test {

constexpr int kPictureSize = 64;

class OffscreenContext {
 public:
  // Empty when OSMesa refuses the context; error() says why.
  static std::unique_ptr<OffscreenContext> create(int width, int height, std::string& error);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  int width() const { return width_; }
  int height() const { return height_; }
  // RGBA8, rows bottom to top, after glFinish.
  std::vector<std::uint8_t> read_pixels() const;
  // Whether this kind of context draws textures (render_case binds one for textured cases).
  static bool has_textures();

 private:
  OffscreenContext() = default;
  void* context_ = nullptr;
  int width_ = 0, height_ = 0;
  std::vector<std::uint8_t> buffer_;  // the colour buffer, where the context needs one
};

// An 8 x 8 checkerboard as the current GL_TEXTURE_2D, modulating; the context's own.
void bind_checkerboard_texture();

// Clears the context and draws the case in the fixed scene; returns the quadric's error.
int render_case(const QuadricCase& q);

}  // namespace glu_test
