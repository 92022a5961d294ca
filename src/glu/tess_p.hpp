// The tessellator's geometry, apart from GLU's state machine and callbacks: contours in,
// triangles or boundary loops out. Private to librastrum-glu.
#pragma once

#include <GL/glu.h>

#include <cstddef>
#include <vector>

namespace rastrum::glu_tess {

struct InputVertex {
  double xyz[3];
  void* data;
};

// What the geometry asks of its caller: new vertices at crossings, and the output.
class Sink {
 public:
  virtual ~Sink() = default;
  // A vertex where two edges cross; returns its user data, or nullptr when none can be
  // made (no combine callback, or the callback gave none).
  virtual void* combine(const double xyz[3], void* const data[4], const float weights[4]) = 0;
  virtual void begin(GLenum type) = 0;
  virtual void edge_flag(bool boundary) = 0;
  virtual void vertex(void* data) = 0;
  virtual void end() = 0;
};

struct Options {
  GLenum winding_rule = GLU_TESS_WINDING_ODD;
  bool boundary_only = false;
  bool edge_flags = false;       // GL_TRIANGLES with an edge flag before each change
  double normal[3] = {0, 0, 0};  // all zero: computed from the vertices
};

enum class Status { kOk, kNeedCombine };

// Tessellates one polygon. Reports kNeedCombine (and sends nothing) when edges cross and
// the sink cannot make the vertex at a crossing.
Status tessellate(const std::vector<std::vector<InputVertex>>& contours, const Options& options,
                  Sink& sink);

// Exact sign of the orientation of c about the directed line a -> b (+1 counter-clockwise),
// for finite coordinates up to GLU_TESS_MAX_COORD. Exposed for the tests.
int orient2d(double ax, double ay, double bx, double by, double cx, double cy);

}  // namespace rastrum::glu_tess
