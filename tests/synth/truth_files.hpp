// The truth files in the contract's formats: events.csv, summary.json, and
// the generator's own scene.json.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tests/synth/clip_renderer.hpp"
#include "tests/synth/motion.hpp"

namespace stridecam::synth {

struct GaitSummary {
  int strides = 0;
  double stride_frequency_hz = 0, cadence_spm = 0, stride_length_m = 0;
  double contact_time_s = 0, flight_time_s = 0, duty_factor = 0, stride_angle_deg = 0;
};

// Means over the complete strides/contacts/flights among `events` (clip
// time). side < 0: both sides together. Stride angle (Santos-Concejero et al.
// 2014): atan(H / (L / 2)) with L the stride length and H = g t_f^2 / 8 the
// height of the ballistic flight parabola.
GaitSummary summarize(const std::vector<GaitEvent>& events, int side, double belt_speed_mps);

Status write_events_csv(const std::filesystem::path& file, const std::vector<GaitEvent>& events,
                        double fps);

struct ClipCounts {
  double fps = 0;
  int frames = 0, valid_frames = 0;
  double belt_speed_mps = 0;
};
Status write_summary_json(const std::filesystem::path& file, const ClipCounts& counts,
                          const std::vector<GaitEvent>& events);

Status write_scene_json(const std::filesystem::path& file, const ClipOptions& o,
                        const ClipRenderer& renderer, const Motion& motion, const MotionLoop& loop,
                        double belt_speed_mps, const std::vector<std::string>& files);

}  // namespace stridecam::synth
