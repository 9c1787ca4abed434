#include "app/device/session_recorder.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string_view>

#include "app/contract/angles_csv.hpp"
#include "app/contract/events_csv.hpp"
#include "app/contract/line_builder.hpp"
#include "app/contract/session_summary_json.hpp"
#include "app/device/gait_files.hpp"

namespace stridecam::device {
namespace {

constexpr std::string_view kEventsHeader = "time_s,frame,event,detail\n";

std::unique_ptr<AppendFile> or_posix(std::unique_ptr<AppendFile> file) {
  return file ? std::move(file) : std::make_unique<PosixAppendFile>();
}

std::string folder_name(const std::string& dir) {
  const std::size_t slash = dir.find_last_of('/');
  return slash == std::string::npos ? dir : dir.substr(slash + 1);
}

}  // namespace

SessionRecorder::SessionRecorder(const SessionStore& store, const RecorderSettings& settings,
                                 std::unique_ptr<AppendFile> angles_file,
                                 std::unique_ptr<AppendFile> events_file)
    : store_(store),
      settings_(settings),
      angles_(or_posix(std::move(angles_file)), settings.buffer_bytes),
      events_(or_posix(std::move(events_file)), settings.buffer_bytes / 4),
      gait_events_(std::make_unique<PosixAppendFile>(), settings.buffer_bytes / 4),
      strides_(std::make_unique<PosixAppendFile>(), settings.buffer_bytes / 4) {}

void SessionRecorder::note(const Status& status) {
  if (status || !last_error_.is_ok()) return;
  last_error_ = status;
  std::fprintf(stderr, "stridecam run: recording: %.*s\n",
               static_cast<int>(status.message().size()), status.message().data());
  gave_up_.store(true, std::memory_order_release);
}

void SessionRecorder::on_session_start(const SessionStartInfo& info) {
  last_error_ = Status::ok();
  fps_ = info.fps;
  stride_totals_.clear();
  last_dir_.clear();
  gave_up_.store(false, std::memory_order_release);
  have_first_ = false;
  auto dir = store_.begin_session(settings_.config_text);
  if (!dir) {
    dir_.clear();
    note(dir.status());
    return;
  }
  dir_ = dir.value();
  Status s = angles_.open(dir_ + "/angles.csv");
  if (s) s = events_.open(dir_ + "/device_events.csv");
  if (s) s = gait_events_.open(dir_ + "/events.csv");
  if (s) s = strides_.open(dir_ + "/strides.csv");
  if (s) s = angles_.append(contract::kAnglesCsvHeader);
  if (s) s = events_.append(kEventsHeader);
  if (s) s = gait_events_.append(contract::kEventsCsvHeader);
  if (s) s = strides_.append(kStridesHeader);
  if (s) flush_all();
  note(s);
}

double SessionRecorder::seconds_since_start(std::int64_t timestamp_ns) const {
  return have_first_ ? static_cast<double>(timestamp_ns - first_timestamp_ns_) * 1e-9 : 0.0;
}

double SessionRecorder::seconds_since_start(double sensor_time_s) const {
  return have_first_ ? sensor_time_s - static_cast<double>(first_timestamp_ns_) * 1e-9 : 0.0;
}

void SessionRecorder::flush_all() {
  note(angles_.flush());
  note(events_.flush());
  note(gait_events_.flush());
  note(strides_.flush());
}

void SessionRecorder::on_frame(const FrameResult& r) {
  if (dir_.empty() || gave_up()) return;
  if (!have_first_) {
    have_first_ = true;
    first_timestamp_ns_ = r.timestamp_ns;
    first_sequence_ = r.sequence;
    next_flush_ns_ = r.timestamp_ns + settings_.flush_period_ns;
  }
  note(angles_.append(contract::format_live_angles_row(line_, r.sequence - first_sequence_,
                                                       seconds_since_start(r.timestamp_ns),
                                                       r.valid ? &r.angles : nullptr, r.fit)));
  if (r.timestamp_ns >= next_flush_ns_) {
    next_flush_ns_ = r.timestamp_ns + settings_.flush_period_ns;
    flush_all();
  }
}

void SessionRecorder::on_event(const DeviceEvent& e) {
  if (dir_.empty()) return;
  contract::LineBuilder line(line_);
  line.fixed(seconds_since_start(e.time_ns), 6).ch(',');
  line.u64(e.frame >= first_sequence_ ? e.frame - first_sequence_ : 0).ch(',');
  line.text(device_event_name(e.kind)).text(",\"");
  for (const char* c = e.detail; *c != '\0'; ++c)
    line.ch(*c == '"' ? '\'' : *c);
  line.text("\"\n");
  // Events are few and worth keeping: written even after the angles stopped.
  if (!events_.disk_full()) note(events_.append(line.view()));
  flush_all();
}

void SessionRecorder::on_gait_event(const GaitEvent& e) {
  if (dir_.empty() || gave_up() || !have_first_) return;
  const double frame = std::floor(e.frame) - static_cast<double>(first_sequence_);
  note(gait_events_.append(contract::format_live_event_row(
      line_, e, frame > 0 ? static_cast<std::uint64_t>(frame) : 0, seconds_since_start(e.time_s))));
}

void SessionRecorder::on_stride(const Stride& stride) {
  if (dir_.empty() || !have_first_) return;
  stride_totals_.add(stride);  // the summary counts it even when the disk is full
  if (!gave_up())
    note(strides_.append(stride_row(line_, stride, seconds_since_start(stride.strike_s))));
}

void SessionRecorder::on_model(std::string_view model_text) {
  if (dir_.empty() || gave_up()) return;
  note(store_.write_file(dir_, "model.txt", model_text));
}

void SessionRecorder::on_session_end(const SessionSummary& summary) {
  if (dir_.empty()) return;
  note(angles_.close());
  note(events_.close());
  note(gait_events_.close());
  note(strides_.close());
  const PipelineCounters& c = summary.counters;
  char json[1024];
  std::snprintf(
      json, sizeof json,
      "{\"session\": \"%s\", \"end\": \"%s\", \"recovered\": false,\n"
      " \"frames_captured\": %llu, \"frames_processed\": %llu, \"valid_frames\": %llu,\n"
      " \"frames_recorded\": %llu, \"frames_settling\": %llu, \"frames_dropped_full\": %llu,\n"
      " \"camera_dropped\": %llu, \"link_frames_dropped\": %llu, \"storage_frames_dropped\": "
      "%llu,\n"
      " \"records_lost\": %llu, \"duration_s\": %.3f, \"storage_full\": %s,\n"
      " \"belt_roll_deg\": %.2f, \"fps\": %.3f, \"frames\": %llu, ",
      folder_name(dir_.substr(0, dir_.size() - SessionStore::kPartialSuffix.size())).c_str(),
      session_end_name(summary.end), static_cast<unsigned long long>(c.frames_captured),
      static_cast<unsigned long long>(c.frames_processed),
      static_cast<unsigned long long>(c.valid_frames),
      static_cast<unsigned long long>(frames_recorded()),
      static_cast<unsigned long long>(c.frames_settling),
      static_cast<unsigned long long>(c.frames_dropped_full),
      static_cast<unsigned long long>(c.camera_dropped),
      static_cast<unsigned long long>(c.link_frames_dropped),
      static_cast<unsigned long long>(c.storage_frames_dropped),
      static_cast<unsigned long long>(c.records_lost),
      static_cast<double>(summary.last_timestamp_ns - summary.first_timestamp_ns) * 1e-9,
      summary.storage_full || gave_up() ? "true" : "false",
      std::isfinite(summary.belt_roll_deg) ? summary.belt_roll_deg : 0.0, fps_,
      static_cast<unsigned long long>(c.frames_processed));
  auto committed = store_.commit_session(
      dir_, json + contract::session_stride_summary_json(stride_totals_) + "}\n");
  if (committed) {
    last_dir_ = committed.value();
  } else {
    // Left as .partial: recovery at the next start-up finishes it.
    note(committed.status());
  }
  dir_.clear();
}

std::string recovered_session_summary(const std::string& session_dir) {
  std::ifstream in(session_dir + "/angles.csv", std::ios::binary);
  std::string line, last;
  std::uint64_t rows = 0;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    ++rows;
    last.swap(line);
  }
  // time_s is the second field of a row.
  std::string duration = "0";
  if (const std::size_t comma = last.find(','); comma != std::string::npos)
    duration = last.substr(comma + 1, last.find(',', comma + 1) - comma - 1);
  if (duration.empty()) duration = "0";
  std::ifstream strides(session_dir + "/strides.csv", std::ios::binary);
  const std::string stride_rows((std::istreambuf_iterator<char>(strides)),
                                std::istreambuf_iterator<char>());
  return "{\"session\": \"" +
         folder_name(
             session_dir.substr(0, session_dir.size() - SessionStore::kPartialSuffix.size())) +
         "\", \"end\": \"interrupted\", \"recovered\": true,\n \"frames_recorded\": " +
         std::to_string(rows) + ", \"duration_s\": " + duration + ",\n " +
         contract::session_stride_summary_json(strides_from_csv(stride_rows)) + "}\n";
}

}  // namespace stridecam::device
