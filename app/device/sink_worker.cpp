#include "app/device/sink_worker.hpp"

#include <algorithm>
#include <chrono>

namespace stridecam::device {

SinkWorker::SinkWorker(SessionSink& sink, std::span<const char> model)
    : sink_(sink), model_(model) {}

SinkWorker::~SinkWorker() {
  quit_.store(true);
  ready_.release();
  if (thread_.joinable()) thread_.join();
}

void SinkWorker::start() {
  thread_ = std::thread([this] { run(); });
}

bool SinkWorker::post_frame(const FrameResult& frame) {
  if (queue_.size() >= kFrameLimit) return false;
  scratch_.kind = SinkRecord::Kind::kFrame;
  scratch_.frame = frame;
  return post(scratch_);
}

bool SinkWorker::post(const SinkRecord& record) {
  if (!queue_.push(record)) return false;
  ready_.release();
  return true;
}

bool SinkWorker::wait_sessions_finished(std::uint64_t count, int timeout_ms) const {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  while (sessions_finished_.load() < count) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

void SinkWorker::run() {
  for (;;) {
    (void)ready_.try_acquire_for(std::chrono::milliseconds(100));
    while (queue_.pop(current_))
      dispatch(current_);
    if (quit_.load() && queue_.empty()) return;
  }
}

void SinkWorker::dispatch(const SinkRecord& record) {
  switch (record.kind) {
    case SinkRecord::Kind::kStart:
      sink_.on_session_start(record.start);
      break;
    case SinkRecord::Kind::kFrame:
      sink_.on_frame(record.frame);
      break;
    case SinkRecord::Kind::kEvent:
      sink_.on_event(record.event);
      break;
    case SinkRecord::Kind::kStatus:
      sink_.on_status(record.counters);
      break;
    case SinkRecord::Kind::kModel:
      sink_.on_model({model_.data(), std::min(record.model_bytes, model_.size())});
      break;
    case SinkRecord::Kind::kGaitEvent:
      sink_.on_gait_event(record.gait_event);
      break;
    case SinkRecord::Kind::kStride:
      sink_.on_stride(record.stride);
      break;
    case SinkRecord::Kind::kEnd:
      sink_.on_session_end(record.summary);
      sessions_finished_.fetch_add(1);
      break;
  }
}

}  // namespace stridecam::device
