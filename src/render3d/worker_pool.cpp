#include "render3d/worker_pool_p.hpp"

#include <algorithm>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace rastrum::render3d::detail {

namespace {

void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  _mm_pause();
#endif
}

// Spins until `ready()` or until `limit` has passed; true when ready.
template <class Ready>
bool spin_until(Ready ready, std::chrono::microseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  for (int k = 0;; ++k) {
    if (ready()) return true;
    cpu_relax();
    if ((k & 63) == 63 && std::chrono::steady_clock::now() >= end) return false;
  }
}

}  // namespace

WorkerPool::WorkerPool(int threads)
    : owned_tasks_(std::make_unique<OwnedTasks[]>(std::size_t(std::max(threads, 1)))) {
  for (int w = 1; w < std::max(threads, 1); ++w)
    workers_.emplace_back([this, w] { worker_loop(w); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
    stop_seen_.store(true, std::memory_order_release);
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
    run_complete_.store(finished_ == tasks_ && active_ == 0, std::memory_order_release);
  }
}

void WorkerPool::work_owned(int worker) {
  const int n = threads();
  std::size_t done = 0;
  for (int k = 0; k < n; ++k) {
    OwnedTasks& list = owned_tasks_[std::size_t((worker + k) % n)];
    for (;;) {
      const std::size_t i = list.next.fetch_add(1, std::memory_order_relaxed);
      if (i >= list.tasks.size()) break;
      (*job_)(list.tasks[i], worker);
      ++done;
    }
  }
  std::lock_guard lock(mutex_);
  finished_ += done;
  run_complete_.store(finished_ == tasks_ && active_ == 0, std::memory_order_release);
}

void WorkerPool::worker_loop(int worker) {
  std::size_t seen = 0;
  bool owned = false;
  for (;;) {
    spin_until(
        [&] {
          return stop_seen_.load(std::memory_order_acquire) ||
                 generation_seen_.load(std::memory_order_acquire) != seen;
        },
        kSpin);
    {
      std::unique_lock lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      owned = owned_;
      ++active_;
      run_complete_.store(false, std::memory_order_release);
    }
    if (owned) {
      work_owned(worker);
    } else {
      work(worker);
    }
    {
      std::lock_guard lock(mutex_);
      --active_;
      run_complete_.store(finished_ == tasks_ && active_ == 0, std::memory_order_release);
    }
    done_.notify_all();
  }
}

void WorkerPool::start(std::size_t tasks, const std::function<void(std::size_t, int)>& job) {
  // Called with mutex_ held.
  job_ = &job;
  tasks_ = tasks;
  next_ = 0;
  finished_ = 0;
  ++generation_;
  run_complete_.store(false, std::memory_order_release);
  generation_seen_.store(generation_, std::memory_order_release);
}

void WorkerPool::finish() {
  spin_until([&] { return run_complete_.load(std::memory_order_acquire); }, kSpin);
  std::unique_lock lock(mutex_);
  // Every task finished and no worker still inside `work` (it might otherwise read the
  // next run's counters with this run's job).
  done_.wait(lock, [&] { return finished_ == tasks_ && active_ == 0; });
  job_ = nullptr;
  owned_ = false;
}

bool WorkerPool::run_here(std::size_t tasks, const std::function<void(std::size_t, int)>& job) {
  if (!workers_.empty() && tasks > 1) return false;
  for (std::size_t t = 0; t < tasks; ++t)
    job(t, 0);
  return true;
}

void WorkerPool::run(std::size_t tasks, const std::function<void(std::size_t, int)>& job) {
  if (run_here(tasks, job)) return;
  {
    std::lock_guard lock(mutex_);
    owned_ = false;
    start(tasks, job);
  }
  start_.notify_all();
  work(0);
  finish();
}

void WorkerPool::run_owned(std::size_t tasks, const std::function<int(std::size_t)>& owner,
                           const std::function<void(std::size_t, int)>& job) {
  if (run_here(tasks, job)) return;
  {
    std::lock_guard lock(mutex_);
    const int n = threads();
    for (int w = 0; w < n; ++w) {
      owned_tasks_[std::size_t(w)].tasks.clear();
      owned_tasks_[std::size_t(w)].next.store(0, std::memory_order_relaxed);
    }
    for (std::size_t t = 0; t < tasks; ++t)
      owned_tasks_[std::size_t(std::clamp(owner(t), 0, n - 1))].tasks.push_back(t);
    owned_ = true;
    start(tasks, job);
    next_ = tasks;  // nothing for `work`: a worker that joins late takes from the lists
  }
  start_.notify_all();
  work_owned(0);
  finish();
}

}  // namespace rastrum::render3d::detail
