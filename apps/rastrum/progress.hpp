// A progress bar on standard error, shown only when it is a terminal and the work has
// already taken a moment (so quick runs and pipelines stay quiet).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace rastrum::cli {

class ProgressBar {
 public:
  explicit ProgressBar(std::string label);
  ~ProgressBar();
  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

  void update(std::size_t done, std::size_t total);
  // Erases the bar, if one was drawn.
  void finish();

 private:
  using Clock = std::chrono::steady_clock;
  std::string label_;
  bool enabled_;
  bool drawn_ = false;
  Clock::time_point start_;
  Clock::time_point last_draw_;
};

}  // namespace rastrum::cli
