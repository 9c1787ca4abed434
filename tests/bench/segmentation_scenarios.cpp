// One scenario through both segmenters: synthetic (rendered in memory), a
// generated clip directory, or the real outdoor clip.
#include <string>
#include <vector>

#include "tests/bench/clip_frames.hpp"
#include "tests/bench/segmentation_bench_parts.hpp"
#include "tests/bench/side_by_side.hpp"

namespace stridecam::bench {
namespace {

// The generator's clips start with 2 s of empty treadmill; learn on 1.5 s.
constexpr float kLearningS = 1.5F;

SegmenterConfig config_for(double fps) {
  SegmenterConfig c;
  c.frame_rate_hz = static_cast<float>(fps);
  c.learning_s = kLearningS;
  return c;
}

// Seconds per scenario: enough running after learning, a full drift period
// for lighting-drift, the scenario's own 10 minutes for long-presence.
double default_seconds(const std::string& name, double scenario_seconds) {
  if (name == "long-presence") return scenario_seconds;
  if (name == "lighting-drift") return 14.0;
  if (name == "1080p-wide") return 6.0;
  return 8.0;
}

void accumulate(const StepResult& s, ScenarioRow& row) {
  ++row.frames;
  if (!s.scored) return;
  ++row.tracked;
  row.ours_ns += s.ours_ns;
  row.mog2_ns += s.mog2_ns;
  row.allocations += s.allocations;
  row.ours_foreground += s.ours_foreground_fraction;
  row.mog2_foreground += s.mog2_foreground_fraction;
}

Result<ScenarioRow> run_clip(ClipFrames& clip, const std::string& name, double runner_from_s,
                             bool absorption) {
  SideBySide both;
  STRIDECAM_RETURN_IF_ERROR(both.configure(config_for(clip.fps()), clip.width(), clip.height()));
  ScenarioRow row;
  row.name = name;
  row.width = both.segmenter().processing_width();
  row.height = both.segmenter().processing_height();
  row.measures_absorption = absorption;
  const double total_s = clip.frame_count() / clip.fps();
  MaskScores frame_ours, frame_mog2;
  for (int i = 0;; ++i) {
    ClipFrame frame;
    const Status s = clip.next(frame);
    if (s.code() == StatusCode::kEndOfStream) break;
    STRIDECAM_RETURN_IF_ERROR(s);
    frame_ours = {};
    frame_mog2 = {};
    auto step = both.step({frame.luma, frame.u, frame.v}, frame.truth, frame.shadow, &frame_ours,
                          &frame_mog2);
    if (!step) return step.status();
    accumulate(step.value(), row);
    if (!step->scored || frame.truth.empty()) continue;
    const auto merge = [](MaskScores& into, const MaskScores& from) { into.merge(from); };
    merge(row.ours, frame_ours);
    merge(row.mog2, frame_mog2);
    const double t = i / clip.fps();
    if (absorption && t >= runner_from_s && t < runner_from_s + 60.0) {
      merge(row.first_minute, frame_ours);
      merge(row.mog2_first_minute, frame_mog2);
    }
    if (absorption && t >= total_s - 60.0) {
      merge(row.last_minute, frame_ours);
      merge(row.mog2_last_minute, frame_mog2);
    }
  }
  return row;
}

}  // namespace

Result<ScenarioRow> run_synthetic(const std::string& scenario, double seconds_override) {
  auto options = synth::scenario_by_name(scenario);
  if (!options) return options.status();
  synth::ClipOptions o = options.value();
  o.seconds = seconds_override > 0 ? seconds_override : default_seconds(scenario, o.seconds);
  auto clip = render_clip(o);
  if (!clip) return clip.status();
  const bool absorption = scenario == "long-presence" && o.seconds >= 180.0;
  return run_clip(*clip.value(), scenario, o.empty_s, absorption);
}

Result<ScenarioRow> run_clip_directory(const std::filesystem::path& dir) {
  auto clip = open_clip_directory(dir);
  if (!clip) return clip.status();
  return run_clip(*clip.value(), dir.filename().string(), 2.0, false);
}

Result<ScenarioRow> run_real_clip() {
  const std::string path =
      std::string(STRIDECAM_SHARED_DIR) + "/data/video/running-side-outdoor.mp4";
  auto clip = open_plain_video(path);
  if (!clip) return clip.status();
  // Keep every frame: they are fed twice (learning, then the remedy). Each
  // as Y, then Cb and Cr when the video has colour.
  std::vector<std::vector<std::uint8_t>> frames;
  const int w = clip.value()->width(), h = clip.value()->height();
  const int cw = (w + 1) / 2, ch = (h + 1) / 2;
  bool colour = true;
  for (;;) {
    ClipFrame f;
    const Status s = clip.value()->next(f);
    if (s.code() == StatusCode::kEndOfStream) break;
    STRIDECAM_RETURN_IF_ERROR(s);
    colour = colour && !f.u.empty() && !f.v.empty();
    std::vector<std::uint8_t>& copy = frames.emplace_back(static_cast<std::size_t>(w) * h +
                                                          2 * static_cast<std::size_t>(cw) * ch);
    for (int y = 0; y < h; ++y)
      std::copy(f.luma.row(y), f.luma.row(y) + w, copy.data() + y * w);
    if (!colour) continue;
    std::uint8_t* chroma = copy.data() + static_cast<std::ptrdiff_t>(w) * h;
    for (int y = 0; y < ch; ++y) {
      std::copy(f.u.row(y), f.u.row(y) + cw, chroma + y * cw);
      std::copy(f.v.row(y), f.v.row(y) + cw, chroma + (ch + y) * cw);
    }
  }
  if (frames.empty())
    return Status::error(StatusCode::kDataLoss, "'%s' has no frames", path.c_str());
  const auto view = [&](std::size_t i) {
    const std::uint8_t* p = frames[i].data();
    const ConstGrayView luma{p, w, h, w};
    if (!colour) return ConstYuvView(luma);
    const std::uint8_t* chroma = p + static_cast<std::ptrdiff_t>(w) * h;
    return ConstYuvView(luma, {chroma, cw, ch, cw},
                        {chroma + static_cast<std::ptrdiff_t>(cw) * ch, cw, ch, cw});
  };

  SideBySide both;
  STRIDECAM_RETURN_IF_ERROR(both.configure(config_for(clip.value()->fps()), w, h));
  ScenarioRow row;
  row.name = "real-outdoor";
  row.has_truth = false;
  row.width = both.segmenter().processing_width();
  row.height = both.segmenter().processing_height();
  // 1. The runner is in view from the first frame: learning must say so.
  Status refused = Status::ok();
  for (std::size_t i = 0; i < frames.size() && refused.is_ok(); ++i) {
    refused = both.segmenter().process(view(i)).status();
  }
  row.note = refused.is_ok() ? "runner-in-view NOT detected"
                             : "runner-in-view detected; background from the clip's frames";
  // 2. The remedy analyze uses: the background from frames across the clip
  // (Segmenter::add_background_sample), then the whole clip.
  SideBySide remedied;
  STRIDECAM_RETURN_IF_ERROR(remedied.configure(config_for(clip.value()->fps()), w, h));
  for (std::size_t i = 0; i < frames.size(); ++i)
    STRIDECAM_RETURN_IF_ERROR(remedied.segmenter().add_background_sample(view(i)));
  STRIDECAM_RETURN_IF_ERROR(remedied.segmenter().set_background_from_samples());
  for (std::size_t i = 0; i < frames.size(); ++i) {
    auto step = remedied.step(view(i), {}, {}, nullptr, nullptr);
    if (!step) return step.status();
    accumulate(step.value(), row);
  }
  return row;
}

}  // namespace stridecam::bench
