// The GL 1.x lighting equation against an evaluation written here from the specification
// (GL 1.5, section 2.14.1), independently of the library: light_vertex to the rounding of
// its float output, light_vertices within 1/255 per channel, over thousands of random
// lights, materials and vertices for every feature; closed forms; and the state checks.
#include "rastrum/render3d/lighting.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "render3d/lighting_fast_p.hpp"
#include "support/splitmix.hpp"

namespace rastrum::render3d {
namespace {

using test_support::Rng;
using D3 = std::array<double, 3>;
using D4 = std::array<double, 4>;

// ---------------------------------------------------------------------------------------
// The reference: the spec's formula, term by term, in double precision.

double dot3(const D3& a, const D3& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
D3 scaled(const D3& a, double s) {
  return {a[0] * s, a[1] * s, a[2] * s};
}
D3 sum3(const D3& a, const D3& b) {
  return {a[0] + b[0], a[1] + b[1], a[2] + b[2]};
}
D3 unit3(const D3& a) {
  const double len = std::sqrt(dot3(a, a));
  return len == 0 ? D3{0, 0, 0} : scaled(a, 1 / len);
}
// The spec's "x (.) y": max(x . y, 0).
double clamped_dot(const D3& a, const D3& b) {
  return std::max(dot3(a, b), 0.0);
}
D4 rgba(RgbaF c) {
  return {c.r, c.g, c.b, c.a};
}

// The unit vector from P1 to P2 with the spec's rules for points at infinity.
D3 unit_from_to(const D4& p1, const D4& p2) {
  const D3 d1{p1[0], p1[1], p1[2]}, d2{p2[0], p2[1], p2[2]};
  if (p1[3] != 0 && p2[3] != 0) return unit3(sum3(scaled(d2, 1 / p2[3]), scaled(d1, -1 / p1[3])));
  if (p1[3] != 0) return unit3(d2);
  if (p2[3] != 0) return scaled(unit3(d1), -1);
  return unit3(sum3(d2, scaled(d1, -1)));
}
double distance_between(const D4& p1, const D4& p2) {
  double s = 0;
  for (int i = 0; i < 3; ++i) {
    const double d = p2[std::size_t(i)] / p2[3] - p1[std::size_t(i)] / p1[3];
    s += d * d;
  }
  return std::sqrt(s);
}

struct Reference {
  D4 primary{}, secondary{};
  // The smallest distance of the inputs to a place where the equation jumps: n.VP = 0
  // (f_i), the spot cone's edge, and steep powers near 0 (x^s with s < 1).
  double margin = 1e300;
  int spots_inside = 0, spots_outside = 0;
};

Reference reference_lighting(const LightingState& st, Vec4 vertex, Vec3d normal_in, RgbaF color,
                             bool back) {
  // Material of the face, with colour material.
  Material m = back ? st.back : st.front;
  const bool cm_face = st.color_material && (st.color_material_faces == Faces::front_and_back ||
                                             (st.color_material_faces == Faces::back) == back);
  if (cm_face) {
    const ColorMaterialMode mode = st.color_material_mode;
    if (mode == ColorMaterialMode::ambient || mode == ColorMaterialMode::ambient_and_diffuse)
      m.ambient = color;
    if (mode == ColorMaterialMode::diffuse || mode == ColorMaterialMode::ambient_and_diffuse)
      m.diffuse = color;
    if (mode == ColorMaterialMode::specular) m.specular = color;
    if (mode == ColorMaterialMode::emission) m.emission = color;
  }
  const D4 e_cm = rgba(m.emission), a_cm = rgba(m.ambient), d_cm = rgba(m.diffuse),
           s_cm = rgba(m.specular), a_cs = rgba(st.model.ambient);
  const double s_rm = m.shininess;
  D3 n{normal_in.x, normal_in.y, normal_in.z};
  if (back) n = scaled(n, -1);
  const D4 v{vertex.x, vertex.y, vertex.z, vertex.w};
  const D4 eye{0, 0, 0, 1};
  const D3 vp_e = st.model.local_viewer ? unit_from_to(v, eye) : D3{0, 0, 1};

  Reference out;
  D3 c{}, spec{};
  for (int i = 0; i < 3; ++i)
    c[std::size_t(i)] = e_cm[std::size_t(i)] + a_cm[std::size_t(i)] * a_cs[std::size_t(i)];
  for (const Light& L : st.lights) {
    if (!L.enabled) continue;
    const D4 p{L.position.x, L.position.y, L.position.z, L.position.w};
    const D3 vp = unit_from_to(v, p);
    double att = 1;
    if (p[3] != 0 && v[3] != 0) {
      const double d = distance_between(v, p);
      att =
          1 / (L.constant_attenuation + L.linear_attenuation * d + L.quadratic_attenuation * d * d);
    } else if (p[3] != 0) {
      // A vertex at infinity is infinitely far from the light: only a constant attenuation
      // leaves anything.
      const bool distance_counts = L.linear_attenuation != 0 || L.quadratic_attenuation != 0;
      att = distance_counts ? 0.0 : 1 / L.constant_attenuation;
    }
    double spot = 1;
    if (L.spot_cutoff != 180) {
      const D3 pv = unit_from_to(p, v);
      const double along =
          clamped_dot(pv, unit3({L.spot_direction.x, L.spot_direction.y, L.spot_direction.z}));
      const double edge = std::cos(L.spot_cutoff * std::numbers::pi / 180);
      out.margin = std::min(out.margin, std::abs(along - edge));
      if (along >= edge) {
        spot = std::pow(along, L.spot_exponent);
        ++out.spots_inside;
        if (L.spot_exponent < 1) out.margin = std::min(out.margin, along);
      } else {
        spot = 0;
        ++out.spots_outside;
      }
    }
    const double n_vp = clamped_dot(n, vp);
    out.margin = std::min(out.margin, std::abs(dot3(n, vp)));
    const double f = n_vp != 0 ? 1 : 0;
    double raw_cosine = 0;
    if (st.specular_model == SpecularModel::half_vector) {
      raw_cosine = dot3(n, unit3(sum3(vp, vp_e)));
    } else {
      const D3 r = sum3(scaled(n, 2 * dot3(n, vp)), scaled(vp, -1));
      raw_cosine = dot3(r, vp_e);
    }
    const double cosine = std::max(raw_cosine, 0.0);
    if (f != 0 && s_rm < 1) out.margin = std::min(out.margin, std::abs(raw_cosine));
    const double highlight = f * std::pow(cosine, s_rm);  // pow(0, 0) = 1
    const D4 a_cl = rgba(L.ambient), d_cl = rgba(L.diffuse), s_cl = rgba(L.specular);
    for (std::size_t k = 0; k < 3; ++k) {
      c[k] += att * spot * (a_cm[k] * a_cl[k] + n_vp * d_cm[k] * d_cl[k]);
      spec[k] += att * spot * highlight * s_cm[k] * s_cl[k];
    }
  }
  auto clamp01 = [](double x) { return std::clamp(x, 0.0, 1.0); };
  for (std::size_t k = 0; k < 3; ++k) {
    if (st.model.separate_specular) {
      out.primary[k] = clamp01(c[k]);
      out.secondary[k] = clamp01(spec[k]);
    } else {
      out.primary[k] = clamp01(c[k] + spec[k]);
      out.secondary[k] = 0;
    }
  }
  out.primary[3] = clamp01(d_cm[3]);
  out.secondary[3] = 0;
  return out;
}

// ---------------------------------------------------------------------------------------
// Random states and vertices, with features forced on or off.

enum class Kind { any, directional, positional };
enum class Spot { any, none, spot };

struct Scenario {
  Kind kind = Kind::any;
  Spot spot = Spot::any;
  int local_viewer = -1;  // -1: random, else 0 or 1
  int two_side_back = -1;
  int separate = -1;
  int color_material = -1;
  int color_material_mode = -1;  // -1: random, else a ColorMaterialMode
  int color_material_faces = -1;
  int reflection = -1;
  double fixed_shininess = -1;  // < 0: random
  double brightness = 1;        // light colours up to this (above 1: clamping)
  bool finite_vertices = true;  // false: some vertices at infinity (w = 0)
};

float random_channel(Rng& rng, double top) {
  return float(rng.uniform(0, top));
}
RgbaF random_color(Rng& rng, double top = 1) {
  return {random_channel(rng, top), random_channel(rng, top), random_channel(rng, top),
          random_channel(rng, 1)};
}
Vec3d random_unit(Rng& rng) {
  for (;;) {
    const Vec3d v{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    const double len2 = dot(v, v);
    if (len2 > 0.01 && len2 <= 1) return normalize(v);
  }
}
bool pick(Rng& rng, int forced) {
  return forced < 0 ? rng.below(2) == 1 : forced == 1;
}
double random_exponent(Rng& rng) {
  switch (rng.below(4)) {
    case 0:
      return 0;
    case 1:
      return 128;
    default:
      return rng.uniform(0, 128);
  }
}

LightingState random_state(Rng& rng, const Scenario& sc) {
  LightingState st;
  const int count = 1 + int(rng.below(kMaxLights));
  for (int i = 0; i < kMaxLights; ++i) {
    Light& L = st.lights[std::size_t(i)];
    L.enabled = i < count && rng.below(5) != 0;
    L.ambient = random_color(rng, 0.3 * sc.brightness);
    L.diffuse = random_color(rng, sc.brightness);
    L.specular = random_color(rng, sc.brightness);
    const bool positional =
        sc.kind == Kind::positional || (sc.kind == Kind::any && rng.below(2) == 1);
    if (positional) {
      const double w = rng.below(3) == 0 ? rng.uniform(0.5, 2) : 1.0;
      L.position = {w * rng.uniform(-8, 8), w * rng.uniform(-8, 8), w * rng.uniform(-8, 8), w};
      L.constant_attenuation = rng.uniform(0.2, 2);
      L.linear_attenuation = rng.below(2) ? rng.uniform(0, 0.5) : 0.0;
      L.quadratic_attenuation = rng.below(2) ? rng.uniform(0, 0.2) : 0.0;
    } else {
      const Vec3d d = random_unit(rng);
      L.position = {d.x, d.y, d.z, 0};
    }
    const bool spot = sc.spot == Spot::spot || (sc.spot == Spot::any && rng.below(2) == 1);
    if (spot) {
      L.spot_cutoff = rng.below(8) == 0 ? 90.0 : rng.uniform(5, 90);
      L.spot_exponent = random_exponent(rng);
      // Point the spot roughly at the vertex cloud so that both sides of the cone occur.
      const Vec3d towards_origin =
          positional ? Vec3d{-L.position.x, -L.position.y, -L.position.z} : -random_unit(rng);
      L.spot_direction = normalize(towards_origin) + 0.6 * random_unit(rng);
    }
  }
  for (Material* m : {&st.front, &st.back}) {
    m->ambient = random_color(rng);
    m->diffuse = random_color(rng);
    m->specular = random_color(rng);
    m->emission = random_color(rng, 0.3);
    m->shininess = sc.fixed_shininess >= 0 ? sc.fixed_shininess : random_exponent(rng);
  }
  st.model.ambient = random_color(rng, 0.4);
  st.model.local_viewer = pick(rng, sc.local_viewer);
  st.model.two_side = pick(rng, sc.two_side_back);
  st.model.separate_specular = pick(rng, sc.separate);
  st.color_material = pick(rng, sc.color_material);
  st.color_material_faces =
      Faces(sc.color_material_faces >= 0 ? std::size_t(sc.color_material_faces) : rng.below(3));
  st.color_material_mode = ColorMaterialMode(
      sc.color_material_mode >= 0 ? std::size_t(sc.color_material_mode) : rng.below(5));
  st.specular_model =
      pick(rng, sc.reflection) ? SpecularModel::reflection_vector : SpecularModel::half_vector;
  return st;
}

struct Vertex {
  Vec4 position;
  Vec3d normal;
  RgbaF color;
};

// Components rounded to float, so that both paths see the same numbers.
Vertex random_vertex(Rng& rng, bool finite) {
  auto f = [](double x) { return double(float(x)); };
  Vertex v;
  const double w =
      !finite && rng.below(4) == 0 ? 0.0 : (rng.below(3) == 0 ? f(rng.uniform(0.5, 2)) : 1.0);
  const double scale = w == 0 ? 1.0 : w;
  v.position = {f(scale * rng.uniform(-3, 3)), f(scale * rng.uniform(-3, 3)),
                f(scale * rng.uniform(-3, 3)), w};
  // Mostly unit normals; sometimes not (GL uses the normal as given).
  const double len = rng.below(4) == 0 ? rng.uniform(0.7, 1.3) : 1.0;
  const Vec3d n = len * random_unit(rng);
  v.normal = {f(n.x), f(n.y), f(n.z)};
  v.color = random_color(rng);
  return v;
}

bool back_face(Rng& rng, const LightingState& st) {
  return st.model.two_side && rng.below(2) == 1;
}

// Half an ulp of a float in [0.5, 1): light_vertex rounds its double result to float once.
constexpr double kFloatRounding = 0x1p-25 + 1e-12;

double worst_difference(const LitColor& got, const Reference& want) {
  const RgbaF* parts[2] = {&got.primary, &got.secondary};
  const D4* refs[2] = {&want.primary, &want.secondary};
  double worst = 0;
  for (int p = 0; p < 2; ++p) {
    const D4 g = rgba(*parts[p]);
    for (std::size_t k = 0; k < 4; ++k)
      worst = std::max(worst, std::abs(g[k] - (*refs[p])[k]));
  }
  return worst;
}

struct Tally {
  int vertices = 0;
  int spots_inside = 0, spots_outside = 0;
  double worst = 0;
};

// light_vertex against the reference over `states` random states, `per_state` vertices each.
Tally check_light_vertex(std::uint64_t seed, const Scenario& sc, int states = 100,
                         int per_state = 40) {
  Rng rng{seed};
  Tally t;
  for (int s = 0; s < states; ++s) {
    const LightingState st = random_state(rng, sc);
    EXPECT_TRUE(check_lighting(st).ok()) << check_lighting(st).message();
    for (int i = 0; i < per_state; ++i) {
      const Vertex v = random_vertex(rng, sc.finite_vertices);
      const bool back = sc.two_side_back == 1 ? back_face(rng, st) : false;
      const Reference want = reference_lighting(st, v.position, v.normal, v.color, back);
      if (want.margin < 1e-9) continue;  // on a jump of the equation: either side is right
      const LitColor got = light_vertex(st, v.position, v.normal, v.color, back);
      const double diff = worst_difference(got, want);
      t.worst = std::max(t.worst, diff);
      ++t.vertices;
      t.spots_inside += want.spots_inside;
      t.spots_outside += want.spots_outside;
      if (diff > kFloatRounding) {
        ADD_FAILURE() << "state " << s << " vertex " << i << ": light_vertex is off by " << diff;
        return t;
      }
    }
  }
  return t;
}

// light_vertices against the reference, in batches of 1 to 300 vertices (block tails), and
// the baseline kernel against the widest one, bit for bit.
Tally check_light_vertices(std::uint64_t seed, const Scenario& sc, int states = 60) {
  Rng rng{seed};
  Tally t;
  for (int s = 0; s < states; ++s) {
    const LightingState st = random_state(rng, sc);
    const bool back = sc.two_side_back == 1 ? rng.below(2) == 1 : false;
    const std::size_t wanted = 1 + rng.below(300);
    std::vector<Vertex> verts;
    std::vector<Reference> refs;
    for (std::size_t attempts = 0; verts.size() < wanted && attempts < 100 * wanted; ++attempts) {
      const Vertex v = random_vertex(rng, sc.finite_vertices);
      const Reference r = reference_lighting(st, v.position, v.normal, v.color, back);
      // Float inputs cannot tell which side of a jump a vertex this close to it is on.
      if (r.margin < 1e-3) continue;
      verts.push_back(v);
      refs.push_back(r);
    }
    const std::size_t n = verts.size();
    std::vector<float> pos, nor, col, pri(4 * n, -1.0f), sec(4 * n, -1.0f);
    for (const Vertex& v : verts) {
      pos.insert(pos.end(), {float(v.position.x), float(v.position.y), float(v.position.z),
                             float(v.position.w)});
      nor.insert(nor.end(), {float(v.normal.x), float(v.normal.y), float(v.normal.z)});
      col.insert(col.end(), {v.color.r, v.color.g, v.color.b, v.color.a});
    }
    LightingBatch batch{pos, nor, col, pri, sec};
    light_vertices(st, back, batch);
    for (std::size_t i = 0; i < n; ++i) {
      LitColor got;
      got.primary = {pri[4 * i], pri[4 * i + 1], pri[4 * i + 2], pri[4 * i + 3]};
      got.secondary = {sec[4 * i], sec[4 * i + 1], sec[4 * i + 2], sec[4 * i + 3]};
      const double diff = worst_difference(got, refs[i]);
      t.worst = std::max(t.worst, diff);
      ++t.vertices;
      t.spots_inside += refs[i].spots_inside;
      t.spots_outside += refs[i].spots_outside;
      if (diff > 1.0 / 255) {
        ADD_FAILURE() << "state " << s << " vertex " << i << ": light_vertices is off by " << diff;
        return t;
      }
    }
    std::vector<float> pri_base(4 * n), sec_base(4 * n);
    lighting_fast::light_vertices_with(lighting_fast::Simd::baseline, st, back,
                                       {pos, nor, col, pri_base, sec_base});
    EXPECT_EQ(pri_base, pri) << "state " << s;
    EXPECT_EQ(sec_base, sec) << "state " << s;
  }
  return t;
}

void check_both(std::uint64_t seed, const Scenario& sc) {
  const Tally one = check_light_vertex(seed, sc);
  const Tally many = check_light_vertices(seed + 1, sc);
  EXPECT_GT(one.vertices, 3000);
  EXPECT_GT(many.vertices, 3000);
  // The float path is far inside its 1/255 contract.
  EXPECT_LT(many.worst, 2e-4);
}

// ---------------------------------------------------------------------------------------

TEST(LightingRandom, Mixed) {
  check_both(1, {});
}

TEST(LightingRandom, DirectionalLights) {
  Scenario sc;
  sc.kind = Kind::directional;
  sc.spot = Spot::none;
  check_both(10, sc);
}

TEST(LightingRandom, DirectionalSpotsFollowTheSpec) {
  // The spec applies spot_i to directional lights too (the direction from the light to the
  // vertex is minus the light's direction).
  Scenario sc;
  sc.kind = Kind::directional;
  sc.spot = Spot::spot;
  check_both(20, sc);
}

TEST(LightingRandom, PositionalLightsWithAttenuation) {
  Scenario sc;
  sc.kind = Kind::positional;
  sc.spot = Spot::none;
  check_both(30, sc);
}

TEST(LightingRandom, SpotsInsideAndOutsideTheirCones) {
  Scenario sc;
  sc.kind = Kind::positional;
  sc.spot = Spot::spot;
  check_both(40, sc);
  const Tally t = check_light_vertex(41, sc);
  EXPECT_GT(t.spots_inside, 1000);
  EXPECT_GT(t.spots_outside, 1000);
}

TEST(LightingRandom, LocalAndInfiniteViewer) {
  for (int local = 0; local < 2; ++local) {
    Scenario sc;
    sc.local_viewer = local;
    check_both(50 + std::uint64_t(local) * 2, sc);
  }
}

TEST(LightingRandom, TwoSidedBackFaces) {
  Scenario sc;
  sc.two_side_back = 1;
  check_both(60, sc);
}

TEST(LightingRandom, ColorMaterialEveryModeAndFace) {
  for (int mode = 0; mode < 5; ++mode)
    for (int faces = 0; faces < 3; ++faces) {
      SCOPED_TRACE(::testing::Message() << "mode " << mode << " faces " << faces);
      Scenario sc;
      sc.color_material = 1;
      sc.color_material_mode = mode;
      sc.color_material_faces = faces;
      sc.two_side_back = 1;  // both faces, so that each face setting is seen to apply or not
      const std::uint64_t seed = 700 + std::uint64_t(mode * 3 + faces) * 2;
      EXPECT_GT(check_light_vertex(seed, sc, 40).vertices, 1200);
      EXPECT_GT(check_light_vertices(seed + 1, sc, 15).vertices, 1200);
    }
}

TEST(LightingRandom, SeparateSpecular) {
  for (int separate = 0; separate < 2; ++separate) {
    Scenario sc;
    sc.separate = separate;
    check_both(90 + std::uint64_t(separate) * 2, sc);
  }
}

TEST(LightingRandom, ReflectionVectorModel) {
  for (int local = 0; local < 2; ++local) {
    Scenario sc;
    sc.reflection = 1;
    sc.local_viewer = local;
    check_both(100 + std::uint64_t(local) * 2, sc);
  }
}

TEST(LightingRandom, ShininessZeroAndMaximum) {
  for (double s : {0.0, 128.0}) {
    Scenario sc;
    sc.fixed_shininess = s;
    check_both(110 + std::uint64_t(s), sc);
  }
}

TEST(LightingRandom, BrightLightsClamp) {
  Scenario sc;
  sc.brightness = 4;
  check_both(120, sc);
}

TEST(LightingRandom, VerticesAtInfinity) {
  Scenario sc;
  sc.finite_vertices = false;
  check_both(130, sc);
}

// ---------------------------------------------------------------------------------------
// Closed forms.

LightingState single_light_state() {
  LightingState st;
  st.lights[0].enabled = true;
  st.lights[0].ambient = {0.25f, 0.25f, 0.25f, 1};
  st.lights[0].diffuse = {0.5f, 0.5f, 0.5f, 1};
  st.lights[0].specular = {0.5f, 0.5f, 0.5f, 1};
  st.lights[0].position = {0, 0, 1, 0};
  st.front.emission = {0.125f, 0, 0, 1};
  st.front.ambient = {0.5f, 0.5f, 0.5f, 1};
  st.front.diffuse = {0.5f, 0.25f, 0.5f, 0.75f};
  st.front.specular = {0.25f, 0.25f, 0, 1};
  st.front.shininess = 17;
  st.model.ambient = {0.25f, 0.25f, 0.25f, 1};
  return st;
}

LitColor light_one_batched(const LightingState& st, Vec4 p, Vec3d n) {
  const std::array<float, 4> pos{float(p.x), float(p.y), float(p.z), float(p.w)};
  const std::array<float, 3> nor{float(n.x), float(n.y), float(n.z)};
  std::array<float, 4> pri{}, sec{};
  light_vertices(st, false, {pos, nor, {}, pri, sec});
  return {{pri[0], pri[1], pri[2], pri[3]}, {sec[0], sec[1], sec[2], sec[3]}};
}

TEST(LightingClosedForm, LightStraightAboveAUnitNormal) {
  // n = l = h = (0, 0, 1): every cosine is 1, so the colour is the sum of the terms,
  // exactly (all of them are dyadic): e + a_cm a_cs + a_cm a_cl + d_cm d_cl + s_cm s_cl.
  const LightingState st = single_light_state();
  const RgbaF want{0.125f + 0.125f + 0.125f + 0.25f + 0.125f, 0.125f + 0.125f + 0.125f + 0.125f,
                   0.125f + 0.125f + 0.25f, 0.75f};
  for (Vec4 p : {Vec4{0, 0, 0, 1}, Vec4{2, -1, -4, 1}}) {
    EXPECT_EQ(light_vertex(st, p, {0, 0, 1}, {}, false).primary, want);
    EXPECT_EQ(light_one_batched(st, p, {0, 0, 1}).primary, want);
  }
}

TEST(LightingClosedForm, LambertCosineLaw) {
  // Diffuse light alone: what it adds to emission and ambient is d_cm d_cl cos(theta) for
  // the angle theta between the normal and the light, and nothing past 90 degrees.
  LightingState st = single_light_state();
  st.front.specular = {0, 0, 0, 1};
  st.front.emission = {0, 0, 0, 1};
  const double base = 0.5 * 0.25 + 0.5 * 0.25;  // a_cm (a_cs + a_cl), red channel
  const double full = 0.5 * 0.5;                // d_cm d_cl, red channel
  for (int step = 0; step <= 180; ++step) {
    const double theta = step * std::numbers::pi / 180;
    st.lights[0].position = {std::sin(theta), 0, std::cos(theta), 0};
    const double want = base + full * std::max(std::cos(theta), 0.0);
    EXPECT_NEAR(light_vertex(st, {0, 0, 0, 1}, {0, 0, 1}, {}, false).primary.r, want, 1e-7) << step;
    EXPECT_NEAR(light_one_batched(st, {0, 0, 0, 1}, {0, 0, 1}).primary.r, want, 1e-6) << step;
  }
}

TEST(LightingClosedForm, SpotJustOutsideItsCutoffLeavesEmissionAndSceneAmbient) {
  LightingState st = single_light_state();
  Light& spot = st.lights[0];
  spot.position = {0, 0, 5, 1};
  spot.spot_cutoff = 30;
  spot.spot_exponent = 3;
  // The vertex is at the origin, straight below the light; tilt the spot away from it.
  for (double tilt : {30.01, 45.0, 89.0}) {
    const double a = tilt * std::numbers::pi / 180;
    spot.spot_direction = {std::sin(a), 0, -std::cos(a)};
    const RgbaF want{0.125f + 0.125f, 0.125f, 0.125f, 0.75f};  // e + a_cm a_cs only
    EXPECT_EQ(light_vertex(st, {0, 0, 0, 1}, {0, 0, 1}, {}, false).primary, want) << tilt;
    EXPECT_EQ(light_one_batched(st, {0, 0, 0, 1}, {0, 0, 1}).primary, want) << tilt;
  }
  // Just inside, the light's terms are back, scaled by cos(tilt)^3.
  const double a = 29.99 * std::numbers::pi / 180;
  spot.spot_direction = {std::sin(a), 0, -std::cos(a)};
  const double spot_factor = std::pow(std::cos(a), 3);
  const double want_r = 0.25 + spot_factor * (0.125 + 0.25 + 0.125);
  EXPECT_NEAR(light_vertex(st, {0, 0, 0, 1}, {0, 0, 1}, {}, false).primary.r, want_r, 1e-7);
  EXPECT_NEAR(light_one_batched(st, {0, 0, 0, 1}, {0, 0, 1}).primary.r, want_r, 1e-5);
}

TEST(LightingClosedForm, AttenuationOfAPositionalLight) {
  LightingState st = single_light_state();
  st.front.specular = {0, 0, 0, 1};
  st.front.emission = {0, 0, 0, 1};
  st.model.ambient = {0, 0, 0, 1};
  st.lights[0].ambient = {0, 0, 0, 1};
  st.lights[0].position = {0, 0, 4, 1};
  st.lights[0].constant_attenuation = 0.5;
  st.lights[0].linear_attenuation = 0.25;
  st.lights[0].quadratic_attenuation = 0.125;
  // d = 4: 1 / (0.5 + 1 + 2) = 2/7 of d_cm d_cl = 0.25.
  EXPECT_NEAR(light_vertex(st, {0, 0, 0, 1}, {0, 0, 1}, {}, false).primary.r, 0.25 * 2 / 7, 1e-8);
  EXPECT_NEAR(light_one_batched(st, {0, 0, 0, 1}, {0, 0, 1}).primary.r, 0.25 * 2 / 7, 1e-6);
}

TEST(LightingClosedForm, ShininessZeroLightsEveryLitVertexFully) {
  // (n (.) h)^0 = 1 wherever n (.) VP > 0, even where n (.) h = 0 (0^0 = 1).
  LightingState st = single_light_state();
  st.front.shininess = 0;
  st.model.local_viewer = true;
  st.front.ambient = {0, 0, 0, 1};
  st.front.diffuse = {0, 0, 0, 1};
  st.front.emission = {0, 0, 0, 1};
  // Light along +x, eye along -x as seen from the vertex at (5, 0, 0): h = 0.
  st.lights[0].position = {1, 0, 0, 0};
  const Vec4 vertex{5, 0, 0, 1};
  const Vec3d n = normalize(Vec3d{1, 0, 1});
  EXPECT_FLOAT_EQ(light_vertex(st, vertex, n, {}, false).primary.r, 0.125f);
  EXPECT_FLOAT_EQ(light_one_batched(st, vertex, n).primary.r, 0.125f);
  // Unlit side: f_i = 0 removes it.
  EXPECT_FLOAT_EQ(light_vertex(st, vertex, -n, {}, false).primary.r, 0.0f);
  EXPECT_FLOAT_EQ(light_one_batched(st, vertex, -n).primary.r, 0.0f);
}

TEST(LightingClosedForm, SeparateSpecularGoesToTheSecondaryColour) {
  LightingState st = single_light_state();
  st.model.separate_specular = true;
  const LitColor lit = light_vertex(st, {0, 0, 0, 1}, {0, 0, 1}, {}, false);
  EXPECT_EQ(lit.secondary, (RgbaF{0.125f, 0.125f, 0, 0}));
  EXPECT_EQ(lit.primary, (RgbaF{0.625f, 0.375f, 0.5f, 0.75f}));
  const LitColor batched = light_one_batched(st, {0, 0, 0, 1}, {0, 0, 1});
  EXPECT_EQ(batched.secondary, lit.secondary);
  EXPECT_EQ(batched.primary, lit.primary);
}

TEST(LightingClosedForm, BackFacesUseTheBackMaterialAndTheNegatedNormal) {
  LightingState st = single_light_state();
  st.model.two_side = true;
  st.back = Material{};
  st.back.emission = {0, 0.5f, 0, 1};
  st.back.diffuse = {1, 1, 1, 0.5f};
  st.back.ambient = {0, 0, 0, 1};
  // The normal points away from the light; the back face sees it head on.
  const LitColor lit = light_vertex(st, {0, 0, 0, 1}, {0, 0, -1}, {}, true);
  EXPECT_EQ(lit.primary, (RgbaF{0.5f, 1.0f, 0.5f, 0.5f}));
  EXPECT_EQ(light_vertex(st, {0, 0, 0, 1}, {0, 0, -1}, {}, false).primary,
            (RgbaF{0.125f + 0.25f, 0.25f, 0.25f, 0.75f}));
}

// ---------------------------------------------------------------------------------------
// The batched path's pieces and edges.

TEST(LightingFast, PowerAgainstStdPow) {
  Rng rng{7};
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const float x = float(rng.below(4) == 0 ? rng.uniform(0.9, 1.0) : rng.uniform(1e-6, 1.2));
    const float s = float(rng.below(8) == 0 ? 128.0 : rng.uniform(0, 128));
    const double want = std::pow(double(x), double(s));
    const double got = lighting_fast::power(x, s);
    worst = std::max(worst, std::abs(got - want) / std::max(want, 1e-30));
    if (want < 1e-30) {
      EXPECT_LT(got, 1e-30);
    }
  }
  EXPECT_LT(worst, 2e-5);
  EXPECT_EQ(lighting_fast::power(0.0f, 0.0f), 1.0f);
  EXPECT_EQ(lighting_fast::power(-0.5f, 0.0f), 1.0f);
  EXPECT_EQ(lighting_fast::power(0.0f, 3.0f), 0.0f);
  EXPECT_EQ(lighting_fast::power(-0.5f, 3.0f), 0.0f);
  EXPECT_EQ(lighting_fast::power(1.0f, 128.0f), 1.0f);
  EXPECT_EQ(lighting_fast::power(0.7f, 2.0f, false), 0.0f);
}

TEST(LightingFast, InverseSqrtAgainstSqrt) {
  Rng rng{8};
  for (int i = 0; i < 100000; ++i) {
    const float x = float(std::exp2(rng.uniform(-60, 60)));
    const double want = 1 / std::sqrt(double(x));
    EXPECT_NEAR(lighting_fast::inverse_sqrt(x) / want, 1.0, 4e-7) << x;
  }
}

TEST(LightingFast, BatchLengthsAndMissingArrays) {
  // The count is what every needed array has room for; extra room is left untouched.
  LightingState st = single_light_state();
  const std::array<float, 8> pos{0, 0, 0, 1, 0, 0, 0, 1};
  const std::array<float, 6> nor{0, 0, 1, 0, 0, 1};
  std::array<float, 12> pri;
  pri.fill(-1);
  light_vertices(st, false, {pos, nor, {}, pri, {}});
  EXPECT_EQ(pri[0], 0.75f);
  EXPECT_EQ(pri[4], 0.75f);
  EXPECT_EQ(pri[8], -1.0f);
  // Directional lights and an infinite viewer need no positions.
  pri.fill(-1);
  light_vertices(st, false, {{}, nor, {}, pri, {}});
  EXPECT_EQ(pri[4], 0.75f);
  // A local viewer does: without them nothing is lit.
  st.model.local_viewer = true;
  pri.fill(-1);
  light_vertices(st, false, {{}, nor, {}, pri, {}});
  EXPECT_EQ(pri[0], -1.0f);
}

TEST(LightingFast, W3SetupAgainstTheReference) {
  // The benchmark's lights and material over a sphere of normals.
  LightingState st;
  Light& l0 = st.lights[0];
  l0.enabled = true;
  set_light_position(l0, Mat4::identity(), {1, 1, 1, 0});
  l0.diffuse = {0.8f, 0.8f, 0.8f, 1};
  l0.specular = {1, 1, 1, 1};
  l0.ambient = {0, 0, 0, 1};
  Light& l1 = st.lights[1];
  l1.enabled = true;
  set_light_position(l1, Mat4::identity(), {-1, 0.5, 0.5, 0});
  l1.diffuse = {0.3f, 0.3f, 0.6f, 1};
  l1.specular = {0.5f, 0.5f, 0.5f, 1};
  st.front.ambient = {0.2f, 0.2f, 0.2f, 1};
  st.front.diffuse = {0.8f, 0.3f, 0.3f, 1};
  st.front.specular = {1, 1, 1, 1};
  st.front.shininess = 32;
  st.back = st.front;
  ASSERT_TRUE(check_lighting(st).ok());
  const int slices = 200, stacks = 101;
  std::vector<float> nor;
  for (int i = 0; i <= stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      const double phi = std::numbers::pi * i / stacks, theta = 2 * std::numbers::pi * j / slices;
      nor.insert(nor.end(), {float(std::sin(phi) * std::cos(theta)), float(std::cos(phi)),
                             float(std::sin(phi) * std::sin(theta))});
    }
  const std::size_t n = nor.size() / 3;
  std::vector<float> pri(4 * n);
  light_vertices(st, false, {{}, nor, {}, pri, {}});
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3d normal{nor[3 * i], nor[3 * i + 1], nor[3 * i + 2]};
    const Reference want = reference_lighting(st, {0, 0, 0, 1}, normal, {}, false);
    for (std::size_t k = 0; k < 4; ++k)
      worst = std::max(worst, std::abs(double(pri[4 * i + k]) - want.primary[k]));
  }
  EXPECT_LT(worst, 1e-4);
}

// ---------------------------------------------------------------------------------------
// State.

TEST(LightingState, DefaultsAreGls) {
  const Light l0 = default_light(0), l3 = default_light(3);
  EXPECT_EQ(l0.diffuse, (RgbaF{1, 1, 1, 1}));
  EXPECT_EQ(l0.specular, (RgbaF{1, 1, 1, 1}));
  EXPECT_EQ(l3.diffuse, (RgbaF{0, 0, 0, 1}));
  EXPECT_EQ(l3.specular, (RgbaF{0, 0, 0, 1}));
  for (const Light& l : {l0, l3}) {
    EXPECT_FALSE(l.enabled);
    EXPECT_EQ(l.ambient, (RgbaF{0, 0, 0, 1}));
    EXPECT_EQ(l.position, (Vec4{0, 0, 1, 0}));
    EXPECT_EQ(l.spot_direction, (Vec3d{0, 0, -1}));
    EXPECT_EQ(l.spot_cutoff, 180);
    EXPECT_EQ(l.constant_attenuation, 1);
  }
  EXPECT_TRUE(check_lighting(LightingState{}).ok());
}

TEST(LightingState, PositionsAndSpotDirectionsGoThroughTheModelview) {
  const Mat4 mv = gl_translate(1, 2, 3) * gl_rotate(90, 0, 0, 1).value();
  Light l;
  set_light_position(l, mv, {1, 0, 0, 1});
  EXPECT_NEAR(l.position.x, 1, 1e-15);
  EXPECT_NEAR(l.position.y, 3, 1e-15);
  EXPECT_NEAR(l.position.z, 3, 1e-15);
  EXPECT_EQ(l.position.w, 1);
  set_light_position(l, mv, {1, 0, 0, 0});  // a direction: no translation
  EXPECT_NEAR(l.position.x, 0, 1e-15);
  EXPECT_NEAR(l.position.y, 1, 1e-15);
  EXPECT_EQ(l.position.w, 0);
  set_spot_direction(l, mv, {1, 0, 0});
  EXPECT_NEAR(l.spot_direction.x, 0, 1e-15);
  EXPECT_NEAR(l.spot_direction.y, 1, 1e-15);
  EXPECT_NEAR(l.spot_direction.z, 0, 1e-15);
}

TEST(LightingState, CheckNamesTheParameter) {
  struct Case {
    void (*spoil)(LightingState&);
    const char* expected;
  };
  const Case cases[] = {
      {[](LightingState& s) { s.lights[2].spot_exponent = 129; }, "light 2: spot exponent 129"},
      {[](LightingState& s) { s.lights[0].spot_exponent = -1; }, "light 0: spot exponent -1"},
      {[](LightingState& s) { s.lights[5].spot_cutoff = 91; }, "light 5: spot cutoff 91"},
      {[](LightingState& s) { s.lights[5].spot_cutoff = -0.5; }, "light 5: spot cutoff -0.5"},
      {[](LightingState& s) { s.lights[7].spot_cutoff = 179; }, "light 7: spot cutoff 179"},
      {[](LightingState& s) { s.lights[1].constant_attenuation = -1; },
       "light 1: constant attenuation -1"},
      {[](LightingState& s) { s.lights[1].linear_attenuation = -0.25; },
       "light 1: linear attenuation -0.25"},
      {[](LightingState& s) { s.lights[3].quadratic_attenuation = -2; },
       "light 3: quadratic attenuation -2"},
      {[](LightingState& s) { s.front.shininess = 128.5; }, "front material shininess 128.5"},
      {[](LightingState& s) { s.back.shininess = -3; }, "back material shininess -3"},
      {[](LightingState& s) { s.back.shininess = std::nan(""); }, "back material shininess"},
      {[](LightingState& s) { s.lights[4].position.x = INFINITY; }, "light 4: position"},
      {[](LightingState& s) { s.lights[6].diffuse.g = NAN; }, "light 6"},
  };
  for (const Case& c : cases) {
    LightingState st;
    c.spoil(st);
    const Status s = check_lighting(st);
    ASSERT_FALSE(s.ok()) << c.expected;
    EXPECT_NE(s.message().find(c.expected), std::string::npos) << s.message();
  }
  // The edges of the ranges are allowed.
  LightingState st;
  st.lights[0].spot_exponent = 128;
  st.lights[1].spot_cutoff = 90;
  st.lights[2].spot_cutoff = 0;
  st.front.shininess = 128;
  st.back.shininess = 0;
  st.lights[3].constant_attenuation = 0;
  EXPECT_TRUE(check_lighting(st).ok());
}

}  // namespace
}  // namespace rastrum::render3d
