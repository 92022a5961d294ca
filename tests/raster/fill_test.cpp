// Seed fills against a plain breadth-first search over pixels (a queue of pixels and a
// visited array, written independently of the span algorithm), on seeded random mazes and
// noise images, plus the notes' cautions and the degenerate cases.
#include "rastrum/raster/fill.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "rastrum/raster/line.hpp"

namespace rastrum::raster {
namespace {

constexpr Rgba8 kBlack{0, 0, 0, 255};
constexpr Rgba8 kWhite{255, 255, 255, 255};
constexpr Rgba8 kRed{220, 30, 40, 255};
constexpr Rgba8 kGreen{20, 200, 60, 255};
constexpr Rgba8 kBlue{30, 60, 230, 255};
constexpr Rgba8 kGlass{40, 90, 200, 128};

Image make(int width, int height, Rgba8 fill) {
  auto image = Image::create(width, height, fill);
  EXPECT_TRUE(image.ok());
  return std::move(image).value();
}

// Integer in [0, n) from the generator (the small modulo bias does not matter here).
int below(std::mt19937& rng, int n) {
  return static_cast<int>(rng() % static_cast<unsigned>(n));
}

// ---------------------------------------------------------------------------------------
// The oracle.

struct Expected {
  Image image;
  std::uint64_t pixels = 0;
  std::uint64_t spans = 0;
};

enum class Kind { flood, boundary };

Expected oracle_fill(const Image& input, Point2i seed, Kind kind, Rgba8 boundary, Rgba8 color,
                     Connectivity connectivity, PixelRect limit) {
  Expected out{input, 0, 0};
  const int w = input.width(), h = input.height();
  const PixelRect clip{std::max<std::int64_t>(limit.xmin, 0), std::max<std::int64_t>(limit.ymin, 0),
                       std::min<std::int64_t>(limit.xmax, w - 1),
                       std::min<std::int64_t>(limit.ymax, h - 1)};
  const Rgba8 target = input.at(int(seed.x), int(seed.y));
  auto in_region = [&](int x, int y) {
    if (!clip.contains(x, y)) return false;
    const Rgba8 p = input.at(x, y);
    return kind == Kind::flood ? p == target : p != boundary;
  };
  std::vector<char> visited(std::size_t(w) * std::size_t(h), 0);
  auto index = [&](int x, int y) { return std::size_t(y) * std::size_t(w) + std::size_t(x); };
  std::vector<std::pair<int, int>> queue;
  if (in_region(int(seed.x), int(seed.y))) {
    queue.push_back({int(seed.x), int(seed.y)});
    visited[index(int(seed.x), int(seed.y))] = 1;
  }
  const int steps = connectivity == Connectivity::eight ? 8 : 4;
  const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1};
  const int dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const auto [x, y] = queue[head];
    for (int k = 0; k < steps; ++k) {
      const int nx = x + dx[k], ny = y + dy[k];
      if (in_region(nx, ny) && !visited[index(nx, ny)]) {
        visited[index(nx, ny)] = 1;
        queue.push_back({nx, ny});
      }
    }
  }
  for (const auto& [x, y] : queue)
    put_pixel(out.image.at(x, y), color);
  out.pixels = queue.size();
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      out.spans += visited[index(x, y)] && (x == 0 || !visited[index(x - 1, y)]);
    }
  }
  return out;
}

// Runs the fill (with and without statistics) and compares it with the oracle.
void expect_matches_oracle(const Image& input, Point2i seed, Kind kind, Rgba8 boundary, Rgba8 color,
                           Connectivity connectivity, PixelRect limit, const std::string& what) {
  const Expected expected = oracle_fill(input, seed, kind, boundary, color, connectivity, limit);
  Image image = input;
  FillStats stats;
  const Status status =
      kind == Kind::flood
          ? flood_fill(image, seed, color, connectivity, limit, &stats)
          : boundary_fill(image, seed, boundary, color, connectivity, limit, &stats);
  ASSERT_TRUE(status.ok()) << what << ": " << status.message();
  ASSERT_EQ(stats.pixels, expected.pixels) << what;
  ASSERT_EQ(stats.spans, expected.spans) << what;
  ASSERT_LE(stats.peak_pending, stats.spans) << what;
  ASSERT_TRUE(image == expected.image) << what;

  Image quiet = input;
  const Status quiet_status =
      kind == Kind::flood ? flood_fill(quiet, seed, color, connectivity, limit)
                          : boundary_fill(quiet, seed, boundary, color, connectivity, limit);
  ASSERT_TRUE(quiet_status.ok()) << what;
  ASSERT_TRUE(quiet == expected.image) << what << " (without statistics)";
}

// ---------------------------------------------------------------------------------------
// Generators.

// A perfect grid maze (passages on odd coordinates, carved by a depth-first walk with an
// explicit stack), then `holes` random wall pixels knocked out to make loops and diagonal
// contacts.
Image random_maze(std::mt19937& rng, int width, int height, Rgba8 wall, Rgba8 passage, int holes) {
  Image image = make(width, height, wall);
  const int cells_x = (width - 1) / 2, cells_y = (height - 1) / 2;
  if (cells_x > 0 && cells_y > 0) {
    std::vector<char> seen(std::size_t(cells_x) * std::size_t(cells_y), 0);
    std::vector<std::pair<int, int>> stack{{below(rng, cells_x), below(rng, cells_y)}};
    seen[std::size_t(stack[0].second) * cells_x + stack[0].first] = 1;
    image.at(2 * stack[0].first + 1, 2 * stack[0].second + 1) = passage;
    const int dx[4] = {1, -1, 0, 0}, dy[4] = {0, 0, 1, -1};
    while (!stack.empty()) {
      const auto [cx, cy] = stack.back();
      int options[4], n = 0;
      for (int k = 0; k < 4; ++k) {
        const int nx = cx + dx[k], ny = cy + dy[k];
        if (nx >= 0 && nx < cells_x && ny >= 0 && ny < cells_y &&
            !seen[std::size_t(ny) * cells_x + nx]) {
          options[n++] = k;
        }
      }
      if (n == 0) {
        stack.pop_back();
        continue;
      }
      const int k = options[below(rng, n)];
      const int nx = cx + dx[k], ny = cy + dy[k];
      seen[std::size_t(ny) * cells_x + nx] = 1;
      image.at(2 * cx + 1 + dx[k], 2 * cy + 1 + dy[k]) = passage;
      image.at(2 * nx + 1, 2 * ny + 1) = passage;
      stack.push_back({nx, ny});
    }
  }
  for (int k = 0; k < holes; ++k)
    image.at(below(rng, width), below(rng, height)) = passage;
  return image;
}

// Each pixel one of the first `colors` palette entries, the first one more likely.
Image random_noise(std::mt19937& rng, int width, int height, int colors) {
  const Rgba8 palette[4] = {kWhite, kBlack, kRed, kGreen};
  Image image = make(width, height, kWhite);
  const int bias = below(rng, 3);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const int pick = below(rng, colors + bias);
      image.at(x, y) = palette[pick < colors ? pick : 0];
    }
  }
  return image;
}

Rgba8 random_color(std::mt19937& rng) {
  return {std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng()), std::uint8_t(rng())};
}

// ---------------------------------------------------------------------------------------
// Random cases against the oracle.

TEST(FillOracle, RandomMazesAndNoiseImages) {
  std::mt19937 rng(20240611);
  int trials = 0;
  for (int trial = 0; trial < 4000; ++trial) {
    const int shape = below(rng, 4);
    int width = 1 + below(rng, 48), height = 1 + below(rng, 48);
    if (shape == 0) width = 1;   // 1 x N
    if (shape == 1) height = 1;  // N x 1
    const bool maze = below(rng, 2) == 0;
    const Image input = maze ? random_maze(rng, width, height, kBlack, kWhite, below(rng, 12))
                             : random_noise(rng, width, height, 2 + below(rng, 3));
    Point2i seed{below(rng, width), below(rng, height)};
    if (below(rng, 8) == 0) seed = {below(rng, 2) * (width - 1), below(rng, 2) * (height - 1)};
    const Connectivity connectivity = below(rng, 2) ? Connectivity::four : Connectivity::eight;
    const Kind kind = below(rng, 2) ? Kind::flood : Kind::boundary;
    const Rgba8 seed_color = input.at(int(seed.x), int(seed.y));
    const Rgba8 boundary = below(rng, 4) ? kBlack : (below(rng, 2) ? kRed : kWhite);
    Rgba8 color;
    switch (below(rng, 6)) {
      case 0:
        color = seed_color;
        break;  // the region's own colour
      case 1:
        color = boundary;
        break;  // the boundary colour
      case 2:
        color = kGlass;
        break;  // translucent
      case 3:
        color = random_color(rng);
        break;  // any alpha, 0 included
      case 4:
        color = {boundary.r, boundary.g, boundary.b, 100};
        break;
      default:
        color = kBlue;
        break;
    }
    PixelRect limit = input.bounds();
    if (below(rng, 2) == 0) {
      // A rectangle around the seed, sometimes reaching outside the image.
      limit = {seed.x - below(rng, width + 2), seed.y - below(rng, height + 2),
               seed.x + below(rng, width + 2), seed.y + below(rng, height + 2)};
    }
    expect_matches_oracle(input, seed, kind, boundary, color, connectivity, limit,
                          "trial " + std::to_string(trial));
    if (HasFatalFailure()) return;
    ++trials;
  }
  EXPECT_EQ(trials, 4000);
}

// Long runs exercise the vector scans at every alignment and length, both directions.
TEST(FillOracle, RowsAtEveryAlignment) {
  std::mt19937 rng(7);
  for (int width = 1; width <= 40; ++width) {
    for (int pattern = 0; pattern < 20; ++pattern) {
      Image input = make(width, 3, kWhite);
      for (int x = 0; x < width; ++x) {
        if (below(rng, 9) == 0) input.at(x, 1) = kBlack;
        if (below(rng, 5) == 0) input.at(x, 0) = kBlack;
        if (below(rng, 5) == 0) input.at(x, 2) = kBlack;
      }
      for (int x = 0; x < width; ++x) {
        for (const Connectivity c : {Connectivity::four, Connectivity::eight}) {
          const std::string what = "width " + std::to_string(width) + " seed " + std::to_string(x);
          expect_matches_oracle(input, {x, 1}, Kind::flood, kBlack, kRed, c, input.bounds(), what);
          expect_matches_oracle(input, {x, 1}, Kind::boundary, kBlack, kGreen, c, input.bounds(),
                                what);
          if (HasFatalFailure()) return;
        }
      }
    }
  }
}

// A maze of about 4096 x 4096: corridors a pixel wide, 4 million cells, so the work list
// holds the branches still to visit.
TEST(FillOracle, LargeMazeAgainstOracle) {
  std::mt19937 rng(99);
  const Image input = random_maze(rng, 4095, 4095, kBlack, kWhite, 20000);
  expect_matches_oracle(input, {1, 1}, Kind::flood, kBlack, kRed, Connectivity::four,
                        input.bounds(), "flood 4");
  const Image smaller = random_maze(rng, 1023, 1023, kBlack, kWhite, 400);
  expect_matches_oracle(smaller, {1, 1}, Kind::boundary, kBlack, kGlass, Connectivity::eight,
                        smaller.bounds(), "boundary 8");
}

// ---------------------------------------------------------------------------------------
// Fill colours that a naive boundary fill loops on or blends twice.

TEST(Fill, FloodWithTheRegionsOwnColourChangesNothingAndCountsTheRegion) {
  Image image = make(16, 8, kWhite);
  for (int y = 0; y < 8; ++y)
    image.at(10, y) = kBlack;
  const Image before = image;
  FillStats stats;
  ASSERT_TRUE(flood_fill(image, {2, 3}, kWhite, Connectivity::four, &stats));
  EXPECT_TRUE(image == before);
  EXPECT_EQ(stats.pixels, 80u);
  EXPECT_EQ(stats.spans, 8u);
  EXPECT_TRUE(stats.used_visited_mask);
}

TEST(Fill, TranslucentFloodBlendsEachPixelOnce) {
  Image image = make(20, 20, kWhite);
  ASSERT_TRUE(flood_fill(image, {5, 5}, kGlass, Connectivity::eight));
  const Rgba8 once = blend_over(kGlass, kWhite);
  ASSERT_NE(once, blend_over(kGlass, once));
  for (Rgba8 p : image.pixels())
    ASSERT_EQ(p, once);
}

TEST(Fill, BoundaryFillWithTheInteriorColourDoesNotLoop) {
  // A ring around an interior that already has the fill colour in places.
  Image image = make(12, 12, kWhite);
  for (int k = 2; k <= 9; ++k) {
    image.at(k, 2) = image.at(k, 9) = image.at(2, k) = image.at(9, k) = kBlack;
  }
  image.at(5, 5) = kRed;
  image.at(6, 5) = kRed;
  FillStats stats;
  ASSERT_TRUE(boundary_fill(image, {4, 4}, kBlack, kRed, Connectivity::four, &stats));
  EXPECT_EQ(stats.pixels, 36u);  // the 6 x 6 interior, the red pixels included
  for (int y = 3; y <= 8; ++y)
    for (int x = 3; x <= 8; ++x)
      EXPECT_EQ(image.at(x, y), kRed);
  EXPECT_EQ(image.at(0, 0), kWhite);
}

TEST(Fill, TranslucentBoundaryFillBlendsEachPixelOnceOverMixedColours) {
  Image image = make(6, 1, kWhite);
  image.at(1, 0) = kRed;
  image.at(2, 0) = kGlass;
  image.at(4, 0) = kBlack;
  const Image before = image;
  FillStats stats;
  ASSERT_TRUE(boundary_fill(image, {0, 0}, kBlack, kGlass, Connectivity::four, &stats));
  EXPECT_EQ(stats.pixels, 4u);
  for (int x = 0; x < 4; ++x)
    EXPECT_EQ(image.at(x, 0), blend_over(kGlass, before.at(x, 0)));
  EXPECT_EQ(image.at(4, 0), kBlack);
  EXPECT_EQ(image.at(5, 0), kWhite);
}

TEST(Fill, BoundaryFillWithTheBoundaryColour) {
  Image image = make(10, 10, kWhite);
  for (int y = 0; y < 10; ++y)
    image.at(4, y) = kBlack;
  FillStats stats;
  ASSERT_TRUE(boundary_fill(image, {0, 0}, kBlack, kBlack, Connectivity::eight, &stats));
  EXPECT_EQ(stats.pixels, 40u);
  EXPECT_FALSE(stats.used_visited_mask);
  for (int y = 0; y < 10; ++y) {
    for (int x = 0; x < 10; ++x)
      EXPECT_EQ(image.at(x, y), x <= 4 ? kBlack : kWhite);
  }
}

TEST(Fill, BoundaryFillFromABoundaryPixelFillsNothing) {
  Image image = make(5, 5, kWhite);
  image.at(2, 2) = kBlack;
  const Image before = image;
  FillStats stats;
  stats.pixels = 99;
  ASSERT_TRUE(boundary_fill(image, {2, 2}, kBlack, kRed, Connectivity::four, &stats));
  EXPECT_TRUE(image == before);
  EXPECT_EQ(stats.pixels, 0u);
  EXPECT_EQ(stats.spans, 0u);
}

// ---------------------------------------------------------------------------------------
// The notes' caution: the boundary must be closed under the other connectivity.

// A square ring whose bottom-left corner pixel is missing: the ring is closed only through
// the diagonal step between its two neighbours.
Image ring_with_diagonal_gap(int side, int ring) {
  Image image = make(side, side, kWhite);
  const int lo = (side - ring) / 2, hi = lo + ring - 1;
  for (int k = lo; k <= hi; ++k) {
    image.at(k, lo) = image.at(k, hi) = image.at(lo, k) = image.at(hi, k) = kBlack;
  }
  image.at(lo, lo) = kWhite;
  return image;
}

TEST(FillLeak, DiagonalGapLeaksUnderEightNotFour) {
  const int side = 20, ring = 10;
  const int center = side / 2;
  const std::uint64_t interior = std::uint64_t(ring - 2) * (ring - 2);
  const std::uint64_t outside = std::uint64_t(side) * side - (4 * (ring - 1) - 1);

  Image four = ring_with_diagonal_gap(side, ring);
  FillStats stats4;
  ASSERT_TRUE(boundary_fill(four, {center, center}, kBlack, kRed, Connectivity::four, &stats4));
  EXPECT_EQ(stats4.pixels, interior);
  EXPECT_EQ(four.at(0, 0), kWhite);

  Image eight = ring_with_diagonal_gap(side, ring);
  FillStats stats8;
  ASSERT_TRUE(boundary_fill(eight, {center, center}, kBlack, kRed, Connectivity::eight, &stats8));
  EXPECT_EQ(stats8.pixels, outside);  // every pixel off the ring
  EXPECT_EQ(eight.at(0, 0), kRed);

  // The same holds for flood fill of the white region.
  Image flood = ring_with_diagonal_gap(side, ring);
  FillStats flood8;
  ASSERT_TRUE(flood_fill(flood, {center, center}, kRed, Connectivity::eight, &flood8));
  EXPECT_EQ(flood8.pixels, outside);
}

TEST(FillLeak, OutlineDrawnWithLinesHoldsFourConnectedFills) {
  // Lines are 8-connected, so a polygon outline drawn with them has diagonal steps: it holds
  // a 4-connected fill and lets an 8-connected one out.
  Image image = make(64, 64, kWhite);
  const std::vector<Point2i> diamond{{32, 4}, {60, 32}, {32, 60}, {4, 32}};
  ASSERT_TRUE(draw_polyline(image, diamond, true, kBlack));
  Image four = image, eight = image;
  ASSERT_TRUE(boundary_fill(four, {32, 32}, kBlack, kRed, Connectivity::four));
  ASSERT_TRUE(boundary_fill(eight, {32, 32}, kBlack, kRed, Connectivity::eight));
  EXPECT_EQ(four.at(0, 0), kWhite);
  EXPECT_EQ(four.at(32, 32), kRed);
  EXPECT_EQ(eight.at(0, 0), kRed);
  // Both agree with the oracle.
  expect_matches_oracle(image, {32, 32}, Kind::boundary, kBlack, kRed, Connectivity::four,
                        image.bounds(), "diamond 4");
  expect_matches_oracle(image, {32, 32}, Kind::boundary, kBlack, kRed, Connectivity::eight,
                        image.bounds(), "diamond 8");
}

// ---------------------------------------------------------------------------------------
// Degenerate images and errors.

TEST(Fill, OnePixelImage) {
  Image image = make(1, 1, kWhite);
  FillStats stats;
  ASSERT_TRUE(flood_fill(image, {0, 0}, kRed, Connectivity::eight, &stats));
  EXPECT_EQ(image.at(0, 0), kRed);
  EXPECT_EQ(stats.pixels, 1u);
  EXPECT_EQ(stats.spans, 1u);
  ASSERT_TRUE(boundary_fill(image, {0, 0}, kBlack, kGreen, Connectivity::four, &stats));
  EXPECT_EQ(image.at(0, 0), kGreen);
}

TEST(Fill, SeedsAtTheFourCorners) {
  for (const Connectivity c : {Connectivity::four, Connectivity::eight}) {
    for (const Point2i seed : {Point2i{0, 0}, Point2i{9, 0}, Point2i{0, 6}, Point2i{9, 6}}) {
      Image image = make(10, 7, kWhite);
      FillStats stats;
      ASSERT_TRUE(flood_fill(image, seed, kRed, c, &stats));
      EXPECT_EQ(stats.pixels, 70u);
      EXPECT_EQ(stats.spans, 7u);
      for (Rgba8 p : image.pixels())
        EXPECT_EQ(p, kRed);
    }
  }
}

TEST(FillErrors, SeedOutsideTheImage) {
  Image image = make(8, 4, kWhite);
  const Image before = image;
  for (const Point2i seed : {Point2i{-1, 0}, Point2i{8, 0}, Point2i{0, 4}, Point2i{3, -7},
                             Point2i{std::int64_t(1) << 40, 0}}) {
    const Status s = flood_fill(image, seed, kRed, Connectivity::four);
    ASSERT_FALSE(s.ok());
    EXPECT_NE(s.message().find("flood_fill"), std::string::npos) << s.message();
    std::string where = "(";
    where += std::to_string(seed.x);
    where += ", ";
    where += std::to_string(seed.y);
    where += ")";
    EXPECT_NE(s.message().find(where), std::string::npos) << s.message();
    EXPECT_NE(s.message().find("8 x 4 image"), std::string::npos) << s.message();
    const Status b = boundary_fill(image, seed, kBlack, kRed, Connectivity::eight);
    ASSERT_FALSE(b.ok());
    EXPECT_NE(b.message().find("boundary_fill"), std::string::npos) << b.message();
  }
  EXPECT_TRUE(image == before);
}

TEST(FillErrors, SeedOutsideTheLimit) {
  Image image = make(8, 4, kWhite);
  const Image before = image;
  const Status s = flood_fill(image, {1, 1}, kRed, Connectivity::four, PixelRect{2, 0, 7, 3});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("(1, 1)"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("2 <= i <= 7, 0 <= j <= 3"), std::string::npos) << s.message();
  EXPECT_FALSE(flood_fill(image, {1, 1}, kRed, Connectivity::four, PixelRect{}).ok());
  EXPECT_FALSE(
      boundary_fill(image, {1, 1}, kBlack, kRed, Connectivity::four, PixelRect{1, 2, 5, 3}).ok());
  EXPECT_TRUE(image == before);
}

TEST(FillErrors, EmptyImageAndBadConnectivity) {
  Image empty;
  EXPECT_FALSE(flood_fill(empty, {0, 0}, kRed, Connectivity::four).ok());
  EXPECT_FALSE(boundary_fill(empty, {0, 0}, kBlack, kRed, Connectivity::eight).ok());
  Image image = make(3, 3, kWhite);
  const Status s = flood_fill(image, {1, 1}, kRed, static_cast<Connectivity>(6));
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("connectivity 6"), std::string::npos) << s.message();
  EXPECT_EQ(image.at(1, 1), kWhite);
}

TEST(Fill, LimitRectangleIsNeitherReadNorWritten) {
  Image image = make(10, 10, kWhite);
  FillStats stats;
  ASSERT_TRUE(flood_fill(image, {5, 5}, kRed, Connectivity::eight, PixelRect{3, 4, 6, 8}, &stats));
  EXPECT_EQ(stats.pixels, 20u);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x)
      EXPECT_EQ(image.at(x, y), (x >= 3 && x <= 6 && y >= 4 && y <= 8) ? kRed : kWhite);
}

// ---------------------------------------------------------------------------------------
// The largest image: one region of 16384 x 16384 pixels, folded into a serpentine by walls
// so that the fill turns at every wall; the work list stays a few spans long.

TEST(FillLarge, LargestImageAsOneSerpentineRegion) {
  constexpr int kSide = kMaxImageSide;
  auto created = Image::create(kSide, kSide, kWhite);
  ASSERT_TRUE(created.ok());
  Image& image = *created;
  // Walls across the whole width on rows 1023 + 2048 k, each with a one-pixel gap at
  // alternate ends.
  std::vector<int> walls;
  for (int y = 1023; y < kSide; y += 2048)
    walls.push_back(y);
  for (std::size_t k = 0; k < walls.size(); ++k) {
    auto row = image.row(walls[k]);
    std::fill(row.begin(), row.end(), kBlack);
    row[k % 2 == 0 ? kSide - 1 : 0] = kWhite;
  }
  FillStats stats;
  ASSERT_TRUE(flood_fill(image, {0, 0}, kRed, Connectivity::four, &stats));
  const std::uint64_t total = std::uint64_t(kSide) * kSide;
  EXPECT_EQ(stats.pixels, total - walls.size() * (kSide - 1));
  EXPECT_EQ(stats.spans, std::uint64_t(kSide));  // one per row, walls' gaps included
  EXPECT_LE(stats.peak_pending, 8u);
  for (const int y : {0, 1, 1022, 1024, 8191, kSide - 1}) {
    const auto row = image.row(y);
    EXPECT_TRUE(std::all_of(row.begin(), row.end(), [](Rgba8 p) { return p == kRed; })) << y;
  }
  const auto wall = image.row(walls[1]);
  EXPECT_EQ(wall[0], kRed);
  EXPECT_EQ(wall[1], kBlack);
  EXPECT_EQ(wall[kSide - 1], kBlack);
}

}  // namespace
}  // namespace rastrum::raster
