// Gears, W1, W3 and two texturing workloads through the OpenGL 1.x C API: rastrum's librastrum-gl
// beside Mesa llvmpipe (OSMesa) at the same thread count. Both run the same program
// (gl_frames/gl_frames.cpp, built twice) in child processes, so the two GL libraries never
// share a process and both pay the same round trip per frame.
//
// Each workload is registered once per thread count, so that the ratio table sets rastrum
// with n threads against llvmpipe with n threads.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "child_process.hpp"
#include "harness.hpp"
#include "workloads.hpp"

namespace rastrum_bench {

#ifdef RASTRUM_GL_FRAMES
namespace {

struct GlWorkload {
  std::string name;  // the frames program's workload argument
  Workload workload;
  int threads = 1;
};

// a + b without GCC 12's false -Wrestrict warning on literal + std::string.
std::string join(std::string a, const std::string& b) {
  return a.append(b);
}

int side_of(const std::string& name) {
  return name == "gears" && smoke_mode() ? 256 : kTargetSize;
}

std::uint64_t count_set(const rastrum::Image& img) {
  std::uint64_t n = 0;
  for (const rastrum::Rgba8 p : img.pixels())
    n += (p.r | p.g | p.b) != 0;
  return n;
}

class GlFramesDrawing : public Drawing {
 public:
  GlFramesDrawing(const std::string& exe, const std::string& name, int threads)
      : side_(side_of(name)),
        child_(args(exe, name, threads), {"LP_NUM_THREADS", "GALLIUM_DRIVER"},
               {"LP_NUM_THREADS=" + std::to_string(threads), "GALLIUM_DRIVER=llvmpipe"}, side_,
               side_) {}
  void run() override { child_.frame(); }
  std::uint64_t coverage() const override {
    image_ = child_.image();
    return image_ ? count_set(*image_) : 0;
  }
  std::string check() const override {
    return child_.error().empty() ? std::string() : join("GL frames: ", child_.error());
  }
  std::vector<std::pair<std::string, double>> extra_counters() override {
    return {{kCpuInChildCounter, 1}};
  }
  const std::string& renderer() const { return child_.renderer(); }

 private:
  static std::vector<std::string> args(const std::string& exe, const std::string& name,
                                       int threads) {
    std::vector<std::string> a = {exe, name, std::to_string(threads)};
    if (smoke_mode()) a.push_back("small");
    return a;
  }
  int side_;
  mutable FrameChild child_;
  mutable std::optional<rastrum::Image> image_;
};

std::vector<GlWorkload>& gl_workloads() {
  static std::vector<GlWorkload> all = [] {
    std::vector<GlWorkload> out;
    for (int threads : {1, 2}) {
      const std::string t = join("t", std::to_string(threads));
      const std::string llvmpipe = join("mesa-llvmpipe-", t);
      GlWorkload gears{"gears", {}, threads};
      gears.workload.id = join("GL_gears_", t);
      gears.workload.title = join("GL gears ", t);
      gears.workload.metrics = {{"frames/s", 1, true}};
      gears.workload.goals = {{llvmpipe, 3.0}};
      out.push_back(gears);
      const double w1_triangles = smoke_mode() ? kW1Count / 10 : kW1Count;
      GlWorkload w1{"w1", {}, threads};
      w1.workload.id = join("GL_W1_", t);
      w1.workload.title = join("GL W1 ", t);
      w1.workload.metrics = {{"Mtri/s", w1_triangles * 1e-6, true}};
      w1.workload.goals = {{llvmpipe, threads == 1 ? 6.0 : 2.0}};
      out.push_back(w1);
      GlWorkload w3{"w3", {}, threads};
      w3.workload.id = join("GL_W3_", t);
      w3.workload.title = join("GL W3 ", t);
      w3.workload.metrics = {{"frames/s", 1, true}};
      if (threads == 2) w3.workload.goals = {{llvmpipe, 2.0}};
      out.push_back(w3);
      // Texturing: full-window bilinear quads (pixels per second) and W3 textured.
      GlWorkload quads{"texquads", {}, threads};
      quads.workload.id = join("GL_texquads_", t);
      quads.workload.title = join("GL bilinear textured quads ", t);
      quads.workload.metrics = {
          {"Mpixel/s", 8.0 * double(kTargetSize) * double(kTargetSize) * 1e-6, true}};
      quads.workload.goals = {{llvmpipe, 1.0}};
      out.push_back(quads);
      GlWorkload lit{"texlit", {}, threads};
      lit.workload.id = join("GL_texlit_", t);
      lit.workload.title = join("GL textured lit W3 ", t);
      lit.workload.metrics = {{"frames/s", 1, true}};
      lit.workload.goals = {{llvmpipe, 1.0}};
      out.push_back(lit);
    }
    for (GlWorkload& w : out) {
      const bool gears_like = w.name == "gears";
      w.workload.check = [gears_like](const std::string&, std::uint64_t coverage) {
        // Gears cover about a quarter of their window, W1 and W3 more than 5%.
        const double side = gears_like && smoke_mode() ? 256 : kTargetSize;
        return double(coverage) < 0.05 * side * side ? std::string("too few pixels drawn")
                                                     : std::string();
      };
    }
    return out;
  }();
  return all;
}

}  // namespace
#endif

void register_gl_cases() {
#ifdef RASTRUM_GL_FRAMES
  for (const GlWorkload& w : gl_workloads()) {
    // The smoke test runs one thread count only.
    if (smoke_mode() && w.threads != 2) continue;
    const std::string name = w.name;
    const int threads = w.threads;
    add_case(w.workload, "rastrum", [name, threads] {
      return std::make_unique<GlFramesDrawing>(RASTRUM_GL_FRAMES, name, threads);
    });
#ifdef MESA_GL_FRAMES
    add_case(w.workload, join("mesa-llvmpipe-t", std::to_string(threads)), [name, threads] {
      return std::make_unique<GlFramesDrawing>(MESA_GL_FRAMES, name, threads);
    });
#endif
  }
#ifdef MESA_GL_FRAMES
  note_anchor(
      "GL API: gears, W1, W3, textured quads and textured W3 through librastrum-gl and Mesa "
      "llvmpipe (OSMesa), each "
      "in a child process, at 1 and 2 threads");
#else
  note_anchor("GL API: gears, W1, W3 through librastrum-gl only (OSMesa not found)");
#endif
#endif
}

}  // namespace rastrum_bench
