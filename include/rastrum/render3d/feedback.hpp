// The front half of the pipeline without rasterization, for GL's selection and feedback
// modes (GL 1.3 sections 5.2 and 5.3): every primitive of a draw call is transformed, lit,
// flat shaded, clipped against the view volume and the user planes, culled by facing and
// split by the polygon mode exactly as for rendering, and then handed to a callback in
// window coordinates instead of being rasterized.
#pragma once

#include <functional>
#include <span>

#include "rastrum/core/color.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/render3d/pipeline.hpp"

namespace rastrum::render3d {

// One vertex after the viewport transformation: x and y in window coordinates, z in the
// depth range (0..1, not scaled to the depth buffer), w the clip coordinate w. The colour
// is the one rasterization would use (lit, clamped, of the polygon's face, flat shaded);
// the texture coordinates are after generation and the texture matrix.
struct FeedbackVertex {
  Vec4 window{0, 0, 0, 1};
  RgbaF color{1, 1, 1, 1};
  Vec4 texcoord{0, 0, 0, 1};
};

// What reaches rasterization: a point, a line (line_reset when the line stipple restarts
// with it: each line of GL_LINES, the first line drawn of a strip or loop, the first edge
// drawn of a polygon in line mode) or a filled polygon, with its clipped vertices.
enum class FeedbackKind { point, line, line_reset, polygon };

struct FeedbackPrimitive {
  FeedbackKind kind = FeedbackKind::point;
  std::span<const FeedbackVertex> vertices;  // 1, 2, or 3 and more for a polygon
};

using FeedbackSink = std::function<void(const FeedbackPrimitive&)>;

// Runs the draw call's front half and calls `sink` for every primitive left, in order.
// Independent triangles, strips, fans, quads, quad strips and polygons each give one
// polygon (a quad is one polygon, not two triangles). Errors as Renderer::draw's, apart
// from the viewport, which may be empty here; nothing is passed to `sink` then.
Status feedback_draw(const RenderState& state, const VertexArrays& arrays, const DrawCall& call,
                     const FeedbackSink& sink);

}  // namespace rastrum::render3d
