// The live pipeline of one session at a time:
//
//   camera --capture thread--> [frame pool, SPSC] --processing thread--+--> [SPSC] link worker
//                                                                      +--> [SPSC] storage worker
//
// Every buffer (frame pool, queues, results, model text, the live gait
// detector) is allocated in
// configure(); a session then runs without allocating. Back-pressure never
// reaches the camera: with no free frame buffer the frame is dropped and
// counted, and a sink whose queue is full loses frames, counted per sink.
// The control thread starts and finishes sessions and reads progress().
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <semaphore>
#include <thread>
#include <vector>

#include "algo/gait/live_far_leg_repair.hpp"
#include "algo/gait/live_gait_detector.hpp"
#include "app/common/spsc_queue.hpp"
#include "app/device/frame_processor.hpp"
#include "app/device/session_runner.hpp"
#include "app/device/session_sink.hpp"
#include "app/device/sink_worker.hpp"
#include "drivers/camera/device_camera.hpp"

namespace stridecam::device {

struct PipelineSettings {
  int width = 0;  // what the camera is configured to deliver
  int height = 0;
  double fps = 0.0;
  int exposure_settle_frames = 15;  // skipped, then exposure and white balance are locked
  std::int64_t status_period_ns = 1'000'000'000;
  int storage_finish_timeout_ms = 5000;  // waiting for the recorder's commit
  // Sessions are numbered from here (`stridecam replay` starts at the wall clock).
  std::uint32_t first_session_number = 1;
  // A recorded video instead of a camera (`stridecam replay`): with no free
  // buffer the capture thread waits instead of dropping the frame, and the
  // video's end ends capturing normally (progress().source_ended).
  bool finite_source = false;
};

class SessionPipeline final : public SessionRunner {
 public:
  static constexpr std::size_t kFramePoolSize = 8;
  static constexpr std::size_t kModelTextBytes = 8192;

  SessionPipeline(DeviceCamera& camera, FrameProcessor& processor, SessionSink& link,
                  SessionSink& storage, const PipelineSettings& settings);
  ~SessionPipeline() override;
  SessionPipeline(const SessionPipeline&) = delete;
  SessionPipeline& operator=(const SessionPipeline&) = delete;

  // Sizes every buffer and starts the sink workers; once.
  Status configure();
  // Starts the camera and the session's threads; the camera's error otherwise.
  Status start_session() override;
  PipelineProgress progress() const override;
  // The problem behind camera_lost / failed (valid once progress() says so).
  Status failure() const override { return failure_; }
  // Stops the camera and the threads, hands the summary to both sinks and
  // waits (bounded) for the recorder to commit. Safe to call in any state.
  SessionSummary finish_session(SessionEnd end) override;
  // Waits (bounded) until both sinks have handled the last session's end;
  // false on time-out. For a caller that reads a sink's totals afterwards.
  bool wait_sinks_finished(int timeout_ms) const;
  // Announces an event outside a session (e.g. entering the safe state).
  void post_idle_event(const DeviceEvent& event) override;
  PipelineCounters counters() const;
  bool running() const { return running_; }

 private:
  // A frame's copy: luma, then Cb and Cr (4:2:0), in buffers sized in configure().
  struct Slot {
    std::vector<std::uint8_t> pixels;
    std::vector<std::uint8_t> chroma;  // Cb plane, then Cr plane
    Frame frame;
  };
  struct Counters {
    std::atomic<std::uint64_t> captured{0}, settling{0}, dropped_full{0}, camera_dropped{0},
        processed{0}, valid{0}, link_dropped{0}, storage_dropped{0}, records_lost{0};
  };

  void capture_loop();
  Status check_frame_size(const Frame& frame) const;
  int chroma_width() const { return (settings_.width + 1) / 2; }  // 4:2:0
  int chroma_height() const { return (settings_.height + 1) / 2; }
  void copy_into(const Frame& frame, Slot& slot) const;
  bool take_free_slot(std::uint8_t& slot);
  void processing_loop();
  void fail(const Status& status, bool camera);
  void post_both(const SinkRecord& record);
  void on_phase_change(ProcessingPhase phase, const FrameResult& result);
  void feed_gait(const LiveGaitSample& sample);
  void post_gait_outputs();

  DeviceCamera& camera_;
  FrameProcessor& processor_;
  PipelineSettings settings_;
  std::vector<char> model_text_;
  std::unique_ptr<SinkWorker> link_;
  std::unique_ptr<SinkWorker> storage_;
  std::vector<Slot> slots_;
  SpscQueue<std::uint8_t, kFramePoolSize> free_slots_;    // processing -> capture
  SpscQueue<std::uint8_t, kFramePoolSize> filled_slots_;  // capture -> processing
  std::counting_semaphore<> filled_ready_{0};
  std::counting_semaphore<> free_ready_{0};  // finite_source only
  Counters counters_;
  SinkRecord record_;  // the processing thread's scratch record
  FrameResult result_;
  // The live gait stage runs here, on the processing thread, not inside the
  // processor: it needs only what every FrameResult carries (so it works
  // behind any FrameProcessor and the pipeline tests can drive it with a
  // scripted one), and its events and strides are control records that the
  // pipeline posts to both sinks in order with the frames.
  LiveGaitDetector gait_;
  LiveFarLegRepair far_leg_;

  bool configured_ = false;
  bool running_ = false;
  std::uint32_t sessions_started_ = 0;
  std::atomic<bool> stop_{false};
  std::atomic<bool> capture_done_{false};
  std::atomic<bool> source_ended_{false};  // finite_source: every frame processed
  std::atomic<bool> camera_lost_{false};
  std::atomic<bool> failed_{false};
  std::atomic<bool> storage_gave_up_{false};
  std::atomic<std::uint8_t> phase_{0};
  Status failure_;  // written before camera_lost_/failed_ are set
  std::int64_t first_timestamp_ns_ = 0, last_timestamp_ns_ = 0;
  std::uint64_t last_sequence_ = 0;
  std::thread capture_thread_;
  std::thread processing_thread_;
};

}  // namespace stridecam::device
