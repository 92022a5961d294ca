#include "rastrum/halftone/dither.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>

#include "halftone/halftone_p.hpp"

namespace rastrum::halftone {

using detail::channel;
using detail::check_levels;
using detail::mix64;

std::uint8_t level_value(int k, int levels) {
  // round(k * 255 / (levels - 1)) in integers, halves up.
  const int steps = levels - 1;
  return static_cast<std::uint8_t>((2 * k * 255 + steps) / (2 * steps));
}

namespace {

// Splits value v (0..255) into a level index `base` and the fraction rem / 255 of the way
// to the next level: v * (levels - 1) / 255 = base + rem / 255.
struct LevelSplit {
  int base;
  int rem;
};
LevelSplit split(int v, int levels) {
  const int scaled = v * (levels - 1);
  return {scaled / 255, scaled % 255};
}

Status check_map(const ThresholdMap& map) {
  const std::size_t n = std::size_t(map.width) * std::size_t(map.height);
  if (map.width < 1 || map.height < 1 || map.rank.size() != n) {
    return make_error("threshold map must be width x height ranks");
  }
  std::vector<bool> seen(n, false);
  for (std::uint32_t r : map.rank) {
    if (r >= n || seen[r]) return make_error("threshold map ranks must be a permutation");
    seen[r] = true;
  }
  return {};
}

// Goes up when rem / 255 > (t + 1/2) / count, compared exactly in integers.
bool above(int rem, std::uint64_t t, std::uint64_t count) {
  return 2ull * std::uint64_t(rem) * count > (2ull * t + 1ull) * 255ull;
}

}  // namespace

Status threshold(Image& image, int levels) {
  if (Status s = check_levels(levels); !s) return s;
  std::array<std::uint8_t, 256> table{};
  for (int v = 0; v < 256; ++v) {
    // Nearest level: k = round(v * (levels - 1) / 255), halves up.
    const int k = (2 * v * (levels - 1) + 255) / 510;
    table[std::size_t(v)] = level_value(k, levels);
  }
  for (Rgba8& p : image.pixels()) {
    p.r = table[p.r];
    p.g = table[p.g];
    p.b = table[p.b];
  }
  return {};
}

Result<ThresholdMap> bayer_matrix(int n) {
  if (n < 1 || n > 256 || !std::has_single_bit(unsigned(n))) {
    return make_error("Bayer matrix size must be a power of two in 1..256, got " +
                      std::to_string(n));
  }
  ThresholdMap map{1, 1, {0}};
  // Doubling step: each quadrant holds 4 * B plus its offset from B2 = [[0, 2], [3, 1]].
  constexpr std::array<std::array<std::uint32_t, 2>, 2> kOffset{{{0, 2}, {3, 1}}};
  while (map.width < n) {
    const int m = map.width;
    ThresholdMap next{2 * m, 2 * m, std::vector<std::uint32_t>(std::size_t(4 * m * m))};
    for (int y = 0; y < 2 * m; ++y) {
      for (int x = 0; x < 2 * m; ++x) {
        next.rank[std::size_t(y * 2 * m + x)] =
            4 * map.at(x % m, y % m) + kOffset[std::size_t(y / m)][std::size_t(x / m)];
      }
    }
    map = std::move(next);
  }
  return map;
}

Status ordered_dither(Image& image, const ThresholdMap& map, int levels) {
  if (Status s = check_levels(levels); !s) return s;
  if (Status s = check_map(map); !s) return s;
  const std::uint64_t count = map.rank.size();
  for (int j = 0; j < image.height(); ++j) {
    const int y = j % map.height;
    auto row = image.row(j);
    for (int i = 0; i < image.width(); ++i) {
      const std::uint32_t t = map.at(i % map.width, y);
      for (int c = 0; c < 3; ++c) {
        std::uint8_t& v = channel(row[std::size_t(i)], c);
        const LevelSplit s = split(v, levels);
        v = level_value(s.base + (above(s.rem, t, count) ? 1 : 0), levels);
      }
    }
  }
  return {};
}

Status random_dither(Image& image, std::uint64_t seed, int levels) {
  if (Status s = check_levels(levels); !s) return s;
  constexpr std::uint64_t kThresholdCount = 1ull << 24;
  const std::uint64_t seed_hash = mix64(seed);
  for (int j = 0; j < image.height(); ++j) {
    auto row = image.row(j);
    for (int i = 0; i < image.width(); ++i) {
      // One threshold (24 bits of a hash of the pixel's position) for all three channels,
      // so greys stay grey, as with a threshold map.
      const std::uint64_t t =
          mix64(seed_hash ^ ((std::uint64_t(std::uint32_t(j)) << 32) | std::uint32_t(i))) >> 40;
      for (int c = 0; c < 3; ++c) {
        std::uint8_t& v = channel(row[std::size_t(i)], c);
        const LevelSplit s = split(v, levels);
        v = level_value(s.base + (above(s.rem, t, kThresholdCount) ? 1 : 0), levels);
      }
    }
  }
  return {};
}

namespace {

// Cell pixels sorted by distance from the centre, then by angle, so the dot grows as a
// near-disc. Squared distances and the angle quadrant order are exact; atan2 only breaks
// ties between pixels at the same distance.
ThresholdMap clustered_cell(int n) {
  struct Cell {
    int x, y;
    long d2;
    double angle;
  };
  std::vector<Cell> cells;
  for (int y = 0; y < n; ++y) {
    for (int x = 0; x < n; ++x) {
      const long dx = 2 * x + 1 - n, dy = 2 * y + 1 - n;  // twice the offset from the centre
      cells.push_back({x, y, dx * dx + dy * dy, std::atan2(double(dy), double(dx))});
    }
  }
  std::stable_sort(cells.begin(), cells.end(), [](const Cell& a, const Cell& b) {
    return a.d2 != b.d2 ? a.d2 < b.d2 : a.angle < b.angle;
  });
  ThresholdMap map{n, n, std::vector<std::uint32_t>(std::size_t(n * n))};
  for (std::size_t r = 0; r < cells.size(); ++r) {
    map.rank[std::size_t(cells[r].y * n + cells[r].x)] = std::uint32_t(r);
  }
  return map;
}

// A seeded random permutation of the n x n cell (Fisher-Yates with splitmix64 draws).
void random_cell(std::uint64_t key, ThresholdMap& map) {
  std::iota(map.rank.begin(), map.rank.end(), 0u);
  for (std::size_t k = map.rank.size(); k > 1; --k) {
    key = mix64(key);
    std::swap(map.rank[k - 1], map.rank[std::size_t(key % k)]);
  }
}

}  // namespace

Result<ThresholdMap> halftone_cell(int n, CellOrder order) {
  if (n < 1 || n > 16) {
    return make_error("halftone cell size must be in 1..16, got " + std::to_string(n));
  }
  switch (order) {
    case CellOrder::clustered:
      return clustered_cell(n);
    case CellOrder::dispersed:
      return bayer_matrix(n);
    case CellOrder::random:
      break;
  }
  return make_error("the random cell order has no single cell; it is drawn per block");
}

Status halftone(Image& image, int n, CellOrder order, std::uint64_t seed) {
  ThresholdMap cell{n, n, std::vector<std::uint32_t>(std::size_t(std::max(n, 0) * std::max(n, 0)))};
  if (order != CellOrder::random) {
    auto fixed = halftone_cell(n, order);
    if (!fixed) return fixed.error();
    cell = std::move(*fixed);
  } else if (n < 1 || n > 16) {
    return make_error("halftone cell size must be in 1..16, got " + std::to_string(n));
  }
  const std::uint64_t seed_hash = mix64(seed);
  for (int by = 0; by < image.height(); by += n) {
    for (int bx = 0; bx < image.width(); bx += n) {
      const int w = std::min(n, image.width() - bx), h = std::min(n, image.height() - by);
      if (order == CellOrder::random) {
        random_cell(seed_hash ^ mix64((std::uint64_t(std::uint32_t(by)) << 32) | std::uint32_t(bx)),
                    cell);
      }
      for (int c = 0; c < 3; ++c) {
        long sum = 0;
        for (int y = 0; y < h; ++y) {
          for (int x = 0; x < w; ++x)
            sum += channel(image.at(bx + x, by + y), c);
        }
        // Level k of n^2 + 1 nearest the block mean: round(mean * n^2 / 255), halves up.
        const long pixels = long(w) * h, cells = long(n) * n;
        const long k = (2 * sum * cells + 255 * pixels) / (2 * 255 * pixels);
        for (int y = 0; y < h; ++y) {
          for (int x = 0; x < w; ++x) {
            const long r = cell.at(x, y);
            channel(image.at(bx + x, by + y), c) = r < k ? 255 : 0;
          }
        }
      }
    }
  }
  return {};
}

}  // namespace rastrum::halftone
