// Void-and-cluster (Ulichney 1993): a binary pattern is relaxed until its tightest cluster
// and its largest void coincide, then its pixels are ranked by removing clusters (ranks
// below the pattern's count) and filling voids (ranks above). Filling the largest void of
// the ones is the same as removing the tightest cluster of the zeros, because the two
// energies add up to the filter's total, so one loop serves both halves above.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "halftone/halftone_p.hpp"
#include "rastrum/halftone/dither.hpp"

namespace rastrum::halftone {

namespace {

constexpr double kSigma = 1.5;
constexpr int kFilterRadius = 6;  // exp(-r^2 / (2 sigma^2)) < 1e-3 beyond it

class EnergyField {
 public:
  explicit EnergyField(int size) : size_(size), energy_(std::size_t(size) * size, 0.0) {
    radius_ = std::min(kFilterRadius, (size - 1) / 2);
    for (int dy = -radius_; dy <= radius_; ++dy) {
      for (int dx = -radius_; dx <= radius_; ++dx) {
        weights_.push_back(std::exp(-(dx * dx + dy * dy) / (2.0 * kSigma * kSigma)));
      }
    }
  }
  // Adds (sign +1) or removes (sign -1) one pixel's Gaussian on the torus.
  void splat(std::size_t index, double sign) {
    const int x0 = int(index % std::size_t(size_)), y0 = int(index / std::size_t(size_));
    std::size_t w = 0;
    for (int dy = -radius_; dy <= radius_; ++dy) {
      const int y = (y0 + dy + size_) % size_;
      for (int dx = -radius_; dx <= radius_; ++dx, ++w) {
        const int x = (x0 + dx + size_) % size_;
        energy_[std::size_t(y) * std::size_t(size_) + std::size_t(x)] += sign * weights_[w];
      }
    }
  }
  // The pixel with the highest energy among the ones (a cluster) or the lowest among the
  // zeros (a void); ties go to the lowest index, so the result is deterministic.
  std::size_t tightest_cluster(const std::vector<bool>& on) const { return pick(on, true); }
  std::size_t largest_void(const std::vector<bool>& on) const { return pick(on, false); }

 private:
  std::size_t pick(const std::vector<bool>& on, bool want_on) const {
    std::size_t best = energy_.size();
    for (std::size_t k = 0; k < energy_.size(); ++k) {
      if (on[k] != want_on) continue;
      if (best == energy_.size() ||
          (want_on ? energy_[k] > energy_[best] : energy_[k] < energy_[best])) {
        best = k;
      }
    }
    return best;
  }
  int size_;
  int radius_ = 0;
  std::vector<double> energy_;
  std::vector<double> weights_;
};

}  // namespace

Result<ThresholdMap> blue_noise_mask(int size, std::uint64_t seed) {
  if (size < 2 || size > 128) {
    return make_error("blue-noise mask size must be in 2..128, got " + std::to_string(size));
  }
  const std::size_t count = std::size_t(size) * std::size_t(size);
  // Initial pattern: a tenth of the pixels (at least one), drawn without repetition.
  std::vector<bool> on(count, false);
  std::size_t ones = std::max<std::size_t>(1, count / 10);
  std::uint64_t key = detail::mix64(seed);
  for (std::size_t placed = 0; placed < ones;) {
    key = detail::mix64(key);
    const std::size_t k = std::size_t(key % count);
    if (!on[k]) {
      on[k] = true;
      ++placed;
    }
  }
  EnergyField field(size);
  for (std::size_t k = 0; k < count; ++k) {
    if (on[k]) field.splat(k, 1.0);
  }
  // Relaxation: move the tightest cluster's pixel into the largest void until that void is
  // the very pixel just removed. Each move lowers the pattern's energy; the cap bounds it.
  for (std::size_t moves = 0; moves < 4 * count; ++moves) {
    const std::size_t cluster = field.tightest_cluster(on);
    on[cluster] = false;
    field.splat(cluster, -1.0);
    const std::size_t hole = field.largest_void(on);
    on[hole] = true;
    field.splat(hole, 1.0);
    if (hole == cluster) break;
  }
  ThresholdMap map{size, size, std::vector<std::uint32_t>(count, 0)};
  // Ranks below `ones`: peel the prototype's clusters off, tightest first gets the top rank.
  {
    std::vector<bool> peel = on;
    EnergyField peel_field = field;
    for (std::size_t rank = ones; rank-- > 0;) {
      const std::size_t cluster = peel_field.tightest_cluster(peel);
      peel[cluster] = false;
      peel_field.splat(cluster, -1.0);
      map.rank[cluster] = std::uint32_t(rank);
    }
  }
  // Ranks from `ones` up: fill the largest void each time.
  for (std::size_t rank = ones; rank < count; ++rank) {
    const std::size_t hole = field.largest_void(on);
    on[hole] = true;
    field.splat(hole, 1.0);
    map.rank[hole] = std::uint32_t(rank);
  }
  return map;
}

}  // namespace rastrum::halftone
