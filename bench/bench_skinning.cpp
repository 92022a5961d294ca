// Skeletal skinning: a tube of 100,000 vertices (1000 rings of 100) along a chain of 64
// joints, four influences per vertex (cubic B-spline weights over the nearest joints), the
// joints bent and twisted a little each. Skinned vertices per second for rastrum's fast
// path (linear blending and dual quaternions, 1 and 2 threads), its double-precision
// reference, and the anchor: the linear blend skinning a user would write with glm (one
// glm::mat4 per joint, the weighted sum of four matrices per vertex, applied to the
// position and the normal).
//
// The rest mesh holds positions and normals only, so every variant writes the same bytes.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#define GLM_ENABLE_EXPERIMENTAL
#include <glm/gtc/quaternion.hpp>
#include <glm/gtx/dual_quaternion.hpp>

#include "harness.hpp"
#include "rastrum/anim/quaternion.hpp"
#include "rastrum/anim/skinning.hpp"
#include "rastrum/render3d/transform3d.hpp"

namespace rastrum_bench {
namespace {

using rastrum::Mat4;
namespace anim = rastrum::anim;
namespace r3 = rastrum::render3d;

constexpr int kJoints = 64;
constexpr int kRings = 1000;
constexpr int kSlices = 100;

struct SkinWorkload {
  r3::Mesh rest;
  anim::SkinWeights weights;
  std::vector<Mat4> skinning;
};

const SkinWorkload& workload() {
  static const SkinWorkload w = [] {
    SkinWorkload s;
    for (int i = 0; i < kRings; ++i) {
      const double x = (kJoints - 1) * double(i) / (kRings - 1);
      const int j = std::min(int(x), kJoints - 2);
      const double u = x - j;
      // Uniform cubic B-spline weights of joints j - 1 .. j + 2: positive, summing to one.
      const std::array<double, 4> b{(1 - u) * (1 - u) * (1 - u) / 6,
                                    (3 * u * u * u - 6 * u * u + 4) / 6,
                                    (-3 * u * u * u + 3 * u * u + 3 * u + 1) / 6, u * u * u / 6};
      std::array<std::uint16_t, 4> ids{};
      std::array<float, 4> ws{};
      for (int k = 0; k < 4; ++k) {
        ids[k] = static_cast<std::uint16_t>(std::clamp(j - 1 + k, 0, kJoints - 1));
        ws[k] = static_cast<float>(b[k]);
      }
      for (int k = 0; k < kSlices; ++k) {
        const double a = 2 * std::numbers::pi * k / kSlices;
        s.rest.positions.insert(s.rest.positions.end(),
                                {float(x), float(std::cos(a)), float(std::sin(a))});
        s.rest.normals.insert(s.rest.normals.end(), {0.0f, float(std::cos(a)), float(std::sin(a))});
        s.weights.joints.push_back(ids);
        s.weights.weights.push_back(ws);
      }
    }
    anim::Skeleton skeleton;
    std::vector<Mat4> bind_world, local;
    for (int j = 0; j < kJoints; ++j) {
      skeleton.parents.push_back(j - 1);
      bind_world.push_back(r3::translation({double(j), 0, 0}));
      const Mat4 bend = anim::to_matrix(anim::from_axis_angle(3, {0, 0, 1}) *
                                        anim::from_axis_angle(4, {1, 0, 0}));
      local.push_back(r3::translation({j == 0 ? 0.0 : 1.0, 0, 0}) * bend);
    }
    skeleton.inverse_bind = *anim::inverse_bind_matrices(bind_world);
    s.skinning = anim::skinning_matrices(skeleton, anim::joint_world_matrices(skeleton, local));
    (void)anim::prepare_weights(s.weights, s.rest.vertex_count(), kJoints);
    return s;
  }();
  return w;
}

// The rates of every repetition, by benchmark name, for the summary.
std::map<std::string, std::vector<double>>& rates() {
  static std::map<std::string, std::vector<double>> r;
  return r;
}

// The same per second of processor time, all threads together (the wall clock counts time
// the process waited for a busy machine; this does not).
std::map<std::string, std::vector<double>>& cpu_rates() {
  static std::map<std::string, std::vector<double>> r;
  return r;
}

std::vector<std::string>& failures() {
  static std::vector<std::string> f;
  return f;
}

template <class Skin>
void run_skin(benchmark::State& state, const std::string& name, Skin skin) {
  const SkinWorkload& w = workload();
  r3::Mesh out;
  skin(w, out);  // sizes the output once
  timespec cpu0{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu0);
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    skin(w, out);
    benchmark::DoNotOptimize(out.positions.data());
    benchmark::ClobberMemory();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  timespec cpu1{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &cpu1);
  const double cpu_seconds =
      double(cpu1.tv_sec - cpu0.tv_sec) + 1e-9 * double(cpu1.tv_nsec - cpu0.tv_nsec);
  const double vertices = double(w.rest.vertex_count()) * double(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(vertices));
  state.counters["Mverts_per_s"] = vertices / seconds * 1e-6;
  rates()[name].push_back(vertices / seconds);
  cpu_rates()[name].push_back(vertices / cpu_seconds);
  // Sanity: the tube's far end has moved, and nothing is NaN.
  const float last = out.positions[out.positions.size() - 3];
  if (!std::isfinite(last) || std::abs(last - (kJoints - 1)) < 1e-3f) {
    failures().push_back(name + ": the skinned tube did not move");
    state.SkipWithError("skinned tube did not move");
  }
}

void fast(benchmark::State& state, anim::SkinningMethod method, int threads, std::string name) {
  run_skin(state, name, [&](const SkinWorkload& w, r3::Mesh& out) {
    (void)anim::skin_mesh(w.rest, w.weights, w.skinning, out, {method, threads});
  });
}

void reference(benchmark::State& state, anim::SkinningMethod method, std::string name) {
  run_skin(state, name, [&](const SkinWorkload& w, r3::Mesh& out) {
    (void)anim::skin_reference(w.rest, w.weights, w.skinning, out, method);
  });
}

void store(r3::Mesh& out, std::size_t v, glm::vec3 p, glm::vec3 n) {
  out.positions[3 * v] = p.x;
  out.positions[3 * v + 1] = p.y;
  out.positions[3 * v + 2] = p.z;
  out.normals[3 * v] = n.x;
  out.normals[3 * v + 1] = n.y;
  out.normals[3 * v + 2] = n.z;
}

// The anchor: glm, as straightforwardly as a user writes it.
void glm_linear(benchmark::State& state, std::string name) {
  std::vector<glm::mat4> joints;
  for (const Mat4& m : workload().skinning) {
    glm::mat4 g;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        g[c][r] = static_cast<float>(m.m[r][c]);
    joints.push_back(g);
  }
  run_skin(state, name, [&](const SkinWorkload& w, r3::Mesh& out) {
    const std::size_t n = w.rest.vertex_count();
    out.positions.resize(3 * n);
    out.normals.resize(3 * n);
    for (std::size_t v = 0; v < n; ++v) {
      const auto& ids = w.weights.joints[v];
      const auto& ws = w.weights.weights[v];
      const glm::mat4 m = ws[0] * joints[ids[0]] + ws[1] * joints[ids[1]] + ws[2] * joints[ids[2]] +
                          ws[3] * joints[ids[3]];
      const glm::vec4 p = m * glm::vec4(w.rest.positions[3 * v], w.rest.positions[3 * v + 1],
                                        w.rest.positions[3 * v + 2], 1.0f);
      const glm::vec3 nn =
          glm::normalize(glm::vec3(m * glm::vec4(w.rest.normals[3 * v], w.rest.normals[3 * v + 1],
                                                 w.rest.normals[3 * v + 2], 0.0f)));
      store(out, v, glm::vec3(p), nn);
    }
  });
}

// The dual-quaternion anchor: glm's dualquat per joint, blended per vertex with the
// hemisphere of the first joint, normalised, applied to the position and (its rotation) to
// the normal.
void glm_dual_quaternion(benchmark::State& state, std::string name) {
  std::vector<glm::dualquat> joints;
  for (const Mat4& m : workload().skinning) {
    glm::mat3 r;
    for (int row = 0; row < 3; ++row)
      for (int c = 0; c < 3; ++c)
        r[c][row] = static_cast<float>(m.m[row][c]);
    const glm::vec3 t(static_cast<float>(m.m[0][3]), static_cast<float>(m.m[1][3]),
                      static_cast<float>(m.m[2][3]));
    joints.emplace_back(glm::quat_cast(r), t);
  }
  run_skin(state, name, [&](const SkinWorkload& w, r3::Mesh& out) {
    const std::size_t n = w.rest.vertex_count();
    out.positions.resize(3 * n);
    out.normals.resize(3 * n);
    for (std::size_t v = 0; v < n; ++v) {
      const auto& ids = w.weights.joints[v];
      const auto& ws = w.weights.weights[v];
      const glm::dualquat& first = joints[ids[0]];
      glm::dualquat b = first * ws[0];
      for (int k = 1; k < 4; ++k) {
        const glm::dualquat& q = joints[ids[std::size_t(k)]];
        const float sign = glm::dot(first.real, q.real) < 0 ? -1.0f : 1.0f;
        b = b + q * (sign * ws[std::size_t(k)]);
      }
      b = glm::normalize(b);
      const glm::vec3 p = b * glm::vec3(w.rest.positions[3 * v], w.rest.positions[3 * v + 1],
                                        w.rest.positions[3 * v + 2]);
      const glm::vec3 nn =
          glm::normalize(b.real * glm::vec3(w.rest.normals[3 * v], w.rest.normals[3 * v + 1],
                                            w.rest.normals[3 * v + 2]));
      store(out, v, glm::vec3(p), nn);
    }
  });
}

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

}  // namespace

void register_skinning_cases() {
  using anim::SkinningMethod;
  auto add = [](const std::string& name, auto fn) {
    auto* b = benchmark::RegisterBenchmark(name.c_str(), fn);
    b->UseRealTime()->Unit(benchmark::kMillisecond);
    if (smoke_mode()) b->Iterations(1)->Repetitions(1);
  };
  struct Method {
    const char* tag;
    SkinningMethod method;
    void (*anchor)(benchmark::State&, std::string);
  };
  for (const Method& m : {Method{"lbs", SkinningMethod::linear_blend, glm_linear},
                          Method{"dqs", SkinningMethod::dual_quaternion, glm_dual_quaternion}}) {
    const std::string p = std::string("skin/") + m.tag + "/";
    for (int threads : {1, 2}) {
      const std::string name = p + "rastrum_fast_" + std::to_string(threads) + "t";
      add(name, [=](benchmark::State& s) { fast(s, m.method, threads, name); });
    }
    add(p + "rastrum_reference",
        [=](benchmark::State& s) { reference(s, m.method, p + "rastrum_reference"); });
    add(p + "glm", [=](benchmark::State& s) { m.anchor(s, p + "glm"); });
  }
}

bool print_skinning_summary() {
  if (rates().empty()) return true;
  // Each method against glm doing the same method.
  auto anchor_of = [](const std::string& name,
                      const std::map<std::string, std::vector<double>>& r) {
    const std::string key = name.substr(0, name.find('/', 5)) + "/glm";
    const auto it = r.find(key);
    return it == r.end() ? 0.0 : median(it->second);
  };
  std::printf("\nskinning (%d vertices, %d joints, 4 influences; medians%s):\n", kRings * kSlices,
              kJoints, smoke_mode() ? ", smoke mode: NOT a measurement" : "");
  std::printf("  %-28s %12s %10s %16s %10s\n", "", "Mverts/s", "vs glm", "Mverts/CPU-s", "vs glm");
  for (const auto& [name, r] : rates()) {
    const double m = median(r), c = median(cpu_rates()[name]);
    const double glm = anchor_of(name, rates()), glm_cpu = anchor_of(name, cpu_rates());
    std::printf("  %-28s %12.2f", name.c_str(), m * 1e-6);
    if (glm > 0) {
      std::printf(" %9.2fx", m / glm);
    } else {
      std::printf(" %10s", "-");
    }
    std::printf(" %16.2f", c * 1e-6);
    if (glm_cpu > 0) std::printf(" %9.2fx", c / glm_cpu);
    std::printf("\n");
  }
  for (const std::string& f : failures())
    std::fprintf(stderr, "skinning: %s\n", f.c_str());
  return failures().empty();
}

}  // namespace rastrum_bench
