// Weiler-Atherton clipping with reusable scratch memory (docs/weiler-atherton.md).
//
// clip_weiler_atherton (clip_polygon.hpp) is the plain entry point; a WeilerAthertonClipper
// gives the same results and keeps its working buffers between calls, so clipping many
// pairs in a loop allocates only the output.
#pragma once

#include <memory>

#include "rastrum/core/result.hpp"
#include "rastrum/geometry/clip_polygon.hpp"
#include "rastrum/geometry/polygon2.hpp"

namespace rastrum::geometry {

// Most vertices (subject and window together) that one clip accepts.
inline constexpr std::size_t kMaxClipVertices = std::size_t(1) << 24;
// Largest coordinate magnitude accepted, so that products of coordinate differences (the
// crossing points' arithmetic) cannot overflow.
inline constexpr double kMaxClipCoordinate = 1e150;

class WeilerAthertonClipper {
 public:
  WeilerAthertonClipper();
  ~WeilerAthertonClipper();
  WeilerAthertonClipper(WeilerAthertonClipper&&) noexcept;
  WeilerAthertonClipper& operator=(WeilerAthertonClipper&&) noexcept;

  // The intersection of subject and window, as clip_weiler_atherton.
  Result<MultiPolygon> intersect(const MultiPolygon& subject, const MultiPolygon& window,
                                 ClipOrigins* origins = nullptr);

 private:
  struct Scratch;
  std::unique_ptr<Scratch> scratch_;
};

}  // namespace rastrum::geometry
