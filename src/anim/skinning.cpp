// Skeletons, skin weights, and linear blend and dual-quaternion skinning: a reference in
// double and a fast path in float.
#include "rastrum/anim/skinning.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <thread>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#endif

#include "rastrum/anim/quaternion.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum::anim {
namespace {

bool finite(const Mat4& m) {
  for (const auto& row : m.m)
    for (double v : row)
      if (!std::isfinite(v)) return false;
  return true;
}

// The checks every skinning call makes on its inputs (weights are assumed prepared; the
// joint indices are checked here because they index memory).
Status check_skin_inputs(const render3d::Mesh& rest, const SkinWeights& weights,
                         std::span<const Mat4> skinning) {
  const std::size_t n = rest.vertex_count();
  if (rest.positions.size() != 3 * n) return make_error("skinning: positions not 3 per vertex");
  if (!rest.normals.empty() && rest.normals.size() != rest.positions.size()) {
    return make_error("skinning: normals neither empty nor one per vertex");
  }
  if (weights.joints.size() != n || weights.weights.size() != n) {
    return make_error("skinning: " + std::to_string(weights.joints.size()) + " joint sets and " +
                      std::to_string(weights.weights.size()) + " weight sets for " +
                      std::to_string(n) + " vertices");
  }
  for (std::size_t j = 0; j < skinning.size(); ++j) {
    if (!finite(skinning[j])) {
      return make_error("skinning: matrix of joint " + std::to_string(j) + " is not finite");
    }
  }
  for (std::size_t v = 0; v < n; ++v) {
    for (int k = 0; k < kMaxJointsPerVertex; ++k) {
      if (weights.joints[v][k] >= skinning.size()) {
        return make_error("skinning: vertex " + std::to_string(v) + " uses joint " +
                          std::to_string(weights.joints[v][k]) + " of " +
                          std::to_string(skinning.size()));
      }
    }
  }
  return {};
}

// Copies what skinning does not change.
void copy_unskinned(const render3d::Mesh& rest, render3d::Mesh& out) {
  out.texcoords = rest.texcoords;
  out.colors = rest.colors;
  out.indices = rest.indices;
  out.positions.resize(rest.positions.size());
  out.normals.resize(rest.normals.size());
}

// The first slot with a positive weight: the hemisphere every dual quaternion of the vertex
// is brought into. Prepared weights have one.
int pivot_slot(const std::array<float, kMaxJointsPerVertex>& w) {
  for (int k = 0; k < kMaxJointsPerVertex; ++k)
    if (w[k] > 0) return k;
  return 0;
}

// ---------------------------------------------------------------------------------------
// The reference, in double.

Vec3d normalize3(Vec3d v) {
  const double len = std::sqrt(v.x * v.x + v.y * v.y + v.z * v.z);
  if (!(len > 0)) return {0, 0, 0};
  return (1 / len) * v;
}

Vec3d cross3(Vec3d a, Vec3d b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

double dot3(Vec3d a, Vec3d b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}

// The direction of A^-T n for the upper 3x3 block A: the cofactor matrix is det(A) A^-T,
// so its product with n, times the sign of det(A), points the same way.
Vec3d normal_by_inverse_transpose(const Mat4& a, Vec3d n) {
  const Vec3d r0{a.m[0][0], a.m[0][1], a.m[0][2]};
  const Vec3d r1{a.m[1][0], a.m[1][1], a.m[1][2]};
  const Vec3d r2{a.m[2][0], a.m[2][1], a.m[2][2]};
  const Vec3d c0 = cross3(r1, r2), c1 = cross3(r2, r0), c2 = cross3(r0, r1);
  const double sign = dot3(r0, c0) < 0 ? -1.0 : 1.0;
  return normalize3(sign * Vec3d{dot3(c0, n), dot3(c1, n), dot3(c2, n)});
}

}  // namespace

bool is_rigid(const Mat4& m) {
  constexpr double kTolerance = 1e-6;
  if (std::abs(m.m[3][0]) > kTolerance || std::abs(m.m[3][1]) > kTolerance ||
      std::abs(m.m[3][2]) > kTolerance || std::abs(m.m[3][3] - 1) > kTolerance) {
    return false;
  }
  // R^T R = I: the columns are orthonormal.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      double s = 0;
      for (int k = 0; k < 3; ++k)
        s += m.m[k][i] * m.m[k][j];
      if (std::abs(s - (i == j ? 1.0 : 0.0)) > kTolerance) return false;
    }
  }
  return render3d::determinant(m) > 0;
}

Status check_skeleton(const Skeleton& skeleton) {
  const std::size_t n = skeleton.parents.size();
  if (n > kMaxJoints) {
    return make_error("skeleton: " + std::to_string(n) + " joints, at most " +
                      std::to_string(kMaxJoints));
  }
  if (skeleton.inverse_bind.size() != n) {
    return make_error("skeleton: " + std::to_string(n) + " parents but " +
                      std::to_string(skeleton.inverse_bind.size()) + " inverse bind matrices");
  }
  for (std::size_t j = 0; j < n; ++j) {
    const int p = skeleton.parents[j];
    if (p < -1 || p >= static_cast<int>(j)) {
      return make_error("skeleton: joint " + std::to_string(j) + " has parent " +
                        std::to_string(p) + ", not an earlier joint or -1");
    }
    if (!finite(skeleton.inverse_bind[j])) {
      return make_error("skeleton: inverse bind matrix of joint " + std::to_string(j) +
                        " is not finite");
    }
  }
  return {};
}

Result<std::vector<Mat4>> inverse_bind_matrices(std::span<const Mat4> bind_world) {
  std::vector<Mat4> out;
  out.reserve(bind_world.size());
  for (std::size_t j = 0; j < bind_world.size(); ++j) {
    const auto inv = render3d::inverse(bind_world[j]);
    if (!inv) {
      return make_error("inverse bind matrices: bind matrix of joint " + std::to_string(j) +
                        " is singular");
    }
    out.push_back(*inv);
  }
  return out;
}

Status prepare_weights(SkinWeights& weights, std::size_t vertex_count, std::size_t joint_count,
                       WeightPolicy policy) {
  if (weights.joints.size() != vertex_count || weights.weights.size() != vertex_count) {
    return make_error("skin weights: " + std::to_string(weights.joints.size()) +
                      " joint sets and " + std::to_string(weights.weights.size()) +
                      " weight sets for " + std::to_string(vertex_count) + " vertices");
  }
  for (std::size_t v = 0; v < vertex_count; ++v) {
    const std::string where = "skin weights: vertex " + std::to_string(v);
    double sum = 0;
    for (int k = 0; k < kMaxJointsPerVertex; ++k) {
      const float w = weights.weights[v][k];
      if (!std::isfinite(w))
        return make_error(where + ": weight " + std::to_string(k) + " is not finite");
      if (w < 0) return make_error(where + ": weight " + std::to_string(k) + " is negative");
      if (weights.joints[v][k] >= joint_count) {
        return make_error(where + ": joint " + std::to_string(weights.joints[v][k]) +
                          " out of range (" + std::to_string(joint_count) + " joints)");
      }
      sum += w;
    }
    if (!(sum > 0)) return make_error(where + ": weights sum to zero");
    if (policy == WeightPolicy::reject && std::abs(sum - 1) > 1e-3) {
      return make_error(where + ": weights sum to " + std::to_string(sum) + ", not 1");
    }
  }
  // Only once every vertex passed: an error leaves the weights as they were.
  for (std::size_t v = 0; v < vertex_count; ++v) {
    double sum = 0;
    for (float w : weights.weights[v])
      sum += w;
    for (float& w : weights.weights[v])
      w = static_cast<float>(w / sum);
  }
  return {};
}

std::vector<Mat4> joint_world_matrices(const Skeleton& skeleton, std::span<const Mat4> local) {
  const std::size_t n = skeleton.parents.size();
  std::vector<Mat4> world(n);
  for (std::size_t j = 0; j < n; ++j) {
    const Mat4 l = j < local.size() ? local[j] : Mat4::identity();
    const int p = skeleton.parents[j];
    world[j] = (p >= 0 && p < static_cast<int>(j)) ? world[static_cast<std::size_t>(p)] * l : l;
  }
  return world;
}

std::vector<Mat4> skinning_matrices(const Skeleton& skeleton, std::span<const Mat4> joint_world) {
  const std::size_t n = std::min(skeleton.inverse_bind.size(), joint_world.size());
  std::vector<Mat4> out(n);
  for (std::size_t j = 0; j < n; ++j)
    out[j] = joint_world[j] * skeleton.inverse_bind[j];
  return out;
}

Status skin_reference(const render3d::Mesh& rest, const SkinWeights& weights,
                      std::span<const Mat4> skinning, render3d::Mesh& out, SkinningMethod method) {
  if (Status s = check_skin_inputs(rest, weights, skinning); !s) return s;
  std::vector<DualQuat> dqs(skinning.size());
  std::vector<char> rigid(skinning.size());
  for (std::size_t j = 0; j < skinning.size(); ++j) {
    rigid[j] = is_rigid(skinning[j]);
    dqs[j] = dual_from_rigid(from_rotation_matrix(skinning[j]),
                             {skinning[j].m[0][3], skinning[j].m[1][3], skinning[j].m[2][3]});
  }
  copy_unskinned(rest, out);
  const bool has_normals = !rest.normals.empty();
  for (std::size_t v = 0; v < rest.vertex_count(); ++v) {
    const auto& js = weights.joints[v];
    const auto& ws = weights.weights[v];
    bool use_dq = method == SkinningMethod::dual_quaternion;
    for (int k = 0; k < kMaxJointsPerVertex; ++k)
      if (ws[k] > 0 && !rigid[js[k]]) use_dq = false;
    Mat4 m;
    if (use_dq) {
      const DualQuat& pivot = dqs[js[pivot_slot(ws)]];
      DualQuat b{{0, 0, 0, 0}, {0, 0, 0, 0}};
      for (int k = 0; k < kMaxJointsPerVertex; ++k) {
        const DualQuat& q = dqs[js[k]];
        const double w = dot(q.real, pivot.real) < 0 ? -double{ws[k]} : double{ws[k]};
        b.real = {b.real.w + w * q.real.w, b.real.x + w * q.real.x, b.real.y + w * q.real.y,
                  b.real.z + w * q.real.z};
        b.dual = {b.dual.w + w * q.dual.w, b.dual.x + w * q.dual.x, b.dual.y + w * q.dual.y,
                  b.dual.z + w * q.dual.z};
      }
      m = to_matrix(b);
    } else {
      for (auto& row : m.m)
        row = {0, 0, 0, 0};
      for (int k = 0; k < kMaxJointsPerVertex; ++k)
        for (int r = 0; r < 4; ++r)
          for (int c = 0; c < 4; ++c)
            m.m[r][c] += double{ws[k]} * skinning[js[k]].m[r][c];
    }
    const Point3d p{rest.positions[3 * v], rest.positions[3 * v + 1], rest.positions[3 * v + 2]};
    // The blend is affine (the bottom rows of affine joints blend to (0, 0, 0, 1)); the
    // position is M p without a divide.
    const auto h = m.apply_homogeneous(p);
    for (int i = 0; i < 3; ++i)
      out.positions[3 * v + i] = static_cast<float>(h[i]);
    if (has_normals) {
      const Vec3d n{rest.normals[3 * v], rest.normals[3 * v + 1], rest.normals[3 * v + 2]};
      const Vec3d r = use_dq ? normalize3(m.apply(n)) : normal_by_inverse_transpose(m, n);
      out.normals[3 * v] = static_cast<float>(r.x);
      out.normals[3 * v + 1] = static_cast<float>(r.y);
      out.normals[3 * v + 2] = static_cast<float>(r.z);
    }
  }
  return {};
}

// ---------------------------------------------------------------------------------------
// The fast path, in float.

namespace {

// Per joint, prepared once per call, kJointFloats floats at a 64-byte boundary: the 3x4
// block column by column (c0, c1, c2, translation; each x y z 0), then the dual quaternion
// (real x y z w, dual x y z w), then 1 when dual quaternions may take the joint, else 0.
constexpr std::size_t kJointFloats = 32;
constexpr std::size_t kDual = 16, kRigid = 24;

struct Kernel {
  const float* joints;
  const float* positions;
  const float* normals;  // null without normals
  const std::array<std::uint16_t, kMaxJointsPerVertex>* joint_ids;
  const std::array<float, kMaxJointsPerVertex>* weights;
  float* out_positions;
  float* out_normals;
  bool dual;
};

// Whether every joint with a positive weight is rigid, and the pivot slot.
[[gnu::always_inline]] inline bool rigid_vertex(const Kernel& k, std::size_t v) {
  const auto& ids = k.joint_ids[v];
  const auto& ws = k.weights[v];
  bool rigid = true;
  for (int s = 0; s < kMaxJointsPerVertex; ++s)
    rigid &= !(ws[s] > 0) || k.joints[ids[s] * kJointFloats + kRigid] != 0;
  return rigid;
}

// Portable: one vertex by linear blending, all outputs computed before any is stored.
inline void linear_vertex(const Kernel& k, std::size_t v) {
  const auto& ids = k.joint_ids[v];
  const auto& ws = k.weights[v];
  const float* j0 = k.joints + ids[0] * kJointFloats;
  const float* j1 = k.joints + ids[1] * kJointFloats;
  const float* j2 = k.joints + ids[2] * kJointFloats;
  const float* j3 = k.joints + ids[3] * kJointFloats;
  float a[16];
  for (int e = 0; e < 16; ++e)
    a[e] = ws[0] * j0[e] + ws[1] * j1[e] + ws[2] * j2[e] + ws[3] * j3[e];
  const float x = k.positions[3 * v], y = k.positions[3 * v + 1], z = k.positions[3 * v + 2];
  const float px = a[0] * x + a[4] * y + a[8] * z + a[12];
  const float py = a[1] * x + a[5] * y + a[9] * z + a[13];
  const float pz = a[2] * x + a[6] * y + a[10] * z + a[14];
  if (k.normals) {
    const float nx = k.normals[3 * v], ny = k.normals[3 * v + 1], nz = k.normals[3 * v + 2];
    // A^-T n = ((c1 x c2) nx + (c2 x c0) ny + (c0 x c1) nz) / det A.
    const float x1x = a[5] * a[10] - a[6] * a[9], x1y = a[6] * a[8] - a[4] * a[10],
                x1z = a[4] * a[9] - a[5] * a[8];
    const float x2x = a[9] * a[2] - a[10] * a[1], x2y = a[10] * a[0] - a[8] * a[2],
                x2z = a[8] * a[1] - a[9] * a[0];
    const float x3x = a[1] * a[6] - a[2] * a[5], x3y = a[2] * a[4] - a[0] * a[6],
                x3z = a[0] * a[5] - a[1] * a[4];
    const float det = a[0] * x1x + a[1] * x1y + a[2] * x1z;
    const float rx = x1x * nx + x2x * ny + x3x * nz;
    const float ry = x1y * nx + x2y * ny + x3y * nz;
    const float rz = x1z * nx + x2z * ny + x3z * nz;
    const float len2 = rx * rx + ry * ry + rz * rz;
    const float f = len2 > 0 ? (det < 0 ? -1.0f : 1.0f) / std::sqrt(len2) : 0.0f;
    k.out_normals[3 * v] = rx * f;
    k.out_normals[3 * v + 1] = ry * f;
    k.out_normals[3 * v + 2] = rz * f;
  }
  k.out_positions[3 * v] = px;
  k.out_positions[3 * v + 1] = py;
  k.out_positions[3 * v + 2] = pz;
}

// Portable: one vertex by dual quaternions (the caller checked that its joints are rigid).
inline void dual_vertex(const Kernel& k, std::size_t v) {
  const auto& ids = k.joint_ids[v];
  const auto& ws = k.weights[v];
  const float* pivot = k.joints + ids[pivot_slot(ws)] * kJointFloats + kDual;
  float b[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (int s = 0; s < kMaxJointsPerVertex; ++s) {
    const float* q = k.joints + ids[s] * kJointFloats + kDual;
    const float d = q[0] * pivot[0] + q[1] * pivot[1] + q[2] * pivot[2] + q[3] * pivot[3];
    const float w = d < 0 ? -ws[s] : ws[s];
    for (int e = 0; e < 8; ++e)
      b[e] += w * q[e];
  }
  const float inv = 1.0f / std::sqrt(b[0] * b[0] + b[1] * b[1] + b[2] * b[2] + b[3] * b[3]);
  const float rx = b[0] * inv, ry = b[1] * inv, rz = b[2] * inv, rw = b[3] * inv;
  const float dx = b[4] * inv, dy = b[5] * inv, dz = b[6] * inv, dw = b[7] * inv;
  // t = 2 vector(d conj(r)) = 2 (rw dv - dw rv + rv x dv).
  const float tx = 2 * (rw * dx - dw * rx + (ry * dz - rz * dy));
  const float ty = 2 * (rw * dy - dw * ry + (rz * dx - rx * dz));
  const float tz = 2 * (rw * dz - dw * rz + (rx * dy - ry * dx));
  const float xx = rx * rx, yy = ry * ry, zz = rz * rz, xy = rx * ry, xz = rx * rz, yz = ry * rz;
  const float wx = rw * rx, wy = rw * ry, wz = rw * rz;
  const float m00 = 1 - 2 * (yy + zz), m01 = 2 * (xy - wz), m02 = 2 * (xz + wy);
  const float m10 = 2 * (xy + wz), m11 = 1 - 2 * (xx + zz), m12 = 2 * (yz - wx);
  const float m20 = 2 * (xz - wy), m21 = 2 * (yz + wx), m22 = 1 - 2 * (xx + yy);
  const float x = k.positions[3 * v], y = k.positions[3 * v + 1], z = k.positions[3 * v + 2];
  const float px = m00 * x + m01 * y + m02 * z + tx;
  const float py = m10 * x + m11 * y + m12 * z + ty;
  const float pz = m20 * x + m21 * y + m22 * z + tz;
  if (k.normals) {
    const float nx = k.normals[3 * v], ny = k.normals[3 * v + 1], nz = k.normals[3 * v + 2];
    const float ox = m00 * nx + m01 * ny + m02 * nz;
    const float oy = m10 * nx + m11 * ny + m12 * nz;
    const float oz = m20 * nx + m21 * ny + m22 * nz;
    const float len2 = ox * ox + oy * oy + oz * oz;
    const float f = len2 > 0 ? 1.0f / std::sqrt(len2) : 0.0f;
    k.out_normals[3 * v] = ox * f;
    k.out_normals[3 * v + 1] = oy * f;
    k.out_normals[3 * v + 2] = oz * f;
  }
  k.out_positions[3 * v] = px;
  k.out_positions[3 * v + 1] = py;
  k.out_positions[3 * v + 2] = pz;
}

void skin_range_portable(const Kernel& k, std::size_t begin, std::size_t end) {
  for (std::size_t v = begin; v < end; ++v) {
    if (k.dual && rigid_vertex(k, v)) {
      dual_vertex(k, v);
    } else {
      linear_vertex(k, v);
    }
  }
}

using RangeFn = void (*)(const Kernel&, std::size_t, std::size_t);

#if defined(__x86_64__) && defined(__GNUC__)
// AVX2 with FMA: one vertex at a time, the four joints' columns (or dual quaternions)
// blended in 256-bit registers, the rest in 128-bit lanes x y z (w).
#define RASTRUM_AVX2 __attribute__((target("avx2,fma"), always_inline)) inline

RASTRUM_AVX2 __m128 cross4(__m128 a, __m128 b) {
  // The w lane comes out 0 (a.w b.w - a.w b.w).
  const __m128 a_yzx = _mm_shuffle_ps(a, a, _MM_SHUFFLE(3, 0, 2, 1));
  const __m128 b_yzx = _mm_shuffle_ps(b, b, _MM_SHUFFLE(3, 0, 2, 1));
  const __m128 c = _mm_fmsub_ps(a, b_yzx, _mm_mul_ps(a_yzx, b));
  return _mm_shuffle_ps(c, c, _MM_SHUFFLE(3, 0, 2, 1));
}

RASTRUM_AVX2 __m128 load3(const float* p) {
  return _mm_setr_ps(p[0], p[1], p[2], 0.0f);
}

RASTRUM_AVX2 void store3(float* p, __m128 v) {
  _mm_storel_pi(reinterpret_cast<__m64*>(p), v);
  _mm_store_ss(p + 2, _mm_movehl_ps(v, v));
}

// The sum of the four lanes, in every lane.
RASTRUM_AVX2 __m128 hsum4(__m128 v) {
  const __m128 t = _mm_add_ps(v, _mm_shuffle_ps(v, v, _MM_SHUFFLE(2, 3, 0, 1)));
  return _mm_add_ps(t, _mm_shuffle_ps(t, t, _MM_SHUFFLE(1, 0, 3, 2)));
}

// 1 / sqrt(x) in every lane, to about 2 ulp: the 12-bit estimate and one Newton step.
// x is at least the smallest normal float, so a zero vector times it stays zero.
RASTRUM_AVX2 __m128 rsqrt_nr(__m128 x) {
  x = _mm_max_ps(x, _mm_set1_ps(std::numeric_limits<float>::min()));
  const __m128 y = _mm_rsqrt_ps(x);
  const __m128 half_x_yy = _mm_mul_ps(_mm_mul_ps(_mm_set1_ps(0.5f), x), _mm_mul_ps(y, y));
  return _mm_mul_ps(y, _mm_sub_ps(_mm_set1_ps(1.5f), half_x_yy));
}

// v / |v| over the four lanes (a w lane of 0 leaves x y z); 0 for a zero vector.
RASTRUM_AVX2 __m128 normalize4(__m128 v) {
  return _mm_mul_ps(v, rsqrt_nr(hsum4(_mm_mul_ps(v, v))));
}

// rotate(x) = x + 2 u x (u x x + rw x), u the vector part of r (the w lanes cancel).
RASTRUM_AVX2 __m128 rotate_by(__m128 r, __m128 rw, __m128 x) {
  return _mm_fmadd_ps(_mm_set1_ps(2.0f), cross4(r, _mm_fmadd_ps(rw, x, cross4(r, x))), x);
}

RASTRUM_AVX2 void linear_vertex_avx2(const Kernel& k, std::size_t v) {
  const auto& ids = k.joint_ids[v];
  const auto& ws = k.weights[v];
  __m256 c01 = _mm256_setzero_ps(), c23 = _mm256_setzero_ps();
  for (int s = 0; s < kMaxJointsPerVertex; ++s) {
    const float* j = k.joints + ids[s] * kJointFloats;
    const __m256 w = _mm256_set1_ps(ws[s]);
    c01 = _mm256_fmadd_ps(w, _mm256_load_ps(j), c01);
    c23 = _mm256_fmadd_ps(w, _mm256_load_ps(j + 8), c23);
  }
  const __m128 c0 = _mm256_castps256_ps128(c01), c1 = _mm256_extractf128_ps(c01, 1);
  const __m128 c2 = _mm256_castps256_ps128(c23), c3 = _mm256_extractf128_ps(c23, 1);
  const float* p = k.positions + 3 * v;
  const __m128 out_p =
      _mm_fmadd_ps(c0, _mm_set1_ps(p[0]),
                   _mm_fmadd_ps(c1, _mm_set1_ps(p[1]), _mm_fmadd_ps(c2, _mm_set1_ps(p[2]), c3)));
  if (k.normals) {
    const float* n = k.normals + 3 * v;
    const __m128 x1 = cross4(c1, c2), x2 = cross4(c2, c0), x3 = cross4(c0, c1);
    // det A = c0 . (c1 x c2); its sign bit flips the result's.
    const __m128 sign = _mm_and_ps(hsum4(_mm_mul_ps(c0, x1)), _mm_set1_ps(-0.0f));
    const __m128 r =
        _mm_fmadd_ps(x1, _mm_set1_ps(n[0]),
                     _mm_fmadd_ps(x2, _mm_set1_ps(n[1]), _mm_mul_ps(x3, _mm_set1_ps(n[2]))));
    store3(k.out_normals + 3 * v, _mm_xor_ps(normalize4(r), sign));
  }
  store3(k.out_positions + 3 * v, out_p);
}

RASTRUM_AVX2 void dual_vertex_avx2(const Kernel& k, std::size_t v) {
  const auto& ids = k.joint_ids[v];
  const auto& ws = k.weights[v];
  const float* pivot = k.joints + ids[pivot_slot(ws)] * kJointFloats + kDual;
  __m256 b = _mm256_setzero_ps();
  for (int s = 0; s < kMaxJointsPerVertex; ++s) {
    const float* j = k.joints + ids[s] * kJointFloats + kDual;
    const float d = j[0] * pivot[0] + j[1] * pivot[1] + j[2] * pivot[2] + j[3] * pivot[3];
    b = _mm256_fmadd_ps(_mm256_set1_ps(d < 0 ? -ws[s] : ws[s]), _mm256_load_ps(j), b);
  }
  __m128 r = _mm256_castps256_ps128(b), d = _mm256_extractf128_ps(b, 1);
  const __m128 inv = rsqrt_nr(hsum4(_mm_mul_ps(r, r)));
  r = _mm_mul_ps(r, inv);
  d = _mm_mul_ps(d, inv);
  const __m128 rw = _mm_shuffle_ps(r, r, _MM_SHUFFLE(3, 3, 3, 3));
  const __m128 dw = _mm_shuffle_ps(d, d, _MM_SHUFFLE(3, 3, 3, 3));
  const __m128 two = _mm_set1_ps(2.0f);
  // t = 2 (rw dv - dw rv + rv x dv); its w lane is 0.
  const __m128 t =
      _mm_mul_ps(two, _mm_add_ps(_mm_fmsub_ps(rw, d, _mm_mul_ps(dw, r)), cross4(r, d)));
  const __m128 out_p = _mm_add_ps(rotate_by(r, rw, load3(k.positions + 3 * v)), t);
  if (k.normals)
    store3(k.out_normals + 3 * v, normalize4(rotate_by(r, rw, load3(k.normals + 3 * v))));
  store3(k.out_positions + 3 * v, out_p);
}

// Two vertices at once, one in each 128-bit half of the 256-bit registers: the same
// operations lane by lane as the one-vertex functions above, so the same results, with
// twice the work in flight.
RASTRUM_AVX2 __m256 pair(__m128 lo, __m128 hi) {
  return _mm256_insertf128_ps(_mm256_castps128_ps256(lo), hi, 1);
}
RASTRUM_AVX2 __m256 load_pair(const float* a, const float* b) {
  return pair(_mm_load_ps(a), _mm_load_ps(b));
}
RASTRUM_AVX2 __m256 broadcast_pair(float a, float b) {
  return pair(_mm_set1_ps(a), _mm_set1_ps(b));
}
RASTRUM_AVX2 __m256 load3_pair(const float* a, const float* b) {
  return pair(load3(a), load3(b));
}
RASTRUM_AVX2 void store3_pair(float* a, float* b, __m256 v) {
  store3(a, _mm256_castps256_ps128(v));
  store3(b, _mm256_extractf128_ps(v, 1));
}
RASTRUM_AVX2 __m256 cross8(__m256 a, __m256 b) {
  const __m256 a_yzx = _mm256_shuffle_ps(a, a, _MM_SHUFFLE(3, 0, 2, 1));
  const __m256 b_yzx = _mm256_shuffle_ps(b, b, _MM_SHUFFLE(3, 0, 2, 1));
  const __m256 c = _mm256_fmsub_ps(a, b_yzx, _mm256_mul_ps(a_yzx, b));
  return _mm256_shuffle_ps(c, c, _MM_SHUFFLE(3, 0, 2, 1));
}
RASTRUM_AVX2 __m256 hsum8(__m256 v) {
  const __m256 t = _mm256_add_ps(v, _mm256_shuffle_ps(v, v, _MM_SHUFFLE(2, 3, 0, 1)));
  return _mm256_add_ps(t, _mm256_shuffle_ps(t, t, _MM_SHUFFLE(1, 0, 3, 2)));
}
RASTRUM_AVX2 __m256 rsqrt_nr8(__m256 x) {
  x = _mm256_max_ps(x, _mm256_set1_ps(std::numeric_limits<float>::min()));
  // _mm256_rsqrt_ps gives the same estimate as _mm_rsqrt_ps lane by lane.
  const __m256 y = _mm256_rsqrt_ps(x);
  const __m256 half_x_yy =
      _mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(0.5f), x), _mm256_mul_ps(y, y));
  return _mm256_mul_ps(y, _mm256_sub_ps(_mm256_set1_ps(1.5f), half_x_yy));
}
RASTRUM_AVX2 __m256 normalize8(__m256 v) {
  return _mm256_mul_ps(v, rsqrt_nr8(hsum8(_mm256_mul_ps(v, v))));
}
RASTRUM_AVX2 __m256 rotate_by8(__m256 r, __m256 rw, __m256 x) {
  return _mm256_fmadd_ps(_mm256_set1_ps(2.0f), cross8(r, _mm256_fmadd_ps(rw, x, cross8(r, x))), x);
}

RASTRUM_AVX2 void linear_pair_avx2(const Kernel& k, std::size_t v) {
  const auto& ia = k.joint_ids[v];
  const auto& ib = k.joint_ids[v + 1];
  const auto& wa = k.weights[v];
  const auto& wb = k.weights[v + 1];
  __m256 c0 = _mm256_setzero_ps(), c1 = c0, c2 = c0, c3 = c0;
  for (int s = 0; s < kMaxJointsPerVertex; ++s) {
    const float* ja = k.joints + ia[s] * kJointFloats;
    const float* jb = k.joints + ib[s] * kJointFloats;
    const __m256 w = broadcast_pair(wa[s], wb[s]);
    c0 = _mm256_fmadd_ps(w, load_pair(ja, jb), c0);
    c1 = _mm256_fmadd_ps(w, load_pair(ja + 4, jb + 4), c1);
    c2 = _mm256_fmadd_ps(w, load_pair(ja + 8, jb + 8), c2);
    c3 = _mm256_fmadd_ps(w, load_pair(ja + 12, jb + 12), c3);
  }
  const float* pa = k.positions + 3 * v;
  const float* pb = pa + 3;
  const __m256 out_p =
      _mm256_fmadd_ps(c0, broadcast_pair(pa[0], pb[0]),
                      _mm256_fmadd_ps(c1, broadcast_pair(pa[1], pb[1]),
                                      _mm256_fmadd_ps(c2, broadcast_pair(pa[2], pb[2]), c3)));
  if (k.normals) {
    const float* na = k.normals + 3 * v;
    const float* nb = na + 3;
    const __m256 x1 = cross8(c1, c2), x2 = cross8(c2, c0), x3 = cross8(c0, c1);
    const __m256 sign = _mm256_and_ps(hsum8(_mm256_mul_ps(c0, x1)), _mm256_set1_ps(-0.0f));
    const __m256 r =
        _mm256_fmadd_ps(x1, broadcast_pair(na[0], nb[0]),
                        _mm256_fmadd_ps(x2, broadcast_pair(na[1], nb[1]),
                                        _mm256_mul_ps(x3, broadcast_pair(na[2], nb[2]))));
    store3_pair(k.out_normals + 3 * v, k.out_normals + 3 * v + 3,
                _mm256_xor_ps(normalize8(r), sign));
  }
  store3_pair(k.out_positions + 3 * v, k.out_positions + 3 * v + 3, out_p);
}

RASTRUM_AVX2 void dual_pair_avx2(const Kernel& k, std::size_t v) {
  const auto& ia = k.joint_ids[v];
  const auto& ib = k.joint_ids[v + 1];
  const auto& wa = k.weights[v];
  const auto& wb = k.weights[v + 1];
  const __m256 pivot = load_pair(k.joints + ia[pivot_slot(wa)] * kJointFloats + kDual,
                                 k.joints + ib[pivot_slot(wb)] * kJointFloats + kDual);
  __m256 r = _mm256_setzero_ps(), d = r;
  for (int s = 0; s < kMaxJointsPerVertex; ++s) {
    const float* ja = k.joints + ia[s] * kJointFloats + kDual;
    const float* jb = k.joints + ib[s] * kJointFloats + kDual;
    const __m256 q = load_pair(ja, jb);
    // The weight is negated where q . pivot < 0, as in the portable loop.
    const __m256 below =
        _mm256_cmp_ps(hsum8(_mm256_mul_ps(q, pivot)), _mm256_setzero_ps(), _CMP_LT_OQ);
    const __m256 sign = _mm256_and_ps(below, _mm256_set1_ps(-0.0f));
    const __m256 w = _mm256_xor_ps(broadcast_pair(wa[s], wb[s]), sign);
    r = _mm256_fmadd_ps(w, q, r);
    d = _mm256_fmadd_ps(w, load_pair(ja + 4, jb + 4), d);
  }
  const __m256 inv = rsqrt_nr8(hsum8(_mm256_mul_ps(r, r)));
  r = _mm256_mul_ps(r, inv);
  d = _mm256_mul_ps(d, inv);
  const __m256 rw = _mm256_shuffle_ps(r, r, _MM_SHUFFLE(3, 3, 3, 3));
  const __m256 dw = _mm256_shuffle_ps(d, d, _MM_SHUFFLE(3, 3, 3, 3));
  const __m256 t =
      _mm256_mul_ps(_mm256_set1_ps(2.0f),
                    _mm256_add_ps(_mm256_fmsub_ps(rw, d, _mm256_mul_ps(dw, r)), cross8(r, d)));
  const __m256 out_p =
      _mm256_add_ps(rotate_by8(r, rw, load3_pair(k.positions + 3 * v, k.positions + 3 * v + 3)), t);
  if (k.normals) {
    store3_pair(
        k.out_normals + 3 * v, k.out_normals + 3 * v + 3,
        normalize8(rotate_by8(r, rw, load3_pair(k.normals + 3 * v, k.normals + 3 * v + 3))));
  }
  store3_pair(k.out_positions + 3 * v, k.out_positions + 3 * v + 3, out_p);
}

__attribute__((target("avx2,fma"))) void skin_range_avx2(const Kernel& k, std::size_t begin,
                                                         std::size_t end) {
  std::size_t v = begin;
  if (k.dual) {
    for (; v + 1 < end; v += 2) {
      const bool a = rigid_vertex(k, v), b = rigid_vertex(k, v + 1);
      if (a && b) {
        dual_pair_avx2(k, v);
      } else if (!a && !b) {
        linear_pair_avx2(k, v);
      } else {
        a ? dual_vertex_avx2(k, v) : linear_vertex_avx2(k, v);
        b ? dual_vertex_avx2(k, v + 1) : linear_vertex_avx2(k, v + 1);
      }
    }
    if (v < end) rigid_vertex(k, v) ? dual_vertex_avx2(k, v) : linear_vertex_avx2(k, v);
  } else {
    for (; v + 1 < end; v += 2)
      linear_pair_avx2(k, v);
    if (v < end) linear_vertex_avx2(k, v);
  }
}
#undef RASTRUM_AVX2

RangeFn choose_range_fn() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma")) return skin_range_avx2;
  return skin_range_portable;
}
#else
RangeFn choose_range_fn() {
  return skin_range_portable;
}
#endif

// Vertices per chunk: a thread takes whole chunks, so no vertex's arithmetic depends on how
// many threads there are.
constexpr std::size_t kChunk = 4096;

}  // namespace

Status skin_mesh(const render3d::Mesh& rest, const SkinWeights& weights,
                 std::span<const Mat4> skinning, render3d::Mesh& out, const SkinOptions& options) {
  if (Status s = check_skin_inputs(rest, weights, skinning); !s) return s;
  if (&out == &rest) return make_error("skin_mesh: the output mesh is the rest mesh");
  // The joint table, 64-byte aligned for the 256-bit loads.
  std::vector<float> table(skinning.size() * kJointFloats + 16, 0.0f);
  float* joints = table.data();
  while (reinterpret_cast<std::uintptr_t>(joints) % 64 != 0)
    ++joints;
  for (std::size_t j = 0; j < skinning.size(); ++j) {
    const Mat4& m = skinning[j];
    float* f = joints + j * kJointFloats;
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 3; ++r)
        f[4 * c + r] = static_cast<float>(m.m[r][c]);
    const DualQuat dq = dual_from_rigid(from_rotation_matrix(m), {m.m[0][3], m.m[1][3], m.m[2][3]});
    const double q[8] = {dq.real.x, dq.real.y, dq.real.z, dq.real.w,
                         dq.dual.x, dq.dual.y, dq.dual.z, dq.dual.w};
    for (int e = 0; e < 8; ++e)
      f[kDual + e] = static_cast<float>(q[e]);
    f[kRigid] = is_rigid(m) ? 1.0f : 0.0f;
  }
  copy_unskinned(rest, out);
  const std::size_t n = rest.vertex_count();
  if (n == 0) return {};
  const Kernel kernel{joints,
                      rest.positions.data(),
                      rest.normals.empty() ? nullptr : rest.normals.data(),
                      weights.joints.data(),
                      weights.weights.data(),
                      out.positions.data(),
                      rest.normals.empty() ? nullptr : out.normals.data(),
                      options.method == SkinningMethod::dual_quaternion};
  static const RangeFn range_fn = choose_range_fn();
  const RangeFn fn = options.portable ? skin_range_portable : range_fn;

  const std::size_t chunks = (n + kChunk - 1) / kChunk;
  std::size_t threads = options.threads > 0 ? static_cast<std::size_t>(options.threads)
                                            : std::max(1u, std::thread::hardware_concurrency());
  threads = std::min(threads, chunks);
  // Thread t takes the chunks t, t + threads, ...
  auto work = [&](std::size_t t) {
    for (std::size_t c = t; c < chunks; c += threads)
      fn(kernel, c * kChunk, std::min(n, (c + 1) * kChunk));
  };
  // A thread that cannot be started leaves its chunks to the calling thread; the result is
  // the same.
  std::vector<std::thread> pool;
  std::size_t started = 1;
  try {
    pool.reserve(threads - 1);
    for (; started < threads; ++started)
      pool.emplace_back(work, started);
  } catch (...) {
  }
  work(0);
  for (std::size_t t = started; t < threads; ++t)
    work(t);
  for (auto& th : pool)
    th.join();
  return {};
}

}  // namespace rastrum::anim
