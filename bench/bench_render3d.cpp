// W1 (small triangles), W2 (fill rate) and W3 (lit sphere) through render3d's pipeline and
// through Mesa's software OpenGL (OSMesa), as workloads.md defines them: GL coordinates
// (glOrtho(0, 1024, 0, 1024, -1, 1) for W1 and W2, so the workloads' continuous
// coordinates go in unchanged), one glDrawArrays or glDrawElements per frame, glFinish.
//
// Mesa reads its driver (GALLIUM_DRIVER) and llvmpipe's thread count (LP_NUM_THREADS) once
// per process, so every Mesa configuration runs in a child process: this binary again,
// started as `rastrum_bench --mesa-child WORKLOAD arrays|vbo` with the environment of the
// configuration. The child sets up the workload (untimed), then renders one frame each
// time the parent asks over a pipe; the parent times the round trips with the harness, so
// Mesa's figures sit in the same table as rastrum's. A round trip adds some microseconds
// to frames of milliseconds.
//
// Checks: every drawing's image is compared with Mesa llvmpipe's (one thread, client
// arrays), rendered once by a child of its own.

#include <algorithm>
#include <array>
#include <cerrno>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "child_process.hpp"
#include "harness.hpp"
#include "rastrum/core/image.hpp"
#include "rastrum/render3d/pipeline.hpp"
#include "rastrum/render3d/transform3d.hpp"
#include "rastrum_target.hpp"
#include "workloads.hpp"

#ifdef RASTRUM_HAVE_MESA
#include "support/mesa_reference.hpp"
#endif

namespace rastrum_bench {

#if defined(RASTRUM_HAVE_MESA) || defined(RASTRUM_RENDER3D_HAS_PIPELINE)
namespace {

namespace r3 = rastrum::render3d;

constexpr int kSide = kTargetSize;

enum class Which { w1, w2, w3 };

[[maybe_unused]] const char* workload_name(Which w) {
  return w == Which::w1 ? "W1" : w == Which::w2 ? "W2" : "W3";
}
[[maybe_unused]] std::optional<Which> workload_from_name(const std::string& s) {
  if (s == "W1") return Which::w1;
  if (s == "W2") return Which::w2;
  if (s == "W3") return Which::w3;
  return std::nullopt;
}

rastrum::Mat4 checked(rastrum::Result<rastrum::Mat4> m) {
  if (!m) {
    std::fprintf(stderr, "rastrum_bench: %s\n", m.error().message.c_str());
    std::abort();
  }
  return *m;
}

// The smoke test's inputs: the first tenth of W1's and W2's triangles, a sphere of 100 x
// 51 (the same pixels, a hundredth of the triangles). Set before any scene is made.
bool g_small = false;

// A workload as GL takes it: arrays, the state, the draw call.
struct Scene {
  std::vector<float> positions;      // 2 floats per vertex (W1, W2) or 3 (W3)
  std::vector<std::uint8_t> colors;  // RGBA8 per vertex (W1, W2)
  std::vector<std::uint32_t> indices;
  r3::RenderState state;
  bool depth = false;

  r3::VertexArrays arrays() const {
    r3::VertexArrays a;
    if (colors.empty()) {
      a.count = positions.size() / 3;
      a.positions = {positions.data(), 3, 0};
      a.normals = {positions.data(), 3, 0};  // W3: normal = position on the unit sphere
    } else {
      a.count = positions.size() / 2;
      a.positions = {positions.data(), 2, 0};
      a.colors8 = {colors.data(), 4, 0};
    }
    return a;
  }
  r3::DrawCall call() const {
    r3::DrawCall c;
    c.mode = r3::Primitive::triangles;
    c.count = indices.empty() ? arrays().count : indices.size();
    c.indices = indices;
    return c;
  }
};

// W1 and W2: 2 floats per vertex, the triangle's colour replicated on its three vertices,
// GL_FLAT, no depth test.
Scene triangles_scene(const std::vector<Triangle>& tris) {
  Scene s;
  for (const Triangle& t : tris) {
    for (const Pt& p : t.v) {
      s.positions.push_back(static_cast<float>(p.x));
      s.positions.push_back(static_cast<float>(p.y));
      s.colors.insert(s.colors.end(), {t.color.r, t.color.g, t.color.b, 255});
    }
  }
  s.state.set_viewport_to(kSide, kSide);
  s.state.projection = checked(r3::gl_ortho(0, kSide, 0, kSide, -1, 1));
  s.state.shade_model = r3::ShadeModel::flat;
  return s;
}

// W3's state, as workloads.md lists it.
Scene w3_scene() {
  Scene s;
  IndexedMesh mesh = g_small ? w3_sphere(100, 51) : w3_sphere();
  s.positions = std::move(mesh.positions);
  s.indices = std::move(mesh.indices);
  r3::RenderState& st = s.state;
  st.set_viewport_to(kSide, kSide);
  const double t = std::tan(22.5 * kPi / 180);
  st.projection = checked(r3::gl_frustum(-t, t, -t, t, 1, 10));
  st.modelview = r3::gl_translate(0, 0, -3) * checked(r3::gl_rotate(20, 1, 0, 0));
  st.lighting = true;
  st.shade_model = r3::ShadeModel::smooth;
  st.depth_test = true;
  st.depth_func = r3::CompareFunc::less;
  r3::LightingState& l = st.light;
  // Lights set under an identity modelview: the positions are eye coordinates as given.
  l.lights[0].enabled = true;
  l.lights[0].position = {1, 1, 1, 0};
  l.lights[0].ambient = {0, 0, 0, 1};
  l.lights[0].diffuse = {0.8f, 0.8f, 0.8f, 1};
  l.lights[0].specular = {1, 1, 1, 1};
  l.lights[1].enabled = true;
  l.lights[1].position = {-1, 0.5, 0.5, 0};
  l.lights[1].ambient = {0, 0, 0, 1};
  l.lights[1].diffuse = {0.3f, 0.3f, 0.6f, 1};
  l.lights[1].specular = {0.5f, 0.5f, 0.5f, 1};
  r3::Material m;
  m.ambient = {0.2f, 0.2f, 0.2f, 1};
  m.diffuse = {0.8f, 0.3f, 0.3f, 1};
  m.specular = {1, 1, 1, 1};
  m.shininess = 32;
  l.front = m;
  l.back = m;
  s.depth = true;
  return s;
}

std::vector<Triangle> first_tenth(std::vector<Triangle> t) {
  if (g_small) t.resize(t.size() / 10);
  return t;
}

// Each made on first use only: a child process needs one of them.
const Scene& scene(Which w) {
  if (w == Which::w1) {
    static const Scene s = triangles_scene(first_tenth(w1_triangles()));
    return s;
  }
  if (w == Which::w2) {
    static const Scene s = triangles_scene(first_tenth(w2_triangles()));
    return s;
  }
  static const Scene s = w3_scene();
  return s;
}
double triangle_count(Which w) {
  const double n = w == Which::w1 ? kW1Count : w == Which::w2 ? kW2Count : kW3Triangles;
  return g_small ? (w == Which::w3 ? n / 100 : n / 10) : n;
}

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[256];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

// ---------------------------------------------------------------------------------------
// Images compared with llvmpipe's.

struct Difference {
  std::int64_t coverage = 0;  // this image's coverage minus the reference's
  std::uint64_t off_by_more_than_one = 0;
};

Difference compare(const rastrum::Image& reference, const rastrum::Image& image) {
  Difference d;
  const auto a = reference.pixels(), b = image.pixels();
  for (std::size_t k = 0; k < a.size() && k < b.size(); ++k) {
    const rastrum::Rgba8 p = a[k], q = b[k];
    d.coverage += std::int64_t((q.r | q.g | q.b) != 0) - std::int64_t((p.r | p.g | p.b) != 0);
    const int diff = std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
    d.off_by_more_than_one += diff > 1;
  }
  return d;
}

// How far a drawing may be from llvmpipe's. W1 and W2 draw opaque flat colours, so a pixel
// differs only where the two rasterizers give its centre to different triangles: Mesa
// snaps vertices to 1/256 pixel, rastrum does not. W3's lit colours may differ by a level.
struct Tolerance {
  std::int64_t coverage;
  std::uint64_t pixels;
};
Tolerance tolerance(Which w) {
  switch (w) {
    case Which::w1:
      return {64, 4000};
    case Which::w2:
      return {16, 2000};
    case Which::w3:
      return {64, 1000};
  }
  return {0, 0};
}

[[maybe_unused]] std::string judge(Which w, const rastrum::Image* reference,
                                   const rastrum::Image& image, Difference* out) {
  if (!reference) return "no llvmpipe image to compare with (its child process failed)";
  const Difference d = compare(*reference, image);
  if (out) *out = d;
  const Tolerance t = tolerance(w);
  if (std::abs(d.coverage) > t.coverage || d.off_by_more_than_one > t.pixels) {
    return format(
               "differs from llvmpipe: coverage by %.0f pixels (at most %.0f allowed), %.0f pixels "
               "by more than one level",
               double(d.coverage), double(t.coverage), double(d.off_by_more_than_one)) +
           format(" (at most %.0f allowed)", double(t.pixels));
  }
  return {};
}

#ifdef RASTRUM_HAVE_MESA
const rastrum::Image* llvmpipe_reference(Which w);
#endif

#ifdef RASTRUM_HAVE_MESA
// ---------------------------------------------------------------------------------------
// Mesa in child processes.

struct MesaConfig {
  std::string library;  // the benchmark's name for it
  std::string driver;   // GALLIUM_DRIVER
  int threads = 0;      // LP_NUM_THREADS (llvmpipe only)
  bool vbo = false;
};

// One Mesa configuration in a child process (this binary again), rendering one workload.
class MesaChild : public FrameChild {
 public:
  MesaChild(Which w, const MesaConfig& config)
      : FrameChild({"/proc/self/exe", "--mesa-child", workload_name(w),
                    config.vbo ? "vbo" : "arrays", g_small ? "small" : "full"},
                   {"GALLIUM_DRIVER", "LP_NUM_THREADS"}, environment(config), kSide, kSide) {}

 private:
  static std::vector<std::string> environment(const MesaConfig& config) {
    std::vector<std::string> env = {"GALLIUM_DRIVER=" + config.driver};
    if (config.threads > 0) env.push_back("LP_NUM_THREADS=" + std::to_string(config.threads));
    return env;
  }
};

const MesaConfig& reference_config() {
  static const MesaConfig c{"mesa-llvmpipe-t1", "llvmpipe", 1, false};
  return c;
}

class MesaDrawing : public Drawing {
 public:
  MesaDrawing(Which w, const MesaConfig& config) : which_(w), child_(w, config) {
    static std::map<std::string, bool> announced;
    if (child_.error().empty() && !announced[config.library]) {
      announced[config.library] = true;
      std::printf("%s: GL_RENDERER \"%s\"\n", config.library.c_str(), child_.renderer().c_str());
    }
  }
  void run() override { child_.frame(); }
  // The harness asks for the coverage first, then the counters, then the check.
  std::uint64_t coverage() const override {
    image_ = child_.image();
    if (!image_) return 0;
    verdict_ = judge(which_, llvmpipe_reference(which_), *image_, &difference_);
    return count_set(*image_);
  }
  std::string check() const override {
    if (!child_.error().empty()) return "Mesa: " + child_.error();
    return verdict_;
  }
  std::vector<std::pair<std::string, double>> extra_counters() override {
    return {{"coverage_vs_llvmpipe", double(difference_.coverage)},
            {"pixels_off_llvmpipe", double(difference_.off_by_more_than_one)},
            {kCpuInChildCounter, 1}};
  }

 private:
  Which which_;
  mutable MesaChild child_;
  mutable std::optional<rastrum::Image> image_;
  mutable Difference difference_;
  mutable std::string verdict_;
};

// The child's side: set up the workload, then answer the parent's requests.
int serve_mesa(Which w, bool vbo) {
  using rastrum::test_support::MesaBuffers;
  using rastrum::test_support::MesaRenderer;
  const Scene& s = scene(w);
  std::optional<MesaRenderer> gl;
  std::optional<MesaBuffers> buffers;
  r3::DrawCall call = s.call();
  const auto frame = [&]() -> std::string {
    gl->clear({0, 0, 0, 255}, 1.0);
    rastrum::Status st = buffers ? gl->submit(*buffers, call) : gl->submit(s.arrays(), call);
    gl->finish();
    return st ? std::string() : st.message();
  };
  const auto setup = [&]() -> std::string {
    auto made = MesaRenderer::create(kSide, kSide);
    if (!made) return made.error().message;
    gl.emplace(std::move(made).value());
    if (rastrum::Status st = gl->set_state(s.state); !st) return st.message();
    if (vbo) {
      auto b = gl->upload(s.arrays(), s.indices);
      if (!b) return b.error().message;
      buffers = std::move(b).value();
      call.indices = {};
    }
    // One frame untimed: llvmpipe compiles its shaders on the first draw.
    return frame();
  };
  const auto pixels = [&] {
    const rastrum::Image img = gl->read_color();
    const auto bytes = std::as_bytes(img.pixels());
    std::vector<std::uint8_t> out(bytes.size());
    std::memcpy(out.data(), bytes.data(), bytes.size());
    return out;
  };
  // The renderer's name is known only after set-up: serve_frames sends it then.
  std::string name;
  return serve_frames(
      name,
      [&] {
        std::string e = setup();
        if (e.empty()) name = gl->renderer_name();
        return e;
      },
      frame, pixels);
}

const rastrum::Image* llvmpipe_reference(Which w) {
  static std::map<Which, std::optional<rastrum::Image>> made;
  auto it = made.find(w);
  if (it == made.end()) {
    MesaChild child(w, reference_config());
    std::optional<rastrum::Image> img;
    if (child.frame()) img = child.image();
    it = made.emplace(w, std::move(img)).first;
  }
  return it->second ? &*it->second : nullptr;
}
#endif

#ifdef RASTRUM_RENDER3D_HAS_PIPELINE
// ---------------------------------------------------------------------------------------
// rastrum

class RastrumDrawing : public Drawing {
 public:
  RastrumDrawing(Which w, int threads, bool vbo)
      : which_(w), renderer_(threads), target_(make_target()), call_(scene(w).call()) {
    const Scene& s = scene(w);
    arrays_ = s.arrays();
    if (vbo) {
      auto b = r3::VertexBuffer::create(arrays_);
      if (!b) {
        error_ = b.error().message;
      } else {
        buffer_ = std::move(b).value();
        arrays_ = buffer_->arrays();
      }
    }
    run();  // untimed, as Mesa's first frame: threads started, buffers touched
  }
  void run() override {
    target_.clear_color({0, 0, 0, 255});
    if (scene(which_).depth) target_.clear_depth(1.0);
    if (rastrum::Status st = renderer_.draw(target_, scene(which_).state, arrays_, call_); !st) {
      error_ = st.message();
    }
  }
  // The harness asks for the coverage first, then the counters, then the check.
  std::uint64_t coverage() const override {
#ifdef RASTRUM_HAVE_MESA
    verdict_ = judge(which_, llvmpipe_reference(which_), target_.color(), &difference_);
#endif
    return count_set(target_.color());
  }
  std::string check() const override {
    if (!error_.empty()) return "rastrum: " + error_;
    return verdict_;
  }
  std::vector<std::pair<std::string, double>> extra_counters() override {
    const r3::DrawStats& st = renderer_.last_stats();
    return {{"coverage_vs_llvmpipe", double(difference_.coverage)},
            {"pixels_off_llvmpipe", double(difference_.off_by_more_than_one)},
            {"fragments", double(st.fragments)},
            {"clipped", double(st.clipped)}};
  }

 private:
  static r3::Framebuffer make_target() {
    auto fb = r3::Framebuffer::create(kSide, kSide);
    if (!fb) {
      std::fprintf(stderr, "rastrum_bench: %s\n", fb.error().message.c_str());
      std::abort();
    }
    return std::move(fb).value();
  }
  Which which_;
  r3::Renderer renderer_;
  r3::Framebuffer target_;
  r3::VertexArrays arrays_;
  std::optional<r3::VertexBuffer> buffer_;
  r3::DrawCall call_;
  std::string error_;
  mutable Difference difference_;
  mutable std::string verdict_;
};
#endif

// ---------------------------------------------------------------------------------------
// The workloads' metrics and sanity bounds on coverage.

// Coverage below `min_fraction` of the target (or, for W3, away from the definition's
// ~600,000 pixels) means a drawing went wrong.
Workload make_workload(Which w) {
  Workload x;
  const double n = triangle_count(w);
  if (w == Which::w1) {
    x.id = "W1_3d";
    x.title = "W1 3D";
    x.metrics = {{"Mtri/s", n * 1e-6, true}};
  } else if (w == Which::w2) {
    x.id = "W2_3d";
    x.title = "W2 3D";
    x.metrics = {{"Mpixel/s", n * kW2Area * 1e-6, true}};
  } else {
    x.id = "W3_lit";
    x.title = "W3 lit";
    x.metrics = {{"frames/s", 1, true}, {"Mtri/s", n * 1e-6, true}};
  }
  // W1: the triangles' centres keep 16 pixels from the border, 5.8% of the target stays
  // black (38% set in the smoke test's tenth); W2: 93% set (83% with a tenth).
  const double min_fraction = w == Which::w1 ? (g_small ? 0.35 : 0.9) : (g_small ? 0.75 : 0.9);
  x.check = [w, min_fraction](const std::string&, std::uint64_t coverage) -> std::string {
    if (w == Which::w3) {
      if (coverage < 550'000 || coverage > 650'000) {
        return format("%.0f pixels set, expected about 600,000", double(coverage));
      }
      return {};
    }
    if (double(coverage) < min_fraction * kSide * kSide) {
      return format("only %.0f pixels set", double(coverage));
    }
    return {};
  };
  return x;
}

const Workload& workload(Which w) {
  static const Workload w1 = make_workload(Which::w1);
  static const Workload w2 = make_workload(Which::w2);
  static const Workload w3 = make_workload(Which::w3);
  return w == Which::w1 ? w1 : w == Which::w2 ? w2 : w3;
}

}  // namespace
#endif

void register_render3d_cases() {
#if defined(RASTRUM_HAVE_MESA) || defined(RASTRUM_RENDER3D_HAS_PIPELINE)
  g_small = smoke_mode();
  for (Which w : {Which::w1, Which::w2, Which::w3}) {
    const Workload& wl = workload(w);
#ifdef RASTRUM_RENDER3D_HAS_PIPELINE
    add_case(wl, "rastrum", [w] { return std::make_unique<RastrumDrawing>(w, 2, false); });
    add_case(wl, "rastrum-t1", [w] { return std::make_unique<RastrumDrawing>(w, 1, false); });
    add_case(wl, "rastrum-vbo", [w] { return std::make_unique<RastrumDrawing>(w, 2, true); });
    add_case(wl, "rastrum-t1-vbo", [w] { return std::make_unique<RastrumDrawing>(w, 1, true); });
#endif
#ifdef RASTRUM_HAVE_MESA
    static const std::vector<MesaConfig> configs = {{"mesa-llvmpipe-t1", "llvmpipe", 1, false},
                                                    {"mesa-llvmpipe-t2", "llvmpipe", 2, false},
                                                    {"mesa-softpipe", "softpipe", 0, false},
                                                    {"mesa-llvmpipe-t1-vbo", "llvmpipe", 1, true},
                                                    {"mesa-llvmpipe-t2-vbo", "llvmpipe", 2, true},
                                                    {"mesa-softpipe-vbo", "softpipe", 0, true}};
    for (const MesaConfig& c : configs) {
      // The smoke test starts fewer processes: both drivers, both sources, two of them.
      if (g_small && c.library != "mesa-llvmpipe-t2" && c.library != "mesa-softpipe-vbo") {
        continue;
      }
      add_case(wl, c.library, [w, &c] { return std::make_unique<MesaDrawing>(w, c); });
    }
#endif
  }
#endif
#ifdef RASTRUM_HAVE_MESA
  note_anchor(
      "Mesa (OSMesa) anchor: W1, W2, W3 in child processes (llvmpipe 1 and 2 threads, "
      "softpipe; client arrays and buffer objects)");
#else
  note_anchor("Mesa (OSMesa) anchor: not built (libosmesa6-dev missing or switched off)");
#endif
#ifndef RASTRUM_RENDER3D_HAS_PIPELINE
  note_anchor("render3d: the pipeline is not in the build, so W1, W2, W3 run through Mesa only");
#endif
}

int run_as_child(int argc, char** argv) {
  if (argc < 2 || std::strcmp(argv[1], "--mesa-child") != 0) return -1;
#ifdef RASTRUM_HAVE_MESA
  if (argc == 5) {
    if (const auto w = workload_from_name(argv[2])) {
      g_small = std::strcmp(argv[4], "small") == 0;
      return serve_mesa(*w, std::strcmp(argv[3], "vbo") == 0);
    }
  }
  std::fprintf(stderr, "rastrum_bench --mesa-child: expected W1|W2|W3 arrays|vbo full|small\n");
#else
  std::fprintf(stderr, "rastrum_bench: built without the Mesa anchor\n");
#endif
  return 2;
}

}  // namespace rastrum_bench
