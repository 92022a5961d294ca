// A persistent pool of worker threads for the pipeline's parallel stages. `run(n, job)`
// calls job(task, worker) for task = 0 .. n - 1, spread over the workers and the calling
// thread, and returns when every task is done. Tasks are claimed from a shared counter, so
// which worker runs a task varies; callers make results depend on the task index only.
#pragma once

#include <condition_variable>
#include <cstddef>
#include <functional>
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

 private:
  void worker_loop(int worker);
  void work(int worker);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(std::size_t, int)>* job_ = nullptr;
  std::size_t tasks_ = 0;
  std::size_t next_ = 0;      // guarded by mutex_
  std::size_t finished_ = 0;  // guarded by mutex_
  std::size_t generation_ = 0;
  int active_ = 0;
  bool stop_ = false;
};

}  // namespace rastrum::render3d::detail
