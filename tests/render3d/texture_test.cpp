// Texture sampling, completeness and the environment against the GL 1.3 specification's
// formulas written out directly (in double, in the specification's own terms), and
// textured rasterization against closed forms.
#include "rastrum/render3d/texture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "rastrum/render3d/pipeline.hpp"
#include "render3d/texture_spans_p.hpp"
#include "support/splitmix.hpp"

namespace {

using namespace rastrum;
using namespace rastrum::render3d;
using rastrum::test_support::Rng;

TextureLevel random_level(Rng& rng, int w, int h, int border, bool one_d, TextureBase base) {
  TextureLevel l;
  l.width = w;
  l.height = one_d ? 1 : h;
  l.border = border;
  l.base = base;
  const int rows = one_d ? 1 : h + 2 * border;
  l.texels.resize(std::size_t(w + 2 * border) * std::size_t(rows));
  for (Rgba8& t : l.texels)
    t = {std::uint8_t(rng.next()), std::uint8_t(rng.next()), std::uint8_t(rng.next()),
         std::uint8_t(rng.next())};
  return l;
}

// The specification's wrap of a coordinate for nearest sampling (GL 1.3 3.8.7 and 3.8.8):
// REPEAT takes the fractional part first; CLAMP clamps s to [0, 1], CLAMP_TO_EDGE to
// [1/2N, 1 - 1/2N], CLAMP_TO_BORDER to [-1/2N, 1 + 1/2N]; i = floor(u), and i = N is
// taken as N - 1 for the clamps that cannot reach the border.
int spec_nearest(TextureWrap wrap, double s, int n) {
  switch (wrap) {
    case TextureWrap::repeat: {
      const double f = s - std::floor(s);
      return std::min(int(std::floor(f * n)), n - 1);
    }
    case TextureWrap::mirrored_repeat: {
      const double fl = std::floor(s);
      double f = s - fl;
      if (std::fmod(std::abs(fl), 2.0) == 1.0) f = 1 - f;
      return std::min(int(std::floor(f * n)), n - 1);
    }
    case TextureWrap::clamp:
      return std::min(int(std::floor(std::clamp(s, 0.0, 1.0) * n)), n - 1);
    case TextureWrap::clamp_to_edge:
      return std::min(int(std::floor(std::clamp(s, 0.5 / n, 1 - 0.5 / n) * n)), n - 1);
    case TextureWrap::clamp_to_border:
      return std::min(int(std::floor(std::clamp(s, -0.5 / n, 1 + 0.5 / n) * n)), n);
  }
  return 0;
}

// A coordinate is near a texel boundary when float and double rounding may disagree.
bool near_boundary(double s, int n) {
  const double u = s * n;
  return std::abs(u - std::round(u)) < 1e-3 || std::abs(s - std::round(s)) < 1e-4;
}

RgbaF fetch(const Texture& t, const TextureLevel& l, int i, int j) {
  const bool one_d = t.dimensions == 1;
  if (i < -l.border || i >= l.width + l.border ||
      (!one_d && (j < -l.border || j >= l.height + l.border))) {
    return widen_border(l.base, t.border_color);
  }
  return widen_texel(l.base, l.at(i, one_d ? 0 : j, one_d));
}

constexpr TextureWrap kWraps[] = {TextureWrap::repeat, TextureWrap::clamp,
                                  TextureWrap::clamp_to_edge, TextureWrap::clamp_to_border,
                                  TextureWrap::mirrored_repeat};
constexpr TextureBase kBases[] = {
    TextureBase::alpha,     TextureBase::luminance, TextureBase::luminance_alpha,
    TextureBase::intensity, TextureBase::rgb,       TextureBase::rgba};

TEST(Texture, NearestSamplingIsTheSpecificationsTexel) {
  Rng rng{11};
  int checked = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    Texture t;
    t.dimensions = rng.below(4) == 0 ? 1 : 2;
    const int w = 1 + int(rng.below(17)), h = 1 + int(rng.below(17));
    const int border = int(rng.below(2));
    const TextureBase base = kBases[rng.below(6)];
    t.levels.push_back(random_level(rng, w, h, border, t.dimensions == 1, base));
    t.min_filter = t.mag_filter = TextureFilter::nearest;
    t.wrap_s = kWraps[rng.below(5)];
    t.wrap_t = kWraps[rng.below(5)];
    t.border_color = {float(rng.unit()), float(rng.unit()), float(rng.unit()), float(rng.unit())};
    ASSERT_TRUE(texture_complete(t));
    const float s = float(rng.uniform(-3, 3)), tc = float(rng.uniform(-3, 3));
    if (near_boundary(s, w) || near_boundary(tc, h)) continue;
    const TextureLevel& l = t.levels[0];
    int i = spec_nearest(t.wrap_s, s, w);
    int j = t.dimensions == 1 ? 0 : spec_nearest(t.wrap_t, tc, l.height);
    // Without a border, the border texel of CLAMP_TO_BORDER is the border colour.
    const RgbaF expected = fetch(t, l, i, j);
    const RgbaF got = sample_texture(t, s, tc, 0);
    ASSERT_EQ(got, expected) << "trial " << trial;
    ++checked;
  }
  EXPECT_GT(checked, 3500);
}

TEST(Texture, LinearSamplingIsTheSpecificationsWeightedSum) {
  Rng rng{12};
  for (int trial = 0; trial < 4000; ++trial) {
    Texture t;
    t.dimensions = rng.below(4) == 0 ? 1 : 2;
    const int w = 1 + int(rng.below(17)), h = 1 + int(rng.below(17));
    const int border = int(rng.below(2));
    t.levels.push_back(random_level(rng, w, h, border, t.dimensions == 1, kBases[rng.below(6)]));
    t.min_filter = t.mag_filter = TextureFilter::linear;
    t.wrap_s = kWraps[rng.below(5)];
    t.wrap_t = kWraps[rng.below(5)];
    t.border_color = {float(rng.unit()), float(rng.unit()), float(rng.unit()), float(rng.unit())};
    const double s = rng.uniform(-3, 3), tc = rng.uniform(-3, 3);
    const TextureLevel& l = t.levels[0];
    // GL 1.3 equations 3.22 and 3.23: i0 = wrap(floor(u - 1/2)), i1 = wrap(i0 + 1),
    // alpha = frac(u - 1/2), with u from the coordinate after the clamp of the wrap mode.
    auto taps = [&](TextureWrap wrap, double c, int n, int& i0, int& i1, double& a) {
      double u;
      if (wrap == TextureWrap::repeat) {
        u = c * n;
      } else if (wrap == TextureWrap::mirrored_repeat) {
        const double fl = std::floor(c);
        double f = c - fl;
        if (std::fmod(std::abs(fl), 2.0) == 1.0) f = 1 - f;
        u = f * n;
      } else if (wrap == TextureWrap::clamp_to_border) {
        u = std::clamp(c, -0.5 / n, 1 + 0.5 / n) * n;
      } else {
        u = std::clamp(c, 0.0, 1.0) * n;
      }
      const double fl = std::floor(u - 0.5);
      a = u - 0.5 - fl;
      i0 = int(fl);
      i1 = i0 + 1;
      if (wrap == TextureWrap::repeat) {
        i0 = ((i0 % n) + n) % n;
        i1 = ((i1 % n) + n) % n;
      } else if (wrap == TextureWrap::clamp_to_edge || wrap == TextureWrap::mirrored_repeat) {
        i0 = std::clamp(i0, 0, n - 1);
        i1 = std::clamp(i1, 0, n - 1);
      }
    };
    int i0, i1, j0 = 0, j1 = 0;
    double a, b = 0;
    taps(t.wrap_s, s, w, i0, i1, a);
    if (t.dimensions == 2) taps(t.wrap_t, tc, l.height, j0, j1, b);
    const auto channel = [](const RgbaF& c, int k) {
      return double(k == 0 ? c.r : k == 1 ? c.g : k == 2 ? c.b : c.a);
    };
    const RgbaF got = sample_texture(t, float(s), float(tc), 0);
    for (int k = 0; k < 4; ++k) {
      double expected;
      if (t.dimensions == 1) {
        expected = (1 - a) * channel(fetch(t, l, i0, 0), k) + a * channel(fetch(t, l, i1, 0), k);
      } else {
        expected = (1 - a) * (1 - b) * channel(fetch(t, l, i0, j0), k) +
                   a * (1 - b) * channel(fetch(t, l, i1, j0), k) +
                   (1 - a) * b * channel(fetch(t, l, i0, j1), k) +
                   a * b * channel(fetch(t, l, i1, j1), k);
      }
      // Float arithmetic in texel space: the weights carry about 2^-24 times the size.
      ASSERT_NEAR(channel(got, k), expected, 2e-5 * 20) << "trial " << trial << " channel " << k;
    }
  }
}

Texture mip_chain(Rng& rng, int w, int h, TextureFilter min) {
  Texture t;
  t.min_filter = min;
  t.mag_filter = TextureFilter::linear;
  for (;;) {
    t.levels.push_back(random_level(rng, w, h, 0, false, TextureBase::rgba));
    if (w == 1 && h == 1) break;
    w = std::max(1, w / 2);
    h = std::max(1, h / 2);
  }
  return t;
}

TEST(Texture, CompletenessFollowsSection3810) {
  Rng rng{13};
  Texture t = mip_chain(rng, 16, 4, TextureFilter::linear_mipmap_linear);
  EXPECT_EQ(t.levels.size(), 5u);  // 16x4, 8x2, 4x1, 2x1, 1x1
  EXPECT_TRUE(texture_complete(t));
  EXPECT_EQ(texture_last_level(t), 4);
  Texture missing = t;
  missing.levels[3].width = 0;
  EXPECT_FALSE(texture_complete(missing));
  missing.min_filter = TextureFilter::linear;  // no mipmaps needed
  EXPECT_TRUE(texture_complete(missing));
  Texture wrong_size = t;
  wrong_size.levels[2].width = 3;
  EXPECT_FALSE(texture_complete(wrong_size));
  Texture wrong_format = t;
  wrong_format.levels[1].base = TextureBase::rgb;
  EXPECT_FALSE(texture_complete(wrong_format));
  Texture capped = t;
  capped.levels.resize(3);
  EXPECT_FALSE(texture_complete(capped));
  capped.max_level = 2;  // GL_TEXTURE_MAX_LEVEL stops the chain early
  EXPECT_TRUE(texture_complete(capped));
  Texture empty;
  EXPECT_FALSE(texture_complete(empty));
  Texture based = t;
  based.base_level = 2;
  based.levels[0].width = 0;  // levels below the base do not matter
  EXPECT_TRUE(texture_complete(based));
}

TEST(Texture, MipmapLevelsAreChosenAsTheSpecificationSays) {
  Rng rng{14};
  for (int trial = 0; trial < 2000; ++trial) {
    const TextureFilter filters[] = {
        TextureFilter::nearest_mipmap_nearest, TextureFilter::linear_mipmap_nearest,
        TextureFilter::nearest_mipmap_linear, TextureFilter::linear_mipmap_linear};
    const TextureFilter min = filters[rng.below(4)];
    Texture t = mip_chain(rng, 32, 32, min);
    t.mag_filter = rng.below(2) ? TextureFilter::linear : TextureFilter::nearest;
    const int q = texture_last_level(t);
    const float lambda = float(rng.uniform(-2, 8));
    const float s = float(rng.unit()), tc = float(rng.unit());
    // c = 0.5 only for a linear magnification over a mipmap_nearest minification.
    const bool nearest_mip =
        min == TextureFilter::nearest_mipmap_nearest || min == TextureFilter::linear_mipmap_nearest;
    const float c = t.mag_filter == TextureFilter::linear && nearest_mip ? 0.5f : 0.0f;
    const bool linear_in_level =
        min == TextureFilter::linear_mipmap_nearest || min == TextureFilter::linear_mipmap_linear;
    auto level_sample = [&](int d, bool linear) {
      Texture one = t;
      one.levels = {t.levels[std::size_t(d)]};
      one.min_filter = one.mag_filter = linear ? TextureFilter::linear : TextureFilter::nearest;
      return sample_texture(one, s, tc, 0);
    };
    RgbaF expected;
    if (lambda <= c) {
      expected = level_sample(0, t.mag_filter == TextureFilter::linear);
    } else if (nearest_mip) {
      const int d = lambda <= 0.5f ? 0 : std::min(q, int(std::ceil(lambda + 0.5f)) - 1);
      expected = level_sample(d, linear_in_level);
    } else if (lambda >= float(q)) {
      expected = level_sample(q, linear_in_level);
    } else {
      const int d1 = int(std::floor(lambda));
      const float f = lambda - float(d1);
      const RgbaF a = level_sample(d1, linear_in_level), b = level_sample(d1 + 1, linear_in_level);
      expected = {(1 - f) * a.r + f * b.r, (1 - f) * a.g + f * b.g, (1 - f) * a.b + f * b.b,
                  (1 - f) * a.a + f * b.a};
    }
    const RgbaF got = sample_texture(t, s, tc, lambda);
    ASSERT_NEAR(got.r, expected.r, 1e-5f) << trial;
    ASSERT_NEAR(got.a, expected.a, 1e-5f) << trial;
  }
}

TEST(Texture, LodClampAndBaseLevelApply) {
  Rng rng{15};
  Texture t = mip_chain(rng, 8, 8, TextureFilter::nearest_mipmap_nearest);
  t.mag_filter = TextureFilter::nearest;
  t.max_lod = 1;  // never past level 1
  Texture level1 = t;
  level1.levels = {t.levels[1]};
  level1.min_filter = TextureFilter::nearest;
  EXPECT_EQ(sample_texture(t, 0.3f, 0.6f, 5), sample_texture(level1, 0.3f, 0.6f, 0));
  t.max_lod = 1000;
  t.base_level = 2;
  Texture level2 = t;
  level2.base_level = 0;
  level2.levels = {t.levels[2]};
  level2.min_filter = TextureFilter::nearest;
  EXPECT_EQ(sample_texture(t, 0.3f, 0.6f, -1), sample_texture(level2, 0.3f, 0.6f, 0));
}

// GL 1.3 tables 3.22 and 3.23, one row per base format, written as the tables read.
TEST(Texture, EnvironmentFunctionsAreTheTables) {
  Rng rng{16};
  const TextureEnvMode modes[] = {TextureEnvMode::replace, TextureEnvMode::modulate,
                                  TextureEnvMode::decal, TextureEnvMode::blend,
                                  TextureEnvMode::add};
  for (int trial = 0; trial < 3000; ++trial) {
    const TextureBase base = kBases[rng.below(6)];
    const TextureEnvMode mode = modes[rng.below(5)];
    auto r = [&] { return float(rng.unit()); };
    const RgbaF f{r(), r(), r(), r()}, env{r(), r(), r(), r()};
    const Rgba8 raw{std::uint8_t(rng.next()), std::uint8_t(rng.next()), std::uint8_t(rng.next()),
                    std::uint8_t(rng.next())};
    const RgbaF c = widen_texel(base, raw);
    // The texture's own components: Rt Gt Bt At, Lt (red of the stored texel), It.
    const float rt = raw.r / 255.0f, gt = raw.g / 255.0f, bt = raw.b / 255.0f, at = raw.a / 255.0f;
    const float lt = rt, it = rt;
    float er = f.r, eg = f.g, eb = f.b, ea = f.a;
    using B = TextureBase;
    using M = TextureEnvMode;
    const auto rgb = [&](float x, float y, float z) { er = x, eg = y, eb = z; };
    switch (mode) {
      case M::replace:
        if (base == B::alpha) ea = at;
        if (base == B::luminance) rgb(lt, lt, lt);
        if (base == B::luminance_alpha) rgb(lt, lt, lt), ea = at;
        if (base == B::intensity) rgb(it, it, it), ea = it;
        if (base == B::rgb) rgb(rt, gt, bt);
        if (base == B::rgba) rgb(rt, gt, bt), ea = at;
        break;
      case M::modulate:
        if (base == B::alpha) ea = f.a * at;
        if (base == B::luminance) rgb(f.r * lt, f.g * lt, f.b * lt);
        if (base == B::luminance_alpha) rgb(f.r * lt, f.g * lt, f.b * lt), ea = f.a * at;
        if (base == B::intensity) rgb(f.r * it, f.g * it, f.b * it), ea = f.a * it;
        if (base == B::rgb) rgb(f.r * rt, f.g * gt, f.b * bt);
        if (base == B::rgba) rgb(f.r * rt, f.g * gt, f.b * bt), ea = f.a * at;
        break;
      case M::decal:  // undefined for the other formats: the fragment passes unchanged
        if (base == B::rgb) rgb(rt, gt, bt);
        if (base == B::rgba) {
          rgb(f.r * (1 - at) + rt * at, f.g * (1 - at) + gt * at, f.b * (1 - at) + bt * at);
        }
        break;
      case M::blend: {
        const auto mix = [&](float x) {
          rgb(f.r * (1 - x) + env.r * x, f.g * (1 - x) + env.g * x, f.b * (1 - x) + env.b * x);
        };
        if (base == B::alpha) ea = f.a * at;
        if (base == B::luminance) mix(lt);
        if (base == B::luminance_alpha) mix(lt), ea = f.a * at;
        if (base == B::intensity) mix(it), ea = f.a * (1 - it) + env.a * it;
        if (base == B::rgb) {
          rgb(f.r * (1 - rt) + env.r * rt, f.g * (1 - gt) + env.g * gt,
              f.b * (1 - bt) + env.b * bt);
        }
        if (base == B::rgba) {
          rgb(f.r * (1 - rt) + env.r * rt, f.g * (1 - gt) + env.g * gt,
              f.b * (1 - bt) + env.b * bt);
          ea = f.a * at;
        }
        break;
      }
      case M::add:
        if (base == B::alpha) ea = f.a * at;
        if (base == B::luminance) rgb(f.r + lt, f.g + lt, f.b + lt);
        if (base == B::luminance_alpha) rgb(f.r + lt, f.g + lt, f.b + lt), ea = f.a * at;
        if (base == B::intensity) rgb(f.r + it, f.g + it, f.b + it), ea = f.a + it;
        if (base == B::rgb) rgb(f.r + rt, f.g + gt, f.b + bt);
        if (base == B::rgba) rgb(f.r + rt, f.g + gt, f.b + bt), ea = f.a * at;
        break;
    }
    const RgbaF got = apply_texture_env(mode, base, f, c, env);
    ASSERT_NEAR(got.r, std::min(er, 1.0f), 1e-6f) << trial;
    ASSERT_NEAR(got.g, std::min(eg, 1.0f), 1e-6f) << trial;
    ASSERT_NEAR(got.b, std::min(eb, 1.0f), 1e-6f) << trial;
    ASSERT_NEAR(got.a, std::min(ea, 1.0f), 1e-6f) << trial;
  }
}

// A 64 x 64 texture whose texel (i, j) encodes i and j, drawn 1:1 over a 64 x 64 window:
// every pixel shows its own texel.
Texture coordinate_texture(int n) {
  Texture t;
  TextureLevel l;
  l.width = l.height = n;
  l.texels.resize(std::size_t(n) * std::size_t(n));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      l.texels[std::size_t(j) * std::size_t(n) + std::size_t(i)] = {
          std::uint8_t(i), std::uint8_t(j), std::uint8_t(128), 255};
  t.levels.push_back(l);
  t.min_filter = t.mag_filter = TextureFilter::nearest;
  return t;
}

TEST(TexturedRaster, AnAlignedQuadShowsEveryTexelOnce) {
  for (int threads : {1, 2, 3, 5}) {
    auto fb = Framebuffer::create(64, 64);
    ASSERT_TRUE(fb.ok());
    Renderer renderer(threads);
    RenderState s;
    s.set_viewport_to(64, 64);
    s.projection = *gl_ortho(0, 64, 0, 64, -1, 1);
    s.texture.texture = std::make_shared<Texture>(coordinate_texture(64));
    s.texture.env_mode = TextureEnvMode::replace;
    const float pos[] = {0, 0, 64, 0, 64, 64, 0, 64};
    const float tex[] = {0, 0, 1, 0, 1, 1, 0, 1};
    VertexArrays a;
    a.count = 4;
    a.positions = {pos, 2, 0};
    a.texcoords = {tex, 2, 0};
    DrawCall call;
    call.mode = Primitive::quads;
    call.count = 4;
    ASSERT_TRUE(renderer.draw(*fb, s, a, call).ok());
    renderer.flush();
    for (int j = 0; j < 64; ++j)
      for (int i = 0; i < 64; ++i)
        ASSERT_EQ(fb->color().at(i, j), (Rgba8{std::uint8_t(i), std::uint8_t(j), 128, 255}))
            << i << " " << j << " threads " << threads;
  }
}

// In perspective, the texel of each pixel is the one at the exact projective texture
// coordinate of its centre (computed from the inverse of the mapping in double).
TEST(TexturedRaster, PerspectiveTextureCoordinatesAreExact) {
  Rng rng{17};
  int checked = 0;
  for (int trial = 0; trial < 20; ++trial) {
    auto fb = Framebuffer::create(64, 64);
    ASSERT_TRUE(fb.ok());
    Renderer renderer(1);
    RenderState s;
    s.set_viewport_to(64, 64);
    s.projection = *gl_frustum(-1, 1, -1, 1, 1, 10);
    s.texture.texture = std::make_shared<Texture>(coordinate_texture(64));
    s.texture.env_mode = TextureEnvMode::replace;
    // A quad from near to far, tilted at random.
    const double z0 = -rng.uniform(1.2, 2), z1 = -rng.uniform(3, 8);
    const float pos[] = {-1.5f, -1, float(z0), 1.5f,  -1, float(z0),
                         1.5f,  1,  float(z1), -1.5f, 1,  float(z1)};
    const float tex[] = {0, 0, 1, 0, 1, 1, 0, 1};
    VertexArrays a;
    a.count = 4;
    a.positions = {pos, 3, 0};
    a.texcoords = {tex, 2, 0};
    DrawCall call;
    call.mode = Primitive::quads;
    call.count = 4;
    ASSERT_TRUE(renderer.draw(*fb, s, a, call).ok());
    for (int j = 0; j < 64; ++j) {
      for (int i = 0; i < 64; ++i) {
        const Rgba8 p = fb->color().at(i, j);
        if (p.b != 128) continue;  // not covered
        // The ray through the pixel centre meets the quad's plane at (x, y, z).
        const double xn = (i + 0.5) / 32 - 1, yn = (j + 0.5) / 32 - 1;
        // Plane through the quad: y = -1 + 2 (z - z0) / (z1 - z0); on the ray y = -yn z.
        const double k = 2 / (z1 - z0);
        const double z = (-1 - k * z0) / (-yn - k);
        const double x = -xn * z;
        const double u = (x + 1.5) / 3, v = (z - z0) / (z1 - z0);
        // Vertices snap to 1/256 pixel: skip centres within 1/20 texel of a boundary.
        const auto off = [](double c) { return std::abs(c * 64 - std::round(c * 64)) < 0.05; };
        if (off(u) || off(v)) continue;
        ASSERT_EQ(p.r, std::min(63, int(std::floor(u * 64)))) << i << " " << j;
        ASSERT_EQ(p.g, std::min(63, int(std::floor(v * 64)))) << i << " " << j;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 15000);
}

// The eight-pixel textured span kernel draws every pixel, depth and count the general path
// draws, over random textures, filters, wrap modes, environments, shading, perspective and
// depth functions (where the processor runs it; elsewhere both are the general path).
TEST(TexturedRaster, TheSpanKernelEqualsTheGeneralPath) {
  Rng rng{18};
  const TextureWrap wraps[] = {TextureWrap::repeat, TextureWrap::clamp_to_edge};
  for (int trial = 0; trial < 240; ++trial) {
    auto texture = std::make_shared<Texture>();
    const int w = 1 << rng.below(6), h = 1 << rng.below(6);
    texture->levels.push_back(
        random_level(rng, w, h, 0, false, rng.below(2) ? TextureBase::rgba : TextureBase::rgb));
    texture->min_filter = texture->mag_filter =
        rng.below(2) ? TextureFilter::linear : TextureFilter::nearest;
    texture->wrap_s = wraps[rng.below(2)];
    texture->wrap_t = wraps[rng.below(2)];
    RenderState s;
    s.set_viewport_to(61, 53);
    s.projection =
        rng.below(2) ? *gl_frustum(-1, 1, -1, 1, 1, 10) : *gl_ortho(-1, 1, -1, 1, -10, 10);
    s.texture.texture = texture;
    s.texture.env_mode = rng.below(2) ? TextureEnvMode::modulate : TextureEnvMode::replace;
    s.shade_model = rng.below(3) == 0 ? ShadeModel::flat : ShadeModel::smooth;
    s.depth_test = rng.below(2) == 0;
    s.depth_func = CompareFunc(rng.below(8));
    s.depth_mask = rng.below(4) != 0;
    const int tris = 1 + int(rng.below(6));
    // A third of the scenes have one colour everywhere: level colour planes.
    const bool one_color = rng.below(3) == 0;
    const float fixed[4] = {float(rng.unit()), float(rng.unit()), float(rng.unit()),
                            float(rng.uniform(-0.2, 1.2))};
    std::vector<float> pos, col, tex;
    for (int k = 0; k < 3 * tris; ++k) {
      pos.insert(pos.end(), {float(rng.uniform(-1.5, 1.5)), float(rng.uniform(-1.5, 1.5)),
                             float(rng.uniform(-8, -1.2))});
      if (one_color) {
        col.insert(col.end(), fixed, fixed + 4);
      } else {
        col.insert(col.end(), {float(rng.unit()), float(rng.unit()), float(rng.unit()),
                               float(rng.uniform(-0.2, 1.2))});
      }
      tex.insert(tex.end(), {float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3)), 0,
                             float(rng.uniform(0.5, 2))});
    }
    VertexArrays a;
    a.count = std::size_t(3 * tris);
    a.positions = {pos.data(), 3, 0};
    a.colors = {col.data(), 4, 0};
    a.texcoords = {tex.data(), 4, 0};
    DrawCall call;
    call.mode = Primitive::triangles;
    call.count = a.count;
    Framebuffer images[2] = {*Framebuffer::create(61, 53), *Framebuffer::create(61, 53)};
    std::uint64_t fragments[2];
    for (int pass = 0; pass < 2; ++pass) {
      detail::use_textured_span_kernel(pass == 0);
      Renderer renderer(1 + int(rng.below(3)));
      images[pass].clear_color({10, 20, 30, 40});
      images[pass].clear_depth(0.7);
      ASSERT_TRUE(renderer.draw(images[pass], s, a, call).ok());
      renderer.flush();
      fragments[pass] = renderer.last_stats().fragments;
    }
    detail::use_textured_span_kernel(true);
    for (std::size_t p = 0; p < images[0].color().pixels().size(); ++p) {
      ASSERT_EQ(images[0].color().pixels()[p], images[1].color().pixels()[p])
          << "trial " << trial << " pixel " << p;
      ASSERT_EQ(images[0].depth()[p], images[1].depth()[p]) << "trial " << trial;
    }
    EXPECT_EQ(fragments[0], fragments[1]) << "trial " << trial;
  }
}

}  // namespace
