// The named scenario set. Tests and benchmarks refer to these names; change a
// scenario only together with the numbers that depend on it.
#include <string>

#include "tests/synth/generator.hpp"

namespace stridecam::synth {
namespace {

std::vector<Scenario> make_scenarios() {
  std::vector<Scenario> s;
  const ClipOptions base;  // nominal: the Fukuchi trial at 3.5 m/s, 120 fps, 640x360
  const auto add = [&](const char* name, const char* what, auto edit) {
    ClipOptions o = base;
    o.scenario = name;
    edit(o);
    s.push_back({name, what, o});
  };
  add("nominal", "3.5 m/s treadmill, 120 fps, 640x360, facing right, mild noise",
      [](ClipOptions&) {});
  add("low-contrast", "grey shirt on a grey wall, dark shorts and shoes on the dark deck",
      [](ClipOptions& o) {
        o.palette = Palette::kLowContrast;
        o.noise_sigma = 3.0;
      });
  add("lighting-drift", "brightness drifting +-18% with a 12 s period", [](ClipOptions& o) {
    o.drift_amplitude = 0.18;
    o.drift_period_s = 12.0;
  });
  add("facing-left", "runner facing left (left side towards the camera)",
      [](ClipOptions& o) { o.facing = Facing::kLeft; });
  add("60fps", "60 fps (kinematics resampled)", [](ClipOptions& o) { o.fps = 60.0; });
  add("1080p-wide", "1920x1080 at 120 fps through a wide action-camera lens (barrel distortion)",
      [](ClipOptions& o) {
        o.width = 1920;
        o.height = 1080;
        o.k1 = -0.22;
        o.k2 = 0.04;
        o.runner_scale = 0.45;
        o.noise_sigma = 3.0;
      });
  add("long-presence", "10 minutes of running at 320x240, 60 fps, mp4 only (no masks)",
      [](ClipOptions& o) {
        o.seconds = 600.0;
        o.width = 320;
        o.height = 240;
        o.fps = 60.0;
        o.write_masks = false;
        o.drift_amplitude = 0.05;
        o.drift_period_s = 90.0;
      });
  add("240fps", "240 fps slow motion (kinematics resampled)",
      [](ClipOptions& o) { o.fps = 240.0; });
  add("clean", "no noise, drift, shadow or texture; simple stick body (segmentation baseline)",
      [](ClipOptions& o) {
        o.noise_sigma = 0.0;
        o.drift_amplitude = 0.0;
        o.shadow = false;
        o.textured_background = false;
        o.body = BodyStyle::kSimple;
      });
  add("quick", "320x240, 60 fps, 5 s, y4m + masks: fast clips for unit tests", [](ClipOptions& o) {
    o.width = 320;
    o.height = 240;
    o.fps = 60.0;
    o.seconds = 5.0;
    o.format = VideoFormat::kY4m;
  });
  return s;
}

}  // namespace

const std::vector<Scenario>& scenarios() {
  static const std::vector<Scenario> kScenarios = make_scenarios();
  return kScenarios;
}

Result<ClipOptions> scenario_by_name(std::string_view name) {
  for (const Scenario& s : scenarios())
    if (name == s.name) return s.options;
  return Status::error(StatusCode::kNotFound, "no scenario named '%.*s' (try --scenario list)",
                       static_cast<int>(name.size()), name.data());
}

}  // namespace stridecam::synth
