// The side-by-side harness: every workload is registered once per library that draws it
// (rastrum and the anchors), each as one Google Benchmark named "<workload>/<library>".
// The harness times them, sets the workload's metrics and the coverage as counters,
// checks every drawing for sanity, and prints rastrum's ratio to each anchor at the end.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace rastrum_bench {

// One workload drawn by one library. Set up once (untimed: inputs converted to the
// library's own types, targets allocated), then run() many times.
class Drawing {
 public:
  virtual ~Drawing() = default;
  // The timed part: clear the target to black, draw the whole workload.
  virtual void run() = 0;
  // Pixels that are not black after the last run().
  virtual std::uint64_t coverage() const = 0;
  // Library-specific checks of the last run(); empty when sane, else what is wrong.
  virtual std::string check() const { return {}; }
  // Extra counters (name, value) reported with the benchmark, e.g. rastrum's scan stats.
  virtual std::vector<std::pair<std::string, double>> extra_counters() { return {}; }
};

// A metric of a workload: `per_run / seconds` when `rate`, else milliseconds per run.
struct Metric {
  std::string name;  // counter name, e.g. "Mlines/s"
  double per_run = 0;
  bool rate = true;
};

struct Workload {
  std::string id;     // "W5_lines": the first part of the benchmark names
  std::string title;  // "W5 lines": used in the ratio table
  // metrics[0] is the headline metric that ratios are computed from.
  std::vector<Metric> metrics;
  // Checks the coverage of `library`'s drawing; empty when sane.
  std::function<std::string(const std::string& library, std::uint64_t coverage)> check;
  // Goals: (anchor, ratio that rastrum should reach against it).
  std::vector<std::pair<std::string, double>> goals;
  // Reference figure printed beside the coverage line (0: none), e.g. the polygon's area.
  double reference_coverage = 0;
};

struct Case {
  const Workload* workload = nullptr;
  std::string library;
  std::function<std::unique_ptr<Drawing>()> make;
  std::unique_ptr<Drawing> drawing;  // made on first use, kept for every repetition
};

// Registers a drawing of `workload` (which must outlive the run) by `library`.
void add_case(const Workload& workload, std::string library,
              std::function<std::unique_ptr<Drawing>()> make);
// An extra counter (value 1) of drawings that a child process renders: the time spent
// there is not this process's CPU time, so the busy-machine warning leaves them out.
inline constexpr const char* kCpuInChildCounter = "cpu_in_child";
// True under --smoke: workloads may register smaller inputs to stay fast.
bool smoke_mode();
// A line for the output about an anchor that the build has or lacks.
void note_anchor(std::string line);

// Defined by the files that hold the workloads' drawings; each called once by main().
void register_raster_cases();
void register_half_space_cases();
void register_fill_cases();
void register_clip_line_cases();
void register_clip_polygon_cases();
void register_color_cases();
void register_dither_cases();
void register_fractal_cases();
void register_render3d_cases();
void register_gl_cases();
// Skinning (bench_skinning.cpp): plain benchmarks, not drawings; the summary prints each
// one's vertices per second and its ratio to the glm anchor, false when a check failed.
void register_skinning_cases();
bool print_skinning_summary();
// When this process was started as a child of the benchmark (`--mesa-child ...`, by
// bench_render3d.cpp), serves the parent and returns the exit status; else returns -1.
int run_as_child(int argc, char** argv);

}  // namespace rastrum_bench
