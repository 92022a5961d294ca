// Placeholder until the half-space rasterizer lands: falls back to the scanline path.
#include "raster/half_space_p.hpp"

namespace rastrum::raster::detail {

void scan_half_space(std::span<const EdgePiece> pieces, PixelRect clip,
                     const PolygonOptions& options, const std::function<void(Span)>& emit,
                     ScanStats* stats) {
  PolygonOptions scanline = options;
  scanline.algorithm = PolygonAlgorithm::scanline;
  (void)scan_edges(pieces, clip, scanline, emit, stats);
}

}  // namespace rastrum::raster::detail
