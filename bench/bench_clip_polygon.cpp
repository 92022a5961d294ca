// W8 (polygon clipping): 1,000 intersections of star-shaped 100-vertex polygons through
// rastrum's Weiler-Atherton, GEOS and Clipper.
//
// The harness counts pixels; here the "coverage" is the checksum llround(total_area *
// 1000), the sum of the intersection areas in thousandths of a world unit squared, and the
// workload check compares every library's total with those measured before it.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "harness.hpp"
#include "rastrum/geometry/clip_polygon.hpp"
#include "rastrum/geometry/weiler_atherton.hpp"
#include "workloads.hpp"

#ifdef RASTRUM_HAVE_GEOS
#include <geos_c.h>
#endif
#ifdef RASTRUM_HAVE_CLIPPER
#include <polyclipping/clipper.hpp>
#endif

namespace rastrum_bench {
namespace {

constexpr int kW8Pairs = 1000;
constexpr int kW8Vertices = 100;
constexpr double kW8Quantum = 1e5;  // coordinates are multiples of 1e-5

// Integer coordinates (x 1e5) and the same values as doubles.
struct W8Polygon {
  std::vector<std::int64_t> x, y;
  std::vector<Pt> points;
};
struct W8Pair {
  W8Polygon a, b;
};

W8Polygon w8_polygon(Rng& rng, double cx, double cy) {
  double angle[kW8Vertices], radius[kW8Vertices];
  for (double& t : angle)
    t = rng.uni(0, 2 * kPi);
  std::sort(angle, angle + kW8Vertices);
  for (double& r : radius)
    r = rng.uni(20, 100);
  W8Polygon p;
  for (int k = 0; k < kW8Vertices; ++k) {
    const std::int64_t qx = std::llround((cx + radius[k] * std::cos(angle[k])) * kW8Quantum);
    const std::int64_t qy = std::llround((cy + radius[k] * std::sin(angle[k])) * kW8Quantum);
    p.x.push_back(qx);
    p.y.push_back(qy);
    p.points.push_back(
        {static_cast<double>(qx) / kW8Quantum, static_cast<double>(qy) / kW8Quantum});
  }
  return p;
}

const std::vector<W8Pair>& w8() {
  static const std::vector<W8Pair> pairs = [] {
    Rng rng;
    std::vector<W8Pair> out;
    for (int i = 0; i < kW8Pairs; ++i) {
      const double ax = rng.uni(200, 800), ay = rng.uni(200, 800);
      const double bx = ax + rng.uni(-50, 50), by = ay + rng.uni(-50, 50);
      W8Pair pair;
      pair.a = w8_polygon(rng, ax, ay);
      pair.b = w8_polygon(rng, bx, by);
      out.push_back(std::move(pair));
    }
    return out;
  }();
  return pairs;
}

std::uint64_t checksum(double total_area) {
  return static_cast<std::uint64_t>(std::llround(total_area * 1000));
}

// Totals of the libraries that have run, for the cross-check.
std::map<std::string, std::uint64_t>& totals() {
  static std::map<std::string, std::uint64_t> t;
  return t;
}

const Workload& w8_workload() {
  static const Workload w = [] {
    Workload x;
    x.id = "W8_clip";
    x.title = "W8 clip";
    x.metrics = {{"pairs/s", double(kW8Pairs), true}};
    x.goals = {{"clipper", 1.0}};
    x.check = [](const std::string& library, std::uint64_t coverage) -> std::string {
      if (coverage == 0) return "total area is zero";
      totals()[library] = coverage;
      for (const auto& [other, value] : totals()) {
        const double a = double(coverage), b = double(value);
        if (std::fabs(a - b) > 1e-6 * std::max(a, b)) {
          char buf[160];
          std::snprintf(buf, sizeof buf, "total area %.4f differs from %s's %.4f", a / 1000,
                        other.c_str(), b / 1000);
          return buf;
        }
      }
      return {};
    };
    return x;
  }();
  return w;
}

class RastrumClip : public Drawing {
 public:
  RastrumClip() {
    for (const W8Pair& p : w8()) {
      subjects_.push_back(to_multipolygon(p.a));
      windows_.push_back(to_multipolygon(p.b));
    }
  }
  void run() override {
    double total = 0;
    for (std::size_t i = 0; i < subjects_.size(); ++i) {
      auto r = clipper_.intersect(subjects_[i], windows_[i]);
      if (!r.ok()) [[unlikely]] {
        error_ = r.error().message;
        continue;
      }
      total += rastrum::geometry::area(*r);
    }
    total_ = total;
  }
  std::uint64_t coverage() const override { return checksum(total_); }
  std::string check() const override {
    return error_.empty() ? std::string() : "clip failed: " + error_;
  }

 private:
  static rastrum::geometry::MultiPolygon to_multipolygon(const W8Polygon& p) {
    rastrum::geometry::Polygon poly;
    for (const Pt& q : p.points)
      poly.shell.push_back({q.x, q.y});
    return {poly};
  }
  rastrum::geometry::WeilerAthertonClipper clipper_;
  std::vector<rastrum::geometry::MultiPolygon> subjects_, windows_;
  double total_ = 0;
  std::string error_;
};

#ifdef RASTRUM_HAVE_GEOS
// Prebuilt polygons; the results are kept and destroyed (and measured) after the timed
// runs, in coverage().
class GeosClip : public Drawing {
 public:
  GeosClip() : h_(GEOS_init_r()) {
    for (const W8Pair& p : w8()) {
      a_.push_back(make(p.a));
      b_.push_back(make(p.b));
    }
  }
  ~GeosClip() override {
    release();
    for (GEOSGeometry* g : a_)
      GEOSGeom_destroy_r(h_, g);
    for (GEOSGeometry* g : b_)
      GEOSGeom_destroy_r(h_, g);
    GEOS_finish_r(h_);
  }
  void run() override {
    for (std::size_t i = 0; i < a_.size(); ++i)
      results_.push_back(GEOSIntersection_r(h_, a_[i], b_[i]));
  }
  std::uint64_t coverage() const override {
    // The last run's results: the final kW8Pairs entries.
    double total = 0;
    for (std::size_t i = results_.size() - a_.size(); i < results_.size(); ++i) {
      double area = 0;
      if (results_[i]) GEOSArea_r(h_, results_[i], &area);
      total += area;
    }
    const std::uint64_t sum = checksum(total);
    const_cast<GeosClip*>(this)->release();
    return sum;
  }

 private:
  GEOSGeometry* make(const W8Polygon& p) {
    GEOSCoordSequence* seq = GEOSCoordSeq_create_r(h_, kW8Vertices + 1, 2);
    for (unsigned k = 0; k <= kW8Vertices; ++k) {
      const Pt q = p.points[k % kW8Vertices];
      GEOSCoordSeq_setXY_r(h_, seq, k, q.x, q.y);
    }
    return GEOSGeom_createPolygon_r(h_, GEOSGeom_createLinearRing_r(h_, seq), nullptr, 0);
  }
  void release() {
    // Keep the last run's results for the next coverage() call.
    if (results_.size() <= a_.size()) return;
    const std::size_t drop = results_.size() - a_.size();
    for (std::size_t i = 0; i < drop; ++i)
      if (results_[i]) GEOSGeom_destroy_r(h_, results_[i]);
    results_.erase(results_.begin(), results_.begin() + static_cast<std::ptrdiff_t>(drop));
  }
  GEOSContextHandle_t h_;
  std::vector<GEOSGeometry*> a_, b_, results_;
};
#endif

#ifdef RASTRUM_HAVE_CLIPPER
class ClipperClip : public Drawing {
 public:
  ClipperClip() {
    for (const W8Pair& p : w8()) {
      a_.push_back(make(p.a));
      b_.push_back(make(p.b));
    }
  }
  void run() override {
    double total = 0;
    ClipperLib::Paths solution;
    for (std::size_t i = 0; i < a_.size(); ++i) {
      ClipperLib::Clipper c;
      c.AddPath(a_[i], ClipperLib::ptSubject, true);
      c.AddPath(b_[i], ClipperLib::ptClip, true);
      c.Execute(ClipperLib::ctIntersection, solution, ClipperLib::pftNonZero,
                ClipperLib::pftNonZero);
      for (const ClipperLib::Path& path : solution)
        total += ClipperLib::Area(path);  // holes come out negative
    }
    total_ = total / (kW8Quantum * kW8Quantum);
  }
  std::uint64_t coverage() const override { return checksum(total_); }

 private:
  static ClipperLib::Path make(const W8Polygon& p) {
    ClipperLib::Path path;
    for (int k = 0; k < kW8Vertices; ++k)
      path.push_back(ClipperLib::IntPoint(p.x[k], p.y[k]));
    return path;
  }
  std::vector<ClipperLib::Path> a_, b_;
  double total_ = 0;
};
#endif

}  // namespace

void register_clip_polygon_cases() {
  const Workload& w = w8_workload();
  add_case(w, "rastrum", [] { return std::make_unique<RastrumClip>(); });
#ifdef RASTRUM_HAVE_GEOS
  add_case(w, "geos", [] { return std::make_unique<GeosClip>(); });
  note_anchor(std::string("GEOS ") + GEOSversion() + " (W8)");
#else
  note_anchor("GEOS: not built (W8 runs without it)");
#endif
#ifdef RASTRUM_HAVE_CLIPPER
  add_case(w, "clipper", [] { return std::make_unique<ClipperClip>(); });
  note_anchor("Clipper " CLIPPER_VERSION " (W8)");
#else
  note_anchor("Clipper: not built (W8 runs without it)");
#endif
}

}  // namespace rastrum_bench
