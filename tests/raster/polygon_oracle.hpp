// A brute-force oracle for polygon scan conversion in exact rational arithmetic, written
// from the pixel rule of polygon.hpp and nothing else: on row j every piece with
// ylo <= j < yhi crosses at the rational X(j) of its supporting segment; pixel (i, j) is
// inside when the crossings with X(j) <= i are odd in number (even-odd) or their
// directions do not sum to zero (nonzero).
#pragma once

#include <gmpxx.h>

#include <algorithm>
#include <cstddef>
#include <span>
#include <utility>
#include <vector>

#include "rastrum/raster/polygon.hpp"

namespace rastrum::raster::oracle {

using Polygon = std::vector<std::vector<Point2d>>;
using Mask = std::vector<std::vector<int>>;  // [j - ymin][i - xmin]: 1 inside, 0 outside

// The edges of closed contours, each its own support.
inline std::vector<EdgePiece> pieces_of(const Polygon& contours) {
  std::vector<EdgePiece> pieces;
  for (const auto& c : contours)
    for (std::size_t k = 0; k < c.size(); ++k) {
      const Point2d a = c[k], b = c[(k + 1) % c.size()];
      pieces.push_back({a, b, a, b});
    }
  return pieces;
}

inline Mask mask_of(std::span<const EdgePiece> pieces, PixelRect clip, FillRule rule) {
  const auto w = std::size_t(clip.xmax - clip.xmin + 1), h = std::size_t(clip.ymax - clip.ymin + 1);
  Mask m(h, std::vector<int>(w, 0));
  for (std::size_t jj = 0; jj < h; ++jj) {
    const double j = double(clip.ymin + std::int64_t(jj));
    // Each crossing's first column ceil(X(j)), clamped just outside the clip, with its
    // direction.
    std::vector<std::pair<std::int64_t, int>> crossings;
    for (const EdgePiece& p : pieces) {
      if (p.from.y == p.to.y) continue;
      const double ylo = std::min(p.from.y, p.to.y), yhi = std::max(p.from.y, p.to.y);
      if (!(ylo <= j && j < yhi)) continue;
      Point2d a = p.line_from, b = p.line_to;
      if (b.y < a.y) std::swap(a, b);
      const mpq_class xl(a.x), yl(a.y), xh(b.x), yh(b.y);
      const mpq_class x = xl + (mpq_class(j) - yl) * (xh - xl) / (yh - yl);
      mpz_class c;
      mpz_cdiv_q(c.get_mpz_t(), x.get_num_mpz_t(), x.get_den_mpz_t());
      std::int64_t column = clip.xmax + 1;
      if (c < clip.xmin) {
        column = clip.xmin - 1;
      } else if (c <= clip.xmax) {
        column = c.get_si();
      }
      crossings.push_back({column, p.from.y < p.to.y ? 1 : -1});
    }
    for (std::size_t ii = 0; ii < w; ++ii) {
      const std::int64_t i = clip.xmin + std::int64_t(ii);
      int count = 0, winding = 0;
      for (const auto& [column, dir] : crossings) {
        if (column <= i) {
          ++count;
          winding += dir;
        }
      }
      m[jj][ii] = rule == FillRule::even_odd ? (count & 1) : winding != 0;
    }
  }
  return m;
}

inline Mask mask_of(const Polygon& contours, PixelRect clip, FillRule rule) {
  const std::vector<EdgePiece> pieces = pieces_of(contours);
  return mask_of(pieces, clip, rule);
}

// The pixel set of a span list, in the same layout.
inline Mask mask_of_spans(const std::vector<Span>& spans, PixelRect clip) {
  const auto w = std::size_t(clip.xmax - clip.xmin + 1), h = std::size_t(clip.ymax - clip.ymin + 1);
  Mask m(h, std::vector<int>(w, 0));
  for (const Span& s : spans)
    for (int i = s.x0; i < s.x1; ++i)
      m[std::size_t(s.y - clip.ymin)][std::size_t(i - clip.xmin)] += 1;
  return m;
}

}  // namespace rastrum::raster::oracle
