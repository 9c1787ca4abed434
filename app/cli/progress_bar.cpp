#include "app/cli/progress_bar.hpp"

#include <unistd.h>
#include <cstdio>

namespace stridecam::cli {

ProgressBar::ProgressBar(const char* label)
    : label_(label),
      enabled_(::isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()) {}

ProgressBar::~ProgressBar() {
  finish();
}

void ProgressBar::update(std::int64_t done, std::int64_t total) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (shown_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  shown_ = true;
  const double elapsed_s = std::chrono::duration<double>(now - start_).count();
  if (total > 0) {
    const double fraction = static_cast<double>(done) / static_cast<double>(total);
    constexpr int kWidth = 30;
    const int filled = static_cast<int>(fraction * kWidth);
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i)
      bar[i] = i < filled ? '#' : '.';
    bar[kWidth] = '\0';
    const double eta_s = fraction > 0 ? elapsed_s * (1 - fraction) / fraction : 0;
    std::fprintf(stderr, "\r%s [%s] %3d%% %lld/%lld frames, ETA %4.0f s ", label_, bar,
                 static_cast<int>(fraction * 100), static_cast<long long>(done),
                 static_cast<long long>(total), eta_s);
  } else {
    std::fprintf(stderr, "\r%s %lld frames, %.0f s ", label_, static_cast<long long>(done),
                 elapsed_s);
  }
  std::fflush(stderr);
}

void ProgressBar::finish() {
  if (enabled_ && shown_) std::fprintf(stderr, "\n");
  shown_ = false;
}

}  // namespace stridecam::cli
