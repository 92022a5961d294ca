// The pipeline's exact rules against independent oracles: coverage against a per-pixel
// edge test, lines against a segment / open-diamond intersection in 128-bit integers with
// GL's perturbation made concrete, watertightness of closed meshes by winding counts,
// clipping by the affine relations its output must keep, depth against a ray cast, and
// the draw-level rules (provoking vertex, culling, depth functions, threads).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <vector>

#include "rastrum/render3d/mesh.hpp"
#include "rastrum/render3d/pipeline.hpp"
#include "render3d/clip_p.hpp"
#include "render3d/raster3d_p.hpp"
#include "support/splitmix.hpp"

namespace r3 = rastrum::render3d;
namespace d = rastrum::render3d::detail;
using rastrum::PixelRect;
using rastrum::Rgba8;
using rastrum::test_support::Rng;

namespace {

// Reference coverage: the exact edge function at the pixel centre, with the tie rule
// written out from its definition (left edges run downward, bottom edges rightward).
bool reference_inside(std::array<std::int64_t, 3> x, std::array<std::int64_t, 3> y, std::int64_t i,
                      std::int64_t j) {
  const std::int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
  if (area == 0) return false;
  if (area < 0) {
    std::swap(x[1], x[2]);
    std::swap(y[1], y[2]);
  }
  const std::int64_t px = 256 * i + 128, py = 256 * j + 128;
  for (int k = 0; k < 3; ++k) {
    const std::int64_t dx = x[(k + 1) % 3] - x[k], dy = y[(k + 1) % 3] - y[k];
    const std::int64_t e = dx * (py - y[k]) - dy * (px - x[k]);
    if (e < 0) return false;
    if (e == 0 && !(dy < 0 || (dy == 0 && dx > 0))) return false;
  }
  return true;
}

std::array<std::int32_t, 3> random_coords(Rng& rng, int lo, int hi, bool on_grid) {
  std::array<std::int32_t, 3> c{};
  for (auto& v : c) {
    v = std::int32_t(lo + std::int64_t(rng.below(std::size_t(hi - lo))));
    if (on_grid) v = v / 128 * 128;  // centres and edges on pixel centres: many ties
  }
  return c;
}

TEST(TriangleCoverage, MatchesPerPixelEdgeTestOnRandomTriangles) {
  Rng rng{7};
  const PixelRect clip{0, 0, 63, 63};
  for (int t = 0; t < 6000; ++t) {
    const bool grid = t % 2 == 0;
    const int span = t % 3 == 0 ? 256 * 3 : 256 * 70;  // tiny boxes and big ones
    const int base = int(rng.below(256 * 40)) - 256 * 5;
    auto x = random_coords(rng, base, base + span, grid);
    auto y = random_coords(rng, base, base + span, grid);
    std::vector<std::uint8_t> got(64 * 64);
    d::triangle_spans(x, y, clip, [&](std::int64_t j, std::int64_t i0, std::int64_t i1) {
      for (std::int64_t i = i0; i <= i1; ++i)
        got[std::size_t(j * 64 + i)]++;
    });
    for (int j = 0; j < 64; ++j) {
      for (int i = 0; i < 64; ++i) {
        const bool want = reference_inside({x[0], x[1], x[2]}, {y[0], y[1], y[2]}, i, j);
        ASSERT_EQ(got[std::size_t(j * 64 + i)], want ? 1 : 0)
            << "triangle " << t << " pixel " << i << "," << j;
      }
    }
  }
}

TEST(TriangleCoverage, SharedEdgesAreDrawnExactlyOnce) {
  // A jittered grid of points triangulated both ways: every pixel centre inside the outer
  // square is covered exactly once, including centres on shared edges and vertices.
  Rng rng{11};
  for (int round = 0; round < 40; ++round) {
    const int n = 6;
    std::vector<std::int32_t> px((n + 1) * (n + 1)), py((n + 1) * (n + 1));
    for (int r = 0; r <= n; ++r) {
      for (int c = 0; c <= n; ++c) {
        const bool border = r == 0 || c == 0 || r == n || c == n;
        const int jitter = border ? 0 : int(rng.below(6 * 128)) - 3 * 128;
        // Snap half the rounds to pixel centres to force ties.
        int vx = c * 10 * 256 + (border ? 0 : jitter), vy = r * 10 * 256 + (border ? 0 : -jitter);
        if (round % 2 == 0) {
          vx = vx / 128 * 128;
          vy = vy / 128 * 128;
        }
        px[std::size_t(r * (n + 1) + c)] = vx;
        py[std::size_t(r * (n + 1) + c)] = vy;
      }
    }
    std::vector<int> count(60 * 60);
    auto tri = [&](int a, int b, int c) {
      d::triangle_spans({px[std::size_t(a)], px[std::size_t(b)], px[std::size_t(c)]},
                        {py[std::size_t(a)], py[std::size_t(b)], py[std::size_t(c)]},
                        PixelRect{0, 0, 59, 59},
                        [&](std::int64_t j, std::int64_t i0, std::int64_t i1) {
                          for (std::int64_t i = i0; i <= i1; ++i)
                            ++count[std::size_t(j * 60 + i)];
                        });
    };
    for (int r = 0; r < n; ++r) {
      for (int c = 0; c < n; ++c) {
        const int a = r * (n + 1) + c, b = a + 1, e = a + n + 1, f = e + 1;
        if ((r + c + round) % 2 == 0) {
          tri(a, b, f);
          tri(a, f, e);
        } else {
          tri(a, b, e);
          tri(b, f, e);
        }
      }
    }
    for (int k = 0; k < 60 * 60; ++k)
      ASSERT_EQ(count[std::size_t(k)], 1) << "round " << round;
  }
}

// ---- lines: the diamond-exit rule, oracle in 128-bit integers --------------------------

__extension__ typedef __int128 i128;
// Coordinates scaled by 2^40: one fixed-point unit is 2^40, the perturbation eps is 2^20
// and eps^2 is 1, as GL's "perturb the end points by a tiny amount" asks.
constexpr int kScale = 40;
constexpr i128 kEps = i128(1) << 20;

bool segment_meets_open_diamond(i128 ax, i128 ay, i128 bx, i128 by, i128 cx, i128 cy) {
  const i128 r = i128(128) << kScale;
  // Separating axes: the diamond's two edge normals and the segment's normal.
  auto separated = [&](i128 nx, i128 ny) {
    const i128 dc = nx * cx + ny * cy;
    const i128 reach =
        r * ((nx < 0 ? -nx : nx) > (ny < 0 ? -ny : ny) ? (nx < 0 ? -nx : nx) : (ny < 0 ? -ny : ny));
    const i128 sa = nx * ax + ny * ay, sb = nx * bx + ny * by;
    const i128 smin = sa < sb ? sa : sb, smax = sa < sb ? sb : sa;
    return smax <= dc - reach || smin >= dc + reach;
  };
  if (separated(1, 1) || separated(1, -1)) return false;
  const i128 nx = by - ay, ny = -(bx - ax);
  // The diamond's extent along (nx, ny): r max(|nx|, |ny|) for the L1 ball.
  const i128 dc = nx * cx + ny * cy;
  const i128 anx = nx < 0 ? -nx : nx, any = ny < 0 ? -ny : ny;
  const i128 reach = r * (anx > any ? anx : any);
  const i128 s = nx * ax + ny * ay;  // the segment projects to one value
  return !(s <= dc - reach || s >= dc + reach);
}

bool point_in_open_diamond(i128 px, i128 py, i128 cx, i128 cy) {
  const i128 dx = px - cx, dy = py - cy;
  return (dx < 0 ? -dx : dx) + (dy < 0 ? -dy : dy) < (i128(128) << kScale);
}

TEST(TriangleCoverage, EverySmallFillKernelWritesTheSamePixels) {
  // The vectorised kernels (AVX-512, AVX2 where the processor has them, and the portable
  // one) on random small triangles: the same pixels, the same counts, each equal to the
  // reference edge test.
  Rng rng{13};
  const std::vector<d::SmallFiller> kernels = d::small_fillers();
  EXPECT_GE(kernels.size(), 1u);
  for (int t = 0; t < 3000; ++t) {
    std::array<std::int64_t, 3> x{}, y{};
    for (int k = 0; k < 3; ++k) {
      x[std::size_t(k)] = 256 * 8 + std::int64_t(rng.below(256 * 40));
      y[std::size_t(k)] = 256 * 4 + std::int64_t(rng.below(256 * 40));
    }
    const std::int64_t area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if (area == 0) continue;
    if (area < 0) {
      std::swap(x[1], x[2]);
      std::swap(y[1], y[2]);
    }
    const d::TriangleEdges e =
        d::triangle_edges({std::int32_t(x[0]), std::int32_t(x[1]), std::int32_t(x[2])},
                          {std::int32_t(y[0]), std::int32_t(y[1]), std::int32_t(y[2])});
    std::vector<std::vector<std::uint32_t>> images;
    std::vector<std::uint64_t> counts;
    for (const d::SmallFiller& kernel : kernels) {
      // A background of distinct words: pixels outside the triangle must keep theirs.
      std::vector<std::uint32_t> image(64 * 64);
      for (std::size_t k = 0; k < image.size(); ++k)
        image[k] = std::uint32_t(k) * 2654435761u | 1;
      d::SmallFill job{};
      for (int k = 0; k < 3; ++k) {
        job.f[k] = std::int32_t(e.c[k]);  // pixel (0, 0)
        job.a[k] = std::int32_t(e.a[k]);
        job.b[k] = std::int32_t(e.b[k]);
      }
      job.row = image.data();
      job.stride = 64;
      job.groups = 64 / kernel.lanes;
      job.rows = 64;
      job.color = 0xffffffffu;
      counts.push_back(kernel.fill(job));
      images.push_back(image);
    }
    std::uint64_t want = 0;
    for (int j = 0; j < 64; ++j) {
      for (int i = 0; i < 64; ++i) {
        const bool inside = reference_inside(x, y, i, j);
        want += inside;
        const std::size_t at = std::size_t(j * 64 + i);
        const std::uint32_t background = std::uint32_t(at) * 2654435761u | 1;
        ASSERT_EQ(images[0][at], inside ? 0xffffffffu : background) << t;
      }
    }
    for (std::size_t k = 0; k < kernels.size(); ++k) {
      ASSERT_EQ(images[k], images[0]) << "kernel " << k << " triangle " << t;
      ASSERT_EQ(counts[k], want) << "kernel " << k << " triangle " << t;
    }
  }
}

TEST(LineRasterization, DiamondExitRuleMatchesExactOracle) {
  Rng rng{5};
  const PixelRect clip{0, 0, 31, 31};
  for (int t = 0; t < 4000; ++t) {
    const bool grid = t % 3 == 0;
    auto coord = [&] {
      std::int32_t v = std::int32_t(rng.below(256 * 32));
      if (grid) v = v / 64 * 64;  // on centres, edges and diamond corners
      return v;
    };
    const std::int32_t xa = coord(), ya = coord();
    std::int32_t xb = coord(), yb = coord();
    if (t % 5 == 0) yb = ya;                                            // horizontal
    if (t % 7 == 0) xb = xa;                                            // vertical
    if (t % 11 == 0) yb = std::clamp(ya + (xb - xa), 0, 256 * 32 - 1);  // diagonal
    std::map<std::pair<std::int64_t, std::int64_t>, int> got;
    d::line_fragments(xa, ya, xb, yb, clip, [&](std::int64_t i, std::int64_t j) { got[{i, j}]++; });
    const i128 ax = (i128(xa) << kScale) + kEps, ay = (i128(ya) << kScale) + 1;
    const i128 bx = (i128(xb) << kScale) + kEps, by = (i128(yb) << kScale) + 1;
    for (int j = 0; j < 32; ++j) {
      for (int i = 0; i < 32; ++i) {
        const i128 cx = i128(256 * i + 128) << kScale, cy = i128(256 * j + 128) << kScale;
        const bool want = (xa != xb || ya != yb) &&
                          segment_meets_open_diamond(ax, ay, bx, by, cx, cy) &&
                          !point_in_open_diamond(bx, by, cx, cy);
        const auto it = got.find({i, j});
        const int n = it == got.end() ? 0 : it->second;
        ASSERT_EQ(n, want ? 1 : 0) << "segment " << t << " (" << xa << "," << ya << ")-(" << xb
                                   << "," << yb << ") pixel " << i << "," << j;
      }
    }
  }
}

TEST(LineRasterization, ConnectedStripDrawsSharedVerticesOnce) {
  // Consecutive segments of a strip meet at a vertex; when it lies inside a pixel's
  // diamond, the diamond-exit rule gives that pixel to the segment leaving it only.
  Rng rng{9};
  for (int t = 0; t < 500; ++t) {
    std::array<std::int32_t, 3> x{}, y{};
    for (int k = 0; k < 3; ++k) {
      x[std::size_t(k)] = std::int32_t(rng.below(256 * 32));
      y[std::size_t(k)] = std::int32_t(rng.below(256 * 32));
    }
    std::map<std::pair<std::int64_t, std::int64_t>, int> a, b;
    const PixelRect clip{0, 0, 31, 31};
    d::line_fragments(x[0], y[0], x[1], y[1], clip, [&](std::int64_t i, std::int64_t j) {
      a[{i, j}]++;
    });
    d::line_fragments(x[1], y[1], x[2], y[2], clip, [&](std::int64_t i, std::int64_t j) {
      b[{i, j}]++;
    });
    const std::pair<std::int64_t, std::int64_t> joint{x[1] / 256, y[1] / 256};
    const std::int64_t ox = x[1] - (joint.first * 256 + 128),
                       oy = y[1] - (joint.second * 256 + 128);
    if (std::abs(ox) + std::abs(oy) >= 128) continue;  // the joint is in no diamond
    EXPECT_EQ(a.count(joint), 0u) << t;                // the first segment ends there
    const bool third_in_same =
        std::abs(x[2] - (joint.first * 256 + 128)) + std::abs(y[2] - (joint.second * 256 + 128)) <
        128;
    EXPECT_EQ(b.count(joint), third_in_same ? 0u : 1u) << t;  // the second one leaves it
  }
}

// ---- clipping --------------------------------------------------------------------------

TEST(HomogeneousClipping, OutputKeepsAffineAttributesAndStaysInside) {
  // Each vertex carries attributes that are fixed affine functions of its clip position;
  // a correct clipper interpolates them at the same parameter, so the relation holds at
  // every output vertex. Output vertices must also lie inside every plane and be convex
  // combinations of the input (checked through the same relations).
  Rng rng{3};
  const int stride = 4 + 3 + 2;  // position, three attributes, two user distances
  const int user_offset = 7;
  double coef[3][5];
  for (auto& row : coef)
    for (double& c : row)
      c = rng.uniform(-2, 2);
  const double user[2][4] = {{0.3, -0.2, 0.1, 0.4}, {-0.5, 0.1, 0.2, 0.6}};
  std::vector<float> out, scratch;
  int crossed[12] = {};
  for (int t = 0; t < 20000; ++t) {
    float tri[3 * stride];
    for (int k = 0; k < 3; ++k) {
      float* v = tri + k * stride;
      v[3] = float(t % 4 == 0 ? rng.uniform(-1, 3) : rng.uniform(0.2, 3));  // some behind
      for (int c = 0; c < 3; ++c)
        v[c] = float(rng.uniform(-2.5, 2.5) * std::abs(v[3]) + rng.uniform(-0.5, 0.5));
      for (int a = 0; a < 3; ++a) {
        v[4 + a] = float(coef[a][0] + coef[a][1] * v[0] + coef[a][2] * v[1] + coef[a][3] * v[2] +
                         coef[a][4] * v[3]);
      }
      for (int u = 0; u < 2; ++u) {
        v[user_offset + u] =
            float(user[u][0] * v[0] + user[u][1] * v[1] + user[u][2] * v[2] + user[u][3] * v[3]);
      }
    }
    const d::PlaneMask planes = 0xFFu;  // six frustum planes and two user planes
    d::PlaneMask any = 0;
    for (int k = 0; k < 3; ++k)
      any |= d::outcode(tri + k * stride, planes, user_offset);
    for (int p = 0; p < 12; ++p)
      crossed[p] += (any >> p) & 1;
    const int n = d::clip_polygon(tri, 3, stride, any, user_offset, out, scratch);
    ASSERT_LE(n, 3 + 8);
    for (int k = 0; k < n; ++k) {
      const float* v = &out[std::size_t(k) * stride];
      for (int p = 0; p < 8; ++p) {
        if (!(any >> p & 1)) continue;
        const float dist = d::plane_distance(v, p, user_offset);
        const float scale =
            1e-5f * (1 + std::abs(v[3]) + std::abs(v[0]) + std::abs(v[1]) + std::abs(v[2]));
        ASSERT_GE(dist, -scale) << "triangle " << t << " plane " << p;
      }
      for (int a = 0; a < 3; ++a) {
        const double want = coef[a][0] + coef[a][1] * v[0] + coef[a][2] * v[1] + coef[a][3] * v[2] +
                            coef[a][4] * v[3];
        ASSERT_NEAR(v[4 + a], want, 1e-4 * (1 + std::abs(want) + std::abs(v[3]) * 4))
            << "triangle " << t << " attribute " << a;
      }
    }
  }
  for (int p = 0; p < 8; ++p)
    EXPECT_GT(crossed[p], 100) << "plane " << p << " rarely crossed";
}

TEST(HomogeneousClipping, AreaOfClippedTrianglesMatchesAnalyticWindow) {
  // With w = 1 the view volume's x and y planes cut the triangle to the square [-1, 1]^2:
  // the clipped area equals the area of the triangle inside the square, computed here by
  // exact integration over a fine grid of the half-plane tests... in closed form by
  // clipping a polygon in 2D with the classic four half-planes in double.
  Rng rng{17};
  std::vector<float> out, scratch;
  for (int t = 0; t < 5000; ++t) {
    float tri[12];
    std::vector<std::array<double, 2>> poly;
    for (int k = 0; k < 3; ++k) {
      tri[k * 4 + 0] = float(rng.uniform(-3, 3));
      tri[k * 4 + 1] = float(rng.uniform(-3, 3));
      tri[k * 4 + 2] = 0;
      tri[k * 4 + 3] = 1;
      poly.push_back({tri[k * 4 + 0], tri[k * 4 + 1]});
    }
    // Oracle: 2D Sutherland-Hodgman in double against x >= -1, x <= 1, y >= -1, y <= 1.
    for (int p = 0; p < 4; ++p) {
      std::vector<std::array<double, 2>> next;
      auto dist = [&](const std::array<double, 2>& q) {
        const double c = q[std::size_t(p / 2)];
        return p % 2 == 0 ? c + 1 : 1 - c;
      };
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const auto& a = poly[i];
        const auto& b = poly[(i + 1) % poly.size()];
        const double da = dist(a), db = dist(b);
        if (da >= 0) next.push_back(a);
        if ((da >= 0) != (db >= 0)) {
          const double s = da / (da - db);
          next.push_back({a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1])});
        }
      }
      poly = next;
    }
    auto area = [](auto get, int n) {
      double s = 0;
      for (int i = 0; i < n; ++i) {
        const auto [x0, y0] = get(i);
        const auto [x1, y1] = get((i + 1) % n);
        s += x0 * y1 - x1 * y0;
      }
      return s / 2;
    };
    const double want =
        poly.size() < 3 ? 0.0 : area([&](int i) { return poly[std::size_t(i)]; }, int(poly.size()));
    const int n = d::clip_polygon(tri, 3, 4, 0x3Fu, 4, out, scratch);
    const double got = n < 3 ? 0.0
                             : area(
                                   [&](int i) {
                                     return std::array<double, 2>{out[std::size_t(i) * 4],
                                                                  out[std::size_t(i) * 4 + 1]};
                                   },
                                   n);
    ASSERT_NEAR(got, want, 1e-4) << t;
  }
}

// ---- the renderer ----------------------------------------------------------------------

struct Soup {
  std::vector<float> positions;  // x y z w clip coordinates (identity matrices)
  std::vector<std::uint8_t> colors;
};

r3::RenderState window_state(int w, int h) {
  r3::RenderState s;
  s.set_viewport_to(w, h);
  // Window coordinates directly: glOrtho(0, w, 0, h, -1, 1).
  s.projection = r3::gl_ortho(0, w, 0, h, -1, 1).value();
  return s;
}

TEST(Renderer, FullScreenQuadCoversEveryPixelOnce) {
  auto fb = r3::Framebuffer::create(130, 70).value();
  r3::Renderer renderer(2);
  r3::RenderState s = window_state(130, 70);
  s.shade_model = r3::ShadeModel::flat;
  const float pos[] = {0, 0, 130, 0, 130, 70, 0, 70};
  r3::VertexArrays a;
  a.count = 4;
  a.positions = {pos, 2, 0};
  ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::quads, 0, 4, {}}).ok());
  EXPECT_EQ(renderer.last_stats().fragments, 130u * 70u);
  for (Rgba8 p : fb.color().pixels())
    ASSERT_EQ(p, (Rgba8{255, 255, 255, 255}));
}

TEST(Renderer, FastFillPathsMatchTheReferenceCoverage) {
  // Flat triangles without depth take the vectorised small-triangle path or the span path;
  // both must cover exactly the reference pixels, also at framebuffer and viewport edges
  // that are not multiples of the fill's 8-pixel groups.
  Rng rng{41};
  const int w = 203, h = 150;
  auto fb = r3::Framebuffer::create(w, h).value();
  r3::Renderer renderer(2);
  for (int t = 0; t < 1500; ++t) {
    r3::RenderState s;
    const int vx = t % 3 == 0 ? int(rng.below(20)) : 0, vy = t % 3 == 0 ? int(rng.below(20)) : 0;
    const int vw = w - vx - (t % 3 == 0 ? int(rng.below(20)) : 0);
    const int vh = h - vy - (t % 3 == 0 ? int(rng.below(20)) : 0);
    s.viewport = {double(vx), double(vy), double(vw), double(vh)};
    s.shade_model = r3::ShadeModel::flat;
    // Identity matrices and normalised device coordinates that are multiples of 2^-10: the
    // viewport transform is then exact in float, so the snapped window coordinates are
    // known exactly (rounded half to even, as the hardware conversion does).
    const double size = t % 4 == 0 ? 1.5 : 0.12;
    const double cx = rng.uniform(-1.1, 1.1), cy = rng.uniform(-1.1, 1.1);
    float pos[6];
    double win[6];
    for (int k = 0; k < 3; ++k) {
      pos[2 * k] = float(std::round((cx + rng.uniform(-size, size)) * 1024) / 1024);
      pos[2 * k + 1] = float(std::round((cy + rng.uniform(-size, size)) * 1024) / 1024);
      win[2 * k] = double(pos[2 * k]) * (vw / 2.0) + (vx + vw / 2.0);
      win[2 * k + 1] = double(pos[2 * k + 1]) * (vh / 2.0) + (vy + vh / 2.0);
    }
    fb.clear_color({0, 0, 0, 0});
    r3::VertexArrays a;
    a.count = 3;
    a.positions = {pos, 2, 0};
    ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, 3, {}}).ok());
    // Triangles crossing the viewport are clipped first; compare only unclipped ones.
    bool inside = true;
    for (int k = 0; k < 3; ++k) {
      inside = inside && std::abs(pos[2 * k]) <= 1 && std::abs(pos[2 * k + 1]) <= 1;
    }
    std::uint64_t covered = 0;
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        const bool got = fb.color().at(i, j).a != 0;
        covered += got;
        const bool in_viewport = i >= vx && i < vx + vw && j >= vy && j < vy + vh;
        if (!in_viewport) {
          ASSERT_FALSE(got) << "outside the viewport: triangle " << t;
          continue;
        }
        if (!inside) continue;
        std::array<std::int64_t, 3> fx{}, fy{};
        for (int k = 0; k < 3; ++k) {
          fx[std::size_t(k)] = std::int64_t(std::nearbyint(win[2 * k] * 256));
          fy[std::size_t(k)] = std::int64_t(std::nearbyint(win[2 * k + 1] * 256));
        }
        ASSERT_EQ(got, reference_inside(fx, fy, i, j))
            << "triangle " << t << " pixel " << i << "," << j;
      }
    }
    ASSERT_EQ(covered, renderer.last_stats().fragments) << t;
  }
}

// Draws `mesh` under `modelview` one triangle at a time (flat white, no depth test) and
// counts, per pixel, the front-facing and the back-facing triangles covering it.
struct Coverings {
  std::vector<int> front, back;
};

Coverings coverings(const r3::Mesh& mesh, const rastrum::Mat4& modelview, int size) {
  auto fb = r3::Framebuffer::create(size, size).value();
  r3::Renderer renderer(1);
  r3::RenderState s;
  s.set_viewport_to(size, size);
  s.projection = r3::glu_perspective(40, 1, 1, 20).value();
  s.modelview = modelview;
  s.shade_model = r3::ShadeModel::flat;
  s.cull = true;
  r3::VertexArrays a;
  a.count = mesh.vertex_count();
  a.positions = {mesh.positions.data(), 3, 0};
  Coverings c;
  c.front.assign(std::size_t(size) * std::size_t(size), 0);
  c.back = c.front;
  for (r3::Faces culled : {r3::Faces::back, r3::Faces::front}) {
    s.cull_faces = culled;
    std::vector<int>& count = culled == r3::Faces::back ? c.front : c.back;
    for (std::size_t t = 0; t < mesh.triangle_count(); ++t) {
      fb.clear_color({0, 0, 0, 0});
      const std::span<const std::uint32_t> tri(mesh.indices.data() + 3 * t, 3);
      EXPECT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, 3, tri}).ok());
      if (renderer.last_stats().fragments == 0) continue;
      const auto pixels = fb.color().pixels();
      for (std::size_t k = 0; k < pixels.size(); ++k)
        count[k] += pixels[k].a != 0 ? 1 : 0;
    }
  }
  return c;
}

TEST(Watertightness, ClosedMeshesInRandomOrientationsCoverTheirSilhouetteExactlyOnce) {
  // Seen from outside, a ray through a pixel centre enters a closed, consistently oriented
  // mesh as often as it leaves it: front-facing and back-facing coverings are equal at
  // every pixel, in every orientation. A crack along a shared edge breaks the equality on
  // one side, a pixel drawn by both neighbours on the other. A convex mesh is entered at
  // most once: its front faces cover each silhouette pixel exactly once, and one draw call
  // of the whole mesh with back faces culled writes exactly those pixels.
  Rng rng{77};
  const r3::Mesh meshes[] = {r3::make_sphere(1.2, 24, 16).value(), r3::make_cube(1.8).value(),
                             r3::make_torus(0.35, 0.9, 12, 20).value()};
  const int size = 72;
  int torus_layers = 0;
  for (int m = 0; m < 3; ++m) {
    for (int round = 0; round < 12; ++round) {
      const double angle = rng.uniform(0, 360);
      const rastrum::Mat4 mv =
          r3::gl_translate(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), -6) *
          r3::gl_rotate(angle, rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0.1, 1)).value();
      const Coverings c = coverings(meshes[m], mv, size);
      int silhouette = 0, layered = 0;  // pixels covered once or more, twice or more
      for (std::size_t k = 0; k < c.front.size(); ++k) {
        ASSERT_EQ(c.front[k], c.back[k]) << "mesh " << m << " round " << round << " pixel " << k;
        silhouette += c.front[k] > 0;
        layered += c.front[k] > 1;
        if (m < 2) {
          ASSERT_LE(c.front[k], 1) << "convex mesh " << m << " pixel " << k;
        }
      }
      EXPECT_GT(silhouette, 300);
      if (m == 2) {
        torus_layers += layered;
        continue;
      }
      auto fb = r3::Framebuffer::create(size, size).value();
      fb.clear_color({0, 0, 0, 0});
      r3::Renderer renderer(2);
      r3::RenderState s;
      s.set_viewport_to(size, size);
      s.projection = r3::glu_perspective(40, 1, 1, 20).value();
      s.modelview = mv;
      s.cull = true;
      r3::VertexArrays a;
      a.count = meshes[m].vertex_count();
      a.positions = {meshes[m].positions.data(), 3, 0};
      ASSERT_TRUE(
          renderer
              .draw(fb, s, a,
                    {r3::Primitive::triangles, 0, meshes[m].indices.size(), meshes[m].indices})
              .ok());
      EXPECT_EQ(renderer.last_stats().fragments, std::uint64_t(silhouette));
      const auto pixels = fb.color().pixels();
      for (std::size_t k = 0; k < pixels.size(); ++k) {
        ASSERT_EQ(pixels[k].a != 0, c.front[k] == 1) << "mesh " << m << " pixel " << k;
      }
    }
  }
  EXPECT_GT(torus_layers, 0);  // seen edge-on, the torus covers pixels twice
}

TEST(Renderer, ProvokingVertexIsLastForTrianglesAndFirstForPolygons) {
  auto fb = r3::Framebuffer::create(32, 32).value();
  r3::Renderer renderer(1);
  r3::RenderState s = window_state(32, 32);
  s.shade_model = r3::ShadeModel::flat;
  const float pos[] = {2, 2, 30, 2, 30, 30, 2, 30};
  const std::uint8_t col[] = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 9, 9, 9, 255};
  r3::VertexArrays a;
  a.count = 4;
  a.positions = {pos, 2, 0};
  a.colors8 = {col, 4, 0};
  const std::uint32_t tri[] = {0, 1, 2};
  ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, 3, tri}).ok());
  EXPECT_EQ(fb.color().at(25, 10), (Rgba8{0, 0, 255, 255}));
  fb.clear_color({0, 0, 0, 0});
  ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::polygon, 0, 4, {}}).ok());
  EXPECT_EQ(fb.color().at(16, 16), (Rgba8{255, 0, 0, 255}));
  fb.clear_color({0, 0, 0, 0});
  ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::quads, 0, 4, {}}).ok());
  EXPECT_EQ(fb.color().at(16, 16), (Rgba8{9, 9, 9, 255}));
}

TEST(Renderer, CullingByWindowSignedArea) {
  auto fb = r3::Framebuffer::create(16, 16).value();
  r3::Renderer renderer(1);
  r3::RenderState s = window_state(16, 16);
  s.cull = true;
  const float ccw[] = {1, 1, 15, 1, 8, 15};
  const float cw[] = {1, 1, 8, 15, 15, 1};
  r3::VertexArrays a;
  a.count = 3;
  for (r3::FrontFace ff : {r3::FrontFace::ccw, r3::FrontFace::cw}) {
    for (r3::Faces cull : {r3::Faces::back, r3::Faces::front, r3::Faces::front_and_back}) {
      s.front_face = ff;
      s.cull_faces = cull;
      for (const float* p : {ccw, cw}) {
        a.positions = {p, 2, 0};
        ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, 3, {}}).ok());
        const bool front = (p == ccw) == (ff == r3::FrontFace::ccw);
        const bool culled = cull == r3::Faces::front_and_back ||
                            (cull == r3::Faces::back && !front) ||
                            (cull == r3::Faces::front && front);
        EXPECT_EQ(renderer.last_stats().culled, culled ? 1u : 0u);
        EXPECT_EQ(renderer.last_stats().fragments > 0, !culled);
      }
    }
  }
}

// Random triangles in clip space with random depths; each its own colour.
Soup random_soup(Rng& rng, int n) {
  Soup s;
  for (int t = 0; t < n; ++t) {
    const double cx = rng.uniform(-0.5, 0.5), cy = rng.uniform(-0.5, 0.5),
                 cz = rng.uniform(-0.6, 0.6);
    for (int k = 0; k < 3; ++k) {
      s.positions.push_back(float(cx + rng.uniform(-0.5, 0.5)));
      s.positions.push_back(float(cy + rng.uniform(-0.5, 0.5)));
      s.positions.push_back(float(cz + rng.uniform(-0.3, 0.3)));
      s.positions.push_back(1);
    }
    const std::uint32_t id = std::uint32_t(t + 1);
    for (int k = 0; k < 3; ++k) {
      s.colors.push_back(std::uint8_t(id & 255));
      s.colors.push_back(std::uint8_t(id >> 8 & 255));
      s.colors.push_back(0);
      s.colors.push_back(255);
    }
  }
  return s;
}

TEST(Renderer, DepthTestMatchesRayCast) {
  // Every pixel shows the nearest triangle whose exact coverage holds the pixel centre
  // (ray cast per pixel over all triangles in double precision); pixels where two
  // candidates' depths are within the depth buffer's rounding are ambiguous and skipped.
  Rng rng{21};
  const int w = 96, h = 80;
  int compared = 0, ambiguous = 0;
  for (int round = 0; round < 8; ++round) {
    Soup soup = random_soup(rng, 60);
    auto fb = r3::Framebuffer::create(w, h).value();
    fb.clear_color({0, 0, 0, 0});
    fb.clear_depth(1.0);
    r3::RenderState s;
    s.set_viewport_to(w, h);
    s.shade_model = r3::ShadeModel::flat;
    s.depth_test = true;
    r3::VertexArrays a;
    a.count = soup.positions.size() / 4;
    a.positions = {soup.positions.data(), 4, 0};
    a.colors8 = {soup.colors.data(), 4, 0};
    r3::Renderer renderer(2);
    ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, a.count, {}}).ok());
    for (int j = 0; j < h; ++j) {
      for (int i = 0; i < w; ++i) {
        double best = 2, second = 2;
        int best_id = 0;
        for (std::size_t t = 0; t < a.count / 3; ++t) {
          std::array<std::int64_t, 3> fx{}, fy{};
          double zx[3], zy[3], zz[3];
          for (int k = 0; k < 3; ++k) {
            const float* p = &soup.positions[(3 * t + std::size_t(k)) * 4];
            zx[k] = (double(p[0]) + 1) * w / 2;
            zy[k] = (double(p[1]) + 1) * h / 2;
            zz[k] = (double(p[2]) + 1) / 2;
            fx[std::size_t(k)] = std::llround(zx[k] * 256);
            fy[std::size_t(k)] = std::llround(zy[k] * 256);
          }
          if (!reference_inside(fx, fy, i, j)) continue;
          // Depth at the centre by barycentric coordinates in double.
          const double px = i + 0.5, py = j + 0.5;
          const double det = (zx[1] - zx[0]) * (zy[2] - zy[0]) - (zx[2] - zx[0]) * (zy[1] - zy[0]);
          const double b1 = ((px - zx[0]) * (zy[2] - zy[0]) - (zx[2] - zx[0]) * (py - zy[0])) / det;
          const double b2 = ((zx[1] - zx[0]) * (py - zy[0]) - (px - zx[0]) * (zy[1] - zy[0])) / det;
          const double z = zz[0] + b1 * (zz[1] - zz[0]) + b2 * (zz[2] - zz[0]);
          if (z < best) {
            second = best;
            best = z;
            best_id = int(t + 1);
          } else if (z < second) {
            second = z;
          }
        }
        const Rgba8 p = fb.color().at(i, j);
        const int got = p.a == 0 ? 0 : p.r | p.g << 8;
        if (second < 1.5 && second - best < 1e-5) {
          ++ambiguous;
          continue;
        }
        ++compared;
        ASSERT_EQ(got, best_id) << "pixel " << i << "," << j << " round " << round;
      }
    }
  }
  EXPECT_GT(compared, 50000);
  EXPECT_LT(ambiguous, compared / 50);
}

TEST(Renderer, EveryDepthFunctionAgainstAClearedBuffer) {
  using r3::CompareFunc;
  const std::pair<CompareFunc, bool> cases[] = {
      {CompareFunc::never, false},  {CompareFunc::less, true},     {CompareFunc::equal, false},
      {CompareFunc::lequal, true},  {CompareFunc::greater, false}, {CompareFunc::notequal, true},
      {CompareFunc::gequal, false}, {CompareFunc::always, true}};
  for (auto [func, passes] : cases) {
    auto fb = r3::Framebuffer::create(8, 8).value();
    fb.clear_color({0, 0, 0, 0});
    fb.clear_depth(0.75);
    r3::Renderer renderer(1);
    r3::RenderState s = window_state(8, 8);
    s.depth_test = true;
    s.depth_func = func;
    s.projection = rastrum::Mat4::identity();
    const float pos[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};  // window z = 0.5
    r3::VertexArrays a;
    a.count = 4;
    a.positions = {pos, 3, 0};
    ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::quads, 0, 4, {}}).ok());
    EXPECT_EQ(renderer.last_stats().fragments, passes ? 64u : 0u);
    EXPECT_EQ(fb.depth_at(3, 3),
              passes ? std::uint32_t(std::lround(0.5 * r3::Framebuffer::kDepthMax))
                     : std::uint32_t(std::lround(0.75 * r3::Framebuffer::kDepthMax)));
  }
}

TEST(Renderer, SameBytesForAnyThreadCount) {
  Rng rng{33};
  Soup soup = random_soup(rng, 3000);
  std::vector<rastrum::Image> images;
  for (int threads : {1, 2, 3}) {
    auto fb = r3::Framebuffer::create(300, 200).value();
    fb.clear_depth(1.0);
    r3::RenderState s;
    s.set_viewport_to(300, 200);
    s.depth_test = true;
    r3::VertexArrays a;
    a.count = soup.positions.size() / 4;
    a.positions = {soup.positions.data(), 4, 0};
    a.colors8 = {soup.colors.data(), 4, 0};
    r3::Renderer renderer(threads);
    ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, a.count, {}}).ok());
    images.push_back(fb.color());
  }
  EXPECT_EQ(images[0], images[1]);
  EXPECT_EQ(images[0], images[2]);
}

TEST(Renderer, SmallFlatTrianglesLandInOrderAsTheExactCoverageSays) {
  // W1's kind of draw (small flat triangles, no depth test): one thread rasterizes them in
  // order over the whole framebuffer, two and three threads tile by tile. Every pixel must
  // show the last triangle whose exact coverage holds its centre, in both, with a width
  // that cuts the last group of pixels and a scissor box that cuts groups and tiles.
  const int w = 301, h = 203;
  Rng rng{77};
  const int n = 4000;
  std::vector<float> pos;
  std::vector<std::uint8_t> col;
  std::vector<std::array<std::int64_t, 6>> fixed;
  for (int t = 0; t < n; ++t) {
    const double size = t % 50 == 0 ? 0.3 : rng.uniform(0.01, 0.08);
    const double cx = rng.uniform(-0.65, 0.65), cy = rng.uniform(-0.65, 0.65);
    std::array<std::int64_t, 6> f{};
    for (int k = 0; k < 3; ++k) {
      // Multiples of 2^-10 in normalised device coordinates: the viewport transform is
      // exact in float, so the snapped window coordinates are known exactly.
      const float x = float(std::round((cx + rng.uniform(-size, size)) * 1024) / 1024);
      const float y = float(std::round((cy + rng.uniform(-size, size)) * 1024) / 1024);
      pos.insert(pos.end(), {x, y});
      f[std::size_t(2 * k)] = std::int64_t(std::nearbyint((double(x) * (w / 2.0) + w / 2.0) * 256));
      f[std::size_t(2 * k + 1)] =
          std::int64_t(std::nearbyint((double(y) * (h / 2.0) + h / 2.0) * 256));
      col.insert(col.end(), {std::uint8_t((t + 1) & 255), std::uint8_t((t + 1) >> 8), 7, 255});
    }
    fixed.push_back(f);
  }
  for (const bool scissor : {false, true}) {
    const int sx = scissor ? 37 : 0, sy = scissor ? 21 : 0;
    const int sw = scissor ? 201 : w, sh = scissor ? 150 : h;
    std::vector<int> expected(std::size_t(w) * h, 0);
    for (int t = 0; t < n; ++t) {
      const auto& f = fixed[std::size_t(t)];
      for (int j = sy; j < sy + sh; ++j) {
        for (int i = sx; i < sx + sw; ++i) {
          if (reference_inside({f[0], f[2], f[4]}, {f[1], f[3], f[5]}, i, j))
            expected[std::size_t(j) * w + std::size_t(i)] = t + 1;
        }
      }
    }
    for (int threads : {1, 2, 3}) {
      auto fb = r3::Framebuffer::create(w, h).value();
      fb.clear_color({0, 0, 0, 0});
      r3::RenderState s;
      s.set_viewport_to(w, h);
      s.shade_model = r3::ShadeModel::flat;
      s.scissor = {scissor, sx, sy, sw, sh};
      r3::VertexArrays a;
      a.count = std::size_t(3 * n);
      a.positions = {pos.data(), 2, 0};
      a.colors8 = {col.data(), 4, 0};
      r3::Renderer renderer(threads);
      ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, a.count, {}}).ok());
      std::size_t drawn = 0;
      for (int j = 0; j < h; ++j) {
        for (int i = 0; i < w; ++i) {
          const Rgba8 p = fb.color().at(i, j);
          const int got = p.a == 0 ? 0 : p.r + 256 * p.g;
          const int want = expected[std::size_t(j) * w + std::size_t(i)];
          drawn += want != 0;
          ASSERT_EQ(got, want) << threads << " threads, pixel " << i << "," << j;
        }
      }
      EXPECT_GT(drawn, std::size_t(sw) * std::size_t(sh) / 3);  // the triangles cover much
    }
  }
}

TEST(Renderer, TrianglesFinishedAtSetupEqualTheTileRasterizer) {
  // A triangle whose box holds at most four pixels is finished at setup: its covered
  // pixels become fragment records with depth and colour already computed, and, drawn in
  // order, those that already fail the depth test are dropped unshaded. An alpha test that always
  // passes sends the same triangles through the general tile rasterizer instead; colour, depth and
  // the fragments written must agree bit for bit, under perspective, smooth and flat, with and
  // without depth writes, by one thread, by bands (2, 3) and by tiles (5), from arrays and through
  // indices.
  const int w = 157, h = 101;
  Rng rng{91};
  const int n = 20000;
  std::vector<float> pos, col;
  for (int t = 0; t < n; ++t) {
    const double cx = rng.uniform(-1, 1), cy = rng.uniform(-1, 1), cz = rng.uniform(-0.9, 0.9);
    const double size = t % 10 == 0 ? 0.2 : rng.uniform(0.005, 0.03);  // most a pixel or two
    for (int k = 0; k < 3; ++k) {
      const double cw = rng.uniform(1, 3);  // a different w per vertex: perspective planes
      pos.insert(pos.end(), {float((cx + rng.uniform(-size, size)) * cw),
                             float((cy + rng.uniform(-size, size)) * cw),
                             float((cz + rng.uniform(-0.05, 0.05)) * cw), float(cw)});
      col.insert(col.end(), {float(rng.unit()), float(rng.unit()), float(rng.unit()), 1});
    }
  }
  std::vector<std::uint32_t> in_order(std::size_t(3 * n));
  for (std::size_t k = 0; k < in_order.size(); ++k)
    in_order[k] = std::uint32_t(k);
  std::uint64_t finished_pixels = 0;
  for (const r3::ShadeModel shade : {r3::ShadeModel::smooth, r3::ShadeModel::flat}) {
    for (const r3::CompareFunc func : {r3::CompareFunc::less, r3::CompareFunc::lequal,
                                       r3::CompareFunc::greater, r3::CompareFunc::gequal}) {
      for (const bool mask : {true, false}) {
        for (int threads : {1, 2, 3, 5}) {
          for (const bool indexed : {false, true}) {
            std::vector<r3::Framebuffer> results;
            std::uint64_t written[2] = {0, 0};
            for (const bool general : {false, true}) {
              auto fb = r3::Framebuffer::create(w, h).value();
              fb.clear_color({0, 0, 0, 0});
              fb.clear_depth(
                  func == r3::CompareFunc::greater || func == r3::CompareFunc::gequal ? 0.0 : 1.0);
              r3::RenderState s;
              s.set_viewport_to(w, h);
              s.depth_test = true;
              s.depth_func = func;
              s.depth_mask = mask;
              s.shade_model = shade;
              s.alpha_test = general;
              s.alpha_func = r3::CompareFunc::gequal;  // alpha >= 0: every fragment passes
              r3::VertexArrays a;
              a.count = std::size_t(3 * n);
              a.positions = {pos.data(), 4, 0};
              a.colors = {col.data(), 4, 0};
              r3::Renderer renderer(threads);
              const r3::DrawCall call{r3::Primitive::triangles, 0, a.count,
                                      indexed ? std::span<const std::uint32_t>(in_order)
                                              : std::span<const std::uint32_t>()};
              ASSERT_TRUE(renderer.draw(fb, s, a, call).ok());
              written[general ? 1 : 0] = renderer.last_stats().fragments;
              results.push_back(std::move(fb));
            }
            const std::string where = "threads " + std::to_string(threads) +
                                      (indexed ? " indexed" : "") + " func " +
                                      std::to_string(int(func)) + (mask ? "" : " no writes");
            EXPECT_EQ(written[0], written[1]) << where;
            for (int j = 0; j < h; ++j) {
              for (int i = 0; i < w; ++i) {
                const Rgba8 p = results[0].color().at(i, j), q = results[1].color().at(i, j);
                ASSERT_TRUE(p.r == q.r && p.g == q.g && p.b == q.b && p.a == q.a)
                    << "pixel " << i << "," << j << " " << where;
                ASSERT_EQ(results[0].depth_at(i, j), results[1].depth_at(i, j))
                    << "pixel " << i << "," << j << " " << where;
                finished_pixels += p.a != 0;
              }
            }
          }
        }
      }
    }
  }
  // The triangles cover much.
  EXPECT_GT(finished_pixels, std::uint64_t(2 * 4 * 2 * 4 * 2 * w * h / 2));
}

TEST(Renderer, IndexedDrawTransformsSharedVerticesOnce) {
  // A grid of (n + 1)^2 vertices and 2 n^2 triangles.
  const int n = 50;
  std::vector<float> pos;
  for (int r = 0; r <= n; ++r) {
    for (int c = 0; c <= n; ++c) {
      pos.push_back(float(c) / n * 2 - 1);
      pos.push_back(float(r) / n * 2 - 1);
    }
  }
  std::vector<std::uint32_t> idx;
  for (int r = 0; r < n; ++r) {
    for (int c = 0; c < n; ++c) {
      const std::uint32_t a = std::uint32_t(r * (n + 1) + c), b = a + 1, e = a + n + 1, f = e + 1;
      idx.insert(idx.end(), {a, b, f, a, f, e});
    }
  }
  auto fb = r3::Framebuffer::create(100, 100).value();
  r3::Renderer renderer(2);
  r3::RenderState s;
  s.set_viewport_to(100, 100);
  r3::VertexArrays a;
  a.count = pos.size() / 2;
  a.positions = {pos.data(), 2, 0};
  ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, idx.size(), idx}).ok());
  EXPECT_EQ(renderer.last_stats().vertices_transformed, std::uint64_t((n + 1) * (n + 1)));
  EXPECT_EQ(renderer.last_stats().fragments, 100u * 100u);  // watertight grid
}

TEST(Renderer, UserClipPlaneKeepsOneHalf) {
  auto fb = r3::Framebuffer::create(40, 40).value();
  r3::Renderer renderer(1);
  r3::RenderState s;
  s.set_viewport_to(40, 40);
  ASSERT_TRUE(r3::set_clip_plane(s, 0, {1, 0, 0, 0}, rastrum::Mat4::identity()).ok());  // x >= 0
  const float pos[] = {-1, -1, 1, -1, 1, 1, -1, 1};
  r3::VertexArrays a;
  a.count = 4;
  a.positions = {pos, 2, 0};
  ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::quads, 0, 4, {}}).ok());
  EXPECT_EQ(renderer.last_stats().fragments, 20u * 40u);
  EXPECT_EQ(fb.color().at(19, 5).a, 0);
  EXPECT_EQ(fb.color().at(20, 5), (Rgba8{255, 255, 255, 255}));
}

TEST(Renderer, GeometryBehindTheEyeIsClippedAway) {
  // A perspective projection and a triangle reaching behind the eye: only the part in
  // front of the near plane is drawn, and nothing wraps around.
  auto fb = r3::Framebuffer::create(64, 64).value();
  fb.clear_color({0, 0, 0, 0});
  r3::Renderer renderer(1);
  r3::RenderState s;
  s.set_viewport_to(64, 64);
  s.projection = r3::glu_perspective(90, 1, 0.5, 10).value();
  const float pos[] = {-1, -1, -2, 1, -1, -2, 0, -1, 5};  // the last vertex is behind
  r3::VertexArrays a;
  a.count = 3;
  a.positions = {pos, 3, 0};
  ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, 3, {}}).ok());
  EXPECT_EQ(renderer.last_stats().clipped, 1u);
  // The floor triangle is below the horizon: nothing in the upper half.
  for (int j = 33; j < 64; ++j)
    for (int i = 0; i < 64; ++i)
      ASSERT_EQ(fb.color().at(i, j).a, 0) << i << "," << j;
  EXPECT_GT(renderer.last_stats().fragments, 100u);
}

TEST(Renderer, TheGlCameraLooksDownMinusZ) {
  // The notes ask which way the GL camera looks. In eye coordinates the eye sits at the
  // origin and gluPerspective's volume lies at -far <= z <= -near: the same triangle is
  // drawn at z = -5 and clipped away at z = +5. gluLookAt therefore maps the direction
  // centre - eye onto -z.
  auto fb = r3::Framebuffer::create(32, 32).value();
  r3::Renderer renderer(1);
  r3::RenderState s;
  s.set_viewport_to(32, 32);
  s.projection = r3::glu_perspective(60, 1, 1, 10).value();
  for (float z : {-5.0f, 5.0f}) {
    const float pos[] = {-1, -1, z, 1, -1, z, 0, 1, z};
    r3::VertexArrays a;
    a.count = 3;
    a.positions = {pos, 3, 0};
    ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, 3, {}}).ok());
    EXPECT_EQ(renderer.last_stats().fragments > 0, z < 0) << z;
  }
  const rastrum::Mat4 view = r3::glu_look_at({3, 2, 1}, {3, 2, -7}, {0, 1, 0}).value();
  const r3::Vec4 ahead = r3::apply(view, {3, 2, -2, 1});
  EXPECT_NEAR(ahead.z, -3, 1e-12);
  EXPECT_NEAR(ahead.x, 0, 1e-12);
}

TEST(Renderer, StripsFansAndQuadStripsCoverWhatTheirTrianglesCover) {
  // The same region as a triangle strip, a quad strip, a fan and independent triangles:
  // the same pixels, each written once, and every strip triangle front-facing (culling
  // back faces removes nothing).
  const int w = 64, h = 48;
  std::vector<float> pos;
  Rng rng{91};
  for (int k = 0; k <= 8; ++k) {
    pos.push_back(float(k * 8 + rng.uniform(-2, 2)));
    pos.push_back(float(4 + rng.uniform(-2, 2)));
    pos.push_back(float(k * 8 + rng.uniform(-2, 2)));
    pos.push_back(float(40 + rng.uniform(-2, 2)));
  }
  // Strip order: bottom, top, bottom, top ... is counter-clockwise for the first triangle.
  std::vector<std::uint32_t> triangles;
  for (std::uint32_t k = 0; k + 2 < 18; ++k) {
    if (k % 2 == 0) {
      triangles.insert(triangles.end(), {k, k + 2, k + 1});
    } else {
      triangles.insert(triangles.end(), {k, k + 1, k + 2});
    }
  }
  // The strip's vertices 0, 2, 4, ... run along the bottom: reversed bottom then top is a
  // strip with the opposite winding; cull = back then removes everything.
  auto draw = [&](r3::Primitive mode, std::span<const std::uint32_t> indices, bool cull) {
    auto fb = r3::Framebuffer::create(w, h).value();
    fb.clear_color({0, 0, 0, 0});
    r3::Renderer renderer(2);
    r3::RenderState s = window_state(w, h);
    s.cull = cull;
    s.front_face = r3::FrontFace::cw;  // bottom, top, bottom ... turns clockwise here
    r3::VertexArrays a;
    a.count = pos.size() / 2;
    a.positions = {pos.data(), 2, 0};
    const std::size_t n = indices.empty() ? a.count : indices.size();
    EXPECT_TRUE(renderer.draw(fb, s, a, {mode, 0, n, indices}).ok());
    return std::pair{fb.color(), renderer.last_stats()};
  };
  const auto [strip, strip_stats] = draw(r3::Primitive::triangle_strip, {}, true);
  const auto [quads, quad_stats] = draw(r3::Primitive::quad_strip, {}, true);
  const auto [tris, tri_stats] = draw(r3::Primitive::triangles, triangles, false);
  EXPECT_EQ(strip_stats.culled, 0u);
  EXPECT_EQ(quad_stats.culled, 0u);
  EXPECT_EQ(strip, tris);
  EXPECT_EQ(quads, tris);
  std::uint64_t covered = 0;
  for (Rgba8 p : tris.pixels())
    covered += p.a != 0;
  EXPECT_EQ(strip_stats.fragments, covered);
  EXPECT_EQ(quad_stats.fragments, covered);
  EXPECT_GT(covered, 1500u);
  // A fan around the first vertex of a convex polygon covers the polygon like GL_POLYGON.
  const float ring[] = {32, 4, 52, 10, 60, 26, 48, 42, 20, 44, 6, 28, 10, 10};
  auto ring_draw = [&](r3::Primitive mode) {
    auto fb = r3::Framebuffer::create(w, h).value();
    fb.clear_color({0, 0, 0, 0});
    r3::Renderer renderer(1);
    r3::RenderState s = window_state(w, h);
    r3::VertexArrays a;
    a.count = 7;
    a.positions = {ring, 2, 0};
    EXPECT_TRUE(renderer.draw(fb, s, a, {mode, 0, 7, {}}).ok());
    return std::pair{fb.color(), renderer.last_stats().fragments};
  };
  const auto [fan, fan_fragments] = ring_draw(r3::Primitive::triangle_fan);
  const auto [polygon, polygon_fragments] = ring_draw(r3::Primitive::polygon);
  EXPECT_EQ(fan, polygon);
  EXPECT_EQ(fan_fragments, polygon_fragments);
}

TEST(Renderer, NormalizeAndRescaleNormalUndoAUniformScale) {
  // A lit quad facing the light: under a modelview that scales by 3 the inverse transpose
  // shrinks its normal to length 1/3, so the diffuse term drops to a third; GL_NORMALIZE
  // and GL_RESCALE_NORMAL both bring back the unscaled colour.
  auto render = [](double scale, bool normalize, bool rescale) {
    auto fb = r3::Framebuffer::create(8, 8).value();
    r3::Renderer renderer(1);
    r3::RenderState s;
    s.set_viewport_to(8, 8);
    s.modelview = r3::gl_scale(scale, scale, scale);
    s.projection = r3::gl_ortho(-4, 4, -4, 4, -4, 4).value();
    s.lighting = true;
    s.normalize = normalize;
    s.rescale_normal = rescale;
    s.light.lights[0].enabled = true;
    s.light.front.diffuse = {0.3f, 0.3f, 0.3f, 1};
    s.light.front.ambient = {0, 0, 0, 1};
    s.light.model.ambient = {0, 0, 0, 1};
    const float pos[] = {-1, -1, 0, 1, -1, 0, 1, 1, 0, -1, 1, 0};
    const float nrm[] = {0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1};
    r3::VertexArrays a;
    a.count = 4;
    a.positions = {pos, 3, 0};
    a.normals = {nrm, 3, 0};
    EXPECT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::quads, 0, 4, {}}).ok());
    return fb.color().at(4, 4);
  };
  const Rgba8 plain = render(1, false, false);
  EXPECT_EQ(plain.r, 77);                    // 0.3 x 255, rounded
  EXPECT_EQ(render(3, false, false).r, 26);  // n . L = 1/3: 0.1 x 255, rounded
  EXPECT_EQ(render(3, true, false), plain);
  EXPECT_EQ(render(3, false, true), plain);
}

TEST(Renderer, PointsAreSquaresCentredAsGlSays) {
  auto fb = r3::Framebuffer::create(16, 16).value();
  r3::Renderer renderer(1);
  r3::RenderState s = window_state(16, 16);
  const float pos[] = {5.3f, 5.8f};
  r3::VertexArrays a;
  a.count = 1;
  a.positions = {pos, 2, 0};
  for (int size : {1, 2, 3, 4}) {
    fb.clear_color({0, 0, 0, 0});
    s.point_size = size;
    ASSERT_TRUE(renderer.draw(fb, s, a, {r3::Primitive::points, 0, 1, {}}).ok());
    EXPECT_EQ(renderer.last_stats().fragments, std::uint64_t(size * size));
    // Odd sizes centre on pixel (5, 5); even ones on the corner (5, 6).
    const int i0 = size % 2 ? 5 - (size - 1) / 2 : 5 - size / 2;
    const int j0 = size % 2 ? 5 - (size - 1) / 2 : 6 - size / 2;
    EXPECT_EQ(fb.color().at(i0, j0).a, 255) << size;
    EXPECT_EQ(fb.color().at(i0 + size - 1, j0 + size - 1).a, 255) << size;
  }
}

TEST(Renderer, BadInputIsAnErrorNotACrash) {
  auto fb = r3::Framebuffer::create(8, 8).value();
  r3::Renderer renderer(1);
  r3::RenderState s;
  const float pos[] = {0, 0, 1, 0, 1, 1};
  r3::VertexArrays a;
  a.count = 3;
  a.positions = {pos, 2, 0};
  EXPECT_FALSE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, 3, {}}).ok());  // viewport
  s.set_viewport_to(8, 8);
  const std::uint32_t bad[] = {0, 1, 3};
  EXPECT_FALSE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, 3, bad}).ok());
  EXPECT_FALSE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 1, 3, {}}).ok());
  r3::VertexArrays none;
  none.count = 3;
  EXPECT_FALSE(renderer.draw(fb, s, none, {r3::Primitive::triangles, 0, 3, {}}).ok());
  s.modelview.m[0][0] = std::nan("");
  EXPECT_FALSE(renderer.draw(fb, s, a, {r3::Primitive::triangles, 0, 3, {}}).ok());
  EXPECT_FALSE(r3::Framebuffer::create(1000000, 1000000).ok());
}

}  // namespace
