// Per-fragment operations on RGBA8 words (GL 1.5 sections 3.10 and 4.1), private to
// render3d: fog, the alpha test, blending, logic ops and the colour mask.
//
// Blending works on 8-bit values the way Mesa's llvmpipe does for an RGBA8 target: the
// source colour is rounded to 8 bits first, each product of a value and a factor is
// rounded to the nearest of 0..255, and sums and differences saturate.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "rastrum/render3d/pipeline.hpp"

namespace rastrum::render3d::detail {

// The blending and logic-op state, resolved once per draw.
struct FragmentOps {
  bool alpha_test = false;
  CompareFunc alpha_func = CompareFunc::always;
  float alpha_ref = 0;
  bool blend = false;
  BlendFactor src_rgb = BlendFactor::one, dst_rgb = BlendFactor::zero;
  BlendFactor src_alpha = BlendFactor::one, dst_alpha = BlendFactor::zero;
  BlendEquation equation_rgb = BlendEquation::add, equation_alpha = BlendEquation::add;
  std::uint8_t constant[4] = {0, 0, 0, 0};  // glBlendColor in 8 bits
  bool logic = false;
  LogicOp logic_op = LogicOp::copy;
  std::uint32_t write_mask = 0xFFFFFFFFu;  // the bytes glColorMask lets through
};

// Fog, resolved once per draw.
struct FogParams {
  bool enabled = false;
  bool per_fragment = false;  // the vertices carry |z_eye|, not the factor
  FogMode mode = FogMode::exp;
  float density = 1, start = 0, end = 1, scale = 1;  // scale = 1 / (end - start)
  float color[3] = {0, 0, 0};
};

inline FogParams make_fog_params(const FogState& f) {
  FogParams p;
  p.enabled = f.enabled;
  p.per_fragment = f.per_fragment;
  p.mode = f.mode;
  p.density = float(f.density);
  p.start = float(f.start);
  p.end = float(f.end);
  p.scale = f.end != f.start ? float(1.0 / (f.end - f.start)) : 1.0f;
  p.color[0] = std::clamp(f.color.r, 0.0f, 1.0f);
  p.color[1] = std::clamp(f.color.g, 0.0f, 1.0f);
  p.color[2] = std::clamp(f.color.b, 0.0f, 1.0f);
  return p;
}

// The fog factor for the fog coordinate c (the eye distance), clamped to [0, 1].
inline float fog_factor(const FogParams& p, float c) {
  float f = 1;
  switch (p.mode) {
    case FogMode::linear:
      f = (p.end - c) * p.scale;
      break;
    case FogMode::exp:
      f = std::exp(-p.density * c);
      break;
    case FogMode::exp2: {
      const float dc = p.density * c;
      f = std::exp(-dc * dc);
      break;
    }
  }
  return std::clamp(f, 0.0f, 1.0f);
}

template <class T>
inline bool compare(CompareFunc f, T incoming, T stored) {
  switch (f) {
    case CompareFunc::never:
      return false;
    case CompareFunc::less:
      return incoming < stored;
    case CompareFunc::equal:
      return incoming == stored;
    case CompareFunc::lequal:
      return incoming <= stored;
    case CompareFunc::greater:
      return incoming > stored;
    case CompareFunc::notequal:
      return incoming != stored;
    case CompareFunc::gequal:
      return incoming >= stored;
    case CompareFunc::always:
      return true;
  }
  return false;
}

// round(a b / 255) for a, b in 0..255, exactly.
inline std::uint32_t mul_unorm8(std::uint32_t a, std::uint32_t b) {
  const std::uint32_t t = a * b + 128;
  return (t + (t >> 8)) >> 8;
}

// glLogicOp on whole words: every bit of every channel.
inline std::uint32_t logic_op_word(LogicOp op, std::uint32_t s, std::uint32_t d) {
  switch (op) {
    case LogicOp::clear:
      return 0;
    case LogicOp::and_op:
      return s & d;
    case LogicOp::and_reverse:
      return s & ~d;
    case LogicOp::copy:
      return s;
    case LogicOp::and_inverted:
      return ~s & d;
    case LogicOp::noop:
      return d;
    case LogicOp::xor_op:
      return s ^ d;
    case LogicOp::or_op:
      return s | d;
    case LogicOp::nor:
      return ~(s | d);
    case LogicOp::equiv:
      return ~(s ^ d);
    case LogicOp::invert:
      return ~d;
    case LogicOp::or_reverse:
      return s | ~d;
    case LogicOp::copy_inverted:
      return ~s;
    case LogicOp::or_inverted:
      return ~s | d;
    case LogicOp::nand:
      return ~(s & d);
    case LogicOp::set:
      return 0xFFFFFFFFu;
  }
  return s;
}

inline std::uint32_t channel(std::uint32_t word, int c) {
  return (word >> (8 * c)) & 0xFFu;
}

// The factor for channel c (0..3) of source s and destination d.
inline std::uint32_t blend_factor(BlendFactor f, std::uint32_t s, std::uint32_t d, int c,
                                  const std::uint8_t (&constant)[4]) {
  switch (f) {
    case BlendFactor::zero:
      return 0;
    case BlendFactor::one:
      return 255;
    case BlendFactor::src_color:
      return channel(s, c);
    case BlendFactor::one_minus_src_color:
      return 255 - channel(s, c);
    case BlendFactor::dst_color:
      return channel(d, c);
    case BlendFactor::one_minus_dst_color:
      return 255 - channel(d, c);
    case BlendFactor::src_alpha:
      return channel(s, 3);
    case BlendFactor::one_minus_src_alpha:
      return 255 - channel(s, 3);
    case BlendFactor::dst_alpha:
      return channel(d, 3);
    case BlendFactor::one_minus_dst_alpha:
      return 255 - channel(d, 3);
    case BlendFactor::constant_color:
      return constant[c];
    case BlendFactor::one_minus_constant_color:
      return 255u - constant[c];
    case BlendFactor::constant_alpha:
      return constant[3];
    case BlendFactor::one_minus_constant_alpha:
      return 255u - constant[3];
    case BlendFactor::src_alpha_saturate:
      return c == 3 ? 255 : std::min(channel(s, 3), 255 - channel(d, 3));
  }
  return 0;
}

inline std::uint32_t blend_channel(BlendEquation e, std::uint32_t s, std::uint32_t d,
                                   std::uint32_t sf, std::uint32_t df) {
  switch (e) {
    case BlendEquation::add:
      return std::min<std::uint32_t>(255, mul_unorm8(s, sf) + mul_unorm8(d, df));
    case BlendEquation::subtract: {
      const std::uint32_t a = mul_unorm8(s, sf), b = mul_unorm8(d, df);
      return a > b ? a - b : 0;
    }
    case BlendEquation::reverse_subtract: {
      const std::uint32_t a = mul_unorm8(s, sf), b = mul_unorm8(d, df);
      return b > a ? b - a : 0;
    }
    case BlendEquation::min:
      return std::min(s, d);
    case BlendEquation::max:
      return std::max(s, d);
  }
  return s;
}

inline std::uint32_t blend_word(const FragmentOps& o, std::uint32_t s, std::uint32_t d) {
  std::uint32_t out = 0;
  for (int c = 0; c < 4; ++c) {
    const bool alpha = c == 3;
    const std::uint32_t sf = blend_factor(alpha ? o.src_alpha : o.src_rgb, s, d, c, o.constant);
    const std::uint32_t df = blend_factor(alpha ? o.dst_alpha : o.dst_rgb, s, d, c, o.constant);
    out |= blend_channel(alpha ? o.equation_alpha : o.equation_rgb, channel(s, c), channel(d, c),
                         sf, df)
           << (8 * c);
  }
  return out;
}

// Blending or the logic op, then the colour mask: the word stored for source s over d.
inline std::uint32_t combine_word(const FragmentOps& o, std::uint32_t s, std::uint32_t d) {
  std::uint32_t out = s;
  if (o.logic) {
    out = logic_op_word(o.logic_op, s, d);
  } else if (o.blend) {
    out = blend_word(o, s, d);
  }
  return (d & ~o.write_mask) | (out & o.write_mask);
}

inline std::uint32_t color_write_mask(const std::array<bool, 4>& mask) {
  std::uint32_t m = 0;
  for (int c = 0; c < 4; ++c)
    if (mask[std::size_t(c)]) m |= 0xFFu << (8 * c);
  return m;
}

inline std::uint8_t unorm8(float v) {
  v = v < 0 ? 0 : (v > 1 ? 1 : v);
  return static_cast<std::uint8_t>(v * 255.0f + 0.5f);
}

inline FragmentOps make_fragment_ops(const RenderState& s) {
  FragmentOps o;
  o.alpha_test = s.alpha_test && s.alpha_func != CompareFunc::always;
  o.alpha_func = s.alpha_func;
  o.alpha_ref = float(std::clamp(std::isnan(s.alpha_ref) ? 0.0 : s.alpha_ref, 0.0, 1.0));
  o.logic = s.logic_op_enabled;
  o.logic_op = s.logic_op;
  o.blend = s.blend.enabled && !o.logic;
  o.src_rgb = s.blend.src_rgb;
  o.dst_rgb = s.blend.dst_rgb;
  o.src_alpha = s.blend.src_alpha;
  o.dst_alpha = s.blend.dst_alpha;
  o.equation_rgb = s.blend.equation_rgb;
  o.equation_alpha = s.blend.equation_alpha;
  o.constant[0] = unorm8(s.blend.color.r);
  o.constant[1] = unorm8(s.blend.color.g);
  o.constant[2] = unorm8(s.blend.color.b);
  o.constant[3] = unorm8(s.blend.color.a);
  o.write_mask = color_write_mask(s.color_mask);
  return o;
}

}  // namespace rastrum::render3d::detail
