// The benchmark workloads W1 to W8, generated exactly as the project's workload definitions
// specify them, so that every benchmark (and every anchor inside one) sees the same input.
//
// Random numbers: each workload's generator creates its own std::mt19937 seeded with 1
// and draws in the order written below (which is the order of the definition's text).
// No std::*_distribution (they differ between standard libraries); the conversions are
//   u01 = (r() >> 8) * 2^-24,  uni(a, b) = a + (b - a) * u01,  byte = r() >> 24.
//
// Coordinates are the workloads' continuous ones: pixel (i, j) covers [i, i+1) x [j, j+1)
// and its centre is (i + 0.5, j + 0.5). Each benchmark converts them to the convention of
// the library it drives (rastrum samples pixel (i, j) at the integer point (i, j), so it
// gets x - 0.5; OpenCV likewise; cairo takes them as they are).
//
// Implemented: W1 to W7 (W8 is generated in bench_clip_polygon.cpp), one generator function
// per workload, each with its own Rng, drawing in the written order.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

namespace rastrum_bench {

inline constexpr double kPi = 3.14159265358979323846;
inline constexpr int kTargetSize = 1024;  // W1, W2, W4, W5 draw into 1024 x 1024, 4 B/pixel

// The generator of every workload, with the definition's three conversions.
class Rng {
 public:
  Rng() : r_(1) {}
  double u01() { return static_cast<double>(next() >> 8) * 0x1p-24; }
  double uni(double a, double b) { return a + (b - a) * u01(); }
  std::uint8_t byte() { return static_cast<std::uint8_t>(next() >> 24); }
  // One raw 32-bit draw (W7 takes r() % 65).
  std::uint32_t draw() { return next(); }

 private:
  // std::mt19937's result type may be wider than 32 bits; its values are not.
  std::uint32_t next() { return static_cast<std::uint32_t>(r_()); }
  std::mt19937 r_;
};

struct Pt {
  double x = 0, y = 0;
};
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

// Signed area (counter-clockwise positive), shoelace formula in double.
inline double shoelace_area(const std::vector<Pt>& p) {
  double s = 0;
  for (std::size_t i = 0, n = p.size(); i < n; ++i) {
    const Pt& a = p[i];
    const Pt& b = p[(i + 1) % n];
    s += a.x * b.y - b.x * a.y;
  }
  return 0.5 * s;
}
inline double triangle_area(Pt a, Pt b, Pt c) {
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
}

// ---------------------------------------------------------------------------------------
// W1: 100,000 small triangles of area exactly 50 px^2, flat opaque colours.
struct Triangle {
  std::array<Pt, 3> v;
  Rgb color;
};

inline constexpr int kW1Count = 100'000;
inline constexpr double kW1Area = 50.0;

inline std::vector<Triangle> w1_triangles() {
  Rng rng;
  std::vector<Triangle> out;
  out.reserve(kW1Count);
  for (int t = 0; t < kW1Count; ++t) {
    const double cx = rng.uni(16, 1008);
    const double cy = rng.uni(16, 1008);
    const double th0 = rng.uni(0, 2 * kPi);
    std::array<Pt, 3> off;
    for (int k = 0; k < 3; ++k) {
      const double ang = th0 + k * 2 * kPi / 3 + rng.uni(-0.3, 0.3);
      const double rad = rng.uni(0.8, 1.2);
      off[k] = {rad * std::cos(ang), rad * std::sin(ang)};
    }
    // Scale the offsets (about the centre) so that the area is exactly kW1Area.
    const double a = std::abs(triangle_area(off[0], off[1], off[2]));
    const double s = std::sqrt(kW1Area / a);
    Triangle tri;
    for (int k = 0; k < 3; ++k)
      tri.v[k] = {cx + s * off[k].x, cy + s * off[k].y};
    tri.color.r = rng.byte();
    tri.color.g = rng.byte();
    tri.color.b = rng.byte();
    out.push_back(tri);
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// W2: 200 triangles of area exactly 262,144 px^2 inside [0, 1024]^2 (rejection sampling).
inline constexpr int kW2Count = 200;
inline constexpr double kW2Area = 262'144.0;

inline std::vector<Triangle> w2_triangles() {
  Rng rng;
  std::vector<Triangle> out;
  out.reserve(kW2Count);
  while (static_cast<int>(out.size()) < kW2Count) {
    Triangle tri;
    for (Pt& p : tri.v) {
      p.x = rng.uni(0, 1024);
      p.y = rng.uni(0, 1024);
    }
    const double a = std::abs(triangle_area(tri.v[0], tri.v[1], tri.v[2]));
    if (a < 1000) continue;
    const Pt c{(tri.v[0].x + tri.v[1].x + tri.v[2].x) / 3,
               (tri.v[0].y + tri.v[1].y + tri.v[2].y) / 3};
    const double s = std::sqrt(kW2Area / a);
    bool inside = true;
    for (Pt& p : tri.v) {
      p = {c.x + s * (p.x - c.x), c.y + s * (p.y - c.y)};
      inside = inside && p.x >= 0 && p.x <= 1024 && p.y >= 0 && p.y <= 1024;
    }
    if (!inside) continue;
    tri.color.r = rng.byte();
    tri.color.g = rng.byte();
    tri.color.b = rng.byte();
    out.push_back(tri);
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// W3: an indexed UV sphere of radius 1, 1000 slices x 501 stacks, lit by GL 1.x fixed
// function (the state is in bench_render3d.cpp). No random numbers. Vertex (i, j), i =
// 0..501, j = 0..1000 (the seam column twice), at index i * 1001 + j; position = normal =
// (sin phi cos theta, cos phi, sin phi sin theta), phi = pi i / 501, theta = 2 pi j / 1000.
// Quad (i, j) gives (a, b, d) when i > 0 and (d, b, c) when i < 500, with a = (i, j),
// b = (i + 1, j), c = (i + 1, j + 1), d = (i, j + 1): no triangle degenerates at a pole.
inline constexpr int kW3Slices = 1000;
inline constexpr int kW3Stacks = 501;
inline constexpr std::size_t kW3Vertices = std::size_t(kW3Stacks + 1) * (kW3Slices + 1);
inline constexpr std::size_t kW3Triangles = 1'000'000;

struct IndexedMesh {
  std::vector<float> positions;  // x y z per vertex; the normals are the same numbers
  std::vector<std::uint32_t> indices;
};

// The definition's sphere; other sizes (the smoke test's) follow the same rule.
inline IndexedMesh w3_sphere(int slices = kW3Slices, int stacks = kW3Stacks) {
  IndexedMesh m;
  m.positions.reserve(3 * std::size_t(stacks + 1) * std::size_t(slices + 1));
  for (int i = 0; i <= stacks; ++i) {
    const double phi = kPi * i / stacks;
    for (int j = 0; j <= slices; ++j) {
      const double theta = 2 * kPi * j / slices;
      m.positions.push_back(static_cast<float>(std::sin(phi) * std::cos(theta)));
      m.positions.push_back(static_cast<float>(std::cos(phi)));
      m.positions.push_back(static_cast<float>(std::sin(phi) * std::sin(theta)));
    }
  }
  const auto at = [slices](int i, int j) {
    return static_cast<std::uint32_t>(i * (slices + 1) + j);
  };
  m.indices.reserve(6 * std::size_t(slices) * std::size_t(stacks - 1));
  for (int i = 0; i < stacks; ++i) {
    for (int j = 0; j < slices; ++j) {
      const std::uint32_t a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if (i > 0) m.indices.insert(m.indices.end(), {a, b, d});
      if (i < stacks - 1) m.indices.insert(m.indices.end(), {d, b, c});
    }
  }
  return m;
}

// ---------------------------------------------------------------------------------------
// W4: one star-shaped polygon of 10,000 vertices around (512, 512).
inline constexpr int kW4Vertices = 10'000;
inline constexpr double kW4Area = 223'563.65;  // the definition's figure, to 2 decimals

inline std::vector<Pt> w4_star_polygon() {
  Rng rng;
  std::vector<Pt> out;
  out.reserve(kW4Vertices);
  for (int k = 0; k < kW4Vertices; ++k) {
    const double angle = 2 * kPi * (k + rng.uni(-0.4, 0.4)) / kW4Vertices;
    const double radius = rng.uni(25.6, 506.88);
    out.push_back({512 + radius * std::cos(angle), 512 + radius * std::sin(angle)});
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// W5: 100,000 lines of length exactly 100 px with both end points in [0, 1023]^2.
struct Line {
  Pt p0, p1;
  Rgb color;
};

inline constexpr int kW5Count = 100'000;
inline constexpr double kW5Length = 100.0;

inline std::vector<Line> w5_lines() {
  Rng rng;
  std::vector<Line> out;
  out.reserve(kW5Count);
  while (static_cast<int>(out.size()) < kW5Count) {
    Line l;
    l.p0.x = rng.uni(0, 1023);
    l.p0.y = rng.uni(0, 1023);
    const double dir = rng.uni(0, 2 * kPi);
    l.p1 = {l.p0.x + kW5Length * std::cos(dir), l.p0.y + kW5Length * std::sin(dir)};
    // Rejected lines are redrawn from the start point on.
    if (l.p1.x < 0 || l.p1.x > 1023 || l.p1.y < 0 || l.p1.y > 1023) continue;
    l.color.r = rng.byte();
    l.color.g = rng.byte();
    l.color.b = rng.byte();
    out.push_back(l);
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// W6: a 4096 x 4096 packed RGB8 image (3 bytes per pixel, sRGB-encoded), every byte one
// draw of byte(), in row-major order.
inline constexpr int kW6Side = 4096;

inline std::vector<std::uint8_t> w6_rgb() {
  Rng rng;
  std::vector<std::uint8_t> out(std::size_t(3) * kW6Side * kW6Side);
  for (std::uint8_t& v : out)
    v = rng.byte();
  return out;
}

// ---------------------------------------------------------------------------------------
// W7: a 4096 x 4096 grey ramp along x + y with uniform noise of +-32, one byte per pixel,
// row-major (x fastest); row 0 is the first row of a PGM or PNG file (the top).
inline constexpr int kW7Side = 4096;

inline std::vector<std::uint8_t> w7_gray() {
  Rng rng;
  std::vector<std::uint8_t> out(std::size_t(kW7Side) * kW7Side);
  for (int y = 0; y < kW7Side; ++y) {
    for (int x = 0; x < kW7Side; ++x) {
      const int ramp = 255 * (x + y) / 8190;
      const int v = ramp + static_cast<int>(rng.draw() % 65) - 32;
      out[std::size_t(y) * kW7Side + std::size_t(x)] =
          static_cast<std::uint8_t>(v < 0 ? 0 : (v > 255 ? 255 : v));
    }
  }
  return out;
}

// ---------------------------------------------------------------------------------------
// Self-checks of the generators against the definition's figures; run at benchmark start.
// Returns an empty string when all hold, else a message that names the failed check.
inline std::string check_workloads() {
  char buf[256];
  const double a4 = shoelace_area(w4_star_polygon());
  if (std::llround(a4 * 100) != std::llround(kW4Area * 100)) {
    std::snprintf(buf, sizeof buf, "W4: shoelace area %.4f, expected %.2f", a4, kW4Area);
    return buf;
  }
  for (const Line& l : w5_lines()) {
    const double len = std::hypot(l.p1.x - l.p0.x, l.p1.y - l.p0.y);
    if (std::abs(len - kW5Length) > 1e-9 || l.p1.x < 0 || l.p1.x > 1023 || l.p1.y < 0 ||
        l.p1.y > 1023) {
      std::snprintf(buf, sizeof buf,
                    "W5: line (%g,%g)-(%g,%g) has length %.12g or leaves [0,1023]^2", l.p0.x,
                    l.p0.y, l.p1.x, l.p1.y, len);
      return buf;
    }
  }
  double a1 = 0;
  for (const Triangle& t : w1_triangles()) {
    a1 += std::abs(triangle_area(t.v[0], t.v[1], t.v[2]));
    for (const Pt& p : t.v) {
      if (p.x < 0 || p.x > kTargetSize || p.y < 0 || p.y > kTargetSize) {
        std::snprintf(buf, sizeof buf, "W1: vertex (%g,%g) is off screen", p.x, p.y);
        return buf;
      }
    }
  }
  if (std::abs(a1 - kW1Count * kW1Area) > 1e-3) {
    std::snprintf(buf, sizeof buf, "W1: total area %.6f, expected %.1f", a1, kW1Count * kW1Area);
    return buf;
  }
  double a2 = 0;
  for (const Triangle& t : w2_triangles())
    a2 += std::abs(triangle_area(t.v[0], t.v[1], t.v[2]));
  if (std::abs(a2 - kW2Count * kW2Area) > 1e-3) {
    std::snprintf(buf, sizeof buf, "W2: total area %.6f, expected %.1f", a2, kW2Count * kW2Area);
    return buf;
  }
  return {};
}

}  // namespace rastrum_bench
