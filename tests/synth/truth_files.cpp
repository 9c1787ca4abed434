#include "tests/synth/truth_files.hpp"

#include "app/contract/events_csv.hpp"
#include "tests/synth/domain.hpp"

#include <cmath>
#include <cstdio>

namespace stridecam::synth {
namespace {

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v)
    s += x;
  return v.empty() ? 0.0 : s / static_cast<double>(v.size());
}

const GaitEvent* next_event(const std::vector<GaitEvent>& ev, std::size_t from, int side,
                            bool strike) {
  for (std::size_t j = from + 1; j < ev.size(); ++j)
    if (ev[j].side == side && ev[j].foot_strike == strike) return &ev[j];
  return nullptr;
}

}  // namespace

GaitSummary summarize(const std::vector<GaitEvent>& ev, int side, double belt) {
  std::vector<double> strides, contacts, flights;
  int strides_r = 0, strides_l = 0;
  for (std::size_t i = 0; i < ev.size(); ++i) {
    const GaitEvent& e = ev[i];
    if (side >= 0 && e.side != side) continue;
    if (e.foot_strike) {
      if (const GaitEvent* n = next_event(ev, i, e.side, true)) {
        strides.push_back(n->time_s - e.time_s);
        (e.side == kRight ? strides_r : strides_l)++;
      }
      const GaitEvent* off = next_event(ev, i, e.side, false);
      const GaitEvent* again = next_event(ev, i, e.side, true);
      if (off && (!again || off->time_s < again->time_s))
        contacts.push_back(off->time_s - e.time_s);
    } else {
      const GaitEvent* land = next_event(ev, i, e.side == kRight ? kLeft : kRight, true);
      const GaitEvent* own = next_event(ev, i, e.side, true);
      if (land && (!own || land->time_s < own->time_s)) flights.push_back(land->time_s - e.time_s);
    }
  }
  GaitSummary s;
  s.strides = side >= 0 ? static_cast<int>(strides.size()) : std::min(strides_r, strides_l);
  const double stride_s = mean(strides);
  if (stride_s > 0) {
    s.stride_frequency_hz = 1.0 / stride_s;
    s.cadence_spm = 120.0 * s.stride_frequency_hz;
    s.stride_length_m = belt * stride_s;
  }
  s.contact_time_s = mean(contacts);
  s.flight_time_s = mean(flights);
  s.duty_factor = stride_s > 0 ? s.contact_time_s / stride_s : 0.0;
  if (s.stride_length_m > 0) {
    // Santos-Concejero et al. (2014): the flight parabola's height h = g t^2 / 8
    // over the step (half a stride): stride angle = atan(4 h / step length).
    const double h = 9.81 * s.flight_time_s * s.flight_time_s / 8.0;
    const double step_length_m = 0.5 * s.stride_length_m;
    s.stride_angle_deg = std::atan(4.0 * h / step_length_m) * 180.0 / M_PI;
  }
  return s;
}

Status write_events_csv(const std::filesystem::path& file, const std::vector<GaitEvent>& ev,
                        double fps) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) return Status::error(StatusCode::kIoError, "cannot write '%s'", file.c_str());
  std::fwrite(contract::kEventsCsvHeader.data(), 1, contract::kEventsCsvHeader.size(), f);
  for (const GaitEvent& e : ev)
    std::fprintf(f, "%c,%s,%ld,%.6f\n", e.side == kRight ? 'r' : 'l',
                 e.foot_strike ? "foot_strike" : "toe_off", std::lround(e.time_s * fps), e.time_s);
  return std::fclose(f) == 0
             ? Status::ok()
             : Status::error(StatusCode::kIoError, "cannot write '%s'", file.c_str());
}

namespace {
void print_gait(std::FILE* f, const GaitSummary& s) {
  std::fprintf(f,
               "\"strides\": %d, \"stride_frequency_hz\": %.5f, \"cadence_spm\": %.3f, "
               "\"stride_length_m\": %.4f, \"contact_time_s\": %.5f, \"flight_time_s\": %.5f, "
               "\"duty_factor\": %.5f, \"stride_angle_deg\": %.4f",
               s.strides, s.stride_frequency_hz, s.cadence_spm, s.stride_length_m, s.contact_time_s,
               s.flight_time_s, s.duty_factor, s.stride_angle_deg);
}
}  // namespace

Status write_summary_json(const std::filesystem::path& file, const ClipCounts& c,
                          const std::vector<GaitEvent>& ev) {
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) return Status::error(StatusCode::kIoError, "cannot write '%s'", file.c_str());
  std::fprintf(f, "{\"fps\": %.4f, \"frames\": %d, \"valid_frames\": %d, ", c.fps, c.frames,
               c.valid_frames);
  print_gait(f, summarize(ev, -1, c.belt_speed_mps));
  std::fprintf(f, ", \"belt_speed_mps\": %.4f, \"belt_speed_source\": \"given\",\n \"per_side\": {",
               c.belt_speed_mps);
  for (int s = 0; s < 2; ++s) {
    std::fprintf(f, "%s\"%c\": {", s ? ", " : "", s == 0 ? 'r' : 'l');
    print_gait(f, summarize(ev, s, c.belt_speed_mps));
    std::fprintf(f, "}");
  }
  std::fprintf(f, "}}\n");
  return std::fclose(f) == 0
             ? Status::ok()
             : Status::error(StatusCode::kIoError, "cannot write '%s'", file.c_str());
}

Status write_scene_json(const std::filesystem::path& file, const ClipOptions& o,
                        const ClipRenderer& r, const Motion& m, const MotionLoop& loop, double belt,
                        const std::vector<std::string>& files) {
  const SceneGeometry& g = r.geometry();
  std::FILE* f = std::fopen(file.c_str(), "w");
  if (!f) return Status::error(StatusCode::kIoError, "cannot write '%s'", file.c_str());
  std::fprintf(f, "{\n  \"scenario\": \"%s\",\n  \"seed\": %llu,\n  \"fps\": %.4f,\n",
               o.scenario.c_str(), static_cast<unsigned long long>(o.seed), o.fps);
  std::fprintf(f, "  \"width\": %d,\n  \"height\": %d,\n  \"frames\": %d,\n  \"seconds\": %.4f,\n",
               o.width, o.height, r.frame_count(), o.seconds);
  std::fprintf(f, "  \"facing\": \"%s\",\n  \"near_side\": \"%s\",\n",
               o.facing == Facing::kRight ? "right" : "left",
               o.facing == Facing::kRight ? "r" : "l");
  std::fprintf(f, "  \"empty_frames\": %d,\n  \"empty_s\": %.4f,\n", r.empty_frames(), o.empty_s);
  std::fprintf(f, "  \"pixels_per_metre\": %.4f,\n  \"belt_line_y_px\": %.3f,\n", g.ppm,
               g.belt_y_px);
  std::fprintf(f, "  \"runner_origin_x_px\": %.3f,\n", g.origin_x_px);
  std::fprintf(f, "  \"belt_speed_mps\": %.4f,\n  \"belt_speed_source\": \"%s\",\n", belt,
               o.belt_speed_mps > 0 ? "option" : m.belt_speed_source.c_str());
  std::fprintf(f, "  \"subject_height_m\": %.3f,\n  \"motion_source\": \"%s\",\n",
               m.subject_height_m, m.source.c_str());
  std::fprintf(f, "  \"events_source\": \"%s\",\n",
               m.events_from_force_plate ? "force plate" : "kinematics (sole height)");
  std::fprintf(f, "  \"loop_period_s\": %.6f,\n  \"loop_start_source_s\": %.6f,\n", loop.period_s(),
               loop.start_s());
  std::fprintf(f, "  \"phase_offset_s\": %.4f,\n", o.phase_offset_s);
  std::fprintf(f,
               "  \"distortion\": {\"model\": \"radial: x_d = x_u (1 + k1 r^2 + k2 r^4), "
               "normalised by f_px about (cx, cy); ppm and belt line are undistorted\", "
               "\"k1\": %.5f, \"k2\": %.5f, \"f_px\": %.3f, \"cx\": %.3f, \"cy\": %.3f},\n",
               g.k1, g.k2, g.f_px, g.cx, g.cy);
  std::fprintf(
      f,
      "  \"realism\": {\"body\": \"%s\", \"palette\": \"%s\", \"textured_background\": %s, "
      "\"shadow\": %s, \"noise_sigma\": %.3f, \"drift_amplitude\": %.4f, "
      "\"drift_period_s\": %.3f, \"runner_scale\": %.4f},\n",
      o.body == BodyStyle::kFull ? "full" : "simple",
      o.palette == Palette::kNormal ? "normal" : "low-contrast",
      o.textured_background ? "true" : "false", o.shadow ? "true" : "false", o.noise_sigma,
      o.drift_amplitude, o.drift_period_s, o.runner_scale);
  if (o.look.enabled) {
    const DomainLook& l = o.look;
    std::fprintf(
        f,
        "  \"domain\": {\"generator_version\": %d, \"encoding\": \"%s\", \"scene_kind\": \"%s\", "
        "\"body_kind\": \"%s\", \"stature_m\": %.3f, \"tilt_deg\": %.3f, "
        "\"far_depth_m\": %.3f, \"far_scale\": %.5f, \"exposure_s\": %.6f, "
        "\"contact_shadow\": %.3f, \"flicker_amplitude\": %.4f, "
        "\"flicker_hz\": %.1f, \"far_shade\": %.3f, \"gain\": %.3f},\n",
        kDomainGeneratorVersion, encoding_name(l.encoding), l.scene_kind.c_str(),
        l.body_kind.c_str(), m.subject_height_m, l.tilt_deg, l.far_depth_m, g.far_scale,
        l.exposure_s, l.contact_shadow, l.flicker_amplitude, l.flicker_hz, l.far_shade, l.gain);
  }
  std::fprintf(f, "  \"files\": [");
  for (std::size_t i = 0; i < files.size(); ++i)
    std::fprintf(f, "%s\"%s\"", i ? ", " : "", files[i].c_str());
  std::fprintf(f, "]\n}\n");
  return std::fclose(f) == 0
             ? Status::ok()
             : Status::error(StatusCode::kIoError, "cannot write '%s'", file.c_str());
}

}  // namespace stridecam::synth
