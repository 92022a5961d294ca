// The window system under GLUT: offscreen GL contexts with an RGBA8 colour buffer and a
// depth buffer. One implementation is compiled into each GLUT library: backend_rastrum.cpp
// (rastrum's own GL) or backend_osmesa.cpp (Mesa, the reference of the conformance tests).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

namespace rastrum::glut {

class Surface {
 public:
  virtual ~Surface() = default;
  // Makes this surface's context current; false when the backend refuses.
  virtual bool make_current() = 0;
  // New buffer sizes with the GL state kept; the contents are undefined afterwards.
  virtual bool resize(int width, int height) = 0;
  // Copies the colour buffer, RGBA8 rows bottom to top, after all drawing has finished.
  virtual bool read_color(std::vector<std::uint8_t>& rgba) = 0;
  virtual int width() const = 0;
  virtual int height() const = 0;
};

// A context of width x height, or null when the size is out of range or memory is short.
std::unique_ptr<Surface> create_surface(int width, int height);
// No context current on this thread.
void release_current();
// The backend's name for glutGet(GLUT_VERSION)-like reports: "rastrum" or "osmesa".
const char* backend_name();

}  // namespace rastrum::glut
