// The Hausdorff distance of the course notes ("fractals and iterated function systems"),
// the distance in which contractive maps bring sets closer: the largest distance from a
// point of one set to the nearest point of the other, taken both ways,
//   h(A, B) = max(max_{a in A} min_{b in B} |a - b|, max_{b in B} min_{a in A} |a - b|).
// It is 0 exactly for equal (closed) sets, symmetric, and obeys the triangle inequality.
//
// For rasters the sets are the nonzero pixels, and distances come from an exact Euclidean
// distance transform (Felzenszwalb and Huttenlocher's lower envelope of parabolas, one pass
// along columns and one along rows, in integers), so the squared distance is an exact
// integer and the distance its square root. Empty sets have no Hausdorff distance: every
// call fails on one rather than answer infinity.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "rastrum/core/gray_image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::fractal {

// Squared Euclidean distance from every pixel to the nearest nonzero pixel.
struct DistanceField {
  int width = 0, height = 0;
  // Row j at index j * width, as GrayImage; below 2^29, as sides are at most 16384.
  std::vector<std::int32_t> squared;
  std::int64_t at(int i, int j) const {
    return squared[std::size_t(j) * std::size_t(width) + std::size_t(i)];
  }
};

// O(width * height). Fails when `features` has no nonzero pixel.
Result<DistanceField> squared_distance_transform(const GrayImage& features);

// max over nonzero pixels of `from` of the squared distance to the nearest nonzero pixel
// of `to`: the directed Hausdorff distance, squared, exact. Same sizes; both non-empty.
Result<std::int64_t> squared_directed_hausdorff(const GrayImage& from, const GrayImage& to);

// The symmetric distance squared (exact), and in pixels (sqrt of that integer).
Result<std::int64_t> squared_hausdorff_distance(const GrayImage& a, const GrayImage& b);
Result<double> hausdorff_distance(const GrayImage& a, const GrayImage& b);

// Point sets. Coordinates must be finite. Distances are computed as
// sqrt(dx * dx + dy * dy) of the pair that decides, so every method below returns the same
// double for the same input.
Result<double> hausdorff_distance(std::span<const Point2d> a, std::span<const Point2d> b);
// Every pair: O(|a| |b|). The reference for the others.
Result<double> hausdorff_distance_brute_force(std::span<const Point2d> a,
                                              std::span<const Point2d> b);
// A uniform grid over each set (about one point per cell), searched in rings of cells
// around the query until no unseen cell can be nearer; a query stops early once it is
// nearer than the largest distance found so far, since it cannot raise the maximum.
Result<double> hausdorff_distance_grid(std::span<const Point2d> a, std::span<const Point2d> b);

}  // namespace rastrum::fractal
