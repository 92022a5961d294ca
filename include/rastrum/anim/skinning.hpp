// Skeletal animation: a skeleton of joints with inverse bind matrices, and meshes whose
// vertices follow up to four joints each, deformed by linear blend skinning or by
// dual-quaternion skinning.
//
// Skinning matrix of joint j: M_j = W_j * B_j, where W_j is the joint's world matrix now
// and B_j the inverse of its world matrix in the bind pose. A vertex v with joints j_k and
// weights w_k moves to
//   linear blending:   A v with A = sum_k w_k M_{j_k}   (normals: A^-T n, the inverse
//                                                   transpose of the blended matrix,
//                                                   then normalised)
//   dual quaternions:  the rigid motion of normalize(sum_k s_k w_k dq(M_{j_k})), where s_k
//                      = +-1 keeps every quaternion in the hemisphere of the vertex's
//                      first joint with a positive weight (normals: rotated by the
//                      blend's rotation, then normalised).
// Dual quaternions keep a twisted joint's volume where linear blending collapses it (the
// "candy wrapper"); they take only rigid joint motions (rotation and translation), so a
// scaled joint falls back to linear blending for the vertices it moves.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"
#include "rastrum/render3d/mesh.hpp"

namespace rastrum::anim {

inline constexpr int kMaxJointsPerVertex = 4;
inline constexpr std::size_t kMaxJoints = 1024;  // joints in one skeleton

struct Skeleton {
  std::vector<int> parents;        // per joint: an earlier joint's index or -1
  std::vector<Mat4> inverse_bind;  // per joint: B_j
  friend bool operator==(const Skeleton&, const Skeleton&) = default;
};
// Parents come before their children; matrices are finite; at most kMaxJoints.
Status check_skeleton(const Skeleton& skeleton);

// Inverse bind matrices from the joints' world matrices in the bind pose. Errors when one
// is singular.
Result<std::vector<Mat4>> inverse_bind_matrices(std::span<const Mat4> bind_world);

// What to do with a vertex whose weights do not sum to one.
enum class WeightPolicy {
  normalize,  // divide by the sum (the default; glTF exporters often round weights)
  reject,     // an error naming the vertex, when |sum - 1| > 1e-3
};

// Per vertex: four joint indices and four weights (unused slots weight 0).
struct SkinWeights {
  std::vector<std::array<std::uint16_t, kMaxJointsPerVertex>> joints;
  std::vector<std::array<float, kMaxJointsPerVertex>> weights;
  friend bool operator==(const SkinWeights&, const SkinWeights&) = default;
};

// Checks sizes (one entry per vertex), joint indices below `joint_count`, weights finite
// and >= 0 with a positive sum, and applies the policy: normalises in place, or returns
// the error for the first vertex off by more than 1e-3.
Status prepare_weights(SkinWeights& weights, std::size_t vertex_count, std::size_t joint_count,
                       WeightPolicy policy = WeightPolicy::normalize);

// Every joint's world matrix from its local matrix (parents first).
std::vector<Mat4> joint_world_matrices(const Skeleton& skeleton, std::span<const Mat4> local);
// M_j = W_j * B_j.
std::vector<Mat4> skinning_matrices(const Skeleton& skeleton, std::span<const Mat4> joint_world);

enum class SkinningMethod { linear_blend, dual_quaternion };

// Whether dual-quaternion skinning takes this skinning matrix: bottom row (0, 0, 0, 1) and
// upper 3x3 block R with R^T R = I, each within 1e-6, and det R > 0. A vertex with a
// positive weight on a joint that is not rigid is skinned by linear blending.
bool is_rigid(const Mat4& m);

// The deformed copy of `rest`'s positions and normals (other arrays copied). `weights`
// must have passed prepare_weights for this mesh and skeleton. The fast path works in
// float with SIMD; the results match skin_reference to float rounding (tests bound it).
// The output is the same for any thread count; `threads` 0 means one per hardware thread.
// `out` must be another mesh than `rest` (an error otherwise).
struct SkinOptions {
  SkinningMethod method = SkinningMethod::linear_blend;
  int threads = 1;
  // The portable loop even where the processor has AVX2 and FMA (for tests; the two
  // loops round differently, each within the bound the tests check).
  bool portable = false;
};
Status skin_mesh(const render3d::Mesh& rest, const SkinWeights& weights,
                 std::span<const Mat4> skinning, render3d::Mesh& out,
                 const SkinOptions& options = {});

// The reference: each vertex's weighted sum evaluated directly in double, one vertex at a
// time. Tests compare the fast path with it.
Status skin_reference(const render3d::Mesh& rest, const SkinWeights& weights,
                      std::span<const Mat4> skinning, render3d::Mesh& out,
                      SkinningMethod method = SkinningMethod::linear_blend);

}  // namespace rastrum::anim
