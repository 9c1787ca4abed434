#include "app/device/session_pipeline.hpp"

#include <chrono>
#include <cstring>

#include "algo/body/body_angles.hpp"
#include "algo/core/check.hpp"
#include "app/device/gait_sample.hpp"

namespace stridecam::device {

SessionPipeline::SessionPipeline(DeviceCamera& camera, FrameProcessor& processor, SessionSink& link,
                                 SessionSink& storage, const PipelineSettings& settings)
    : camera_(camera), processor_(processor), settings_(settings), model_text_(kModelTextBytes) {
  link_ = std::make_unique<SinkWorker>(link, model_text_);
  storage_ = std::make_unique<SinkWorker>(storage, model_text_);
}

SessionPipeline::~SessionPipeline() {
  if (running_) (void)finish_session(SessionEnd::kShutdown);
  link_.reset();
  storage_.reset();
}

Status SessionPipeline::configure() {
  STRIDECAM_CHECK(!configured_);
  if (settings_.width <= 0 || settings_.height <= 0 || settings_.fps <= 0) {
    return Status::error(StatusCode::kInvalidArgument,
                         "the camera's frame size and rate must be set");
  }
  STRIDECAM_RETURN_IF_ERROR(processor_.configure(settings_.width, settings_.height));
  LiveGaitOptions gait;
  gait.fps = settings_.fps;
  STRIDECAM_RETURN_IF_ERROR(gait_.configure(gait));
  STRIDECAM_RETURN_IF_ERROR(far_leg_.configure(settings_.fps));
  slots_.resize(kFramePoolSize);
  const std::size_t chroma_bytes = static_cast<std::size_t>(chroma_width()) * chroma_height();
  for (Slot& slot : slots_) {
    slot.pixels.assign(static_cast<std::size_t>(settings_.width) * settings_.height, 0);
    slot.chroma.assign(2 * chroma_bytes, 0);
  }
  link_->start();
  storage_->start();
  configured_ = true;
  return Status::ok();
}

Status SessionPipeline::start_session() {
  STRIDECAM_CHECK(configured_ && !running_);
  std::uint8_t drain = 0;
  while (free_slots_.pop(drain)) {
  }
  while (filled_slots_.pop(drain)) {
  }
  while (filled_ready_.try_acquire()) {
  }
  while (free_ready_.try_acquire()) {
  }
  for (std::size_t i = 0; i < kFramePoolSize; ++i)
    (void)free_slots_.push(static_cast<std::uint8_t>(i));
  for (auto* c : {&counters_.captured, &counters_.settling, &counters_.dropped_full,
                  &counters_.camera_dropped, &counters_.processed, &counters_.valid,
                  &counters_.link_dropped, &counters_.storage_dropped, &counters_.records_lost})
    c->store(0);
  stop_ = false;
  capture_done_ = false;
  source_ended_ = false;
  camera_lost_ = false;
  failed_ = false;
  storage_gave_up_ = false;
  phase_ = static_cast<std::uint8_t>(ProcessingPhase::kLearningBackground);
  failure_ = Status::ok();
  first_timestamp_ns_ = last_timestamp_ns_ = 0;
  last_sequence_ = 0;
  processor_.begin_session();
  gait_.reset();
  far_leg_.reset();

  STRIDECAM_RETURN_IF_ERROR(camera_.start());
  ++sessions_started_;
  const std::uint32_t session_number = settings_.first_session_number + sessions_started_ - 1;
  SinkRecord start;
  start.kind = SinkRecord::Kind::kStart;
  start.start = {session_number, settings_.width, settings_.height, settings_.fps};
  post_both(start);
  SinkRecord started;
  started.kind = SinkRecord::Kind::kEvent;
  started.event =
      make_event(DeviceEventKind::kSessionStarted, 0, 0, "session %u: %dx%d at %.1f fps",
                 session_number, settings_.width, settings_.height, settings_.fps);
  post_both(started);
  running_ = true;
  capture_thread_ = std::thread([this] { capture_loop(); });
  processing_thread_ = std::thread([this] { processing_loop(); });
  return Status::ok();
}

void SessionPipeline::fail(const Status& status, bool camera) {
  failure_ = status;
  (camera ? camera_lost_ : failed_).store(true, std::memory_order_release);
}

void SessionPipeline::capture_loop() {
  Frame frame;
  std::uint8_t slot = 0;
  while (!stop_.load(std::memory_order_acquire)) {
    const Status s = camera_.frames().next(frame);
    if (stop_.load(std::memory_order_acquire)) break;
    if (!s) {
      if (s.code() == StatusCode::kEndOfStream && settings_.finite_source) break;
      if (s.code() == StatusCode::kEndOfStream) {
        fail(Status::error(StatusCode::kNotFound, "the camera stopped delivering frames"), true);
      } else {
        fail(s, true);
      }
      break;
    }
    counters_.captured.fetch_add(1, std::memory_order_relaxed);
    counters_.camera_dropped.store(camera_.dropped_frames(), std::memory_order_relaxed);
    if (counters_.settling.load(std::memory_order_relaxed) <
        static_cast<std::uint64_t>(settings_.exposure_settle_frames)) {
      if (counters_.settling.fetch_add(1) + 1 ==
          static_cast<std::uint64_t>(settings_.exposure_settle_frames)) {
        (void)camera_.lock_exposure();  // an unlockable camera still tracks, less robustly
      }
      continue;
    }
    if (Status size = check_frame_size(frame); !size) {
      fail(size, false);
      break;
    }
    if (!take_free_slot(slot)) {
      if (settings_.finite_source) break;  // stopped while waiting
      counters_.dropped_full.fetch_add(1, std::memory_order_relaxed);
      continue;
    }
    copy_into(frame, slots_[slot]);
    STRIDECAM_CHECK(filled_slots_.push(slot));  // never full: it holds at most the pool
    filled_ready_.release();
  }
  capture_done_.store(true, std::memory_order_release);
  filled_ready_.release();
}

Status SessionPipeline::check_frame_size(const Frame& frame) const {
  if (!frame.luma.same_size(settings_.width, settings_.height)) {
    return Status::error(StatusCode::kInvalidArgument,
                         "the camera delivers %dx%d frames, the configuration says %dx%d",
                         frame.luma.width, frame.luma.height, settings_.width, settings_.height);
  }
  const bool no_chroma = frame.u.empty() && frame.v.empty();
  if (!no_chroma && !(frame.u.same_size(chroma_width(), chroma_height()) &&
                      frame.v.same_size(chroma_width(), chroma_height()))) {
    return Status::error(StatusCode::kInvalidArgument,
                         "the camera delivers %dx%d and %dx%d chroma planes, 4:2:0 of %dx%d is "
                         "%dx%d",
                         frame.u.width, frame.u.height, frame.v.width, frame.v.height,
                         settings_.width, settings_.height, chroma_width(), chroma_height());
  }
  return Status::ok();
}

namespace {

void copy_plane(ConstGrayView from, std::uint8_t* to, ConstGrayView& view) {
  for (int y = 0; y < from.height; ++y)
    std::memcpy(to + static_cast<std::size_t>(y) * from.width, from.row(y),
                static_cast<std::size_t>(from.width));
  view = {to, from.width, from.height, from.width};
}

}  // namespace

// The slot's buffers were sized for this frame in configure(), its size checked.
void SessionPipeline::copy_into(const Frame& frame, Slot& slot) const {
  copy_plane(frame.luma, slot.pixels.data(), slot.frame.luma);
  slot.frame.u = slot.frame.v = {};
  if (frame.yuv().has_chroma()) {
    copy_plane(frame.u, slot.chroma.data(), slot.frame.u);
    copy_plane(frame.v, slot.chroma.data() + slot.chroma.size() / 2, slot.frame.v);
  }
  slot.frame.timestamp_ns = frame.timestamp_ns;
  slot.frame.sequence = frame.sequence;
}

bool SessionPipeline::take_free_slot(std::uint8_t& slot) {
  if (!settings_.finite_source) return free_slots_.pop(slot);
  while (!free_slots_.pop(slot)) {  // a file waits for the processing thread
    if (stop_.load(std::memory_order_acquire)) return false;
    (void)free_ready_.try_acquire_for(std::chrono::milliseconds(50));
  }
  return true;
}

void SessionPipeline::post_both(const SinkRecord& record) {
  if (!link_->post(record)) counters_.records_lost.fetch_add(1, std::memory_order_relaxed);
  if (!storage_->post(record)) counters_.records_lost.fetch_add(1, std::memory_order_relaxed);
}

void SessionPipeline::on_phase_change(ProcessingPhase phase, const FrameResult& result) {
  phase_.store(static_cast<std::uint8_t>(phase), std::memory_order_release);
  const bool learned = phase == ProcessingPhase::kGeneratingModel;
  record_.kind = SinkRecord::Kind::kEvent;
  record_.event = make_event(
      learned ? DeviceEventKind::kBackgroundLearned : DeviceEventKind::kModelReady, result.sequence,
      result.timestamp_ns, "%s", learned ? "background learned" : "body model ready");
  post_both(record_);
  // The model text is shared with the workers: only write it when the
  // recorder has finished with the previous session's.
  if (phase == ProcessingPhase::kTracking &&
      storage_->sessions_finished() + 1 == sessions_started_) {
    record_.kind = SinkRecord::Kind::kModel;
    record_.model_bytes = processor_.describe_model(model_text_);
    if (record_.model_bytes > 0 && !storage_->post(record_))
      counters_.records_lost.fetch_add(1, std::memory_order_relaxed);
  }
}

void SessionPipeline::processing_loop() {
  std::uint8_t slot = 0;
  auto phase = ProcessingPhase::kLearningBackground;
  std::int64_t next_status_ns = 0;
  bool first = true;
  while (true) {
    if (!filled_slots_.pop(slot)) {
      if (capture_done_.load(std::memory_order_acquire) && filled_slots_.empty()) break;
      (void)filled_ready_.try_acquire_for(std::chrono::milliseconds(50));
      continue;
    }
    processor_.process(slots_[slot].frame, result_);
    (void)free_slots_.push(slot);
    if (settings_.finite_source) free_ready_.release();
    counters_.processed.fetch_add(1, std::memory_order_relaxed);
    if (result_.valid) counters_.valid.fetch_add(1, std::memory_order_relaxed);
    if (first) {
      first_timestamp_ns_ = result_.timestamp_ns;
      next_status_ns = result_.timestamp_ns + settings_.status_period_ns;
      first = false;
    }
    last_timestamp_ns_ = result_.timestamp_ns;
    last_sequence_ = result_.sequence;
    if (result_.phase != phase) {
      phase = result_.phase;
      on_phase_change(phase, result_);
    }
    // From the belt's vertical, as analyze measures them: the scene's lines
    // give the camera's roll from the first frame; without them the live
    // detector's belt slope does, from its first search (3 s in; level until
    // then).
    gait_.set_scene_slope(result_.scene_slope);
    const LiveGaitSample sample = gait_sample_from(result_);  // the feet: levelling leaves them
    // The far leg from the near one a stride apart where it strays
    // (live_far_leg_repair.hpp), in the image's frame, before levelling.
    far_leg_.push(result_.angles, result_.valid, result_.near_side);
    if (result_.valid) level_segment_angles(result_.angles, gait_.camera_roll_deg(sample));
    if (!link_->post_frame(result_)) counters_.link_dropped.fetch_add(1, std::memory_order_relaxed);
    if (!storage_->post_frame(result_))
      counters_.storage_dropped.fetch_add(1, std::memory_order_relaxed);
    feed_gait(sample);
    if (!storage_gave_up_.load(std::memory_order_relaxed) && storage_->sink_gave_up()) {
      storage_gave_up_.store(true, std::memory_order_release);
      record_.kind = SinkRecord::Kind::kEvent;
      record_.event =
          make_event(DeviceEventKind::kStorageFull, result_.sequence, result_.timestamp_ns,
                     "storage full: recording stopped at frame %llu",
                     static_cast<unsigned long long>(result_.sequence));
      record_.event.code = StatusCode::kResourceExhausted;
      post_both(record_);
    }
    if (result_.timestamp_ns >= next_status_ns) {
      next_status_ns += settings_.status_period_ns;
      record_.kind = SinkRecord::Kind::kStatus;
      record_.counters = counters();
      if (!link_->post(record_)) counters_.records_lost.fetch_add(1, std::memory_order_relaxed);
    }
  }
  gait_.finish();
  post_gait_outputs();
  if (settings_.finite_source && !camera_lost_.load() && !failed_.load())
    source_ended_.store(true, std::memory_order_release);
}

void SessionPipeline::feed_gait(const LiveGaitSample& sample) {
  gait_.push(sample);
  post_gait_outputs();
}

void SessionPipeline::post_gait_outputs() {
  for (const GaitEvent& event : gait_.events()) {
    record_.kind = SinkRecord::Kind::kGaitEvent;
    record_.gait_event = event;
    post_both(record_);
  }
  for (const Stride& stride : gait_.strides()) {
    far_leg_.add_stride(stride.stride_time_s);
    record_.kind = SinkRecord::Kind::kStride;
    record_.stride = stride;
    post_both(record_);
  }
}

PipelineProgress SessionPipeline::progress() const {
  PipelineProgress p;
  p.running = running_;
  p.phase = static_cast<ProcessingPhase>(phase_.load(std::memory_order_acquire));
  p.camera_lost = camera_lost_.load(std::memory_order_acquire);
  p.failed = failed_.load(std::memory_order_acquire);
  p.storage_gave_up = storage_gave_up_.load(std::memory_order_acquire);
  p.source_ended = source_ended_.load(std::memory_order_acquire);
  p.frames_captured = counters_.captured.load(std::memory_order_relaxed);
  p.frames_processed = counters_.processed.load(std::memory_order_relaxed);
  return p;
}

PipelineCounters SessionPipeline::counters() const {
  PipelineCounters c;
  c.frames_captured = counters_.captured.load(std::memory_order_relaxed);
  c.frames_settling = counters_.settling.load(std::memory_order_relaxed);
  c.frames_dropped_full = counters_.dropped_full.load(std::memory_order_relaxed);
  c.camera_dropped = counters_.camera_dropped.load(std::memory_order_relaxed);
  c.frames_processed = counters_.processed.load(std::memory_order_relaxed);
  c.valid_frames = counters_.valid.load(std::memory_order_relaxed);
  c.link_frames_dropped = counters_.link_dropped.load(std::memory_order_relaxed);
  c.storage_frames_dropped = counters_.storage_dropped.load(std::memory_order_relaxed);
  c.records_lost = counters_.records_lost.load(std::memory_order_relaxed);
  return c;
}

SessionSummary SessionPipeline::finish_session(SessionEnd end) {
  SessionSummary summary;
  summary.end = end;
  if (!running_) return summary;
  stop_.store(true, std::memory_order_release);
  // The camera's next() returns within a frame (or its frame timeout), so the
  // capture thread is out of it before the camera is stopped from here.
  capture_thread_.join();
  camera_.stop();
  processing_thread_.join();
  running_ = false;
  SinkRecord record;
  record.kind = SinkRecord::Kind::kEvent;
  if (camera_lost_ || failed_) {
    record.event =
        make_event(camera_lost_ ? DeviceEventKind::kCameraLost : DeviceEventKind::kError,
                   last_sequence_, last_timestamp_ns_, "%.*s",
                   static_cast<int>(failure_.message().size()), failure_.message().data());
    record.event.code = failure_.code();
    post_both(record);
  } else if (end == SessionEnd::kCameraLost) {  // the camera stalled without an error
    record.event = make_event(DeviceEventKind::kCameraLost, last_sequence_, last_timestamp_ns_,
                              "no frame from the camera: it stalled");
    record.event.code = StatusCode::kUnavailable;
    post_both(record);
  } else if (end == SessionEnd::kButton || end == SessionEnd::kSafeStop) {
    record.event = make_event(
        end == SessionEnd::kButton ? DeviceEventKind::kStopRequested : DeviceEventKind::kSafeStop,
        last_sequence_, last_timestamp_ns_, "%s",
        end == SessionEnd::kButton ? "stopped by the button" : "long press: safe stop");
    post_both(record);
  }
  summary.counters = counters();
  summary.first_timestamp_ns = first_timestamp_ns_;
  summary.last_timestamp_ns = last_timestamp_ns_;
  summary.storage_full = storage_gave_up_ || storage_->sink_gave_up();
  summary.belt_roll_deg = gait_.camera_roll_deg();  // the processing thread has ended
  record.kind = SinkRecord::Kind::kEnd;
  record.summary = summary;
  post_both(record);
  (void)storage_->wait_sessions_finished(sessions_started_, settings_.storage_finish_timeout_ms);
  return summary;
}

bool SessionPipeline::wait_sinks_finished(int timeout_ms) const {
  return storage_->wait_sessions_finished(sessions_started_, timeout_ms) &&
         link_->wait_sessions_finished(sessions_started_, timeout_ms);
}

void SessionPipeline::post_idle_event(const DeviceEvent& event) {
  STRIDECAM_CHECK(!running_);
  SinkRecord record;
  record.kind = SinkRecord::Kind::kEvent;
  record.event = event;
  post_both(record);
}

}  // namespace stridecam::device
