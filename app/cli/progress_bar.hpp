// A one-line progress bar with ETA on stderr, shown only when stderr is a
// terminal (scripts and CI logs stay clean).
#pragma once

#include <chrono>
#include <cstdint>

namespace stridecam::cli {

class ProgressBar {
 public:
  explicit ProgressBar(const char* label);
  ~ProgressBar();
  // total < 0: unknown length, shows a count only.
  void update(std::int64_t done, std::int64_t total);
  void finish();

 private:
  const char* label_;
  bool enabled_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_draw_;
};

}  // namespace stridecam::cli
