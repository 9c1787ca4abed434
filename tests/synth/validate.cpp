// The generator's truth against the dataset's own processed mean gait cycle
// (Fukuchi et al. 2017, PeerJ 5:e3298, CC BY 4.0: RBDS001processed.txt,
// sagittal *AngZ35 columns at 3.5 m/s) and against the force-plate events.
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/synth/angles.hpp"
#include "tests/synth/generator.hpp"
#include "tests/synth/loop.hpp"
#include "tests/synth/truth_files.hpp"
#include "tests/synth/upper_body.hpp"

namespace stridecam::synth {
namespace {

Status read_processed(const std::filesystem::path& file, const std::string& column,
                      std::array<double, 101>* out) {
  std::ifstream in(file);
  if (!in) return Status::error(StatusCode::kNotFound, "cannot open '%s'", file.c_str());
  std::string line, cell;
  std::getline(in, line);
  std::stringstream hs(line);
  int col = -1;
  for (int c = 0; std::getline(hs, cell, '\t'); ++c) {
    if (!cell.empty() && cell.back() == '\r') cell.pop_back();
    if (cell == column) col = c;
  }
  if (col < 0)
    return Status::error(StatusCode::kDataLoss, "'%s' has no column %s", file.c_str(),
                         column.c_str());
  for (int row = 0; row < 101; ++row) {
    if (!std::getline(in, line))
      return Status::error(StatusCode::kDataLoss, "'%s' has fewer than 101 rows", file.c_str());
    std::stringstream ss(line);
    for (int c = 0; c <= col; ++c)
      std::getline(ss, cell, '\t');
    (*out)[row] = std::strtod(cell.c_str(), nullptr);
  }
  return Status::ok();
}

void compare(CycleComparison* c) {
  double mt = 0, mr = 0;
  for (int i = 0; i < 101; ++i)
    mt += c->truth[i], mr += c->ref[i];
  mt /= 101, mr /= 101;
  double sxy = 0, sxx = 0, syy = 0;
  c->peak_truth_deg = c->min_truth_deg = c->truth[0];
  c->peak_ref_deg = c->min_ref_deg = c->ref[0];
  for (int i = 0; i < 101; ++i) {
    const double x = c->truth[i] - mt, y = c->ref[i] - mr;
    sxy += x * y, sxx += x * x, syy += y * y;
    c->peak_truth_deg = std::max(c->peak_truth_deg, c->truth[i]);
    c->min_truth_deg = std::min(c->min_truth_deg, c->truth[i]);
    c->peak_ref_deg = std::max(c->peak_ref_deg, c->ref[i]);
    c->min_ref_deg = std::min(c->min_ref_deg, c->ref[i]);
  }
  c->r = sxy / std::sqrt(sxx * syy);
  c->mean_offset_deg = mr - mt;
}

}  // namespace

Status validate_prepared_motion(const Motion& m, const std::filesystem::path& processed,
                                const std::string& speed_code, ValidationReport* rep) {
  *rep = ValidationReport{};
  for (Side s : {kRight, kLeft}) {
    const std::string p = s == kRight ? "R" : "L";
    const std::string z = "AngZ" + speed_code;
    STRIDECAM_RETURN_IF_ERROR(read_processed(processed, p + "knee" + z, &rep->knee[s].ref));
    STRIDECAM_RETURN_IF_ERROR(read_processed(processed, p + "hip" + z, &rep->hip[s].ref));
    STRIDECAM_RETURN_IF_ERROR(read_processed(processed, p + "ankle" + z, &rep->ankle[s].ref));
    std::vector<double> strikes;
    for (const GaitEvent& e : m.events)
      if (e.side == s && e.foot_strike && e.time_s <= m.duration_s()) strikes.push_back(e.time_s);
    std::array<double, 101> knee{}, hip{}, ankle{};
    for (std::size_t k = 0; k + 1 < strikes.size(); ++k) {
      for (int i = 0; i < 101; ++i) {
        const double t = strikes[k] + (strikes[k + 1] - strikes[k]) * i / 100.0;
        const Angles a = compute_angles(sample_motion(m, t));
        knee[i] += a[kRKneeJoint + static_cast<int>(s)];
        hip[i] += a[kRHipJoint + static_cast<int>(s)];
        ankle[i] += a[kRAnkleJoint + static_cast<int>(s)];
      }
      ++rep->cycles[s];
    }
    if (rep->cycles[s] == 0) return Status::error(StatusCode::kDataLoss, "no complete gait cycle");
    for (int i = 0; i < 101; ++i) {
      rep->knee[s].truth[i] = knee[i] / rep->cycles[s];
      rep->hip[s].truth[i] = hip[i] / rep->cycles[s];
      rep->ankle[s].truth[i] = ankle[i] / rep->cycles[s];
    }
    compare(&rep->knee[s]);
    compare(&rep->hip[s]);
    compare(&rep->ankle[s]);
  }
  double trunk = 0;
  for (const PointSet& p : m.frames)
    trunk += compute_angles(p)[kTrunk];
  rep->trunk_lean_deg = trunk / static_cast<double>(m.frames.size());
  rep->pelvic_tilt_deg = m.pelvic_tilt_deg;
  rep->standing_ankle_deg = m.standing_ankle_deg;
  // Force-plate timing.
  const GaitSummary fp = summarize(m.events, -1, m.belt_speed_mps);
  rep->contact_s = fp.contact_time_s;
  rep->flight_s = fp.flight_time_s;
  rep->stride_frequency_hz = fp.stride_frequency_hz;
  int steps = 0;
  double first = 0, last = 0;
  for (const GaitEvent& e : m.events)
    if (e.foot_strike) (steps++ == 0 ? first : last) = e.time_s;
  rep->step_frequency_hz = (steps - 1) / (last - first);
  rep->belt_speed_mps = m.belt_speed_mps;
  rep->belt_speed_stance_mps = estimate_belt_speed(m);
  // The looped clip's truth events must be the force-plate events.
  MotionLoop loop;
  STRIDECAM_RETURN_IF_ERROR(loop.configure(&m));
  const std::vector<GaitEvent> looped = loop.events_between(0.0, 3.0 * loop.period_s());
  for (const GaitEvent& e : looped) {
    const double src = loop.source_time(e.time_s);
    double best = 1e9;
    for (const GaitEvent& f : m.events)
      if (f.side == e.side && f.foot_strike == e.foot_strike)
        best = std::min(best, std::fabs(f.time_s - src));
    rep->max_event_error_s = std::max(rep->max_event_error_s, best);
  }
  const GaitSummary clip = summarize(looped, -1, m.belt_speed_mps);
  rep->clip_contact_s = clip.contact_time_s;
  rep->clip_flight_s = clip.flight_time_s;
  return Status::ok();
}

Status validate_trial(const std::filesystem::path& data_dir, ValidationReport* rep) {
  Motion m;
  STRIDECAM_RETURN_IF_ERROR(load_fukuchi_trial(data_dir, &m));
  STRIDECAM_RETURN_IF_ERROR(prepare_motion(&m));
  return validate_prepared_motion(m, data_dir / "RBDS001processed.txt", "35", rep);
}

}  // namespace stridecam::synth
