// Skinning: the reference against a direct evaluation with glm (an independent
// implementation of the matrices and quaternions), the weight policies and input errors,
// dual quaternions against linear blending, the candy-wrapper twist, and the fast path
// against the reference.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include "rastrum/anim/keyframes.hpp"
#include "rastrum/anim/quaternion.hpp"
#include "rastrum/anim/skinning.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum::anim {
namespace {

using render3d::Mesh;

Quat random_rotation(std::mt19937& rng) {
  std::normal_distribution<double> g(0, 1);
  return normalized({g(rng), g(rng), g(rng), g(rng)});
}

Trs random_trs(std::mt19937& rng, bool with_scale) {
  std::uniform_real_distribution<double> t(-1, 1), s(0.75, 1.3);
  Trs trs;
  trs.translation = {t(rng), t(rng), t(rng)};
  trs.rotation = random_rotation(rng);
  if (with_scale) trs.scale = {s(rng), s(rng), s(rng)};
  return trs;
}

// glm's matrix of a TRS, built from glm's own translate, quaternion and scale.
glm::dmat4 glm_matrix(const Trs& trs) {
  const glm::dquat q(trs.rotation.w, trs.rotation.x, trs.rotation.y, trs.rotation.z);
  return glm::translate(glm::dmat4(1.0),
                        {trs.translation.x, trs.translation.y, trs.translation.z}) *
         glm::mat4_cast(q) * glm::scale(glm::dmat4(1.0), {trs.scale.x, trs.scale.y, trs.scale.z});
}

// A random skeleton: each joint's parent an earlier joint or none; bind pose and current
// pose as random TRS. The skinning matrices come from the library, the glm ones from glm.
struct Rig {
  Skeleton skeleton;
  std::vector<Mat4> skinning;
  std::vector<glm::dmat4> glm_skinning;
};

Rig random_rig(std::mt19937& rng, int joints, bool with_scale) {
  Rig rig;
  std::vector<Trs> bind(joints), pose(joints);
  rig.skeleton.parents.resize(joints);
  for (int j = 0; j < joints; ++j) {
    rig.skeleton.parents[j] = j == 0 ? -1 : std::uniform_int_distribution<int>(-1, j - 1)(rng);
    bind[j] = random_trs(rng, with_scale);
    pose[j] = random_trs(rng, with_scale);
  }
  std::vector<Mat4> bind_local(joints), pose_local(joints);
  for (int j = 0; j < joints; ++j) {
    bind_local[j] = to_matrix(bind[j]);
    pose_local[j] = to_matrix(pose[j]);
  }
  const std::vector<Mat4> bind_world = joint_world_matrices(rig.skeleton, bind_local);
  auto inv = inverse_bind_matrices(bind_world);
  EXPECT_TRUE(inv.ok());
  rig.skeleton.inverse_bind = *inv;
  EXPECT_TRUE(check_skeleton(rig.skeleton).ok());
  rig.skinning = skinning_matrices(rig.skeleton, joint_world_matrices(rig.skeleton, pose_local));

  std::vector<glm::dmat4> gb(joints), gp(joints);
  for (int j = 0; j < joints; ++j) {
    const int p = rig.skeleton.parents[j];
    gb[j] = p < 0 ? glm_matrix(bind[j]) : gb[p] * glm_matrix(bind[j]);
    gp[j] = p < 0 ? glm_matrix(pose[j]) : gp[p] * glm_matrix(pose[j]);
    rig.glm_skinning.push_back(gp[j] * glm::inverse(gb[j]));
  }
  return rig;
}

// Random vertices in [-1, 1]^3 with unit normals, and 1 to 4 influences each with random
// positive weights (not summing to one: prepare_weights normalises them).
struct Skin {
  Mesh mesh;
  SkinWeights weights;
};

Skin random_skin(std::mt19937& rng, std::size_t vertices, int joints) {
  Skin s;
  std::uniform_real_distribution<double> c(-1, 1), w(0.05, 1);
  std::normal_distribution<double> g(0, 1);
  std::uniform_int_distribution<int> count(1, 4), joint(0, joints - 1);
  for (std::size_t v = 0; v < vertices; ++v) {
    for (int i = 0; i < 3; ++i)
      s.mesh.positions.push_back(static_cast<float>(c(rng)));
    const double nx = g(rng), ny = g(rng), nz = g(rng);
    const double len = std::sqrt(nx * nx + ny * ny + nz * nz);
    s.mesh.normals.insert(
        s.mesh.normals.end(),
        {static_cast<float>(nx / len), static_cast<float>(ny / len), static_cast<float>(nz / len)});
    std::array<std::uint16_t, 4> js{0, 0, 0, 0};
    std::array<float, 4> ws{0, 0, 0, 0};
    const int k = count(rng);
    for (int i = 0; i < k; ++i) {
      js[i] = static_cast<std::uint16_t>(joint(rng));
      ws[i] = static_cast<float>(w(rng));
    }
    s.weights.joints.push_back(js);
    s.weights.weights.push_back(ws);
  }
  return s;
}

double max_abs_position(const Mesh& m) {
  double r = 0;
  for (float v : m.positions)
    r = std::max(r, double{std::abs(v)});
  return r;
}

// ---------------------------------------------------------------------------------------

TEST(Skeleton, Checks) {
  Skeleton s{{-1, 0, 0, 2}, std::vector<Mat4>(4)};
  EXPECT_TRUE(check_skeleton(s).ok());
  s.parents[2] = 2;  // itself
  EXPECT_FALSE(check_skeleton(s).ok());
  s.parents[2] = 3;  // a later joint
  EXPECT_FALSE(check_skeleton(s).ok());
  s.parents[2] = -2;
  EXPECT_FALSE(check_skeleton(s).ok());
  s.parents[2] = 0;
  s.inverse_bind.pop_back();
  EXPECT_FALSE(check_skeleton(s).ok());
  s.inverse_bind.push_back(Mat4{});
  s.inverse_bind[1].m[0][1] = std::nan("");
  const Status bad = check_skeleton(s);
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.message().find("joint 1"), std::string::npos) << bad.message();
  Skeleton big{std::vector<int>(kMaxJoints + 1, -1), std::vector<Mat4>(kMaxJoints + 1)};
  EXPECT_FALSE(check_skeleton(big).ok());
}

TEST(Skeleton, InverseBindOfSingularIsAnError) {
  std::vector<Mat4> world{render3d::translation({1, 2, 3}), render3d::scaling(0)};
  const auto r = inverse_bind_matrices(world);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("joint 1"), std::string::npos) << r.error().message;
  world.pop_back();
  const auto ok = inverse_bind_matrices(world);
  ASSERT_TRUE(ok.ok());
  EXPECT_EQ((*ok)[0], render3d::translation({-1, -2, -3}));
}

TEST(Skeleton, WorldMatricesParentsFirst) {
  // A long chain: world[j] is the product of every local matrix up to j.
  const int n = 200;
  Skeleton s;
  std::vector<Mat4> local;
  for (int j = 0; j < n; ++j) {
    s.parents.push_back(j - 1);
    s.inverse_bind.push_back(Mat4{});
    local.push_back(render3d::translation({1, 0, 0}));
  }
  const auto world = joint_world_matrices(s, local);
  ASSERT_EQ(world.size(), std::size_t{n});
  for (int j = 0; j < n; ++j)
    EXPECT_EQ(world[j], render3d::translation({j + 1.0, 0, 0}));
}

// The reference against a direct double evaluation of the weighted sum with glm, for
// thousands of random skeletons.
TEST(SkinReference, LinearBlendMatchesDirectWeightedSum) {
  std::mt19937 rng(101);
  double worst_p = 0, worst_n = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int joints = std::uniform_int_distribution<int>(1, 12)(rng);
    const Rig rig = random_rig(rng, joints, true);
    Skin skin = random_skin(rng, 8, joints);
    ASSERT_TRUE(prepare_weights(skin.weights, 8, joints).ok());
    Mesh out;
    ASSERT_TRUE(skin_reference(skin.mesh, skin.weights, rig.skinning, out).ok());
    for (std::size_t v = 0; v < 8; ++v) {
      glm::dmat4 blend(0.0);
      for (int k = 0; k < 4; ++k)
        blend += double{skin.weights.weights[v][k]} * rig.glm_skinning[skin.weights.joints[v][k]];
      const glm::dvec4 p =
          blend * glm::dvec4(skin.mesh.positions[3 * v], skin.mesh.positions[3 * v + 1],
                             skin.mesh.positions[3 * v + 2], 1.0);
      const glm::dvec3 n =
          glm::normalize(glm::transpose(glm::inverse(glm::dmat3(blend))) *
                         glm::dvec3(skin.mesh.normals[3 * v], skin.mesh.normals[3 * v + 1],
                                    skin.mesh.normals[3 * v + 2]));
      for (int i = 0; i < 3; ++i) {
        const double ep = std::abs(out.positions[3 * v + i] - p[i]) / std::max(1.0, std::abs(p[i]));
        worst_p = std::max(worst_p, ep);
        worst_n = std::max(worst_n, std::abs(out.normals[3 * v + i] - n[i]));
      }
    }
  }
  // The reference rounds to float once at the end; glm's products differ in order.
  EXPECT_LT(worst_p, 1e-6);
  EXPECT_LT(worst_n, 1e-5);
}

TEST(SkinReference, DualQuaternionMatchesGlmDualQuaternionBlend) {
  std::mt19937 rng(102);
  double worst = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const int joints = std::uniform_int_distribution<int>(1, 12)(rng);
    const Rig rig = random_rig(rng, joints, false);
    Skin skin = random_skin(rng, 8, joints);
    ASSERT_TRUE(prepare_weights(skin.weights, 8, joints).ok());
    Mesh out;
    ASSERT_TRUE(
        skin_reference(skin.mesh, skin.weights, rig.skinning, out, SkinningMethod::dual_quaternion)
            .ok());
    for (std::size_t v = 0; v < 8; ++v) {
      // glm: quaternion and translation per joint, blended as real + eps dual.
      glm::dquat real(0, 0, 0, 0), dual(0, 0, 0, 0);
      glm::dquat pivot;
      for (int k = 0; k < 4; ++k) {
        const glm::dmat4& m = rig.glm_skinning[skin.weights.joints[v][k]];
        const glm::dquat q = glm::quat_cast(glm::dmat3(m));
        const glm::dvec3 t(m[3]);
        const glm::dquat d = 0.5 * (glm::dquat(0, t.x, t.y, t.z) * q);
        if (k == 0) pivot = q;
        const double w =
            glm::dot(q, pivot) < 0 ? -skin.weights.weights[v][k] : skin.weights.weights[v][k];
        real = real + w * q;
        dual = dual + w * d;
      }
      const double len = glm::length(real);
      real = real / len;
      dual = dual / len;
      const glm::dquat tq = dual * glm::conjugate(real);
      const glm::dvec3 p0(skin.mesh.positions[3 * v], skin.mesh.positions[3 * v + 1],
                          skin.mesh.positions[3 * v + 2]);
      const glm::dvec3 p = real * p0 + 2.0 * glm::dvec3(tq.x, tq.y, tq.z);
      const glm::dvec3 n = real * glm::dvec3(skin.mesh.normals[3 * v], skin.mesh.normals[3 * v + 1],
                                             skin.mesh.normals[3 * v + 2]);
      for (int i = 0; i < 3; ++i) {
        worst = std::max(worst,
                         std::abs(out.positions[3 * v + i] - p[i]) / std::max(1.0, std::abs(p[i])));
        worst = std::max(worst, std::abs(out.normals[3 * v + i] - n[i]));
      }
    }
  }
  EXPECT_LT(worst, 1e-5);
}

TEST(Weights, NormalizePolicy) {
  SkinWeights w{{{0, 1, 0, 0}}, {{0.6f, 1.1f, 0, 0}}};
  ASSERT_TRUE(prepare_weights(w, 1, 2).ok());
  EXPECT_NEAR(w.weights[0][0], 0.6 / 1.7, 1e-7);
  EXPECT_NEAR(w.weights[0][1], 1.1 / 1.7, 1e-7);
  EXPECT_EQ(w.weights[0][2], 0);

  // Skinning with the normalised weights is skinning with w / sum.
  Mesh rest;
  rest.positions = {1, 2, 3};
  const std::vector<Mat4> m{render3d::translation({1, 0, 0}), render3d::translation({0, 1, 0})};
  Mesh out;
  ASSERT_TRUE(skin_reference(rest, w, m, out).ok());
  EXPECT_NEAR(out.positions[0], 1 + 0.6 / 1.7, 1e-6);
  EXPECT_NEAR(out.positions[1], 2 + 1.1 / 1.7, 1e-6);
  EXPECT_NEAR(out.positions[2], 3, 1e-6);
}

TEST(Weights, RejectPolicyNamesTheVertex) {
  SkinWeights w{{{0, 0, 0, 0}, {0, 1, 0, 0}, {0, 0, 0, 0}, {1, 0, 0, 0}},
                {{1, 0, 0, 0}, {0.5f, 0.5005f, 0, 0}, {1, 0, 0, 0}, {0.5f, 0.3f, 0, 0}}};
  const SkinWeights before = w;
  const Status s = prepare_weights(w, 4, 2, WeightPolicy::reject);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("vertex 3"), std::string::npos) << s.message();
  EXPECT_EQ(w, before);  // unchanged on error
  w.weights[3] = {0.5f, 0.5f, 0, 0};
  EXPECT_TRUE(prepare_weights(w, 4, 2, WeightPolicy::reject).ok());
}

TEST(Weights, BadInputIsAnError) {
  const SkinWeights good{{{0, 1, 0, 0}, {1, 0, 0, 0}}, {{0.5f, 0.5f, 0, 0}, {1, 0, 0, 0}}};
  auto fails = [](SkinWeights w, std::size_t vertices, std::size_t joints, const char* what) {
    const Status s = prepare_weights(w, vertices, joints);
    EXPECT_FALSE(s.ok()) << what;
    return s.message();
  };
  {
    SkinWeights w = good;
    EXPECT_TRUE(prepare_weights(w, 2, 2).ok());
  }
  SkinWeights w = good;
  w.joints[1][2] = 2;
  EXPECT_NE(fails(w, 2, 2, "joint out of range").find("vertex 1"), std::string::npos);
  w = good;
  w.weights[1][1] = -0.25f;
  EXPECT_NE(fails(w, 2, 2, "negative").find("negative"), std::string::npos);
  w = good;
  w.weights[0][3] = std::nanf("");
  EXPECT_NE(fails(w, 2, 2, "nan").find("vertex 0"), std::string::npos);
  w = good;
  w.weights[0][0] = INFINITY;
  fails(w, 2, 2, "infinite");
  w = good;
  w.weights[1] = {0, 0, 0, 0};
  EXPECT_NE(fails(w, 2, 2, "zero sum").find("zero"), std::string::npos);
  fails(good, 3, 2, "too few entries");
  w = good;
  w.weights.pop_back();
  fails(w, 2, 2, "sizes differ");

  // The skinning calls check the sizes and the joint indices too.
  Mesh rest;
  rest.positions = {0, 0, 0, 1, 1, 1};
  const std::vector<Mat4> one{Mat4{}};
  Mesh out;
  EXPECT_FALSE(skin_reference(rest, good, one, out).ok());
  EXPECT_FALSE(skin_mesh(rest, good, one, out).ok());
  const std::vector<Mat4> two{Mat4{}, Mat4{}};
  EXPECT_TRUE(skin_reference(rest, good, two, out).ok());
  EXPECT_TRUE(skin_mesh(rest, good, two, out).ok());
  rest.normals = {0, 0, 1};
  EXPECT_FALSE(skin_mesh(rest, good, two, out).ok());
  rest.normals.clear();
  rest.positions.resize(3);
  EXPECT_FALSE(skin_reference(rest, good, two, out).ok());
  EXPECT_FALSE(skin_mesh(rest, good, two, out).ok());
}

TEST(IsRigid, RotationsAndTranslationsOnly) {
  std::mt19937 rng(7);
  for (int i = 0; i < 100; ++i) {
    const Mat4 m = to_matrix(random_trs(rng, false));
    EXPECT_TRUE(is_rigid(m));
  }
  EXPECT_FALSE(is_rigid(render3d::scaling(1.00001)));
  EXPECT_TRUE(is_rigid(render3d::scaling(1 + 1e-8)));
  EXPECT_FALSE(is_rigid(render3d::scaling(1, -1, 1)));  // a mirror
  Mat4 shear;
  shear.m[0][1] = 1e-5;
  EXPECT_FALSE(is_rigid(shear));
}

// One rigid joint per vertex: both methods move the vertex by that joint's matrix.
TEST(SkinReference, DualQuaternionEqualsLinearForRigidSingleBone) {
  std::mt19937 rng(103);
  for (int trial = 0; trial < 200; ++trial) {
    const int joints = std::uniform_int_distribution<int>(1, 10)(rng);
    const Rig rig = random_rig(rng, joints, false);
    Skin skin = random_skin(rng, 50, joints);
    for (auto& w : skin.weights.weights)
      w = {1, 0, 0, 0};
    ASSERT_TRUE(prepare_weights(skin.weights, 50, joints).ok());
    Mesh lin, dq, fast;
    ASSERT_TRUE(skin_reference(skin.mesh, skin.weights, rig.skinning, lin).ok());
    ASSERT_TRUE(
        skin_reference(skin.mesh, skin.weights, rig.skinning, dq, SkinningMethod::dual_quaternion)
            .ok());
    ASSERT_TRUE(
        skin_mesh(skin.mesh, skin.weights, rig.skinning, fast, {SkinningMethod::dual_quaternion, 1})
            .ok());
    const double scale = std::max(1.0, max_abs_position(lin));
    for (std::size_t i = 0; i < lin.positions.size(); ++i) {
      ASSERT_NEAR(dq.positions[i], lin.positions[i], 1e-5 * scale);
      ASSERT_NEAR(dq.normals[i], lin.normals[i], 1e-5);
      ASSERT_NEAR(fast.positions[i], lin.positions[i], 1e-4 * scale);
      ASSERT_NEAR(fast.normals[i], lin.normals[i], 1e-4);
    }
  }
}

// A vertex with weight on a scaled joint is skinned by linear blending under either method;
// the other vertices are not.
TEST(SkinReference, DualQuaternionFallsBackForScaledJoints) {
  const std::vector<Mat4> m{render3d::scaling(2),
                            to_matrix(Trs{{0, 0, 0}, from_axis_angle(90, {0, 0, 1}), {1, 1, 1}}),
                            render3d::translation({0, 0, 1})};
  Mesh rest;
  rest.positions = {1, 0, 0, 1, 0, 0};
  rest.normals = {1, 0, 0, 1, 0, 0};
  SkinWeights w{{{0, 1, 0, 0}, {1, 2, 0, 0}}, {{0.5f, 0.5f, 0, 0}, {0.5f, 0.5f, 0, 0}}};
  ASSERT_TRUE(prepare_weights(w, 2, 3).ok());
  for (int method = 0; method < 2; ++method) {
    Mesh lin, dq;
    ASSERT_TRUE(skin_reference(rest, w, m, lin).ok());
    if (method == 0) {
      ASSERT_TRUE(skin_reference(rest, w, m, dq, SkinningMethod::dual_quaternion).ok());
    } else {
      ASSERT_TRUE(skin_mesh(rest, w, m, dq, {SkinningMethod::dual_quaternion, 1}).ok());
    }
    // Vertex 0 (scale 2 and a rotation, blended): (1, 0.5, 0) by linear blending.
    EXPECT_NEAR(dq.positions[0], 1.0, 1e-6);
    EXPECT_NEAR(dq.positions[1], 0.5, 1e-6);
    EXPECT_NEAR(dq.positions[2], 0.0, 1e-6);
    // Vertex 1 (rigid joints): half the rotation, on the unit circle, lifted by 0.5.
    const double h = std::sqrt(0.5);
    EXPECT_NEAR(dq.positions[3], h, 1e-6);
    EXPECT_NEAR(dq.positions[4], h, 1e-6);
    EXPECT_NEAR(dq.positions[5], 0.5, 1e-6);
    EXPECT_NEAR(lin.positions[3], 0.5, 1e-6);
    EXPECT_NEAR(lin.positions[4], 0.5, 1e-6);
  }
}

// A cylinder of radius 1 along x from 0 to 2, joints at x = 0 and x = 1, the weight moving
// from the first to the second over 0.5 <= x <= 1.5; the second joint twisted by 180
// degrees about x.
struct CandyWrapper {
  Mesh mesh;
  SkinWeights weights;
  std::vector<Mat4> skinning;
};

CandyWrapper candy_wrapper() {
  CandyWrapper c;
  const int rings = 41, slices = 32;
  for (int i = 0; i < rings; ++i) {
    const double x = 2.0 * i / (rings - 1);
    const float w1 = static_cast<float>(std::clamp(x - 0.5, 0.0, 1.0));
    for (int j = 0; j < slices; ++j) {
      const double a = 2 * std::numbers::pi * j / slices;
      c.mesh.positions.insert(c.mesh.positions.end(),
                              {static_cast<float>(x), static_cast<float>(std::cos(a)),
                               static_cast<float>(std::sin(a))});
      c.mesh.normals.insert(c.mesh.normals.end(), {0.0f, static_cast<float>(std::cos(a)),
                                                   static_cast<float>(std::sin(a))});
      c.weights.joints.push_back({0, 1, 0, 0});
      c.weights.weights.push_back({1 - w1, w1, 0, 0});
    }
  }
  const Skeleton s{{-1, 0}, {Mat4{}, render3d::translation({-1, 0, 0})}};
  const std::vector<Mat4> local{
      Mat4{}, render3d::translation({1, 0, 0}) * to_matrix(from_axis_angle(180, {1, 0, 0}))};
  c.skinning = skinning_matrices(s, joint_world_matrices(s, local));
  EXPECT_TRUE(prepare_weights(c.weights, c.mesh.vertex_count(), 2).ok());
  return c;
}

double distance_to_axis(const Mesh& m, std::size_t v) {
  return std::hypot(m.positions[3 * v + 1], m.positions[3 * v + 2]);
}

TEST(CandyWrapper, LinearBlendCollapsesDualQuaternionsKeepTheRadius) {
  const CandyWrapper c = candy_wrapper();
  // The reference, the fast path, and the fast path's portable loop.
  for (int variant = 0; variant < 3; ++variant) {
    Mesh lin, dq;
    if (variant > 0) {
      const bool portable = variant == 2;
      ASSERT_TRUE(
          skin_mesh(c.mesh, c.weights, c.skinning, lin, {SkinningMethod::linear_blend, 1, portable})
              .ok());
      ASSERT_TRUE(skin_mesh(c.mesh, c.weights, c.skinning, dq,
                            {SkinningMethod::dual_quaternion, 1, portable})
                      .ok());
    } else {
      ASSERT_TRUE(skin_reference(c.mesh, c.weights, c.skinning, lin).ok());
      ASSERT_TRUE(
          skin_reference(c.mesh, c.weights, c.skinning, dq, SkinningMethod::dual_quaternion).ok());
    }
    for (std::size_t v = 0; v < c.mesh.vertex_count(); ++v) {
      const double x = c.mesh.positions[3 * v];
      // Dual quaternions: every vertex stays at the radius, and on its ring's plane.
      ASSERT_NEAR(distance_to_axis(dq, v), 1.0, 1e-5) << "vertex " << v;
      ASSERT_NEAR(dq.positions[3 * v], x, 1e-5);
      // Linear blending: (1 - w) p + w R p with R the half turn about x leaves the
      // distance |1 - 2w|; the ring at the joint (w = 1/2) collapses onto the axis.
      const double w1 = std::clamp(x - 0.5, 0.0, 1.0);
      ASSERT_NEAR(distance_to_axis(lin, v), std::abs(1 - 2 * w1), 1e-5) << "vertex " << v;
      if (std::abs(x - 1) < 1e-9) {
        ASSERT_LT(distance_to_axis(lin, v), 1e-5);
      }
    }
  }
}

// The bound of float against double for one vertex: relative to the size of the products
// summed, s = 1 + max |M entry| (1 + |x| + |y| + |z|), positions within 1e-5 s. Normals:
// within 1e-5 times the condition of the blended 3x3 block, ||A||_F^3 / |det A| (at least 1),
// which is how much the inverse transpose magnifies rounding.
TEST(SkinMesh, FastPathMatchesReference) {
  std::mt19937 rng(104);
  double worst_p = 0, worst_n = 0;
  for (int trial = 0; trial < 600; ++trial) {
    // Both loops: the processor's (AVX2 where it has it) and the portable one.
    const bool portable = trial % 2 == 1;
    const int joints = std::uniform_int_distribution<int>(1, 32)(rng);
    const bool scaled = trial % 3 != 0;  // dual quaternions: some trials all rigid
    Rig rig = random_rig(rng, joints, scaled);
    Skin skin = random_skin(rng, 300, joints);
    ASSERT_TRUE(prepare_weights(skin.weights, 300, joints).ok());
    for (SkinningMethod method : {SkinningMethod::linear_blend, SkinningMethod::dual_quaternion}) {
      Mesh ref, fast;
      ASSERT_TRUE(skin_reference(skin.mesh, skin.weights, rig.skinning, ref, method).ok());
      ASSERT_TRUE(
          skin_mesh(skin.mesh, skin.weights, rig.skinning, fast, {method, 1, portable}).ok());
      for (std::size_t v = 0; v < 300; ++v) {
        double big = 0;
        glm::dmat3 a(0.0);
        for (int k = 0; k < 4; ++k) {
          const Mat4& m = rig.skinning[skin.weights.joints[v][k]];
          for (int r = 0; r < 3; ++r)
            for (int c = 0; c < 4; ++c) {
              big = std::max(big, std::abs(m.m[r][c]));
              if (c < 3) a[c][r] += skin.weights.weights[v][k] * m.m[r][c];
            }
        }
        const double s = 1 + big * (1 + std::abs(skin.mesh.positions[3 * v]) +
                                    std::abs(skin.mesh.positions[3 * v + 1]) +
                                    std::abs(skin.mesh.positions[3 * v + 2]));
        double frob = 0;
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c)
            frob += a[c][r] * a[c][r];
        const double cond =
            std::max(1.0, std::pow(std::sqrt(frob), 3) / std::abs(glm::determinant(a)));
        for (int i = 0; i < 3; ++i) {
          const double ep = std::abs(fast.positions[3 * v + i] - ref.positions[3 * v + i]) / s;
          const double en = std::abs(fast.normals[3 * v + i] - ref.normals[3 * v + i]) / cond;
          worst_p = std::max(worst_p, ep);
          worst_n = std::max(worst_n, en);
          ASSERT_LE(ep, 1e-5) << "vertex " << v << " method " << static_cast<int>(method);
          ASSERT_LE(en, 1e-5) << "vertex " << v << " method " << static_cast<int>(method);
        }
      }
    }
  }
  char text[64];
  std::snprintf(text, sizeof text, "%.3g", worst_p);
  RecordProperty("worst_position_error", text);
  std::snprintf(text, sizeof text, "%.3g", worst_n);
  RecordProperty("worst_normal_error", text);
}

TEST(SkinMesh, SameBytesForAnyThreadCount) {
  std::mt19937 rng(105);
  const int joints = 24;
  const Rig rig = random_rig(rng, joints, true);
  Rig rigid = random_rig(rng, joints, false);
  rigid.skinning[3] = rigid.skinning[3] * render3d::scaling(1.5);  // one joint falls back
  Skin skin = random_skin(rng, 45000, joints);
  skin.mesh.texcoords.assign(2 * 45000, 0.25f);
  ASSERT_TRUE(prepare_weights(skin.weights, 45000, joints).ok());
  for (SkinningMethod method : {SkinningMethod::linear_blend, SkinningMethod::dual_quaternion}) {
    const auto& m = method == SkinningMethod::linear_blend ? rig.skinning : rigid.skinning;
    Mesh one;
    ASSERT_TRUE(skin_mesh(skin.mesh, skin.weights, m, one, {method, 1}).ok());
    EXPECT_EQ(one.texcoords, skin.mesh.texcoords);
    for (int threads : {2, 3, 7, 0}) {
      Mesh many;
      ASSERT_TRUE(skin_mesh(skin.mesh, skin.weights, m, many, {method, threads}).ok());
      Mesh portable_one, portable_many;
      ASSERT_TRUE(skin_mesh(skin.mesh, skin.weights, m, portable_one, {method, 1, true}).ok());
      ASSERT_TRUE(
          skin_mesh(skin.mesh, skin.weights, m, portable_many, {method, threads, true}).ok());
      EXPECT_EQ(portable_one.positions, portable_many.positions);
      EXPECT_EQ(portable_one.normals, portable_many.normals);
      ASSERT_EQ(many.positions.size(), one.positions.size());
      EXPECT_EQ(0, std::memcmp(many.positions.data(), one.positions.data(),
                               one.positions.size() * sizeof(float)))
          << threads << " threads";
      EXPECT_EQ(0, std::memcmp(many.normals.data(), one.normals.data(),
                               one.normals.size() * sizeof(float)))
          << threads << " threads";
    }
  }
}

TEST(SkinMesh, EmptyMeshAndNoNormals) {
  Mesh rest, out;
  SkinWeights w;
  const std::vector<Mat4> m{Mat4{}};
  EXPECT_TRUE(skin_mesh(rest, w, m, out).ok());
  EXPECT_TRUE(out.positions.empty());
  rest.positions = {1, 2, 3};
  w = {{{0, 0, 0, 0}}, {{1, 0, 0, 0}}};
  const std::vector<Mat4> t{render3d::translation({1, 1, 1})};
  ASSERT_TRUE(skin_mesh(rest, w, t, out, {SkinningMethod::dual_quaternion, 4}).ok());
  EXPECT_TRUE(out.normals.empty());
  EXPECT_NEAR(out.positions[0], 2, 1e-6);
  EXPECT_NEAR(out.positions[1], 3, 1e-6);
  EXPECT_NEAR(out.positions[2], 4, 1e-6);
}

}  // namespace
}  // namespace rastrum::anim
