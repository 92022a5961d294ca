// rastrum_bench: the shared workloads (W1 to W8) through rastrum and the
// anchors, side by side in one process, then rastrum's ratio to each anchor.
//
//   rastrum_bench [--smoke] [Google Benchmark flags]
//
// --smoke (or RASTRUM_BENCH_SMOKE=1): every benchmark runs once, one iteration, and its
// drawing is checked; exit status 1 when a check fails. For CI (ctest: bench_smoke).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "harness.hpp"
#include "workloads.hpp"

namespace rastrum_bench {
namespace {

std::vector<std::unique_ptr<Case>>& cases() {
  static std::vector<std::unique_ptr<Case>> all;
  return all;
}
std::vector<std::string>& anchor_notes() {
  static std::vector<std::string> notes;
  return notes;
}

bool g_smoke = false;
std::vector<std::string> g_failures;

void run_case(benchmark::State& state, Case* c) {
  if (!c->drawing) c->drawing = c->make();
  Drawing& d = *c->drawing;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    d.run();
    benchmark::ClobberMemory();
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double iterations = static_cast<double>(state.iterations());
  // The metrics from wall-clock time, as the benchmark's real time (UseRealTime).
  for (const Metric& m : c->workload->metrics) {
    state.counters[m.name] = m.rate ? m.per_run * iterations / seconds : 1e3 * seconds / iterations;
  }
  const std::uint64_t coverage = d.coverage();
  state.counters["coverage"] = static_cast<double>(coverage);
  for (const auto& [name, value] : d.extra_counters())
    state.counters[name] = value;

  std::string problem = d.check();
  if (problem.empty() && c->workload->check) problem = c->workload->check(c->library, coverage);
  if (!problem.empty()) {
    const std::string msg = c->workload->id + "/" + c->library + ": " + problem;
    if (std::find(g_failures.begin(), g_failures.end(), msg) == g_failures.end()) {
      g_failures.push_back(msg);
    }
    state.SkipWithError(msg.c_str());
  }
}

// The console output, plus the median (or single) run of every benchmark kept for the
// ratio table.
class CollectingReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const Run& r : runs) {
      if (r.error_occurred) continue;
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "cv" &&
          r.aggregate_unit == benchmark::kPercentage) {
        // The coefficient of variation of the real time, as a fraction.
        results_[r.run_name.function_name].cv = r.real_accumulated_time;
        continue;
      }
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name != "median") continue;
      Result& out = results_[r.run_name.function_name];
      out.counters.clear();
      for (const auto& [name, counter] : r.counters)
        out.counters[name] = counter.value;
      out.real_over_cpu = r.GetAdjustedRealTime() / r.GetAdjustedCPUTime();
      // A drawing done by a child process leaves this one idle: no sign of a busy machine.
      if (out.counters.count(kCpuInChildCounter)) out.real_over_cpu = 1;
    }
  }
  struct Result {
    std::map<std::string, double> counters;
    double real_over_cpu = 1;  // > 1: the process waited for the CPU (or for I/O)
    double cv = 0;             // run-to-run variation of the repetitions' real times
  };
  double worst_real_over_cpu() const {
    double worst = 1;
    for (const auto& [name, r] : results_)
      worst = std::max(worst, r.real_over_cpu);
    return worst;
  }
  std::pair<std::string, double> worst_cv() const {
    std::pair<std::string, double> worst{"", 0};
    for (const auto& [name, r] : results_)
      if (r.cv > worst.second) worst = {name, r.cv};
    return worst;
  }
  const Result* find(const std::string& name) const {
    auto it = results_.find(name);
    return it == results_.end() ? nullptr : &it->second;
  }

 private:
  std::map<std::string, Result> results_;
};

std::string format_metrics(const Workload& w, const CollectingReporter::Result& r) {
  std::string s;
  char buf[64];
  for (std::size_t i = 0; i < w.metrics.size(); ++i) {
    std::snprintf(buf, sizeof buf, i == 0 ? "%.3g %s" : " (%.3g %s)",
                  r.counters.at(w.metrics[i].name), w.metrics[i].name.c_str());
    s += buf;
  }
  return s;
}

void print_ratio_table(const CollectingReporter& rep) {
  std::vector<const Workload*> workloads;
  for (const auto& c : cases()) {
    if (std::find(workloads.begin(), workloads.end(), c->workload) == workloads.end()) {
      workloads.push_back(c->workload);
    }
  }
  std::printf(
      "\nrastrum vs anchors (%s; same run; ratio = rastrum's speed / the anchor's, "
      ">1 means rastrum is faster)\n",
      g_smoke ? "smoke mode: one iteration each, NOT a measurement" : "medians of the repetitions");
  bool any_anchor = false;
  for (const auto& c : cases())
    any_anchor |= c->library != "rastrum";
  if (!any_anchor) std::printf("no anchor was built, so there are no ratios\n");
  for (const Workload* w : workloads) {
    const auto* mine = rep.find(w->id + "/rastrum");
    for (const auto& c : cases()) {
      if (c->workload != w || c->library == "rastrum") continue;
      const auto* theirs = rep.find(w->id + "/" + c->library);
      if (!mine && !theirs) continue;  // neither ran (--benchmark_filter)
      if (!mine || !theirs) {
        std::printf("%-12s rastrum vs %s: no result for %s (failed or filtered out)\n",
                    w->title.c_str(), c->library.c_str(), mine ? c->library.c_str() : "rastrum");
        continue;
      }
      const Metric& m = w->metrics.front();
      const double a = mine->counters.at(m.name), b = theirs->counters.at(m.name);
      const double ratio = m.rate ? a / b : b / a;
      std::string goal;
      for (const auto& [anchor, target] : w->goals) {
        if (anchor != c->library) continue;
        char buf[64];
        std::snprintf(buf, sizeof buf, "  (goal >= %.2fx: %s)", target,
                      ratio >= target ? "met" : "NOT met");
        goal = buf;
      }
      std::printf("%-12s rastrum %s, %s %s, ratio %.2fx%s\n", w->title.c_str(),
                  format_metrics(*w, *mine).c_str(), c->library.c_str(),
                  format_metrics(*w, *theirs).c_str(), ratio, goal.c_str());
    }
  }
  if (const double busy = rep.worst_real_over_cpu(); busy > 1.05) {
    std::printf(
        "WARNING: real time exceeded CPU time by up to %.0f%%: other processes had the "
        "CPU, so these ratios are unreliable; rerun on a quiet machine\n",
        100 * (busy - 1));
  }
  if (const auto [name, cv] = rep.worst_cv(); cv > 0.10) {
    std::printf(
        "WARNING: the repetitions of %s vary by %.0f%% (coefficient of variation): "
        "something else used the machine, so these ratios are unreliable; rerun on a "
        "quiet machine\n",
        name.c_str(), 100 * cv);
  }
  std::printf("\ncoverage (pixels not black after the run; sampling rules differ):\n");
  for (const Workload* w : workloads) {
    std::string line = w->title + ":";
    bool any = false;
    for (const auto& c : cases())
      any |= c->workload == w && rep.find(w->id + "/" + c->library);
    if (!any) continue;
    for (const auto& c : cases()) {
      if (c->workload != w) continue;
      const auto* r = rep.find(w->id + "/" + c->library);
      char buf[96];
      if (r) {
        std::snprintf(buf, sizeof buf, " %s %.0f", c->library.c_str(), r->counters.at("coverage"));
      } else {
        std::snprintf(buf, sizeof buf, " %s -", c->library.c_str());
      }
      line += buf;
    }
    if (w->reference_coverage > 0) {
      char buf[64];
      std::snprintf(buf, sizeof buf, " (area %.2f px^2)", w->reference_coverage);
      line += buf;
    }
    std::printf("%s\n", line.c_str());
  }
}

}  // namespace

bool smoke_mode() {
  return g_smoke;
}

void add_case(const Workload& workload, std::string library,
              std::function<std::unique_ptr<Drawing>()> make) {
  auto c = std::make_unique<Case>();
  c->workload = &workload;
  c->library = std::move(library);
  c->make = std::move(make);
  cases().push_back(std::move(c));
}

void note_anchor(std::string line) {
  anchor_notes().push_back(std::move(line));
}

}  // namespace rastrum_bench

int main(int argc, char** argv) {
  using namespace rastrum_bench;
  // A child process that holds one Mesa configuration serves its parent, nothing else.
  if (const int status = run_as_child(argc, argv); status >= 0) return status;
  for (int i = 1; i < argc; ++i)
    g_smoke |= std::strcmp(argv[i], "--smoke") == 0;
  if (const char* env = std::getenv("RASTRUM_BENCH_SMOKE");
      env && *env != '\0' && std::strcmp(env, "0") != 0) {
    g_smoke = true;
  }
  // Defaults, before the user's flags so that those override them: 9 repetitions of at
  // least 0.2 s each, randomly interleaved across the benchmarks (a burst of load then
  // hits rastrum and the anchors alike), aggregates only; the table uses the medians.
  static char reps[] = "--benchmark_repetitions=9";
  static char min_time[] = "--benchmark_min_time=0.2";
  static char interleave[] = "--benchmark_enable_random_interleaving=true";
  static char aggregates[] = "--benchmark_report_aggregates_only=true";
  std::vector<char*> args{argv[0]};
  if (!g_smoke) args.insert(args.end(), {reps, min_time, interleave, aggregates});
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--smoke") != 0) args.push_back(argv[i]);
  }
  int nargs = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&nargs, args.data());
  if (benchmark::ReportUnrecognizedArguments(nargs, args.data())) return 2;

  // The generators must reproduce the definition's figures before anything is timed.
  if (std::string bad = check_workloads(); !bad.empty()) {
    std::fprintf(stderr, "rastrum_bench: workload generator check failed: %s\n", bad.c_str());
    return 1;
  }

  register_raster_cases();
  register_half_space_cases();
  register_fill_cases();
  register_clip_line_cases();
  register_clip_polygon_cases();
  register_color_cases();
  register_dither_cases();
  register_fractal_cases();
  register_render3d_cases();
  register_gl_cases();
  register_skinning_cases();
  std::printf(
      "rastrum_bench%s: workloads W1, W2, W4, W5 generated and checked "
      "(W4 shoelace area %.2f px^2)\n",
      g_smoke ? " --smoke" : "", shoelace_area(w4_star_polygon()));
  for (const std::string& note : anchor_notes())
    std::printf("  %s\n", note.c_str());
  std::fflush(stdout);

  for (const auto& c : cases()) {
    auto* b = benchmark::RegisterBenchmark((c->workload->id + "/" + c->library).c_str(), run_case,
                                           c.get());
    b->UseRealTime()->Unit(benchmark::kMillisecond);
    if (g_smoke) b->Iterations(1)->Repetitions(1);
  }

  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  print_ratio_table(reporter);
  if (!print_skinning_summary()) g_failures.push_back("skinning: a check failed");
  benchmark::Shutdown();

  if (!g_failures.empty()) {
    std::fprintf(stderr, "\nrastrum_bench: %zu check(s) failed:\n", g_failures.size());
    for (const std::string& f : g_failures)
      std::fprintf(stderr, "  %s\n", f.c_str());
    return 1;
  }
  if (g_smoke) std::printf("\nsmoke: all drawings sane\n");
  return 0;
}
