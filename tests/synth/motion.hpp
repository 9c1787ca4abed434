// A runner's motion in the sagittal plane, the common currency between the
// motion sources (Fukuchi markers, 2D-trajectory CSV, BVH) and the renderer.
// Coordinates are metres in the runner's own frame: X forward (the way the
// runner faces), Y up, belt surface at Y = 0, the mean forward velocity removed
// (treadmill: the body stays in place while the belt moves back).
#pragma once

#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "algo/core/status.hpp"

namespace stridecam::synth {

enum Side : int { kRight = 0, kLeft = 1 };

// Points of the 2D skeleton. Per side: hip joint centre, knee and ankle joint
// centres, heel and toe tip on the sole line (the foot segment's long axis).
enum Point : int {
  kRHip,
  kRKnee,
  kRAnkle,
  kRHeel,
  kRToe,
  kLHip,
  kLKnee,
  kLAnkle,
  kLHeel,
  kLToe,
  kLumbosacral,
  kNeck,  // base of the head
  kHead,  // centre of the head
  kRShoulder,
  kRElbow,
  kRWrist,
  kLShoulder,
  kLElbow,
  kLWrist,
  kNumPoints
};
constexpr int kNumLegPoints = 10;  // kRHip..kLToe
constexpr int kPointsPerLeg = 5;

inline Point leg_point(Side side, int offset) {
  return static_cast<Point>(side * kPointsPerLeg + offset);
}
enum LegOffset : int { kHipOff = 0, kKneeOff, kAnkleOff, kHeelOff, kToeOff };

// Column-name stem of each point ("r_hip", "neck", ...), for CSV files.
const char* point_name(Point p);

using PointSet = std::array<Eigen::Vector2d, kNumPoints>;

struct GaitEvent {
  Side side = kRight;
  bool foot_strike = true;  // false: toe-off
  double time_s = 0.0;
};

// How prepare_motion() finds the events of a source without a force plate.
enum class KinematicEvents : std::uint8_t {
  kSoleHeight,        // the sole's lowest point crossing 2 cm
  kHeelReachToeLift,  // strike: the heel's most anterior position relative to the
                      // hips (Zeni et al. 2008); toe-off: the toe tip rising through
                      // 1 cm; each shifted by a constant offset
};

struct Motion {
  double rate_hz = 0.0;
  std::vector<PointSet> frames;  // frames[i] at time i / rate_hz
  bool has_lumbosacral = false;
  bool has_upper_body = false;    // neck, head, arms
  std::vector<GaitEvent> events;  // sorted by time
  bool events_from_force_plate = false;
  KinematicEvents kinematic_events = KinematicEvents::kSoleHeight;
  double strike_offset_s = 0.0, toe_off_offset_s = 0.0;  // kHeelReachToeLift only
  double belt_speed_mps = 0.0;
  std::string belt_speed_source;  // "dataset", "file", "removed velocity", ...
  double subject_height_m = 1.75;
  std::string source;  // human description of where it came from
  // Marker sources only, for explaining zero conventions: mean sagittal tilt
  // of the ASIS-PSIS line in the running trial (anterior +), and the
  // contract's angles of the standing (static) trial.
  double pelvic_tilt_deg = 0.0;
  double standing_ankle_deg = 0.0, standing_knee_deg = 0.0, standing_thigh_deg = 0.0;

  double duration_s() const {
    return frames.empty() ? 0.0 : static_cast<double>(frames.size() - 1) / rate_hz;
  }
};

// Catmull-Rom interpolation of all points at time t (clamped to the motion).
PointSet sample_motion(const Motion& motion, double t_s);

// Loaders. Each returns a Motion with at least the leg points; the pipeline
// then completes it with prepare_motion().
Status load_fukuchi_trial(const std::filesystem::path& data_dir, Motion* out);
// A running trial of the dataset's second runner (RBDS0041runT252.txt, ...):
// tab-separated markers, the static trial beside it, force-plate events when
// a <trial>forces.txt exists (2.5 m/s), else none (prepare_motion() detects them).
Status load_fukuchi_rbds0041(const std::filesystem::path& run_file, Motion* out);
Status load_motion_csv(const std::filesystem::path& file, Motion* out);
Status save_motion_csv(const Motion& motion, const std::filesystem::path& file);
Status load_bvh(const std::filesystem::path& file, Motion* out);

// Loads whatever `path` names: a directory or a Fukuchi markers file (the
// trial), a .csv 2D-trajectory file or a .bvh file.
Status load_motion(const std::filesystem::path& path, Motion* out);

// Completes a loaded motion: puts the belt at Y = 0, detects gait events when
// there is no force plate, estimates the belt speed if unknown and
// synthesises the trunk, head and arms when the source has none.
Status prepare_motion(Motion* motion);

// Zero-phase 2nd-order Butterworth low-pass, applied forward and backward.
void lowpass_filtfilt(std::vector<double>& signal, double rate_hz, double cutoff_hz);

}  // namespace stridecam::synth
