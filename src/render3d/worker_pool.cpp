#include "render3d/worker_pool_p.hpp"

#include <algorithm>

namespace rastrum::render3d::detail {

WorkerPool::WorkerPool(int threads) {
  for (int w = 1; w < std::max(threads, 1); ++w)
    workers_.emplace_back([this, w] { worker_loop(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_)
    t.join();
}

void WorkerPool::work(int worker) {
  std::unique_lock lock(mutex_);
  while (next_ < tasks_) {
    const std::size_t task = next_++;
    lock.unlock();
    (*job_)(task, worker);
    lock.lock();
    ++finished_;
  }
}

void WorkerPool::worker_loop(int worker) {
  std::size_t seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      ++active_;
    }
    work(worker);
    {
      std::lock_guard lock(mutex_);
      --active_;
    }
    done_.notify_all();
  }
}

void WorkerPool::run(std::size_t tasks, const std::function<void(std::size_t, int)>& job) {
  if (tasks == 0) return;
  if (workers_.empty() || tasks == 1) {
    for (std::size_t t = 0; t < tasks; ++t)
      job(t, 0);
    return;
  }
  {
    std::lock_guard lock(mutex_);
    job_ = &job;
    tasks_ = tasks;
    next_ = 0;
    finished_ = 0;
    ++generation_;
  }
  start_.notify_all();
  work(0);
  std::unique_lock lock(mutex_);
  // Every task finished and no worker still inside `work` (it might otherwise read the
  // next run's counters with this run's job).
  done_.wait(lock, [&] { return finished_ == tasks_ && active_ == 0; });
  job_ = nullptr;
}

}  // namespace rastrum::render3d::detail
