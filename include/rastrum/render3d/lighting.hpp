// OpenGL 1.x lighting (GL 1.5 specification, section 2.14): emission, global ambient and up
// to eight lights, each directional or positional, attenuated, optionally a spot light;
// front and back materials, colour material, local or infinite viewer, one- or two-sided
// lighting, separate specular colour and clamping to [0, 1].
//
// Everything is in eye coordinates: light positions and spot directions are stored as the
// modelview in force when they were set made them (`set_light_position`,
// `set_spot_direction` do that transformation, as glLight does).
#pragma once

#include <array>
#include <cstddef>
#include <span>

#include "rastrum/core/color.hpp"
#include "rastrum/core/result.hpp"
#include "rastrum/core/vec.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum::render3d {

inline constexpr int kMaxLights = 8;

struct Light {
  bool enabled = false;
  RgbaF ambient{0, 0, 0, 1};
  RgbaF diffuse{0, 0, 0, 1};       // light 0 defaults to (1, 1, 1, 1): see default_light
  RgbaF specular{0, 0, 0, 1};      // likewise
  Vec4 position{0, 0, 1, 0};       // eye coordinates; w = 0 is a directional light
  Vec3d spot_direction{0, 0, -1};  // eye coordinates
  double spot_exponent = 0;        // 0..128
  double spot_cutoff = 180;        // 0..90, or 180 for "not a spot light"
  double constant_attenuation = 1, linear_attenuation = 0, quadratic_attenuation = 0;
};
// GL's initial state of light i (light 0 has white diffuse and specular colours).
Light default_light(int index);

struct Material {
  RgbaF ambient{0.2f, 0.2f, 0.2f, 1};
  RgbaF diffuse{0.8f, 0.8f, 0.8f, 1};
  RgbaF specular{0, 0, 0, 1};
  RgbaF emission{0, 0, 0, 1};
  double shininess = 0;  // 0..128
};

enum class ColorMaterialMode { ambient, diffuse, specular, emission, ambient_and_diffuse };
enum class Faces { front, back, front_and_back };
// The specular term: GL's Blinn half vector (the default), or the notes' Phong
// reflection vector R = 2 (L.N) N - L, as an option beyond GL.
enum class SpecularModel { half_vector, reflection_vector };

struct LightModel {
  RgbaF ambient{0.2f, 0.2f, 0.2f, 1};
  bool local_viewer = false;
  bool two_side = false;
  bool separate_specular = false;  // GL 1.2 LIGHT_MODEL_COLOR_CONTROL = SEPARATE_SPECULAR
};

struct LightingState {
  std::array<Light, kMaxLights> lights = {default_light(0), default_light(1), default_light(2),
                                          default_light(3), default_light(4), default_light(5),
                                          default_light(6), default_light(7)};
  Material front, back;
  LightModel model;
  bool color_material = false;
  Faces color_material_faces = Faces::front_and_back;
  ColorMaterialMode color_material_mode = ColorMaterialMode::ambient_and_diffuse;
  SpecularModel specular_model = SpecularModel::half_vector;
};

// glLight(GL_POSITION): the position transformed by `modelview`.
void set_light_position(Light& light, const Mat4& modelview, Vec4 position);
// glLight(GL_SPOT_DIRECTION): the direction transformed by the upper 3x3 of `modelview`.
void set_spot_direction(Light& light, const Mat4& modelview, Vec3d direction);
// Errors name the parameter out of GL's range (exponent or shininess outside [0, 128],
// cutoff outside [0, 90] and not 180, negative attenuation, light index).
Status check_lighting(const LightingState& state);

// One vertex's lit colours: primary (emission + ambient + diffuse, plus specular unless
// separate) and secondary (specular when separate, else zero); both clamped to [0, 1],
// alpha = the material's diffuse alpha.
struct LitColor {
  RgbaF primary;
  RgbaF secondary{0, 0, 0, 0};
};

// The GL equation for one vertex, in double precision: eye-space position and normal (used
// as given: the caller normalises when GL_NORMALIZE asks), the current colour (for colour
// material). `back` lights the back face: back material and the negated normal.
LitColor light_vertex(const LightingState& state, Vec4 eye_position, Vec3d normal, RgbaF color,
                      bool back);

// The same equation for many vertices in single precision, the renderer's path. Inputs
// are arrays of n vertices: eye positions (4 floats each), normals (3 each), colours
// (4 each; empty unless colour material is on). Outputs: 4 floats per vertex each;
// `secondary` may be empty when the model has no separate specular colour. Agrees with
// light_vertex within 1/255 per channel.
struct LightingBatch {
  std::span<const float> eye_positions;
  std::span<const float> normals;
  std::span<const float> colors;
  std::span<float> primary;
  std::span<float> secondary;
};
void light_vertices(const LightingState& state, bool back, const LightingBatch& batch);

}  // namespace rastrum::render3d
