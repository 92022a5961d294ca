// How both polygon rasterizers read an edge piece, private to the raster module: its
// direction, its supporting segment ordered bottom to top, and the scanlines it crosses.
#pragma once

#include <algorithm>
#include <cmath>
#include <utility>

#include "rastrum/raster/polygon.hpp"

namespace rastrum::raster::detail {

struct PieceRows {
  int dir;               // +1 when the piece runs upward
  Point2d lower, upper;  // the supporting segment's lower and upper end
  int j_first, j_last;   // scanlines ylo <= j < yhi of the piece inside [y_begin, y_end)
};

// False when the piece is horizontal (it takes no part) or crosses no scanline of
// [y_begin, y_end). Crossings come from the supporting segment, the rows from the piece.
inline bool piece_rows(const EdgePiece& piece, int y_begin, int y_end, PieceRows& out) {
  if (piece.from.y == piece.to.y) return false;
  out.dir = piece.from.y < piece.to.y ? 1 : -1;
  out.lower = piece.line_from, out.upper = piece.line_to;
  if (out.upper.y < out.lower.y) std::swap(out.lower, out.upper);
  const double ylo = std::min(piece.from.y, piece.to.y);
  const double yhi = std::max(piece.from.y, piece.to.y);
  if (ylo >= double(y_end) || yhi <= double(y_begin)) return false;
  out.j_first = ylo <= double(y_begin) ? y_begin : int(std::ceil(ylo));
  out.j_last = (yhi > double(y_end) ? y_end : int(std::ceil(yhi))) - 1;
  return out.j_first <= out.j_last;
}

}  // namespace rastrum::raster::detail
