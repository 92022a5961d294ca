// The half-space rasterizer, private to the raster module: polygon.cpp dispatches to it.
#pragma once

#include <functional>
#include <span>

#include "rastrum/raster/polygon.hpp"

namespace rastrum::raster::detail {

// Emits the spans of the polygon made of `pieces` inside `clip` (checked and not empty),
// exactly the spans the scanline algorithm emits for the same input: rows bottom to top,
// left to right, maximal.
void scan_half_space(std::span<const EdgePiece> pieces, PixelRect clip,
                     const PolygonOptions& options, const std::function<void(Span)>& emit,
                     ScanStats* stats);

}  // namespace rastrum::raster::detail
