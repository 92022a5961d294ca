// A persistent pool of worker threads for the pipeline's parallel stages. `run(n, job)`
// calls job(task, worker) for task = 0 .. n - 1, spread over the workers and the calling
// thread, and returns when every task is done. Tasks are claimed from a shared counter, so
// which worker runs a task varies; callers make results depend on the task index only.
// `run_owned` gives each task an owner: a worker first runs the tasks it owns and only then
// takes what is left of the others'. The framebuffer's tiles are run this way, so that a
// tile's pixels stay in the cache of the core that cleared and last drew them (measured:
// when a tile moves between cores every frame, its depth-tested spans take twice as long).
//
// A draw call runs a few short stages back to back, so waking sleeping threads for each
// would cost more than the work of a small draw: idle workers, and the caller waiting for
// them, first spin for a short while (kSpin) on atomic copies of the shared state, then
// sleep on the condition variables. The state itself is only changed under the mutex,
// and every wait ends with the usual check under it.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace rastrum::render3d::detail {

class WorkerPool {
 public:
  // `threads` counts the calling thread: threads - 1 workers are started.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  void run(std::size_t tasks, const std::function<void(std::size_t task, int worker)>& job);
  // owner(task) in [0, threads()) for every task.
  void run_owned(std::size_t tasks, const std::function<int(std::size_t task)>& owner,
                 const std::function<void(std::size_t task, int worker)>& job);

 private:
  void worker_loop(int worker);
  void work(int worker);
  void work_owned(int worker);
  // No workers or at most one task: runs them on the calling thread and returns true.
  bool run_here(std::size_t tasks, const std::function<void(std::size_t, int)>& job);
  void start(std::size_t tasks, const std::function<void(std::size_t, int)>& job);
  void finish();

  // One list of owned tasks per thread, each with its own claim counter; aligned so that
  // claiming from one's own list touches no other thread's cache line.
  struct alignas(64) OwnedTasks {
    std::atomic<std::size_t> next{0};
    std::vector<std::size_t> tasks;
  };

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(std::size_t, int)>* job_ = nullptr;
  std::size_t tasks_ = 0;
  std::size_t next_ = 0;      // guarded by mutex_
  std::size_t finished_ = 0;  // guarded by mutex_
  std::size_t generation_ = 0;
  bool owned_ = false;  // guarded by mutex_: this run claims from `owned_tasks_`
  std::unique_ptr<OwnedTasks[]> owned_tasks_;
  int active_ = 0;
  bool stop_ = false;
  // Copies for spinning, written under mutex_: the generation (and stop), and whether the
  // current run is complete (every task finished, no worker inside `work`).
  std::atomic<std::size_t> generation_seen_{0};
  std::atomic<bool> stop_seen_{false};
  std::atomic<bool> run_complete_{true};
  static constexpr std::chrono::microseconds kSpin{200};
};

}  // namespace rastrum::render3d::detail
