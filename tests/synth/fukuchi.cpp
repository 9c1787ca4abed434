// Joint centres of the Fukuchi RBDS001 treadmill trial (Fukuchi, Fukuchi &
// Duarte 2017, "A public dataset of running biomechanics and the effects of
// running speed on lower extremity kinematics and kinetics", PeerJ 5:e3298,
// CC BY 4.0).
//
// Hip joint centres: Harrington et al. (2007) regression in the pelvis frame
// of the static trial. Knee and ankle centres: the static trial's epicondyle
// and malleolus midpoints expressed in the thigh/shank marker cluster, carried
// into every running frame by a least-squares rigid fit (cluster technique).
// Foot: heel and toe tip of the sole line fixed in the heel/metatarsal
// cluster. Everything is then projected on the sagittal plane (X, Y).
#include <Eigen/Dense>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "tests/synth/motion.hpp"

namespace stridecam::synth {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
using Table = std::map<std::string, std::vector<double>>;  // column -> samples

Status read_table(const std::filesystem::path& file, char sep, Table* table, std::size_t* rows) {
  std::ifstream in(file);
  if (!in) return Status::error(StatusCode::kNotFound, "cannot open '%s'", file.c_str());
  std::string line;
  std::vector<std::string> names;
  if (!std::getline(in, line))
    return Status::error(StatusCode::kDataLoss, "'%s' is empty", file.c_str());
  if (!line.empty() && line.back() == '\r') line.pop_back();
  {
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, sep))
      names.push_back(cell);
  }
  std::vector<std::vector<double>> cols(names.size());
  *rows = 0;
  while (std::getline(in, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    std::size_t c = 0, start = 0;
    for (; c < names.size(); ++c) {
      const std::size_t end = line.find(sep, start);
      const std::string cell = line.substr(start, end == std::string::npos ? end : end - start);
      cols[c].push_back(cell.empty() ? kNan : std::strtod(cell.c_str(), nullptr));
      if (end == std::string::npos) break;
      start = end + 1;
    }
    for (++c; c < names.size(); ++c)
      cols[c].push_back(kNan);
    ++*rows;
  }
  for (std::size_t c = 0; c < names.size(); ++c)
    (*table)[names[c]] = std::move(cols[c]);
  return Status::ok();
}

// Marker trajectories of one trial, millimetres.
struct Trial {
  Table table;
  std::size_t rows = 0;
  const char* axis_sep = "_";
  bool has(const std::string& m) const { return table.count(m + axis_sep + "X") > 0; }
  Eigen::Vector3d at(const std::string& m, std::size_t i) const {
    const auto col = [&](const char* a) { return table.at(m + axis_sep + a)[i]; };
    return {col("X"), col("Y"), col("Z")};
  }
  Eigen::Vector3d mean(const std::string& m) const {  // static trial: average pose
    Eigen::Vector3d s = Eigen::Vector3d::Zero();
    int n = 0;
    for (std::size_t i = 0; i < rows; ++i) {
      const Eigen::Vector3d p = at(m, i);
      if (p.allFinite()) s += p, ++n;
    }
    return n > 0 ? Eigen::Vector3d(s / n) : Eigen::Vector3d::Constant(kNan);
  }
};

// A rigid marker cluster and the anatomical points it carries.
struct Cluster {
  std::vector<std::string> markers;
  std::vector<Eigen::Vector3d> ref;     // marker positions in the static trial
  std::vector<Eigen::Vector3d> points;  // carried points, static-trial positions
};

// Least-squares rigid transform (Kabsch/Soderkvist) of the available markers;
// false when fewer than three are visible.
bool carry(const Cluster& c, const Trial& run, std::size_t i, std::vector<Eigen::Vector3d>* out,
           double* rms_mm = nullptr) {
  std::vector<Eigen::Vector3d> p, q;
  for (std::size_t k = 0; k < c.markers.size(); ++k) {
    const Eigen::Vector3d v = run.at(c.markers[k], i);
    if (v.allFinite()) p.push_back(c.ref[k]), q.push_back(v);
  }
  if (p.size() < 3) return false;
  Eigen::Vector3d pm = Eigen::Vector3d::Zero(), qm = Eigen::Vector3d::Zero();
  for (std::size_t k = 0; k < p.size(); ++k)
    pm += p[k], qm += q[k];
  pm /= static_cast<double>(p.size());
  qm /= static_cast<double>(q.size());
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t k = 0; k < p.size(); ++k)
    h += (p[k] - pm) * (q[k] - qm).transpose();
  Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Eigen::Matrix3d d = Eigen::Matrix3d::Identity();
  d(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Matrix3d r = svd.matrixV() * d * svd.matrixU().transpose();
  out->clear();
  for (const Eigen::Vector3d& a : c.points)
    out->push_back(r * (a - pm) + qm);
  if (rms_mm) {
    double e = 0;
    for (std::size_t k = 0; k < p.size(); ++k)
      e += (r * (p[k] - pm) + qm - q[k]).squaredNorm();
    *rms_mm = std::sqrt(e / static_cast<double>(p.size()));
  }
  return true;
}

// The two trials do not always label a marker pair alike (in RBDS001 the
// running trial's R.MT1 and R.MT5 are swapped relative to the static trial):
// adopt the pair swap that makes the cluster rigid, judged by the fit residual.
void fix_label_swaps(Cluster* c, const Trial& run) {
  const auto residual = [&](const Cluster& k) {
    std::vector<Eigen::Vector3d> tmp;
    double sum = 0, rms = 0;
    int n = 0;
    for (std::size_t i = 0; i < run.rows; i += 97)
      if (carry(k, run, i, &tmp, &rms)) sum += rms, ++n;
    return n ? sum / n : 1e9;
  };
  double best = residual(*c);
  std::size_t ba = 0, bb = 0;
  for (std::size_t a = 0; a < c->markers.size(); ++a)
    for (std::size_t b = a + 1; b < c->markers.size(); ++b) {
      Cluster k = *c;
      std::swap(k.ref[a], k.ref[b]);
      const double e = residual(k);
      if (e < 0.5 * best) best = e, ba = a, bb = b;
    }
  if (ba != bb) std::swap(c->ref[ba], c->ref[bb]);
}

Cluster make_cluster(const Trial& st, std::vector<std::string> markers,
                     std::vector<Eigen::Vector3d> points) {
  Cluster c;
  c.markers = std::move(markers);
  for (const std::string& m : c.markers)
    c.ref.push_back(st.mean(m));
  c.points = std::move(points);
  return c;
}

Status read_events(const std::filesystem::path& file, std::vector<GaitEvent>* events) {
  std::ifstream in(file);
  if (!in) return Status::error(StatusCode::kNotFound, "cannot open '%s'", file.c_str());
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("step", 0) == 0) continue;
    std::stringstream ss(line);
    std::string step, side, strike, off;
    std::getline(ss, step, ',');
    std::getline(ss, side, ',');
    std::getline(ss, strike, ',');
    std::getline(ss, off, ',');
    const Side s = (side == "R" || side == "r") ? kRight : kLeft;
    // A strike at the very first sample is where the recording began, not a
    // foot strike: that contact is truncated and left out.
    if (!strike.empty() && std::strtod(strike.c_str(), nullptr) > 1e-6)
      events->push_back({s, true, std::strtod(strike.c_str(), nullptr)});
    if (!off.empty()) events->push_back({s, false, std::strtod(off.c_str(), nullptr)});
  }
  if (events->empty())
    return Status::error(StatusCode::kDataLoss, "no gait events in '%s'", file.c_str());
  return Status::ok();
}

// Everything that differs between the dataset's trials.
struct TrialFiles {
  std::filesystem::path run, static_trial;
  char run_sep = ',';
  const char* run_axis_sep = "_";
  std::vector<GaitEvent> events;  // empty: from the force plate or the kinematics
  std::filesystem::path forces;   // vertical force (RBDS0041 layout), optional
  double belt_speed_mps = 0.0;
  double subject_height_m = 0.0;
  std::string source;
  KinematicEvents kinematic_events = KinematicEvents::kSoleHeight;
  double strike_offset_s = 0.0, toe_off_offset_s = 0.0;
};

// Contacts from the vertical force: above 50 N for at least 0.1 s (the
// baseline noise reaches ~50 N, so short excursions are not steps). The side
// is the foot whose sole is lower at mid-contact.
Status force_plate_events(const std::filesystem::path& file,
                          const std::vector<std::vector<double>>& channels, double marker_rate_hz,
                          std::vector<GaitEvent>* events) {
  Table t;
  std::size_t rows = 0;
  STRIDECAM_RETURN_IF_ERROR(read_table(file, '\t', &t, &rows));
  if (!t.count("Fy") || rows < 2)
    return Status::error(StatusCode::kDataLoss, "'%s' has no Fy column", file.c_str());
  const std::vector<double>& fy = t.at("Fy");
  constexpr double kRateHz = 300.0, kThresholdN = 50.0, kMinContactS = 0.1;
  const auto crossing = [&](std::size_t i) {  // between samples i-1 and i
    const double a = fy[i - 1] - kThresholdN, b = fy[i] - kThresholdN;
    return (static_cast<double>(i - 1) + a / (a - b)) / kRateHz;
  };
  const auto lowest_sole = [&](Side s, double time_s) {
    const std::size_t i = std::min(channels[0].size() - 1,
                                   static_cast<std::size_t>(std::lround(time_s * marker_rate_hz)));
    return std::min(channels[2 * leg_point(s, kHeelOff) + 1][i],
                    channels[2 * leg_point(s, kToeOff) + 1][i]);
  };
  bool on = fy[0] > kThresholdN;
  double start = -1.0;  // a contact under way at sample 0 is truncated
  for (std::size_t i = 1; i < rows; ++i) {
    const bool now = fy[i] > kThresholdN;
    if (now == on) continue;
    on = now;
    if (on) {
      start = crossing(i);
      continue;
    }
    const double end = crossing(i);
    if (start >= 0.0 && end - start >= kMinContactS) {
      const double mid = 0.5 * (start + end);
      const Side s = lowest_sole(kRight, mid) < lowest_sole(kLeft, mid) ? kRight : kLeft;
      events->push_back({s, true, start});
      events->push_back({s, false, end});
    }
  }
  if (events->empty())
    return Status::error(StatusCode::kDataLoss, "no contacts in '%s'", file.c_str());
  return Status::ok();
}

Status load_marker_trial(TrialFiles files, Motion* out) {
  Trial run, st;
  st.axis_sep = "";
  run.axis_sep = files.run_axis_sep;
  STRIDECAM_RETURN_IF_ERROR(read_table(files.run, files.run_sep, &run.table, &run.rows));
  STRIDECAM_RETURN_IF_ERROR(read_table(files.static_trial, '\t', &st.table, &st.rows));
  std::vector<GaitEvent> events = std::move(files.events);
  for (const char* m : {"R.ASIS", "L.ASIS", "R.PSIS", "L.PSIS", "R.Knee", "R.Ankle", "R.MT2"})
    if (!st.has(m)) return Status::error(StatusCode::kDataLoss, "static trial lacks marker %s", m);

  // Harrington et al. (2007): HJC in the pelvis frame (origin mid-ASIS, x
  // anterior, y superior, z right) from pelvis width PW and depth PD, in mm.
  const Eigen::Vector3d rasis = st.mean("R.ASIS"), lasis = st.mean("L.ASIS");
  const Eigen::Vector3d mid_asis = 0.5 * (rasis + lasis);
  const Eigen::Vector3d mid_psis = 0.5 * (st.mean("R.PSIS") + st.mean("L.PSIS"));
  const Eigen::Vector3d z = (rasis - lasis).normalized();
  const Eigen::Vector3d x = ((mid_asis - mid_psis) - (mid_asis - mid_psis).dot(z) * z).normalized();
  const Eigen::Vector3d y = z.cross(x);
  const double pw = (rasis - lasis).norm(), pd = (mid_asis - mid_psis).norm();
  const auto hjc = [&](double sign) {
    return Eigen::Vector3d(mid_asis + (-0.24 * pd - 9.9) * x + (-0.30 * pw - 10.9) * y +
                           sign * (0.33 * pw + 7.3) * z);
  };
  // L5/S1: between the PSIS, a fifth of the pelvis depth anterior to them.
  const Eigen::Vector3d ls = mid_psis + 0.2 * (mid_asis - mid_psis) + 10.0 * y;
  Cluster pelvis =
      make_cluster(st, {"R.ASIS", "L.ASIS", "R.PSIS", "L.PSIS", "R.Iliac.Crest", "L.Iliac.Crest"},
                   {hjc(1.0), hjc(-1.0), ls});

  Cluster thigh[2], shank[2], foot[2];
  for (Side s : {kRight, kLeft}) {
    const std::string p = s == kRight ? "R." : "L.";
    const Eigen::Vector3d knee = 0.5 * (st.mean(p + "Knee") + st.mean(p + "Knee.Medial"));
    const Eigen::Vector3d ankle = 0.5 * (st.mean(p + "Ankle") + st.mean(p + "Ankle.Medial"));
    thigh[s] = make_cluster(st,
                            {p + "Thigh.Top.Lateral", p + "Thigh.Bottom.Lateral",
                             p + "Thigh.Top.Medial", p + "Thigh.Bottom.Medial"},
                            {knee});
    shank[s] = make_cluster(st,
                            {p + "Shank.Top.Lateral", p + "Shank.Bottom.Lateral",
                             p + "Shank.Top.Medial", p + "Shank.Bottom.Medial"},
                            {ankle});
    // Sole line on the standing floor (Y = 0): heel at the heel marker, toe tip
    // 55 mm beyond the second metatarsal head along the foot's axis.
    const Eigen::Vector3d heel_m = st.mean(p + "Heel.Bottom"), mt2 = st.mean(p + "MT2");
    Eigen::Vector3d axis = mt2 - heel_m;
    axis.y() = 0.0;
    axis.normalize();
    const Eigen::Vector3d heel(heel_m.x() - 8.0 * axis.x(), 0.0, heel_m.z());
    const Eigen::Vector3d toe = Eigen::Vector3d(mt2.x(), 0.0, mt2.z()) + 55.0 * axis;
    foot[s] = make_cluster(
        st, {p + "Heel.Top", p + "Heel.Bottom", p + "Heel.Lateral", p + "MT1", p + "MT5"},
        {heel, toe});
  }

  fix_label_swaps(&pelvis, run);
  for (Side s : {kRight, kLeft}) {
    fix_label_swaps(&thigh[s], run);
    fix_label_swaps(&shank[s], run);
    fix_label_swaps(&foot[s], run);
  }
  const std::size_t n = run.rows;
  std::vector<std::vector<double>> channels(2 * kNumPoints, std::vector<double>(n, kNan));
  std::vector<Eigen::Vector3d> carried;
  const auto put = [&](int point, std::size_t i, const Eigen::Vector3d& v) {
    channels[2 * point][i] = v.x() / 1000.0;
    channels[2 * point + 1][i] = v.y() / 1000.0;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (carry(pelvis, run, i, &carried)) {
      put(kRHip, i, carried[0]);
      put(kLHip, i, carried[1]);
      put(kLumbosacral, i, carried[2]);
    }
    for (Side s : {kRight, kLeft}) {
      if (carry(thigh[s], run, i, &carried)) put(leg_point(s, kKneeOff), i, carried[0]);
      if (carry(shank[s], run, i, &carried)) put(leg_point(s, kAnkleOff), i, carried[0]);
      if (carry(foot[s], run, i, &carried)) {
        put(leg_point(s, kHeelOff), i, carried[0]);
        put(leg_point(s, kToeOff), i, carried[1]);
      }
    }
  }
  // Fill short gaps linearly, then low-pass at 12 Hz (zero lag).
  const double rate = 150.0;
  for (int c = 0; c < 2 * (kLumbosacral + 1); ++c) {
    std::vector<double>& v = channels[c];
    std::size_t last = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!std::isfinite(v[i])) continue;
      if (last == n)
        for (std::size_t k = 0; k < i; ++k)
          v[k] = v[i];
      else
        for (std::size_t k = last + 1; k < i; ++k)
          v[k] = v[last] + (v[i] - v[last]) * double(k - last) / double(i - last);
      last = i;
    }
    if (last == n)
      return Status::error(StatusCode::kDataLoss, "a joint of the trial is never visible");
    for (std::size_t k = last + 1; k < n; ++k)
      v[k] = v[last];
    lowpass_filtfilt(v, rate, 12.0);
  }
  // Zero conventions: pelvic tilt while running, contract angles standing.
  double tilt = 0.0;
  int tilt_n = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a = 0.5 * (run.at("R.ASIS", i) + run.at("L.ASIS", i));
    const Eigen::Vector3d b = 0.5 * (run.at("R.PSIS", i) + run.at("L.PSIS", i));
    if (!a.allFinite() || !b.allFinite()) continue;
    tilt += std::atan2(b.y() - a.y(), a.x() - b.x()) * 180.0 / M_PI;
    ++tilt_n;
  }
  out->pelvic_tilt_deg = tilt_n ? tilt / tilt_n : 0.0;
  {
    const Eigen::Vector3d h = hjc(1.0), k = thigh[kRight].points[0], a = shank[kRight].points[0];
    const double th = std::atan2(k.x() - h.x(), h.y() - k.y()) * 180.0 / M_PI;
    const double sh = std::atan2(a.x() - k.x(), k.y() - a.y()) * 180.0 / M_PI;
    out->standing_thigh_deg = th;
    out->standing_knee_deg = th - sh;
    out->standing_ankle_deg = 90.0 - sh - 90.0;  // the sole is flat on the floor standing
  }
  out->rate_hz = rate;
  out->frames.assign(n, PointSet{});
  for (std::size_t i = 0; i < n; ++i)
    for (int p = 0; p <= kLumbosacral; ++p)
      out->frames[i][p] = {channels[2 * p][i], channels[2 * p + 1][i]};
  out->has_lumbosacral = true;
  out->has_upper_body = false;
  if (!files.forces.empty())
    STRIDECAM_RETURN_IF_ERROR(force_plate_events(files.forces, channels, rate, &events));
  std::sort(events.begin(), events.end(),
            [](const GaitEvent& a, const GaitEvent& b) { return a.time_s < b.time_s; });
  // Without a force plate prepare_motion() detects the events from the soles.
  out->events_from_force_plate = !events.empty();
  out->events = std::move(events);
  out->kinematic_events = files.kinematic_events;
  out->strike_offset_s = files.strike_offset_s;
  out->toe_off_offset_s = files.toe_off_offset_s;
  out->belt_speed_mps = files.belt_speed_mps;
  out->belt_speed_source = "dataset";
  out->subject_height_m = files.subject_height_m;
  out->source = files.source;
  return Status::ok();
}

}  // namespace

Status load_fukuchi_trial(const std::filesystem::path& dir, Motion* out) {
  TrialFiles f;
  f.run = dir / "RBDS001runT35_markers.csv";
  f.static_trial = dir / "RBDS001static.txt";
  STRIDECAM_RETURN_IF_ERROR(read_events(dir / "RBDS001runT35_events.csv", &f.events));
  f.belt_speed_mps = 3.5;  // the trial's treadmill speed (dataset README)
  f.subject_height_m = 1.81;
  f.source = "Fukuchi et al. 2017 RBDS001 3.5 m/s treadmill trial";
  return load_marker_trial(std::move(f), out);
}

Status load_fukuchi_rbds0041(const std::filesystem::path& run_file, Motion* out) {
  const std::string name = run_file.filename().string();  // RBDS0041runT<speed>2.txt
  const std::size_t at = name.find("runT");
  if (at == std::string::npos || at + 6 > name.size())
    return Status::error(StatusCode::kInvalidArgument, "'%s' is not an RBDS0041 running trial",
                         run_file.c_str());
  TrialFiles f;
  f.run = run_file;
  f.static_trial = run_file.parent_path() / "RBDS0041static.txt";
  f.run_sep = '\t';
  f.run_axis_sep = "";
  const std::string code = name.substr(at + 4, 2);  // "25", "35", "45"
  f.belt_speed_mps = std::strtod(code.c_str(), nullptr) / 10.0;
  const std::filesystem::path forces =
      run_file.parent_path() / (run_file.stem().string() + "forces.txt");
  std::error_code ec;
  if (std::filesystem::exists(forces, ec)) f.forces = forces;
  // Without a force plate (3.5, 4.5 m/s): heel reach and toe lift, shifted by
  // their mean offsets from this runner's force-plate events at 2.5 m/s.
  f.kinematic_events = KinematicEvents::kHeelReachToeLift;
  f.strike_offset_s = 0.0247;
  f.toe_off_offset_s = -0.0100;
  // Not in the dataset's subject table: from the static trial's ASIS height (data README).
  f.subject_height_m = 1.87;
  char source[96];
  std::snprintf(source, sizeof source, "Fukuchi et al. 2017 RBDS0041 %.1f m/s treadmill trial",
                f.belt_speed_mps);
  f.source = source;
  return load_marker_trial(std::move(f), out);
}

}  // namespace stridecam::synth
