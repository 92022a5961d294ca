// render3d against Mesa's software OpenGL (OSMesa, llvmpipe with one thread): the same
// state and arrays through rastrum's Renderer and through GL, compared pixel by pixel.
//
// Differences are reported as a histogram of the largest per-channel difference of each
// pixel (0, 1, 2, more than 2 levels), as test properties and in failure messages. Mesa's
// own two rasterizers (llvmpipe and softpipe, the latter in a child process since Mesa
// reads its driver choice once per process) are compared on the lit scene as well: that
// distance is the yardstick rastrum is held to.
//
// This binary has its own main(): run as `render3d_mesa_tests --mesa-lit-scene FILE` it
// renders the lit scene with whatever driver the environment selects and writes it to
// FILE (width, height, then RGBA rows bottom to top).
#include <gtest/gtest.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "rastrum/core/image.hpp"
#include "rastrum/render3d/pipeline.hpp"
#include "rastrum/render3d/transform3d.hpp"
#include "support/mesa_reference.hpp"
#include "support/splitmix.hpp"

extern char** environ;

namespace rastrum::render3d {
namespace {

using test_support::MesaRenderer;

constexpr Rgba8 kBackground{0, 0, 0, 255};
constexpr double kPiD = 3.14159265358979323846;

// ---------------------------------------------------------------------------------------
// Comparison of two images.

struct Comparison {
  // Pixels by their largest per-channel difference.
  std::uint64_t same = 0, one = 0, two = 0, more = 0;
  std::uint64_t covered = 0;            // not background in either image
  std::uint64_t coverage_mismatch = 0;  // background in exactly one
  std::uint64_t more_off_edges = 0;     // > 1 level and not on an edge of the reference

  std::string histogram() const {
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "difference 0: %llu, 1: %llu, 2: %llu, >2: %llu pixels; covered %llu, "
                  "coverage differs at %llu, >1 level off edges %llu",
                  static_cast<unsigned long long>(same), static_cast<unsigned long long>(one),
                  static_cast<unsigned long long>(two), static_cast<unsigned long long>(more),
                  static_cast<unsigned long long>(covered),
                  static_cast<unsigned long long>(coverage_mismatch),
                  static_cast<unsigned long long>(more_off_edges));
    return buf;
  }
  void record(const std::string& prefix) const {
    ::testing::Test::RecordProperty(prefix + "_diff0", std::to_string(same));
    ::testing::Test::RecordProperty(prefix + "_diff1", std::to_string(one));
    ::testing::Test::RecordProperty(prefix + "_diff2", std::to_string(two));
    ::testing::Test::RecordProperty(prefix + "_diff_more", std::to_string(more));
    ::testing::Test::RecordProperty(prefix + "_covered", std::to_string(covered));
    ::testing::Test::RecordProperty(prefix + "_coverage_mismatch",
                                    std::to_string(coverage_mismatch));
  }
};

int channel_difference(Rgba8 a, Rgba8 b) {
  return std::max(
      {std::abs(a.r - b.r), std::abs(a.g - b.g), std::abs(a.b - b.b), std::abs(a.a - b.a)});
}

// `edge(i, j)` marks the reference's edge pixels (silhouettes, where one surface meets
// another), where sampling a different surface is allowed.
template <class EdgeTest>
Comparison compare_images(const Image& reference, const Image& other, EdgeTest edge) {
  Comparison c;
  for (int j = 0; j < reference.height(); ++j) {
    for (int i = 0; i < reference.width(); ++i) {
      const Rgba8 a = reference.at(i, j), b = other.at(i, j);
      const bool in_a = a != kBackground, in_b = b != kBackground;
      c.covered += in_a || in_b;
      c.coverage_mismatch += in_a != in_b;
      const int d = channel_difference(a, b);
      (d == 0 ? c.same : d == 1 ? c.one : d == 2 ? c.two : c.more) += 1;
      if (d > 1 && !edge(i, j)) ++c.more_off_edges;
    }
  }
  return c;
}

[[maybe_unused]] Comparison compare_images(const Image& reference, const Image& other) {
  return compare_images(reference, other, [](int, int) { return false; });
}

// Edges from the reference's depth buffer: a 4-neighbour that is background or whose depth
// differs by more than 1/64 of the range.
auto depth_edges(const Image& reference, const std::vector<std::uint32_t>& depth) {
  const int w = reference.width(), h = reference.height();
  return [&reference, &depth, w, h](int i, int j) {
    const auto d = [&](int x, int y) { return std::int64_t(depth[std::size_t(y) * w + x]); };
    if (reference.at(i, j) == kBackground) return true;
    const std::array<std::array<int, 2>, 4> steps{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
    for (const auto& s : steps) {
      const int x = i + s[0], y = j + s[1];
      if (x < 0 || y < 0 || x >= w || y >= h) return true;
      if (reference.at(x, y) == kBackground) return true;
      if (std::abs(d(x, y) - d(i, j)) > (std::int64_t(1) << 18)) return true;
    }
    return false;
  };
}

// ---------------------------------------------------------------------------------------
// Scenes.

struct MeshArrays {
  std::vector<float> positions, normals;
  std::vector<std::uint32_t> indices;
  VertexArrays view() const {
    VertexArrays a;
    a.count = positions.size() / 3;
    a.positions = {positions.data(), 3, 0};
    a.normals = {normals.data(), 3, 0};
    return a;
  }
  DrawCall call() const {
    DrawCall c;
    c.mode = Primitive::triangles;
    c.count = indices.size();
    c.indices = indices;
    return c;
  }
};

// A UV sphere of radius r about `centre`, counter-clockwise seen from outside.
MeshArrays uv_sphere(double r, Vec3d centre, int slices, int stacks) {
  MeshArrays m;
  for (int i = 0; i <= stacks; ++i) {
    const double phi = kPiD * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double theta = 2 * kPiD * j / slices;
      const Vec3d n{std::sin(phi) * std::cos(theta), std::cos(phi),
                    std::sin(phi) * std::sin(theta)};
      m.positions.insert(m.positions.end(), {float(centre.x + r * n.x), float(centre.y + r * n.y),
                                             float(centre.z + r * n.z)});
      m.normals.insert(m.normals.end(), {float(n.x), float(n.y), float(n.z)});
    }
  }
  const auto at = [&](int i, int j) { return std::uint32_t(i * (slices + 1) + j); };
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (i > 0) m.indices.insert(m.indices.end(), {a, d, b});
      if (i < stacks - 1) m.indices.insert(m.indices.end(), {d, c, b});
    }
  }
  return m;
}

// A torus around the z axis: tube radius `tube`, centre circle radius `ring`.
MeshArrays torus(double tube, double ring, int sides, int rings) {
  MeshArrays m;
  for (int i = 0; i <= rings; ++i) {
    const double u = 2 * kPiD * i / rings;
    for (int j = 0; j <= sides; ++j) {
      const double v = 2 * kPiD * j / sides;
      const Vec3d n{std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v)};
      const Vec3d p{(ring + tube * std::cos(v)) * std::cos(u),
                    (ring + tube * std::cos(v)) * std::sin(u), tube * std::sin(v)};
      m.positions.insert(m.positions.end(), {float(p.x), float(p.y), float(p.z)});
      m.normals.insert(m.normals.end(), {float(n.x), float(n.y), float(n.z)});
    }
  }
  const auto at = [&](int i, int j) { return std::uint32_t(i * (sides + 1) + j); };
  for (int i = 0; i < rings; ++i) {
    for (int j = 0; j < sides; ++j) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      m.indices.insert(m.indices.end(), {a, b, c, a, c, d});
    }
  }
  return m;
}

Mat4 must(Result<Mat4> m) {
  EXPECT_TRUE(m.ok()) << (m.ok() ? "" : m.error().message);
  return m.ok() ? *m : Mat4::identity();
}

constexpr int kLitSide = 256;

// glClipPlane's eye-space plane: the object-space plane times the inverse modelview.
Vec4 eye_plane(Vec4 p, const Mat4& modelview) {
  const std::optional<Mat4> inv = inverse(modelview);
  EXPECT_TRUE(inv.has_value());
  const Mat4 m = inv.value_or(Mat4::identity());
  const std::array<double, 4> q{p.x, p.y, p.z, p.w};
  std::array<double, 4> out{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r)
      out[std::size_t(c)] += q[std::size_t(r)] * m(r, c);
  return {out[0], out[1], out[2], out[3]};
}

// The lit scene: a sphere opened by a user clip plane (its inside shows the back material
// through two-sided lighting) and a torus around it drawn with back faces culled; two
// directional-or-positional lights, an attenuated positional light, a spot light,
// separate specular colour, depth test.
struct LitScene {
  MeshArrays sphere = uv_sphere(1.0, {0, 0, 0}, 48, 32);
  MeshArrays ring = torus(0.25, 1.6, 24, 64);
  RenderState sphere_state, ring_state;

  LitScene() {
    RenderState s;
    s.set_viewport_to(kLitSide, kLitSide);
    s.projection = must(gl_frustum(-0.5, 0.5, -0.5, 0.5, 1.5, 12));
    s.modelview = gl_translate(0, 0, -5.5) * must(gl_rotate(30, 1, 0.4, 0));
    s.lighting = true;
    s.depth_test = true;
    s.shade_model = ShadeModel::smooth;
    LightingState& l = s.light;
    l.lights[0].enabled = true;
    l.lights[0].position = {1, 1, 1, 0};
    l.lights[0].diffuse = {0.6f, 0.6f, 0.6f, 1};
    l.lights[0].specular = {0.8f, 0.8f, 0.8f, 1};
    l.lights[1].enabled = true;
    l.lights[1].position = {-3, 1, -2, 1};  // positional, eye coordinates
    l.lights[1].diffuse = {0.3f, 0.3f, 0.7f, 1};
    l.lights[1].specular = {0.4f, 0.4f, 0.6f, 1};
    l.lights[1].constant_attenuation = 0.6;
    l.lights[1].linear_attenuation = 0.08;
    l.lights[1].quadratic_attenuation = 0.02;
    l.lights[2].enabled = true;
    l.lights[2].position = {0.5, -0.5, -1, 1};
    l.lights[2].spot_direction = {-0.1, 0.15, -1};
    l.lights[2].spot_cutoff = 25;
    l.lights[2].spot_exponent = 6;
    l.lights[2].diffuse = {0.7f, 0.6f, 0.2f, 1};
    l.lights[2].specular = {0.5f, 0.5f, 0.3f, 1};
    l.lights[2].ambient = {0.05f, 0.05f, 0.0f, 1};
    l.front.ambient = {0.2f, 0.2f, 0.2f, 1};
    l.front.diffuse = {0.8f, 0.35f, 0.3f, 1};
    l.front.specular = {0.9f, 0.9f, 0.9f, 1};
    l.front.shininess = 40;
    l.back.diffuse = {0.2f, 0.7f, 0.35f, 1};
    l.back.specular = {0.3f, 0.3f, 0.3f, 1};
    l.back.emission = {0.05f, 0.0f, 0.08f, 1};
    l.back.shininess = 12;
    l.model.two_side = true;
    l.model.separate_specular = true;
    l.model.local_viewer = true;
    sphere_state = s;
    // Keep z_object <= 0.45 of the sphere: the cap towards the viewer is cut off.
    sphere_state.clip_planes[0] = eye_plane({-0.35, 0.2, -1, 0.45}, s.modelview);
    ring_state = s;
    ring_state.cull = true;
    ring_state.modelview = s.modelview * must(gl_rotate(70, 1, 0, 0));
    ring_state.light.front.diffuse = {0.3f, 0.5f, 0.85f, 1};
    ring_state.light.model.local_viewer = false;
  }
};

// The lit scene through Mesa, with its depth buffer.
struct MesaFrame {
  Image color;
  std::vector<std::uint32_t> depth;
};

Result<MesaFrame> render_lit_scene_with_mesa() {
  LitScene scene;
  auto gl = MesaRenderer::create(kLitSide, kLitSide);
  if (!gl) return gl.error();
  gl->clear(kBackground);
  if (Status st = gl->draw(scene.sphere_state, scene.sphere.view(), scene.sphere.call()); !st) {
    return st.error();
  }
  if (Status st = gl->draw(scene.ring_state, scene.ring.view(), scene.ring.call()); !st) {
    return st.error();
  }
  return MesaFrame{gl->read_color(), gl->read_depth()};
}

bool write_frame(const std::string& path, const Image& image) {
  std::ofstream out(path, std::ios::binary);
  const std::int32_t size[2] = {image.width(), image.height()};
  out.write(reinterpret_cast<const char*>(size), sizeof size);
  out.write(reinterpret_cast<const char*>(image.pixels().data()),
            std::streamsize(image.pixels().size_bytes()));
  return bool(out);
}

std::optional<Image> read_frame(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::int32_t size[2] = {0, 0};
  in.read(reinterpret_cast<char*>(size), sizeof size);
  if (!in) return std::nullopt;
  auto image = Image::create(size[0], size[1]);
  if (!image) return std::nullopt;
  in.read(reinterpret_cast<char*>(image->pixels().data()),
          std::streamsize(image->pixels().size_bytes()));
  if (!in) return std::nullopt;
  return std::move(image).value();
}

// This binary again, with Mesa's driver set to `driver`, writing the lit scene to a file.
std::optional<Image> lit_scene_in_child(const std::string& driver) {
  const std::string path = (std::filesystem::path(::testing::TempDir()) /
                            ("rastrum-mesa-" + driver + "-" + std::to_string(::getpid())))
                               .string();
  std::vector<std::string> env_strings;
  for (char** e = environ; *e; ++e) {
    if (std::strncmp(*e, "GALLIUM_DRIVER=", 15) != 0) env_strings.emplace_back(*e);
  }
  env_strings.push_back("GALLIUM_DRIVER=" + driver);
  std::vector<char*> envp;
  for (std::string& s : env_strings)
    envp.push_back(s.data());
  envp.push_back(nullptr);
  std::string exe = "/proc/self/exe", flag = "--mesa-lit-scene", file = path;
  char* argv[] = {exe.data(), flag.data(), file.data(), nullptr};
  pid_t pid = 0;
  if (posix_spawn(&pid, exe.c_str(), nullptr, nullptr, argv, envp.data()) != 0) {
    return std::nullopt;
  }
  int status = 0;
  if (waitpid(pid, &status, 0) != pid || !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return std::nullopt;
  }
  std::optional<Image> image = read_frame(path);
  std::filesystem::remove(path);
  return image;
}

std::uint64_t count_covered(const Image& image) {
  std::uint64_t n = 0;
  for (Rgba8 p : image.pixels())
    n += p != kBackground;
  return n;
}

// ---------------------------------------------------------------------------------------
// Mesa alone: the reference must be right before it judges anything.

// Orthographic window coordinates: ortho(0, w, 0, h) with a w x h viewport maps object
// (x, y) to window (x, y).
RenderState window_state(int w, int h) {
  RenderState s;
  s.set_viewport_to(w, h);
  s.projection = must(gl_ortho(0, w, 0, h, -1, 1));
  return s;
}

TEST(MesaReference, ClearsAndReadsBackColourAndDepth) {
  auto gl = MesaRenderer::create(7, 5);
  ASSERT_TRUE(gl.ok()) << gl.error().message;
  gl->clear({10, 20, 30, 255}, 0.25);
  const Image c = gl->read_color();
  ASSERT_EQ(c.width(), 7);
  ASSERT_EQ(c.height(), 5);
  for (Rgba8 p : c.pixels())
    ASSERT_EQ(p, (Rgba8{10, 20, 30, 255}));
  const std::vector<std::uint32_t> d = gl->read_depth();
  ASSERT_EQ(d.size(), 35u);
  for (std::uint32_t v : d)
    EXPECT_NEAR(double(v), 0.25 * ((1 << 24) - 1), 1.0);
  EXPECT_FALSE(gl->renderer_name().empty());
  EXPECT_FALSE(MesaRenderer::create(0, 5).ok());
}

// Random triangles with corners on a quarter-pixel grid: every pixel whose centre is
// strictly inside has the triangle's colour, every one strictly outside is background
// (centres on an edge go either way, by GL's tie rule).
TEST(MesaReference, FlatTriangleCoversThePixelCentresInside) {
  const int side = 64;
  auto gl = MesaRenderer::create(side, side);
  ASSERT_TRUE(gl.ok()) << gl.error().message;
  test_support::Rng rng{7};
  RenderState s = window_state(side, side);
  s.shade_model = ShadeModel::flat;
  const Rgba8 color{200, 100, 50, 255};
  std::uint64_t inside_total = 0, ties_total = 0;
  for (int trial = 0; trial < 300; ++trial) {
    std::array<float, 6> xy;
    for (float& v : xy)
      v = float(std::floor(rng.uniform(0, side) * 4) / 4);
    const std::array<std::uint8_t, 12> colors{200, 100, 50,  255, 200, 100,
                                              50,  255, 200, 100, 50,  255};
    VertexArrays a;
    a.count = 3;
    a.positions = {xy.data(), 2, 0};
    a.colors8 = {colors.data(), 4, 0};
    gl->clear(kBackground);
    DrawCall call;
    call.count = 3;
    ASSERT_TRUE(gl->draw(s, a, call).ok());
    const Image img = gl->read_color();
    const double area2 =
        (xy[2] - xy[0]) * double(xy[5] - xy[1]) - (xy[4] - xy[0]) * double(xy[3] - xy[1]);
    for (int j = 0; j < side; ++j) {
      for (int i = 0; i < side; ++i) {
        const double px = i + 0.5, py = j + 0.5;
        int strictly_inside = 0, on_edge = 0;
        for (int k = 0; k < 3; ++k) {
          const double ax = xy[2 * k], ay = xy[2 * k + 1];
          const double bx = xy[2 * ((k + 1) % 3)], by = xy[2 * ((k + 1) % 3) + 1];
          // Exact: quarter-pixel coordinates below 64 have few bits.
          const double e = (bx - ax) * (py - ay) - (by - ay) * (px - ax);
          strictly_inside += area2 > 0 ? e > 0 : e < 0;
          on_edge += e == 0;
        }
        if (area2 != 0 && strictly_inside == 3) {
          ++inside_total;
          ASSERT_EQ(img.at(i, j), color) << "trial " << trial << " pixel " << i << "," << j;
        } else if (area2 == 0 || strictly_inside + on_edge < 3) {
          ASSERT_EQ(img.at(i, j), kBackground) << "trial " << trial << " pixel " << i << "," << j;
        } else {
          ++ties_total;
        }
      }
    }
  }
  RecordProperty("pixels_inside", std::to_string(inside_total));
  RecordProperty("pixel_centres_on_edges", std::to_string(ties_total));
  EXPECT_GT(inside_total, 10000u);
}

TEST(MesaReference, BufferObjectsDrawWhatClientArraysDraw) {
  LitScene scene;
  auto gl = MesaRenderer::create(kLitSide, kLitSide);
  ASSERT_TRUE(gl.ok()) << gl.error().message;
  gl->clear(kBackground);
  ASSERT_TRUE(gl->draw(scene.sphere_state, scene.sphere.view(), scene.sphere.call()).ok());
  const Image from_arrays = gl->read_color();
  auto buffers = gl->upload(scene.sphere.view(), scene.sphere.indices);
  ASSERT_TRUE(buffers.ok()) << buffers.error().message;
  gl->clear(kBackground);
  DrawCall call = scene.sphere.call();
  call.indices = {};
  ASSERT_TRUE(gl->draw(scene.sphere_state, *buffers, call).ok());
  const Image from_buffers = gl->read_color();
  EXPECT_GT(count_covered(from_arrays), 10000u);
  EXPECT_TRUE(std::equal(from_arrays.pixels().begin(), from_arrays.pixels().end(),
                         from_buffers.pixels().begin()));
  gl->release(*buffers);
  EXPECT_EQ(buffers->index_count(), 0u);
}

TEST(MesaReference, RefusesWhatGlCannotDo) {
  auto gl = MesaRenderer::create(8, 8);
  ASSERT_TRUE(gl.ok());
  RenderState s = window_state(8, 8);
  s.shade_model = ShadeModel::phong;
  EXPECT_FALSE(gl->set_state(s).ok());
  s = window_state(8, 8);
  s.viewport.x0 = 0.5;
  EXPECT_FALSE(gl->set_state(s).ok());
  s = window_state(8, 8);
  s.light.specular_model = SpecularModel::reflection_vector;
  EXPECT_FALSE(gl->set_state(s).ok());
  s = window_state(8, 8);
  s.light.lights[3].spot_exponent = 200;  // GL's range is [0, 128]
  EXPECT_FALSE(gl->set_state(s).ok());
  const std::array<float, 6> xy{1, 1, 6, 1, 1, 6};
  VertexArrays a;
  a.count = 3;
  a.positions = {xy.data(), 2, 0};
  const std::array<std::uint32_t, 3> bad{0, 1, 3};
  DrawCall call;
  call.count = 3;
  call.indices = bad;
  EXPECT_FALSE(gl->draw(window_state(8, 8), a, call).ok());
  call.indices = {};
  call.first = 1;
  EXPECT_FALSE(gl->draw(window_state(8, 8), a, call).ok());
}

// The centre of a sphere facing the viewer under one directional light along the view
// axis: the GL lighting equation in closed form, N = L = H = (0, 0, 1).
TEST(MesaReference, LitSphereCentreFollowsTheLightingEquation) {
  const MeshArrays sphere = uv_sphere(1.0, {0, 0, 0}, 64, 64);
  auto gl = MesaRenderer::create(65, 65);
  ASSERT_TRUE(gl.ok());
  RenderState s;
  s.set_viewport_to(65, 65);
  s.projection = must(gl_ortho(-1.5, 1.5, -1.5, 1.5, -5, 5));
  s.modelview = must(gl_rotate(90, 1, 0, 0));  // the pole (0, 1, 0) faces the viewer
  s.depth_test = true;
  s.lighting = true;
  s.light.lights[0].enabled = true;
  s.light.lights[0].position = {0, 0, 1, 0};
  s.light.lights[0].diffuse = {0.5f, 0.25f, 1, 1};
  s.light.lights[0].specular = {0.25f, 0.25f, 0.25f, 1};
  s.light.front.diffuse = {0.5f, 0.5f, 0.5f, 1};
  s.light.front.specular = {1, 1, 1, 1};
  s.light.front.shininess = 10;
  gl->clear(kBackground);
  ASSERT_TRUE(gl->draw(s, sphere.view(), sphere.call()).ok());
  const Image img = gl->read_color();
  // emission 0 + global ambient 0.2 * material ambient 0.2 + diffuse + specular.
  const std::array<double, 3> light_diffuse{0.5, 0.25, 1};
  const Rgba8 centre = img.at(32, 32);
  const std::array<int, 3> got{centre.r, centre.g, centre.b};
  for (int k = 0; k < 3; ++k) {
    const double v = std::min(1.0, 0.04 + 0.5 * light_diffuse[k] + 0.25);
    EXPECT_NEAR(got[k], v * 255, 1.0) << "channel " << k;
  }
}

TEST(MesaReference, SoftpipeAgreesWithLlvmpipeOnTheLitScene) {
  auto llvmpipe = render_lit_scene_with_mesa();
  ASSERT_TRUE(llvmpipe.ok()) << llvmpipe.error().message;
  const std::optional<Image> softpipe = lit_scene_in_child("softpipe");
  ASSERT_TRUE(softpipe.has_value()) << "the softpipe child process failed";
  const Comparison c =
      compare_images(llvmpipe->color, *softpipe, depth_edges(llvmpipe->color, llvmpipe->depth));
  c.record("softpipe_vs_llvmpipe");
  if (auto gl = MesaRenderer::create(1, 1)) RecordProperty("renderer", gl->renderer_name());
  std::printf("softpipe vs llvmpipe, lit scene: %s\n", c.histogram().c_str());
  EXPECT_GT(c.covered, 20000u) << c.histogram();
  EXPECT_LE(double(c.more_off_edges), 0.001 * double(c.covered)) << c.histogram();
}

// ---------------------------------------------------------------------------------------
// rastrum against llvmpipe.

Framebuffer make_framebuffer(int w, int h) {
  auto fb = Framebuffer::create(w, h);
  EXPECT_TRUE(fb.ok());
  return std::move(fb).value();
}

// (a) Unlit triangles, flat and smooth, corners at random multiples of 1/256 pixel (which
// both rasterizers hold exactly), 400 to a draw call and overlapping: identical pixel
// sets, colours within 1 level.
void compare_random_triangles(ShadeModel shading, std::uint64_t seed) {
  const int side = 256;
  test_support::Rng rng{seed};
  const int n = 400;
  std::vector<float> xy;
  std::vector<std::uint8_t> rgba;
  for (int t = 0; t < n; ++t) {
    const double cx = rng.uniform(8, side - 8), cy = rng.uniform(8, side - 8);
    const double reach = rng.uniform(0.5, 24);  // from sub-pixel slivers to large ones
    for (int k = 0; k < 3; ++k) {
      const double x = cx + rng.uniform(-reach, reach), y = cy + rng.uniform(-reach, reach);
      xy.push_back(float(std::floor(std::clamp(x, 0.0, double(side)) * 256) / 256));
      xy.push_back(float(std::floor(std::clamp(y, 0.0, double(side)) * 256) / 256));
      for (int c = 0; c < 3; ++c)
        rgba.push_back(std::uint8_t(1 + rng.below(255)));
      rgba.push_back(255);
    }
  }
  VertexArrays a;
  a.count = std::size_t(3 * n);
  a.positions = {xy.data(), 2, 0};
  a.colors8 = {rgba.data(), 4, 0};
  RenderState s = window_state(side, side);
  s.shade_model = shading;
  DrawCall call;
  call.count = a.count;

  auto gl = MesaRenderer::create(side, side);
  ASSERT_TRUE(gl.ok());
  gl->clear(kBackground);
  ASSERT_TRUE(gl->draw(s, a, call).ok());
  Framebuffer fb = make_framebuffer(side, side);
  fb.clear_color(kBackground);
  Renderer renderer(2);
  ASSERT_TRUE(renderer.draw(fb, s, a, call).ok());
  const Comparison c = compare_images(gl->read_color(), fb.color());
  const std::string name =
      std::string(shading == ShadeModel::flat ? "flat" : "smooth") + "_seed" + std::to_string(seed);
  c.record(name);
  EXPECT_EQ(c.coverage_mismatch, 0u) << name << ": " << c.histogram();
  EXPECT_EQ(c.two + c.more, 0u) << name << ": " << c.histogram();
  if (seed == 1) {
    std::printf("rastrum vs llvmpipe, %s triangles: %s\n", name.c_str(), c.histogram().c_str());
  }
}

TEST(RastrumVsMesa, FlatTrianglesCoverTheSamePixels) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed)
    compare_random_triangles(ShadeModel::flat, seed);
}

TEST(RastrumVsMesa, SmoothTrianglesCoverTheSamePixelsWithinOneLevel) {
  for (std::uint64_t seed = 1; seed <= 8; ++seed)
    compare_random_triangles(ShadeModel::smooth, seed);
}

// Largest depth difference (24-bit units) over the pixels that are off every edge.
template <class EdgeTest>
std::uint32_t largest_depth_difference(const std::vector<std::uint32_t>& mesa,
                                       std::span<const std::uint32_t> mine, int w, int h,
                                       EdgeTest edge) {
  std::uint32_t worst = 0;
  for (int j = 0; j < h; ++j) {
    for (int i = 0; i < w; ++i) {
      if (edge(i, j)) continue;
      const std::size_t k = std::size_t(j) * std::size_t(w) + std::size_t(i);
      worst = std::max(worst, mesa[k] > mine[k] ? mesa[k] - mine[k] : mine[k] - mesa[k]);
    }
  }
  return worst;
}

// (b) The lit scene: all but a handful of pixels (0.1% of those covered, edges aside)
// within 1 level of llvmpipe, for one and two threads; depths within 2^-14 of the range.
TEST(RastrumVsMesa, LitSceneWithinOneLevelOfLlvmpipe) {
  auto mesa = render_lit_scene_with_mesa();
  ASSERT_TRUE(mesa.ok()) << mesa.error().message;
  LitScene scene;
  Framebuffer fb = make_framebuffer(kLitSide, kLitSide);
  for (int threads : {1, 2}) {
    Renderer renderer(threads);
    fb.clear_color(kBackground);
    fb.clear_depth(1.0);
    ASSERT_TRUE(
        renderer.draw(fb, scene.sphere_state, scene.sphere.view(), scene.sphere.call()).ok());
    ASSERT_TRUE(renderer.draw(fb, scene.ring_state, scene.ring.view(), scene.ring.call()).ok());
    const auto edges = depth_edges(mesa->color, mesa->depth);
    const Comparison c = compare_images(mesa->color, fb.color(), edges);
    const std::string name = "lit_t" + std::to_string(threads);
    c.record(name);
    const std::uint32_t depth_diff =
        largest_depth_difference(mesa->depth, fb.depth(), kLitSide, kLitSide, edges);
    RecordProperty(name + "_largest_depth_difference", std::to_string(depth_diff));
    std::printf("rastrum (%d thread(s)) vs llvmpipe, lit scene: %s; depth differs by <= %u\n",
                threads, c.histogram().c_str(), depth_diff);
    EXPECT_GT(c.covered, 20000u) << c.histogram();
    EXPECT_LE(double(c.more_off_edges), 0.001 * double(c.covered)) << c.histogram();
    // llvmpipe interpolates depth in single precision: some hundreds of units of 2^24.
    EXPECT_LE(depth_diff, 1024u);
  }
}

// More of the state: per-vertex float colours through colour material (ambient and
// diffuse, front only), GL_NORMALIZE under a non-uniform scale, flat shading of lit
// vertices (the provoking vertex's colour), clockwise front faces with front faces
// culled, two user clip planes, an attenuated local light with a local viewer.
TEST(RastrumVsMesa, ColourMaterialFlatShadingAndCullingAgreeWithLlvmpipe) {
  MeshArrays ring = torus(0.45, 1.3, 32, 48);
  std::vector<float> colors;
  for (std::size_t v = 0; v < ring.positions.size() / 3; ++v) {
    const float x = ring.positions[3 * v], y = ring.positions[3 * v + 1];
    colors.insert(colors.end(), {0.5f + 0.35f * x / 1.75f, 0.5f + 0.35f * y / 1.75f, 0.6f, 1});
  }
  VertexArrays arrays = ring.view();
  arrays.colors = {colors.data(), 4, 0};
  RenderState s;
  s.set_viewport_to(kLitSide, kLitSide);
  s.projection = must(glu_perspective(40, 1, 2, 12));
  s.modelview =
      gl_translate(0.2, -0.1, -6) * must(gl_rotate(55, 1, 0.2, 0)) * gl_scale(1.3, 0.8, 1.0);
  s.lighting = true;
  s.normalize = true;
  s.depth_test = true;
  s.depth_func = CompareFunc::lequal;
  s.shade_model = ShadeModel::flat;
  s.cull = true;
  s.cull_faces = Faces::front;
  s.front_face = FrontFace::cw;
  s.light.color_material = true;
  s.light.color_material_faces = Faces::front;
  s.light.color_material_mode = ColorMaterialMode::ambient_and_diffuse;
  s.light.lights[0].enabled = true;
  s.light.lights[0].position = {0.3, 0.6, 1, 0};
  s.light.lights[1].enabled = true;
  s.light.lights[1].position = {2, 2, -3, 1};
  s.light.lights[1].diffuse = {0.5f, 0.4f, 0.3f, 1};
  s.light.lights[1].specular = {0.5f, 0.5f, 0.5f, 1};
  s.light.lights[1].linear_attenuation = 0.1;
  s.light.front.specular = {0.6f, 0.6f, 0.6f, 1};
  s.light.front.shininess = 20;
  s.light.model.local_viewer = true;
  s.clip_planes[0] = eye_plane({1, 0, 0, 1.2}, s.modelview);
  s.clip_planes[3] = eye_plane({0.2, -1, 0, 1.1}, s.modelview);

  auto gl = MesaRenderer::create(kLitSide, kLitSide);
  ASSERT_TRUE(gl.ok());
  gl->clear(kBackground);
  ASSERT_TRUE(gl->draw(s, arrays, ring.call()).ok());
  const Image mesa = gl->read_color();
  const std::vector<std::uint32_t> mesa_depth = gl->read_depth();
  Framebuffer fb = make_framebuffer(kLitSide, kLitSide);
  fb.clear_color(kBackground);
  fb.clear_depth(1.0);
  Renderer renderer(2);
  ASSERT_TRUE(renderer.draw(fb, s, arrays, ring.call()).ok());
  const Comparison c = compare_images(mesa, fb.color(), depth_edges(mesa, mesa_depth));
  c.record("colour_material");
  std::printf("rastrum vs llvmpipe, colour material scene: %s\n", c.histogram().c_str());
  EXPECT_GT(c.covered, 9000u) << c.histogram();
  EXPECT_LE(double(c.more_off_edges), 0.001 * double(c.covered)) << c.histogram();
}

}  // namespace
}  // namespace rastrum::render3d

int main(int argc, char** argv) {
  // llvmpipe with one rasterizer thread: the reference renders the same bytes every run.
  // Mesa reads this when the first context is made.
  setenv("LP_NUM_THREADS", "1", 1);
  if (argc == 3 && std::strcmp(argv[1], "--mesa-lit-scene") == 0) {
    if (auto gl = rastrum::test_support::MesaRenderer::create(1, 1)) {
      std::printf("child renderer: %s\n", gl->renderer_name().c_str());
    }
    auto frame = rastrum::render3d::render_lit_scene_with_mesa();
    if (!frame) {
      std::fprintf(stderr, "%s\n", frame.error().message.c_str());
      return 1;
    }
    return rastrum::render3d::write_frame(argv[2], frame->color) ? 0 : 1;
  }
  ::testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
