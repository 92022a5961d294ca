#include "rastrum/render3d/lighting.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <string>

#include "render3d/lighting_fast_p.hpp"

namespace rastrum::render3d {
namespace {

// The same ceiling as the batched path's (lighting_fast::kCeiling), so that both saturate
// alike where the equation is unbounded (a light on the vertex with no constant attenuation,
// powers of long unnormalised normals).
constexpr double kCeiling = 0x1p100;

using Rgb = std::array<double, 3>;

Rgb rgb_of(RgbaF c) {
  return {c.r, c.g, c.b};
}

// A material with colour material applied.
struct Surface {
  Rgb emission{}, ambient{}, diffuse{}, specular{};
  double alpha = 1;
  double shininess = 0;
};

bool color_material_applies(const LightingState& state, bool back) {
  if (!state.color_material) return false;
  switch (state.color_material_faces) {
    case Faces::front:
      return !back;
    case Faces::back:
      return back;
    case Faces::front_and_back:
      return true;
  }
  return false;
}

Surface surface_of(const LightingState& state, bool back, RgbaF color) {
  Material m = back ? state.back : state.front;
  if (color_material_applies(state, back)) {
    switch (state.color_material_mode) {
      case ColorMaterialMode::ambient:
        m.ambient = color;
        break;
      case ColorMaterialMode::diffuse:
        m.diffuse = color;
        break;
      case ColorMaterialMode::specular:
        m.specular = color;
        break;
      case ColorMaterialMode::emission:
        m.emission = color;
        break;
      case ColorMaterialMode::ambient_and_diffuse:
        m.ambient = color;
        m.diffuse = color;
        break;
    }
  }
  return {rgb_of(m.emission), rgb_of(m.ambient), rgb_of(m.diffuse),
          rgb_of(m.specular), m.diffuse.a,       m.shininess};
}

// v / |v|, and the zero vector for the zero vector (where GL leaves the direction undefined).
Vec3d unit_or_zero(Vec3d v) {
  const double len = length(v);
  return len > 0 ? (1.0 / len) * v : Vec3d{};
}

Vec3d xyz(Vec4 h) {
  return {h.x, h.y, h.z};
}

// The spec's unit vector from `from` to `to` (section 2.14.1), for points that may lie at
// infinity (w = 0), and the distance between them (infinite when one of them does).
struct Toward {
  Vec3d unit;
  double distance = 0;
};
Toward toward(Vec4 from, Vec4 to) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  if (from.w != 0 && to.w != 0) {
    const Vec3d d = (1.0 / to.w) * xyz(to) - (1.0 / from.w) * xyz(from);
    return {unit_or_zero(d), length(d)};
  }
  if (from.w != 0) return {unit_or_zero(xyz(to)), kInfinity};
  if (to.w != 0) return {-unit_or_zero(xyz(from)), kInfinity};
  return {unit_or_zero(xyz(to) - xyz(from)), kInfinity};
}

// x^s with GL's clamped base (x (.) y = max(x . y, 0)); 0^0 is taken as 1, the limit of x^0
// as x falls to 0 and what pow gives (Mesa agrees).
double clamped_power(double x, double s) {
  if (x <= 0) return s == 0 ? 1.0 : 0.0;
  return std::min(std::pow(x, s), kCeiling);
}

// 1 / (k0 + k1 d + k2 d^2); a term whose coefficient is zero is absent even when d is
// infinite, and a zero denominator gives the ceiling.
double attenuation(const Light& light, double distance) {
  double denominator = light.constant_attenuation;
  if (light.linear_attenuation != 0) denominator += light.linear_attenuation * distance;
  if (light.quadratic_attenuation != 0)
    denominator += light.quadratic_attenuation * distance * distance;
  return denominator > 0 ? std::min(1.0 / denominator, kCeiling) : kCeiling;
}

double cos_degrees(double degrees) {
  return std::cos(degrees * (std::numbers::pi / 180.0));
}

// spot_i: 1 for a cutoff of 180, else (PV (.) s)^exponent inside the cone and 0 outside,
// where PV is the unit vector from the light to the vertex.
double spot_factor(const Light& light, Vec3d light_to_vertex) {
  if (light.spot_cutoff == 180) return 1.0;
  const double along = std::max(dot(light_to_vertex, unit_or_zero(light.spot_direction)), 0.0);
  if (along < cos_degrees(light.spot_cutoff)) return 0.0;
  return clamped_power(along, light.spot_exponent);
}

double clamp_unit(double v) {
  return v > 0 ? (v < 1 ? v : 1) : 0;  // NaN goes to 0
}

RgbaF to_rgba(const Rgb& c, double alpha) {
  return {float(clamp_unit(c[0])), float(clamp_unit(c[1])), float(clamp_unit(c[2])),
          float(clamp_unit(alpha))};
}

bool finite(RgbaF c) {
  return std::isfinite(c.r) && std::isfinite(c.g) && std::isfinite(c.b) && std::isfinite(c.a);
}

bool finite(Vec4 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z) && std::isfinite(v.w);
}

bool finite(Vec3d v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

std::string number_text(double v) {
  std::string s = std::to_string(v);
  // to_string prints six decimals; drop the trailing zeros for readable messages.
  if (s.find('.') != std::string::npos) {
    while (!s.empty() && s.back() == '0')
      s.pop_back();
    if (!s.empty() && s.back() == '.') s.pop_back();
  }
  return s;
}

Status check_material(const Material& m, const std::string& name) {
  if (!(m.shininess >= 0 && m.shininess <= 128))
    return make_error(name + " shininess " + number_text(m.shininess) + " is outside [0, 128]");
  if (!finite(m.ambient) || !finite(m.diffuse) || !finite(m.specular) || !finite(m.emission))
    return make_error(name + " has a colour that is not finite");
  return {};
}

Status check_light(const Light& light, int index) {
  const std::string name = "light " + std::to_string(index);
  if (!(light.spot_exponent >= 0 && light.spot_exponent <= 128))
    return make_error(name + ": spot exponent " + number_text(light.spot_exponent) +
                      " is outside [0, 128]");
  if (!((light.spot_cutoff >= 0 && light.spot_cutoff <= 90) || light.spot_cutoff == 180))
    return make_error(name + ": spot cutoff " + number_text(light.spot_cutoff) +
                      " is outside [0, 90] and not 180");
  const std::array<std::pair<const char*, double>, 3> coefficients{
      {{"constant", light.constant_attenuation},
       {"linear", light.linear_attenuation},
       {"quadratic", light.quadratic_attenuation}}};
  for (const auto& [which, k] : coefficients)
    if (!(k >= 0) || !std::isfinite(k))
      return make_error(name + ": " + which + " attenuation " + number_text(k) +
                        " is negative or not finite");
  if (!finite(light.position)) return make_error(name + ": position is not finite");
  if (!finite(light.spot_direction)) return make_error(name + ": spot direction is not finite");
  if (!finite(light.ambient) || !finite(light.diffuse) || !finite(light.specular))
    return make_error(name + " has a colour that is not finite");
  return {};
}

}  // namespace

Light default_light(int index) {
  Light light;
  if (index == 0) {
    light.diffuse = {1, 1, 1, 1};
    light.specular = {1, 1, 1, 1};
  }
  return light;
}

void set_light_position(Light& light, const Mat4& modelview, Vec4 position) {
  light.position = apply(modelview, position);
}

void set_spot_direction(Light& light, const Mat4& modelview, Vec3d direction) {
  const auto& m = modelview.m;
  light.spot_direction = {m[0][0] * direction.x + m[0][1] * direction.y + m[0][2] * direction.z,
                          m[1][0] * direction.x + m[1][1] * direction.y + m[1][2] * direction.z,
                          m[2][0] * direction.x + m[2][1] * direction.y + m[2][2] * direction.z};
}

Status check_lighting(const LightingState& state) {
  for (int i = 0; i < kMaxLights; ++i)
    if (Status s = check_light(state.lights[std::size_t(i)], i); !s) return s;
  if (Status s = check_material(state.front, "front material"); !s) return s;
  if (Status s = check_material(state.back, "back material"); !s) return s;
  if (!finite(state.model.ambient)) return make_error("light model ambient colour is not finite");
  return {};
}

LitColor light_vertex(const LightingState& state, Vec4 eye_position, Vec3d normal, RgbaF color,
                      bool back) {
  const Surface m = surface_of(state, back, color);
  const Vec3d n = back ? -normal : normal;
  const Rgb scene_ambient = rgb_of(state.model.ambient);
  // The eye is the origin (0, 0, 0, 1) of eye space; an infinite viewer looks along -z.
  const Vec3d to_eye =
      state.model.local_viewer ? toward(eye_position, {0, 0, 0, 1}).unit : Vec3d{0, 0, 1};

  Rgb primary{}, specular_sum{};
  for (int c = 0; c < 3; ++c)
    primary[std::size_t(c)] =
        m.emission[std::size_t(c)] + m.ambient[std::size_t(c)] * scene_ambient[std::size_t(c)];

  for (const Light& light : state.lights) {
    if (!light.enabled) continue;
    const Toward to_light = toward(eye_position, light.position);
    const Vec3d l = to_light.unit;
    const double att = light.position.w != 0 ? attenuation(light, to_light.distance) : 1.0;
    const double spot = spot_factor(light, -l);
    const double n_dot_l = dot(n, l);
    double highlight = 0;  // f_i (n (.) h)^s, or f_i (R (.) V)^s for the reflection model
    if (n_dot_l > 0) {
      double cosine = 0;
      if (state.specular_model == SpecularModel::half_vector) {
        cosine = dot(n, unit_or_zero(l + to_eye));
      } else {
        const Vec3d reflected = (2 * n_dot_l) * n - l;
        cosine = dot(reflected, to_eye);
      }
      highlight = clamped_power(cosine, m.shininess);
    }
    const double weight = att * spot;
    const double diffuse = std::max(n_dot_l, 0.0);
    const Rgb la = rgb_of(light.ambient), ld = rgb_of(light.diffuse), ls = rgb_of(light.specular);
    for (std::size_t c = 0; c < 3; ++c) {
      primary[c] += weight * (m.ambient[c] * la[c] + diffuse * m.diffuse[c] * ld[c]);
      specular_sum[c] += weight * highlight * m.specular[c] * ls[c];
    }
  }

  LitColor out;
  if (state.model.separate_specular) {
    out.primary = to_rgba(primary, m.alpha);
    out.secondary = to_rgba(specular_sum, 0.0);
  } else {
    for (std::size_t c = 0; c < 3; ++c)
      primary[c] += specular_sum[c];
    out.primary = to_rgba(primary, m.alpha);
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// The batched single-precision path. Each call turns the state into a plan (per-light
// constants in float, everything that does not depend on the vertex computed once), then
// lights blocks of kBlock vertices held as structure-of-arrays, one loop per light per block,
// so that every loop is straight-line arithmetic that the compiler vectorises.

namespace {

namespace lf = lighting_fast;

constexpr std::size_t kBlock = 64;

struct PlannedLight {
  bool positional = false;
  // Positional: the light's position divided by w. Directional: the unit vector towards it.
  float px = 0, py = 0, pz = 0;
  // Directional with an infinite viewer and the half vector: the unit half vector.
  float hx = 0, hy = 0, hz = 0;
  float ambient[3] = {}, diffuse[3] = {}, specular[3] = {};  // a_cli, d_cli, s_cli
  float k0 = 1, k1 = 0, k2 = 0;
  bool spot = false;  // positional and cutoff != 180
  float sx = 0, sy = 0, sz = 0, cos_cutoff = 0, spot_exponent = 0;
};

struct Plan {
  bool back = false;
  bool local_viewer = false;
  bool reflection = false;
  bool separate = false;
  bool needs_positions = false;
  bool color_material = false;
  ColorMaterialMode mode = ColorMaterialMode::ambient_and_diffuse;
  float shininess = 0;
  // The ambient light that reaches every vertex: a_cs plus each directional light's
  // spot_i a_cli; positional lights add theirs per vertex.
  float base_ambient[3] = {};
  Material material;  // the face's material before colour material
  std::array<PlannedLight, kMaxLights> lights{};
  int light_count = 0;
};

void copy_rgb(float (&target)[3], RgbaF c) {
  target[0] = c.r;
  target[1] = c.g;
  target[2] = c.b;
}

Plan make_plan(const LightingState& state, bool back) {
  Plan plan;
  plan.back = back;
  plan.local_viewer = state.model.local_viewer;
  plan.reflection = state.specular_model == SpecularModel::reflection_vector;
  plan.separate = state.model.separate_specular;
  plan.color_material = color_material_applies(state, back);
  plan.mode = state.color_material_mode;
  plan.material = back ? state.back : state.front;
  plan.shininess = float(plan.material.shininess);
  plan.needs_positions = plan.local_viewer;
  Rgb base = rgb_of(state.model.ambient);
  for (const Light& light : state.lights) {
    if (!light.enabled) continue;
    PlannedLight& p = plan.lights[std::size_t(plan.light_count++)];
    copy_rgb(p.ambient, light.ambient);
    copy_rgb(p.diffuse, light.diffuse);
    copy_rgb(p.specular, light.specular);
    if (light.position.w != 0) {
      p.positional = true;
      plan.needs_positions = true;
      const double inv_w = 1.0 / light.position.w;
      p.px = float(light.position.x * inv_w);
      p.py = float(light.position.y * inv_w);
      p.pz = float(light.position.z * inv_w);
      p.k0 = float(light.constant_attenuation);
      p.k1 = float(light.linear_attenuation);
      p.k2 = float(light.quadratic_attenuation);
      if (light.spot_cutoff != 180) {
        p.spot = true;
        const Vec3d s = unit_or_zero(light.spot_direction);
        p.sx = float(s.x), p.sy = float(s.y), p.sz = float(s.z);
        p.cos_cutoff = float(cos_degrees(light.spot_cutoff));
        p.spot_exponent = float(light.spot_exponent);
      }
      continue;
    }
    // A directional light: the vector to it, its spot factor and (with an infinite viewer)
    // the half vector are the same at every vertex, so the spot factor is folded into the
    // light's colours here.
    const Vec3d l = unit_or_zero(xyz(light.position));
    const double spot = spot_factor(light, -l);
    p.px = float(l.x), p.py = float(l.y), p.pz = float(l.z);
    const Vec3d h = unit_or_zero(l + Vec3d{0, 0, 1});
    p.hx = float(h.x), p.hy = float(h.y), p.hz = float(h.z);
    const Rgb la = rgb_of(light.ambient), ld = rgb_of(light.diffuse), ls = rgb_of(light.specular);
    for (std::size_t c = 0; c < 3; ++c) {
      base[c] += spot * la[c];
      p.diffuse[c] = float(spot * ld[c]);
      p.specular[c] = float(spot * ls[c]);
    }
  }
  for (std::size_t c = 0; c < 3; ++c)
    plan.base_ambient[c] = float(base[c]);
  return plan;
}

// One block's working arrays. Material colours are arrays too, so that colour material
// (a per-vertex material) and a fixed material share the final loop.
struct Block {
  alignas(64) float nx[kBlock], ny[kBlock], nz[kBlock];
  alignas(64) float vx[kBlock], vy[kBlock], vz[kBlock];  // eye position / w
  alignas(64) float ex[kBlock], ey[kBlock], ez[kBlock];  // unit vector to the eye (local)
  alignas(64) float lx[kBlock], ly[kBlock], lz[kBlock];  // unit vector to the light
  alignas(64) float weight[kBlock];                      // att_i spot_i
  alignas(64) float amb[3][kBlock], dif[3][kBlock], spe[3][kBlock];  // sums over the lights
  alignas(64) float emission[3][kBlock], ambient[3][kBlock], diffuse[3][kBlock],
      specular[3][kBlock], alpha[kBlock];
  alignas(64) float out[3][kBlock], out2[3][kBlock];  // primary and secondary RGB
};

void fill_material(Block& b, const Material& m) {
  const RgbaF* colours[4] = {&m.emission, &m.ambient, &m.diffuse, &m.specular};
  float(*targets[4])[kBlock] = {b.emission, b.ambient, b.diffuse, b.specular};
  for (int which = 0; which < 4; ++which) {
    const RgbaF& c = *colours[which];
    std::fill_n(targets[which][0], kBlock, c.r);
    std::fill_n(targets[which][1], kBlock, c.g);
    std::fill_n(targets[which][2], kBlock, c.b);
  }
  std::fill_n(b.alpha, kBlock, m.diffuse.a);
}

[[gnu::always_inline]] inline void load_color_material(Block& b, const Plan& plan,
                                                       const float* colors, std::size_t count) {
  auto load_into = [&](float(*target)[kBlock]) {
    for (std::size_t k = 0; k < count; ++k) {
      target[0][k] = colors[4 * k];
      target[1][k] = colors[4 * k + 1];
      target[2][k] = colors[4 * k + 2];
    }
  };
  switch (plan.mode) {
    case ColorMaterialMode::ambient:
      load_into(b.ambient);
      return;
    case ColorMaterialMode::diffuse:
      load_into(b.diffuse);
      break;
    case ColorMaterialMode::specular:
      load_into(b.specular);
      return;
    case ColorMaterialMode::emission:
      load_into(b.emission);
      return;
    case ColorMaterialMode::ambient_and_diffuse:
      load_into(b.ambient);
      load_into(b.diffuse);
      break;
  }
  for (std::size_t k = 0; k < count; ++k)
    b.alpha[k] = colors[4 * k + 3];
}

// The specular cosine's power for every vertex of the block, into `out`, given the unit
// vector to the light in b.l* (per vertex) and n (.) l in `n_dot_l`; f_i is applied here.
// The unit vector to the eye is b.e* for a local viewer, else (0, 0, 1).
template <bool kLocalViewer, bool kReflection>
[[gnu::always_inline]] inline void highlight_loop(const Block& b, float s, const float* n_dot_l,
                                                  float* out, std::size_t count) {
  for (std::size_t k = 0; k < count; ++k) {
    float ex = 0.0f, ey = 0.0f, ez = 1.0f;
    if constexpr (kLocalViewer) ex = b.ex[k], ey = b.ey[k], ez = b.ez[k];
    float cosine = 0.0f;
    if constexpr (kReflection) {
      // (2 (n.l) n - l) . e
      const float n_dot_e = b.nx[k] * ex + b.ny[k] * ey + b.nz[k] * ez;
      const float l_dot_e = b.lx[k] * ex + b.ly[k] * ey + b.lz[k] * ez;
      cosine = 2.0f * n_dot_l[k] * n_dot_e - l_dot_e;
    } else {
      const float hx = b.lx[k] + ex, hy = b.ly[k] + ey, hz = b.lz[k] + ez;
      const float inv = lf::inverse_sqrt(hx * hx + hy * hy + hz * hz);
      cosine = (b.nx[k] * hx + b.ny[k] * hy + b.nz[k] * hz) * inv;
    }
    out[k] = lf::power(cosine, s, n_dot_l[k] > 0.0f);
  }
}

[[gnu::always_inline]] inline void highlight_per_vertex(const Block& b, const Plan& plan,
                                                        const float* n_dot_l, float* out,
                                                        std::size_t count) {
  const float s = plan.shininess;
  if (plan.local_viewer) {
    if (plan.reflection)
      highlight_loop<true, true>(b, s, n_dot_l, out, count);
    else
      highlight_loop<true, false>(b, s, n_dot_l, out, count);
  } else {
    if (plan.reflection)
      highlight_loop<false, true>(b, s, n_dot_l, out, count);
    else
      highlight_loop<false, false>(b, s, n_dot_l, out, count);
  }
}

// Adds weight * (diffuse d_cli, highlight s_cli) to the block's sums; an unweighted light
// (directional: att_i = 1, spot_i folded into its colours) passes no weights.
template <bool kWeighted>
[[gnu::always_inline]] inline void accumulate(Block& b, const PlannedLight& p, const float* weight,
                                              const float* n_dot_l, const float* highlight,
                                              std::size_t count) {
  const float d0 = p.diffuse[0], d1 = p.diffuse[1], d2 = p.diffuse[2];
  const float s0 = p.specular[0], s1 = p.specular[1], s2 = p.specular[2];
  for (std::size_t k = 0; k < count; ++k) {
    const float w = kWeighted ? weight[k] : 1.0f;
    const float diffuse = w * lf::select(n_dot_l[k] > 0.0f, n_dot_l[k], 0.0f);
    const float highlight_k = w * highlight[k];
    b.dif[0][k] += diffuse * d0;
    b.dif[1][k] += diffuse * d1;
    b.dif[2][k] += diffuse * d2;
    b.spe[0][k] += highlight_k * s0;
    b.spe[1][k] += highlight_k * s1;
    b.spe[2][k] += highlight_k * s2;
  }
}

[[gnu::always_inline]] inline void light_directional(Block& b, const Plan& plan,
                                                     const PlannedLight& p, std::size_t count) {
  alignas(64) float n_dot_l[kBlock];
  alignas(64) float highlight[kBlock];
  for (std::size_t k = 0; k < count; ++k)
    n_dot_l[k] = b.nx[k] * p.px + b.ny[k] * p.py + b.nz[k] * p.pz;
  if (!plan.local_viewer && !plan.reflection) {
    // The common case: a constant half vector.
    const float s = plan.shininess;
    for (std::size_t k = 0; k < count; ++k) {
      const float cosine = b.nx[k] * p.hx + b.ny[k] * p.hy + b.nz[k] * p.hz;
      highlight[k] = lf::power(cosine, s, n_dot_l[k] > 0.0f);
    }
  } else {
    for (std::size_t k = 0; k < count; ++k) {
      b.lx[k] = p.px;
      b.ly[k] = p.py;
      b.lz[k] = p.pz;
    }
    highlight_per_vertex(b, plan, n_dot_l, highlight, count);
  }
  accumulate<false>(b, p, nullptr, n_dot_l, highlight, count);
}

[[gnu::always_inline]] inline void light_positional(Block& b, const Plan& plan,
                                                    const PlannedLight& p, std::size_t count) {
  alignas(64) float n_dot_l[kBlock];
  alignas(64) float highlight[kBlock];
  for (std::size_t k = 0; k < count; ++k) {
    const float dx = p.px - b.vx[k], dy = p.py - b.vy[k], dz = p.pz - b.vz[k];
    const float d2 = dx * dx + dy * dy + dz * dz;
    const float inv = lf::inverse_sqrt(d2);
    const float distance = d2 * inv;
    const float lx = dx * inv, ly = dy * inv, lz = dz * inv;
    b.lx[k] = lx;
    b.ly[k] = ly;
    b.lz[k] = lz;
    const float denominator = p.k0 + p.k1 * distance + p.k2 * d2;
    const float reciprocal = 1.0f / denominator;
    // A zero denominator gives +inf, which the ceiling replaces.
    b.weight[k] = lf::select(reciprocal < lf::kCeiling, reciprocal, lf::kCeiling);
    n_dot_l[k] = b.nx[k] * lx + b.ny[k] * ly + b.nz[k] * lz;
  }
  if (p.spot) {
    for (std::size_t k = 0; k < count; ++k) {
      const float along_raw = -(b.lx[k] * p.sx + b.ly[k] * p.sy + b.lz[k] * p.sz);
      const float along = lf::select(along_raw > 0.0f, along_raw, 0.0f);
      const float spot = lf::power(along, p.spot_exponent, along >= p.cos_cutoff);
      b.weight[k] *= spot;
    }
  }
  highlight_per_vertex(b, plan, n_dot_l, highlight, count);
  for (std::size_t c = 0; c < 3; ++c) {
    const float la = p.ambient[c];
    for (std::size_t k = 0; k < count; ++k)
      b.amb[c][k] += b.weight[k] * la;
  }
  accumulate<true>(b, p, b.weight, n_dot_l, highlight, count);
}

struct Arrays {
  const float* positions = nullptr;  // null when the lighting does not need them
  const float* normals = nullptr;
  const float* colors = nullptr;  // null unless colour material applies
  float* primary = nullptr;
  float* secondary = nullptr;  // null when not wanted
};

// Vertices [first, first + count), count <= kBlock.
[[gnu::always_inline]] inline void light_block(Block& b, const Plan& plan, const Arrays& a,
                                               std::size_t first, std::size_t count) {
  const float* normals = a.normals + 3 * first;
  const float sign = plan.back ? -1.0f : 1.0f;
  for (std::size_t k = 0; k < count; ++k) {
    b.nx[k] = sign * normals[3 * k];
    b.ny[k] = sign * normals[3 * k + 1];
    b.nz[k] = sign * normals[3 * k + 2];
  }
  if (plan.needs_positions) {
    const float* positions = a.positions + 4 * first;
    for (std::size_t k = 0; k < count; ++k) {
      const float inv_w = 1.0f / positions[4 * k + 3];
      b.vx[k] = positions[4 * k] * inv_w;
      b.vy[k] = positions[4 * k + 1] * inv_w;
      b.vz[k] = positions[4 * k + 2] * inv_w;
    }
    if (plan.local_viewer) {
      for (std::size_t k = 0; k < count; ++k) {
        const float inv =
            lf::inverse_sqrt(b.vx[k] * b.vx[k] + b.vy[k] * b.vy[k] + b.vz[k] * b.vz[k]);
        b.ex[k] = -b.vx[k] * inv;
        b.ey[k] = -b.vy[k] * inv;
        b.ez[k] = -b.vz[k] * inv;
      }
    }
  }
  if (plan.color_material) load_color_material(b, plan, a.colors + 4 * first, count);
  for (std::size_t c = 0; c < 3; ++c) {
    std::fill_n(b.amb[c], count, plan.base_ambient[c]);
    std::fill_n(b.dif[c], count, 0.0f);
    std::fill_n(b.spe[c], count, 0.0f);
  }
  for (int i = 0; i < plan.light_count; ++i) {
    const PlannedLight& p = plan.lights[std::size_t(i)];
    if (p.positional)
      light_positional(b, plan, p, count);
    else
      light_directional(b, plan, p, count);
  }
  // Specular goes to the primary colour, or to the secondary one when separate.
  const float keep_specular = plan.separate ? 0.0f : 1.0f, separate_specular = 1.0f - keep_specular;
  for (std::size_t c = 0; c < 3; ++c) {
    for (std::size_t k = 0; k < count; ++k) {
      const float lit =
          b.emission[c][k] + b.ambient[c][k] * b.amb[c][k] + b.diffuse[c][k] * b.dif[c][k];
      const float highlight = b.specular[c][k] * b.spe[c][k];
      b.out[c][k] = lf::clamp_unit(lit + highlight * keep_specular);
      b.out2[c][k] = lf::clamp_unit(highlight * separate_specular);
    }
  }
  // Interleaved stores, four channels of a vertex at a time.
  float* primary = a.primary + 4 * first;
  for (std::size_t k = 0; k < count; ++k) {
    primary[4 * k] = b.out[0][k];
    primary[4 * k + 1] = b.out[1][k];
    primary[4 * k + 2] = b.out[2][k];
    primary[4 * k + 3] = lf::clamp_unit(b.alpha[k]);
  }
  if (a.secondary) {
    float* secondary = a.secondary + 4 * first;
    for (std::size_t k = 0; k < count; ++k) {
      secondary[4 * k] = b.out2[0][k];
      secondary[4 * k + 1] = b.out2[1][k];
      secondary[4 * k + 2] = b.out2[2][k];
      secondary[4 * k + 3] = 0.0f;
    }
  }
}

[[gnu::always_inline]] inline void light_range(const Plan& plan, const Arrays& a, std::size_t n) {
  Block b;
  fill_material(b, plan.material);
  for (std::size_t first = 0; first < n; first += kBlock)
    light_block(b, plan, a, first, std::min(kBlock, n - first));
}

void light_range_baseline(const Plan& plan, const Arrays& a, std::size_t n) {
  light_range(plan, a, n);
}

#if defined(__x86_64__) || defined(__i386__)
[[gnu::target("avx2")]] void light_range_avx2(const Plan& plan, const Arrays& a, std::size_t n) {
  light_range(plan, a, n);
}
bool cpu_has_avx2() {
  return __builtin_cpu_supports("avx2");
}
#else
void light_range_avx2(const Plan& plan, const Arrays& a, std::size_t n) {
  light_range(plan, a, n);
}
bool cpu_has_avx2() {
  return false;
}
#endif

// Vertices at infinity (w = 0) follow the spec's rules for directions between points at
// infinity, which the batched arithmetic does not; they are relit by light_vertex.
void relight_points_at_infinity(const LightingState& state, bool back, const Arrays& a,
                                std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (a.positions[4 * i + 3] != 0.0f) continue;
    const float* p = a.positions + 4 * i;
    const float* nv = a.normals + 3 * i;
    RgbaF color{1, 1, 1, 1};
    if (a.colors)
      color = {a.colors[4 * i], a.colors[4 * i + 1], a.colors[4 * i + 2], a.colors[4 * i + 3]};
    const LitColor lit =
        light_vertex(state, {p[0], p[1], p[2], p[3]}, {nv[0], nv[1], nv[2]}, color, back);
    const RgbaF out[2] = {lit.primary, lit.secondary};
    float* targets[2] = {a.primary + 4 * i, a.secondary ? a.secondary + 4 * i : nullptr};
    for (int t = 0; t < 2; ++t) {
      if (!targets[t]) continue;
      targets[t][0] = out[t].r;
      targets[t][1] = out[t].g;
      targets[t][2] = out[t].b;
      targets[t][3] = out[t].a;
    }
  }
}

}  // namespace

namespace lighting_fast {

bool has_wider_kernel() {
  return cpu_has_avx2();
}

void light_vertices_with(Simd simd, const LightingState& state, bool back,
                         const LightingBatch& batch) {
  const Plan plan = make_plan(state, back);
  // The vertex count is what every array the call needs has room for.
  std::size_t n = std::min(batch.primary.size() / 4, batch.normals.size() / 3);
  const bool have_positions = !batch.eye_positions.empty();
  if (plan.needs_positions || have_positions) n = std::min(n, batch.eye_positions.size() / 4);
  if (plan.color_material) n = std::min(n, batch.colors.size() / 4);
  if (plan.separate) n = std::min(n, batch.secondary.size() / 4);
  if (n == 0) return;
  Arrays a;
  a.positions = plan.needs_positions || have_positions ? batch.eye_positions.data() : nullptr;
  a.normals = batch.normals.data();
  a.colors = plan.color_material ? batch.colors.data() : nullptr;
  a.primary = batch.primary.data();
  a.secondary = batch.secondary.size() >= 4 * n ? batch.secondary.data() : nullptr;
  if (simd == Simd::best && cpu_has_avx2())
    light_range_avx2(plan, a, n);
  else
    light_range_baseline(plan, a, n);
  if (a.positions) relight_points_at_infinity(state, back, a, n);
}

}  // namespace lighting_fast

void light_vertices(const LightingState& state, bool back, const LightingBatch& batch) {
  lighting_fast::light_vertices_with(lighting_fast::Simd::best, state, back, batch);
}

}  // namespace rastrum::render3d
