// Fractal dimension (course notes, "fractals and iterated function systems"): the
// similarity dimension of a set of contracting similarities, and a box-counting estimate
// of the dimension of a set drawn into a raster.
//
// Similarity dimension. N maps that each scale by r have D = log N / log(1/r), the notes'
// -log(#transformations) / log(scale factor). Maps with different ratios r_i have the D
// that solves Moran's equation sum_i r_i^D = 1 (the left side falls strictly with D, so
// the root is unique); it equals the Hausdorff dimension of the attractor when the pieces
// do not overlap.
//
// Box counting. N(s) is the number of s x s boxes of a grid that hold a pixel of the set;
// for a set of dimension D, N(s) ~ s^-D, so D is the slope of log N(s) against log(1/s).
// Sizes run over 1, then powers of sqrt 2 rounded to whole pixels; each count is the
// smallest over a few grid offsets (a grid that happens to split the set badly counts
// too many boxes). The slope is a least-squares fit over a window of consecutive sizes
// chosen by one rule (BoxCountOptions): the sizes between min_box_floor and a quarter of
// the set's extent are the candidates; of the windows of at least min_fit_sizes
// consecutive candidates whose R^2 is within r_squared_tie of the largest R^2 of any, the
// longest is taken (the higher R^2 between two of one length).
#pragma once

#include <span>
#include <utility>
#include <vector>

#include "rastrum/core/gray_image.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::fractal {

// Whether `map` is affine (last row 0 0 1) with a linear part r Q, Q orthogonal (a
// rotation or a reflection), r >= 0: the columns are orthogonal and of equal length, to
// within tol relative to their squared lengths.
bool is_similarity(const Mat3& map, double tol = 1e-9);

// r of a similarity (sqrt of |det| of the linear part); fails when `map` is not one.
Result<double> similarity_ratio(const Mat3& map, double tol = 1e-9);

// D with sum_i ratios[i]^D = 1, to 1e-12. Equal ratios give the closed form log N /
// log(1/r); others a Newton iteration kept inside a shrinking bracket. Fails when `ratios`
// is empty or a ratio is not in (0, 1).
Result<double> similarity_dimension(std::span<const double> ratios);

// The same for maps; fails, naming the first offender, when a map is not a similarity
// (then the attractor has no similarity dimension) or does not contract.
Result<double> similarity_dimension(std::span<const Mat3> maps, double tol = 1e-9);

struct BoxCountOptions {
  // Grid offsets per axis tried at each size (offsets t * s / n, t < n); the count is the
  // minimum over the n^2 grids.
  int offsets_per_axis = 3;
  // Sizes below this many pixels are left out of the fit (the pixel scale, where every
  // set looks like a union of squares or lines).
  int min_box_floor = 2;
  // Sizes above extent / max_box_divisor are left out (the whole-set scale, where a few
  // boxes cover everything); extent is the larger side of the set's bounding box.
  int max_box_divisor = 4;
  // Fewest consecutive sizes in the fitted window.
  int min_fit_sizes = 6;
  // How far below the best R^2 a longer window may fall and still be taken.
  double r_squared_tie = 1e-4;
};

struct BoxCountResult {
  double dimension = 0;          // slope of the fit
  double r_squared = 0;          // of the fit over [min_box, max_box]
  int min_box = 0, max_box = 0;  // the fitted sizes, in pixels (of the grid for points)
  // (log(1/s), log N(s)) for every size s counted, in order of growing s.
  std::vector<std::pair<double, double>> points;
  // The box sizes, in the order of `points`, and the fitted line log N = slope x + intercept.
  std::vector<int> sizes;
  double intercept = 0;
};

// The nonzero pixels of `set` are the set. Fails when it has none, or when fewer than
// min_fit_sizes sizes lie in the candidate range (a set a few pixels wide). Needs a
// summed-area table of 4 bytes per pixel; with the default offsets it tests about 4 boxes
// per pixel in all, whatever the set.
Result<BoxCountResult> box_count(const GrayImage& set, const BoxCountOptions& options = {});

// Points are binned into a resolution x resolution grid over their bounding square, then
// counted as a raster. Fails on an empty list, a non-finite coordinate or a resolution
// outside [16, kMaxImageSide].
Result<BoxCountResult> box_count(std::span<const Point2d> points, int resolution = 1024,
                                 const BoxCountOptions& options = {});

}  // namespace rastrum::fractal
