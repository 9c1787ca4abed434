// The storage sink: records each session into the SessionStore as
//
//   config.txt         the effective configuration (written at start)
//   model.txt          the body model (written when tracking starts)
//   angles.csv         one row per processed frame, the contract's angles.csv header (fit last)
//   events.csv         the live gait events, the contract's events.csv
//   strides.csv        one row per stride (gait_files.hpp)
//   device_events.csv  time_s,frame,event,detail — device events as they happen
//   summary.json       counters, how the session ended and the contract's
//                      stride keys (written at commit)
//
// Rows collect in fixed buffers and are flushed (write + fdatasync) every
// `flush_period_ns` of sensor time and at every device event, so a power cut
// or a kill loses at most that much (recovery rebuilds the stride summary
// from strides.csv). A full disk stops the recording (gave_up()),
// not the session.
#pragma once

#include <array>
#include <atomic>
#include <memory>
#include <string>

#include "algo/gait/stride_totals.hpp"
#include "app/device/session_sink.hpp"
#include "drivers/storage/buffered_appender.hpp"
#include "drivers/storage/session_store.hpp"

namespace stridecam::device {

struct RecorderSettings {
  std::int64_t flush_period_ns = 500'000'000;
  std::size_t buffer_bytes = 64 * 1024;
  std::string config_text;  // copied into each session's config.txt
};

class SessionRecorder final : public SessionSink {
 public:
  // Files default to PosixAppendFile; tests pass ones that fill up
  // (`events_file` is device_events.csv).
  SessionRecorder(const SessionStore& store, const RecorderSettings& settings,
                  std::unique_ptr<AppendFile> angles_file = nullptr,
                  std::unique_ptr<AppendFile> events_file = nullptr);

  void on_session_start(const SessionStartInfo& info) override;
  void on_frame(const FrameResult& result) override;
  void on_event(const DeviceEvent& event) override;
  void on_status(const PipelineCounters&) override {}
  void on_session_end(const SessionSummary& summary) override;
  void on_model(std::string_view model_text) override;
  void on_gait_event(const GaitEvent& event) override;
  void on_stride(const Stride& stride) override;
  bool gave_up() const override { return gave_up_.load(std::memory_order_acquire); }

  // Outcome of the last session: its committed folder, or why it is not.
  const std::string& last_session_dir() const { return last_dir_; }
  const Status& last_error() const { return last_error_; }
  std::uint64_t frames_recorded() const {  // rows after the header
    return angles_.records_written() > 0 ? angles_.records_written() - 1 : 0;
  }

 private:
  void note(const Status& status);
  void flush_all();
  double seconds_since_start(std::int64_t timestamp_ns) const;
  double seconds_since_start(double sensor_time_s) const;

  const SessionStore& store_;
  RecorderSettings settings_;
  BufferedAppender angles_;
  BufferedAppender events_;  // device events
  BufferedAppender gait_events_;
  BufferedAppender strides_;
  StrideTotals stride_totals_;
  double fps_ = 0;
  std::string dir_;  // the open session's .partial folder; empty when none
  std::string last_dir_;
  Status last_error_;
  std::atomic<bool> gave_up_{false};
  bool have_first_ = false;
  std::int64_t first_timestamp_ns_ = 0;
  std::uint64_t first_sequence_ = 0;
  std::int64_t next_flush_ns_ = 0;
  std::array<char, 512> line_{};
};

// summary.json of a session that was interrupted (power cut, kill): what its
// angles.csv and strides.csv hold. For SessionStore::recover_interrupted().
std::string recovered_session_summary(const std::string& session_dir);

}  // namespace stridecam::device
