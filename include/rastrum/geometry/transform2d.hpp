// 2D transformations as 3x3 homogeneous matrices (course notes, "transformations in 2D").
//
// A point (x, y) is the column (x, y, 1) and a vector (x, y) is the column (x, y, 0), so one
// matrix product moves points and turns vectors alike: the translation column reaches points
// and leaves vectors alone. An affine matrix has the bottom row (0, 0, 1):
//
//   [x']   [a b c] [x]
//   [y'] = [d e f] [y]        x' = a x + b y + c,  y' = d x + e y + f
//   [1 ]   [0 0 1] [1]
//
// [[a, b], [d, e]] is the linear part and (c, f) the translation.
//
// Composition order. M2 * M1 applies M1 first. A list of transformations in the order in
// which they act (the scene format's `transform` list: the first OP acts first) composes to
// M = M_n * ... * M_2 * M_1; `compose` builds exactly that product.
//
// Non-finite input. The constructors that return a plain Mat3 pass NaN and infinities
// through into the entries (`is_finite` tells); those that return a Result refuse them.
// The dot product, the perpendicular (perp(v) = (-v.y, v.x)) and the 2D cross product are in
// rastrum/core/vec.hpp.
#pragma once

#include <span>

#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"

namespace rastrum::geometry {

// p -> p + d.
Mat3 translation(Vec2d d);

// Counter-clockwise by `degrees` about `about`: T(about) R T(-about). The angle is reduced
// modulo 360 exactly, so whole multiples of 90 degrees give cosines and sines of exactly
// 0 and +-1 (four quarter turns about the origin are exactly the identity).
Mat3 rotation(double degrees, Point2d about = {0, 0});

// Scales x by factors.x and y by factors.y, keeping `about` fixed; {s, s} is the uniform
// scaling of the notes.
Mat3 scaling(Vec2d factors, Point2d about = {0, 0});

// Scales the component along `direction` by `factor` and keeps the perpendicular one, about
// `about`: with u = direction / |u| and q = p - about, p' = about + q + (factor - 1)(q.u) u.
// Fails for a zero or non-finite direction or a non-finite factor or point.
Result<Mat3> scaling_along(Vec2d direction, double factor, Point2d about = {0, 0});

// Moves each point along `direction` by `factor` times its signed distance from the line
// through `about` along `direction` (positive on the left, where perp(direction) points):
// with u = direction / |u|, p' = p + factor * cross(u, p - about) * u. Along (1, 0) this is
// x' = x + factor (y - about.y). Determinant exactly 1 in exact arithmetic: areas are kept.
// Fails for a zero or non-finite direction or a non-finite factor or point.
Result<Mat3> shear(Vec2d direction, double factor, Point2d about = {0, 0});

// The mirror image in the line through p0 and p1. Fails when p0 == p1 or a coordinate is not
// finite.
Result<Mat3> reflection(Point2d p0, Point2d p1);

// The affine map taking from[i] to to[i] for i = 0, 1, 2. Its six coefficients are computed
// from the exact rational solution and each rounded once to the nearest double (ties to
// even), so a map whose solution is representable is found exactly. Fails when the `from`
// points are collinear (decided exactly with orient2d: nearly collinear points succeed),
// when a coordinate is not finite, or when a coefficient exceeds the double range. Integer
// and other grid coordinates are solved in doubles, each step proven exact (the same bits);
// the rest with GMP rationals.
Result<Mat3> affine_from_points(std::span<const Point2d, 3> from, std::span<const Point2d, 3> to);

// T(about) * m * T(-about): the transformation m performed with `about` as the origin.
Mat3 about_point(const Mat3& m, Point2d about);

// The product that applies the matrices in the order given: for {M1, M2, ..., Mn} it is
// Mn * ... * M2 * M1. An empty list gives the identity.
Mat3 compose(std::span<const Mat3> in_order_of_application);
// `first`, then `second`: second * first.
Mat3 then(const Mat3& first, const Mat3& second);

// Points get the translation, vectors do not. A non-affine (projective) matrix divides by
// the homogeneous w for points.
Point2d apply(const Mat3& m, Point2d p);
Vec2d apply(const Mat3& m, Vec2d v);

// Whether the bottom row is exactly (0, 0, 1).
bool is_affine(const Mat3& m);
bool is_finite(const Mat3& m);

// The inverse matrix. Fails when the matrix is singular (decided exactly for affine
// matrices), has a non-finite entry, or the inverse does not fit in doubles. An affine
// matrix has an affine inverse, with the bottom row exactly (0, 0, 1).
Result<Mat3> inverse(const Mat3& m);

// The area weight of a map: |det| of the linear part, the factor by which it multiplies
// every area (used to weight the maps of an iterated function system).
double area_scale(const Mat3& m);

// The affine map (top two rows of the matrix) as M = T * R * S * H, acting right to left:
// first the shear H (x' = x + shear * y), then the scaling S = diag(scale.x, scale.y), then
// the counter-clockwise rotation R, then the translation T. This is the QR factorisation of
// the linear part, which exists for every matrix, singular ones included:
//   scale.x = |first column| >= 0; scale.y < 0 exactly when the map reverses orientation;
//   rotation_degrees in (-180, 180], 0 when the linear part is zero.
struct AffineParts {
  Vec2d translation;
  double rotation_degrees = 0;
  Vec2d scale{1, 1};
  double shear = 0;
  bool reflection = false;  // determinant < 0, carried by scale.y < 0
};
AffineParts decompose(const Mat3& m);
// translation(t) * rotation(degrees) * scaling(scale) * (x-shear), the inverse of decompose.
Mat3 recompose(const AffineParts& parts);

// What kind of map an affine matrix is. With L its linear part, L splits into a conformal
// part C = [[p, -q], [q, p]] and an anti-conformal part A = [[r, s], [s, -r]] (L = C + A).
// Conventions:
//   similarity:  keeps all angles, orientation possibly reversed (A = 0 or C = 0): a rigid
//                map times a uniform scaling; reflections included.
//   conformal:   keeps angles and orientation (A = 0, L != 0), the usual meaning of the
//                word: translations, rotations, uniform scalings and their products.
//   rigid:       keeps distances (a similarity of scale 1): rotations, translations,
//                reflections.
// Tolerances: `tolerance` bounds |A| relative to |L| for the angle tests, |det| relative to
// |L|^2 / 2 for singularity, and absolute differences for the dimensionless comparisons with
// 1 (rigid, area-preserving, identity linear part) and for the translation of `identity`.
// tolerance = 0 asks for exact answers on the double entries as they are. A non-affine
// (projective) matrix reports affine = false, its 3x3 determinant and singularity, and
// false for every other flag.
struct AffineClass {
  bool affine = true;
  bool identity = false;
  bool translation_only = false;  // linear part the identity (the identity included)
  bool rigid = false;
  bool similarity = false;
  bool conformal = false;
  bool area_preserving = false;         // |det| = 1 (reflections included)
  bool orientation_preserving = false;  // det > 0
  bool singular = false;
  double determinant = 0;  // of the linear part, the same as of the whole affine matrix
  double area_scale = 0;   // |determinant|
  double scale = 0;        // for a similarity, the factor by which it multiplies lengths
};
AffineClass classify(const Mat3& m, double tolerance = 1e-12);

}  // namespace rastrum::geometry
