// The worker pool's two ways of running tasks (shared counter; owners first, then what is
// left) and the word fill of clears, against plain loops.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <vector>

#include "render3d/raster3d_p.hpp"
#include "render3d/worker_pool_p.hpp"
#include "support/splitmix.hpp"

namespace {

namespace d = rastrum::render3d::detail;
using rastrum::test_support::Rng;

TEST(WorkerPool, RunsEveryTaskExactlyOnceEitherWay) {
  Rng rng{7};
  for (int threads = 1; threads <= 4; ++threads) {
    d::WorkerPool pool(threads);
    for (int round = 0; round < 2000; ++round) {
      const std::size_t tasks = rng.below(3) == 0 ? rng.below(3) : rng.below(300);
      std::vector<std::atomic<int>> ran(tasks);
      std::atomic<int> bad_worker{0};
      const auto job = [&](std::size_t t, int worker) {
        ran[t].fetch_add(1, std::memory_order_relaxed);
        if (worker < 0 || worker >= threads) bad_worker.store(1);
      };
      if (round % 2 == 0) {
        pool.run(tasks, job);
      } else {
        const std::uint64_t salt = rng.below(1000);
        pool.run_owned(
            tasks, [&](std::size_t t) { return int((t * 7 + salt) % std::size_t(threads)); }, job);
      }
      for (std::size_t t = 0; t < tasks; ++t)
        ASSERT_EQ(ran[t].load(), 1) << threads << " threads, round " << round << ", task " << t;
      ASSERT_EQ(bad_worker.load(), 0);
    }
  }
}

TEST(WorkerPool, OwnedTasksAllOnOneOwnerStillFinish) {
  d::WorkerPool pool(3);
  std::vector<std::atomic<int>> ran(500);
  pool.run_owned(
      ran.size(), [](std::size_t) { return 2; }, [&](std::size_t t, int) { ran[t].fetch_add(1); });
  for (const auto& r : ran)
    EXPECT_EQ(r.load(), 1);
}

TEST(FillWords, EqualsStdFillAtEveryAlignmentAndLength) {
  constexpr std::uint32_t kGuard = 0xDEADBEEFu;
  alignas(64) std::uint32_t buffer[256];
  for (int offset = 0; offset < 20; ++offset) {
    for (std::size_t count = 0; count <= 150; ++count) {
      std::fill(std::begin(buffer), std::end(buffer), kGuard);
      const std::uint32_t value = 0x01020304u + std::uint32_t(count);
      d::fill_words(buffer + offset, count, value);
      for (int k = 0; k < 256; ++k) {
        const bool inside = k >= offset && std::size_t(k) < std::size_t(offset) + count;
        ASSERT_EQ(buffer[k], inside ? value : kGuard)
            << "offset " << offset << ", count " << count << ", word " << k;
      }
    }
  }
}

}  // namespace
