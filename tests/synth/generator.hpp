// stridecam::synth — synthetic side-view treadmill videos with exact truth.
//
// Real running kinematics (by default the Fukuchi et al. 2017 RBDS001 trial,
// PeerJ 5:e3298, CC BY 4.0) drive a rendered runner whose body is not the
// tracker's model; the output directory holds the video, the truth in the
// contract's formats and per-frame silhouette masks. Tests and benchmarks
// generate clips on demand by scenario name:
//
//   auto opts = stridecam::synth::scenario_by_name("nominal");
//   opts->seconds = 6;
//   Status s = stridecam::synth::generate_clip(opts.value(), build_dir / "clip");
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "algo/body/body_model.hpp"
#include "algo/core/status.hpp"
#include "tests/synth/look.hpp"

namespace stridecam::synth {

// The runner faces the way the product names it (algo/body): right or left.
using stridecam::Facing;
enum class VideoFormat : std::uint8_t { kMp4, kY4m, kBoth };
enum class Palette : std::uint8_t { kNormal, kLowContrast };
enum class BodyStyle : std::uint8_t { kFull, kSimple };  // simple: sticks, no arms/shoes

struct ClipOptions {
  std::string scenario = "nominal";
  std::uint64_t seed = 1;
  double fps = 120.0;
  int width = 640;
  int height = 360;
  double seconds = 10.0;  // whole clip, including the empty lead-in
  double empty_s = 2.0;   // empty treadmill at the start
  Facing facing = Facing::kRight;
  std::filesystem::path motion;    // empty: the Fukuchi trial in data_dir
  std::filesystem::path data_dir;  // empty: default_data_dir()
  VideoFormat format = VideoFormat::kMp4;
  bool write_masks = true;
  // Realism, each switchable.
  BodyStyle body = BodyStyle::kFull;
  Palette palette = Palette::kNormal;
  bool textured_background = true;
  bool shadow = true;
  double noise_sigma = 2.5;       // sensor noise, grey levels
  double drift_amplitude = 0.02;  // relative brightness change
  double drift_period_s = 40.0;
  double k1 = 0.0, k2 = 0.0;    // radial distortion, normalised by half the width
  double runner_scale = 0.62;   // subject height / image height
  double phase_offset_s = 0.1;  // where in the loop the runner starts
  double belt_speed_mps = 0.0;  // 0: from the motion source
  DomainLook look;              // the randomised domain's clips only (domain.hpp)
};

struct Scenario {
  const char* name;
  const char* description;
  ClipOptions options;
};

const std::vector<Scenario>& scenarios();
Result<ClipOptions> scenario_by_name(std::string_view name);

// STRIDECAM_DATA_DIR if set, else the build's shared data folder.
std::filesystem::path default_data_dir();

// Checks ranges (320x240..1920x1080, 60..240 fps, even sizes, ...).
Status validate_options(const ClipOptions& options);

struct ClipReport {
  int frames = 0;
  int valid_frames = 0;
  int events = 0;
  double belt_speed_mps = 0.0;
  double render_s = 0.0;
};

// Writes video.mp4 and/or video.y4m, masks.y4m, angles.csv, events.csv,
// summary.json, joints.csv and scene.json into out_dir (created).
Status generate_clip(const ClipOptions& options, const std::filesystem::path& out_dir,
                     ClipReport* report = nullptr);

// 8 frames evenly over one stride, tiled 4x2, written as PNG.
Status write_contact_sheet(const ClipOptions& options, const std::filesystem::path& png);

// The generator's truth for the whole trial against the dataset's own mean
// cycle (RBDS001processed.txt, 3.5 m/s, *AngZ35 columns).
struct CycleComparison {
  double r = 0.0;               // Pearson correlation of the 101-point mean cycles
  double peak_truth_deg = 0.0;  // maximum of the generator's mean cycle
  double peak_ref_deg = 0.0;    // maximum of the dataset's mean cycle
  double min_truth_deg = 0.0, min_ref_deg = 0.0;
  double mean_offset_deg = 0.0;  // mean(dataset - truth): the zero-convention offset
  std::array<double, 101> truth{}, ref{};
};
struct ValidationReport {
  CycleComparison knee[2], hip[2], ankle[2];  // [kRight], [kLeft]
  int cycles[2] = {0, 0};
  double pelvic_tilt_deg = 0.0;                      // mean sagittal ASIS-PSIS tilt (anterior +)
  double trunk_lean_deg = 0.0;                       // mean synthesised trunk angle
  double standing_ankle_deg = 0.0;                   // contract ankle angle of the static trial
  double contact_s = 0.0, flight_s = 0.0;            // means over the force-plate events
  double clip_contact_s = 0.0, clip_flight_s = 0.0;  // the same from a looped clip's truth
  double max_event_error_s = 0.0;                    // clip truth events vs force plate
  double step_frequency_hz = 0.0, stride_frequency_hz = 0.0;
  double belt_speed_mps = 0.0;         // dataset value
  double belt_speed_stance_mps = 0.0;  // from the stance foot's velocity
};
Status validate_trial(const std::filesystem::path& data_dir, ValidationReport* report);

// Writes the trial's prepared 2D motion (with synthesised upper body) as the
// 2D-trajectory CSV, the format --motion accepts.
Status export_motion_csv(const ClipOptions& options, const std::filesystem::path& csv);

}  // namespace stridecam::synth
