// One consumer thread per sink: drains a fixed queue of records into a
// SessionSink. The pipeline thread is its producer while a session runs; the
// control thread produces only while no session runs (session start, end and
// idle events), so the queue stays single-producer.
#pragma once

#include <atomic>
#include <semaphore>
#include <span>
#include <thread>

#include "app/common/spsc_queue.hpp"
#include "app/device/session_sink.hpp"

namespace stridecam::device {

struct SinkRecord {
  enum class Kind : std::uint8_t {
    kStart,
    kFrame,
    kEvent,
    kStatus,
    kModel,
    kGaitEvent,
    kStride,
    kEnd
  };
  Kind kind = Kind::kFrame;
  FrameResult frame;
  DeviceEvent event;
  PipelineCounters counters;
  SessionStartInfo start;
  SessionSummary summary;
  std::size_t model_bytes = 0;  // kModel: how much of the shared model text is valid
  GaitEvent gait_event;
  Stride stride;
};

class SinkWorker {
 public:
  static constexpr std::size_t kQueueCapacity = 256;
  // Frames may fill the queue only up to here; the rest is kept for control
  // records, so a slow sink loses frames before it loses an event.
  static constexpr std::size_t kFrameLimit = kQueueCapacity - 32;

  // `model` is read when a kModel record is consumed.
  SinkWorker(SessionSink& sink, std::span<const char> model);
  ~SinkWorker();  // finishes the queue, then stops the thread
  SinkWorker(const SinkWorker&) = delete;
  SinkWorker& operator=(const SinkWorker&) = delete;

  void start();
  // false when the queue was too full for this record.
  bool post_frame(const FrameResult& frame);
  bool post(const SinkRecord& record);
  // How many kEnd records the sink has finished with.
  std::uint64_t sessions_finished() const { return sessions_finished_.load(); }
  // Waits until the sink finished `count` sessions or `timeout_ms` passed.
  bool wait_sessions_finished(std::uint64_t count, int timeout_ms) const;
  bool sink_gave_up() const { return sink_.gave_up(); }

 private:
  void run();
  void dispatch(const SinkRecord& record);

  SessionSink& sink_;
  std::span<const char> model_;
  SpscQueue<SinkRecord, kQueueCapacity> queue_;
  std::counting_semaphore<> ready_{0};
  SinkRecord scratch_;  // producer side: built here, copied into the queue
  SinkRecord current_;  // consumer side
  std::atomic<bool> quit_{false};
  std::atomic<std::uint64_t> sessions_finished_{0};
  std::thread thread_;
};

}  // namespace stridecam::device
