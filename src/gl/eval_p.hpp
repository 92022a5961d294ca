// The evaluators' state (GL 1.5 section 5.1), private to the gl module.
//
// `EvalAttribs` is what glPushAttrib(GL_EVAL_BIT) saves besides GL_AUTO_NORMAL: the map
// enables and the grids. It lives in Server, so the attribute stack copies it with the
// rest. The maps themselves (orders, domains, control points) are not in any attribute
// group and live in `EvalMaps`, outside Server, so that a push never copies them.
#pragma once

#include <array>
#include <vector>

#include "rastrum/core/color.hpp"
#include "rastrum/core/vec.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum::gl {

// GL asks for at least 8; 30 as Mesa, so programs written for it keep their orders.
inline constexpr int kMaxEvalOrder = 30;

// A map's kind is its target's offset from GL_MAP1_COLOR_4 (or GL_MAP2_COLOR_4): GL's
// enums list the nine kinds in this order for both dimensions.
enum EvalKind : int {
  kEvalColor4 = 0,
  kEvalIndex,
  kEvalNormal,
  kEvalTexture1,
  kEvalTexture2,
  kEvalTexture3,
  kEvalTexture4,
  kEvalVertex3,
  kEvalVertex4,
  kEvalKinds
};

// Values per control point of each kind.
inline constexpr std::array<int, kEvalKinds> kEvalComponents = {4, 1, 3, 1, 2, 3, 4, 3, 4};

struct EvalAttribs {
  std::array<bool, kEvalKinds> map1_enabled{}, map2_enabled{};
  double grid1_u1 = 0, grid1_u2 = 1;
  int grid1_n = 1;
  double grid2_u1 = 0, grid2_u2 = 1, grid2_v1 = 0, grid2_v2 = 1;
  int grid2_nu = 1, grid2_nv = 1;
};

struct EvalMap {
  int uorder = 1, vorder = 1;  // vorder stays 1 for one-dimensional maps
  double u1 = 0, u2 = 1, v1 = 0, v2 = 1;
  // Control point (i, j) (i along u) starts at (j * uorder + i) * components: the order in
  // which glGetMap returns them.
  std::vector<double> points;
};

struct EvalMaps {
  std::array<EvalMap, kEvalKinds> map1, map2;
  EvalMaps();
};

// The Bernstein basis of degree order - 1 at t (basis[i] = C(n, i) t^i (1 - t)^(n - i)),
// and its derivatives by t when `derivative` is not null; order is 1..kMaxEvalOrder.
void bernstein(int order, double t, double* basis, double* derivative);

// A map's value at (u, v) and, when asked, its partial derivatives by u and v (by the
// caller's parameters, not the normalized ones); one-dimensional maps ignore v.
struct Evaluated {
  std::array<double, 4> value{}, du{}, dv{};
};
Evaluated evaluate_map(const EvalMap& m, int components, double u, double v, bool derivatives);

// Grid value i of n segments from a to b: i * ((b - a) / n) + a, exactly b at i = n.
double grid_value(long long i, int n, double a, double b);

// What glEvalCoord sends at (u, v): whether a vertex is sent at all (a vertex map is
// enabled) and its position and attributes, the current ones where no map replaces them.
struct EvalVertex {
  bool sent = false;
  std::array<float, 4> position{0, 0, 0, 1};
  Vec3d normal{0, 0, 1};
  RgbaF color{1, 1, 1, 1};
  render3d::Vec4 texcoord{0, 0, 0, 1};
};
EvalVertex evaluate_vertex(const EvalAttribs& attribs, bool auto_normal, const EvalMaps& maps,
                           int dimensions, double u, double v, const Vec3d& current_normal,
                           const RgbaF& current_color, const render3d::Vec4& current_texcoord);

}  // namespace rastrum::gl
