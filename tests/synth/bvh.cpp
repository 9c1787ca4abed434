// BVH motion (CMU / Mixamo joint names: Hips, LeftUpLeg, LeftLeg, LeftFoot,
// LeftToeBase, Spine, Neck, Head, LeftArm, LeftForeArm, LeftHand, ...),
// forward kinematics, then projection on the sagittal plane (+Y up, forward =
// the direction the feet point). Overground clips are treated as treadmill
// running: prepare_motion() removes the mean forward velocity and takes it as
// the belt speed. Heel and toe tip are placed on a sole line fixed to the
// ankle->toe axis, flat when the foot is lowest.
#include <Eigen/Geometry>

#include <cmath>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "tests/synth/motion.hpp"

namespace stridecam::synth {
namespace {

struct Joint {
  std::string name;
  int parent = -1;
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();
  std::vector<std::string> channels;
  int first_channel = 0;
};

struct Parser {
  std::ifstream in;
  std::vector<Joint> joints;
  int channel_count = 0;
  bool next(std::string* tok) { return static_cast<bool>(in >> *tok); }

  bool parse_joint(int parent, const std::string& name) {
    Joint j;
    j.name = name;
    j.parent = parent;
    const int self = static_cast<int>(joints.size());
    joints.push_back(j);
    std::string tok;
    if (!next(&tok) || tok != "{") return false;
    while (next(&tok)) {
      if (tok == "OFFSET") {
        Eigen::Vector3d o;
        if (!(in >> o.x() >> o.y() >> o.z())) return false;
        joints[self].offset = o;
      } else if (tok == "CHANNELS") {
        int n = 0;
        if (!(in >> n) || n < 0 || n > 6) return false;
        joints[self].first_channel = channel_count;
        for (int k = 0; k < n; ++k) {
          if (!next(&tok)) return false;
          joints[self].channels.push_back(tok);
        }
        channel_count += n;
      } else if (tok == "JOINT") {
        if (!next(&tok) || !parse_joint(self, tok)) return false;
      } else if (tok == "End") {
        if (!next(&tok) || !parse_joint(self, joints[self].name + "_End")) return false;
      } else if (tok == "}") {
        return true;
      } else {
        return false;
      }
    }
    return false;
  }
};

std::string base_name(const std::string& n) {  // "mixamorig:LeftLeg" -> "LeftLeg"
  const std::size_t c = n.find_last_of(':');
  return c == std::string::npos ? n : n.substr(c + 1);
}

}  // namespace

Status load_bvh(const std::filesystem::path& file, Motion* out) {
  Parser p;
  p.in.open(file);
  if (!p.in) return Status::error(StatusCode::kNotFound, "cannot open BVH file '%s'", file.c_str());
  std::string tok, root;
  if (!p.next(&tok) || tok != "HIERARCHY" || !p.next(&tok) || tok != "ROOT" || !p.next(&root) ||
      !p.parse_joint(-1, root))
    return Status::error(StatusCode::kDataLoss, "BVH file '%s' has a malformed HIERARCHY",
                         file.c_str());
  int frames = 0;
  double frame_time = 0;
  if (!p.next(&tok) || tok != "MOTION" || !p.next(&tok) || !(p.in >> frames) || !p.next(&tok) ||
      !p.next(&tok) || !(p.in >> frame_time) || frames < 8 || frame_time <= 0)
    return Status::error(StatusCode::kDataLoss, "BVH file '%s' has a malformed MOTION header",
                         file.c_str());
  std::map<std::string, int> index;
  for (std::size_t j = 0; j < p.joints.size(); ++j)
    index[base_name(p.joints[j].name)] = int(j);
  const auto find = [&](const std::string& n) { return index.count(n) ? index[n] : -1; };
  const char* sides[2] = {"Right", "Left"};
  int leg[2][4];
  for (int s = 0; s < 2; ++s) {
    const std::string pre = sides[s];
    leg[s][0] = find(pre + "UpLeg");
    leg[s][1] = find(pre + "Leg");
    leg[s][2] = find(pre + "Foot");
    leg[s][3] = find(pre + "ToeBase");
    if (leg[s][3] < 0) leg[s][3] = find(pre + "Foot_End");
    for (int k = 0; k < 4; ++k)
      if (leg[s][k] < 0)
        return Status::error(StatusCode::kInvalidArgument,
                             "BVH file '%s' lacks the %sUpLeg/Leg/Foot/ToeBase joints",
                             file.c_str(), sides[s]);
  }
  const int head = find("Head"), head_end = find("Head_End"), spine = find("Spine");
  int arm[2][3];
  bool upper = head >= 0;
  for (int s = 0; s < 2; ++s) {
    const std::string pre = sides[s];
    arm[s][0] = find(pre + "Arm");
    arm[s][1] = find(pre + "ForeArm");
    arm[s][2] = find(pre + "Hand");
    for (int k = 0; k < 3; ++k)
      upper = upper && arm[s][k] >= 0;
  }

  // Forward kinematics of every frame, in the file's units.
  std::vector<std::vector<Eigen::Vector3d>> pos(frames);
  std::vector<double> values(static_cast<std::size_t>(p.channel_count));
  std::vector<Eigen::Isometry3d> global(p.joints.size());
  for (int f = 0; f < frames; ++f) {
    for (double& v : values)
      if (!(p.in >> v))
        return Status::error(StatusCode::kDataLoss, "BVH file '%s' is truncated at frame %d",
                             file.c_str(), f);
    pos[f].resize(p.joints.size());
    for (std::size_t j = 0; j < p.joints.size(); ++j) {
      const Joint& jt = p.joints[j];
      Eigen::Isometry3d local = Eigen::Isometry3d::Identity();
      Eigen::Vector3d t = jt.offset;
      Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
      for (std::size_t c = 0; c < jt.channels.size(); ++c) {
        const double v = values[static_cast<std::size_t>(jt.first_channel) + c];
        const std::string& ch = jt.channels[c];
        const double a = v * M_PI / 180.0;
        if (ch == "Xposition") t.x() += v;
        if (ch == "Yposition") t.y() += v;
        if (ch == "Zposition") t.z() += v;
        if (ch == "Xrotation") r = r * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX());
        if (ch == "Yrotation") r = r * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY());
        if (ch == "Zrotation") r = r * Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ());
      }
      local.translate(t);
      local.rotate(r);
      global[j] = jt.parent < 0 ? local : global[static_cast<std::size_t>(jt.parent)] * local;
      pos[f][j] = global[j].translation();
    }
  }
  // Units from the leg length (hip to ankle ~ 0.8 m).
  const double leg_raw = (pos[0][leg[0][0]] - pos[0][leg[0][2]]).norm();
  const double scale = leg_raw < 3.0     ? 1.0
                       : leg_raw < 50.0  ? 0.0254
                       : leg_raw < 200.0 ? 0.01
                                         : 0.001;
  Eigen::Vector3d fwd = Eigen::Vector3d::Zero();
  for (int f = 0; f < frames; ++f)
    for (int s = 0; s < 2; ++s)
      fwd += pos[f][leg[s][3]] - pos[f][leg[s][2]];
  fwd.y() = 0.0;
  if (fwd.norm() < 1e-9)
    return Status::error(StatusCode::kInvalidArgument, "BVH file '%s': feet point nowhere",
                         file.c_str());
  fwd.normalize();
  const auto to2d = [&](const Eigen::Vector3d& v) {
    return Eigen::Vector2d(scale * v.dot(fwd), scale * v.y());
  };

  *out = Motion{};
  out->rate_hz = 1.0 / frame_time;
  out->source = file.filename().string();
  out->subject_height_m = std::clamp(scale * leg_raw / 0.47, 1.4, 2.1);
  out->frames.assign(static_cast<std::size_t>(frames), PointSet{});
  for (int f = 0; f < frames; ++f) {
    PointSet& ps = out->frames[f];
    for (auto& q : ps)
      q.setZero();
    for (int s = 0; s < 2; ++s) {
      const Side side = s == 0 ? kRight : kLeft;
      ps[leg_point(side, kHipOff)] = to2d(pos[f][leg[s][0]]);
      ps[leg_point(side, kKneeOff)] = to2d(pos[f][leg[s][1]]);
      ps[leg_point(side, kAnkleOff)] = to2d(pos[f][leg[s][2]]);
      ps[leg_point(side, kToeOff)] = to2d(pos[f][leg[s][3]]);  // toe joint, fixed below
    }
    if (upper) {
      ps[kNeck] = to2d(pos[f][head]);
      const Eigen::Vector2d dir = head_end >= 0
                                      ? Eigen::Vector2d(to2d(pos[f][head_end]) - ps[kNeck])
                                      : Eigen::Vector2d(0.0, 0.22);
      ps[kHead] = ps[kNeck] + 0.5 * dir;
      for (int s = 0; s < 2; ++s)
        for (int k = 0; k < 3; ++k)
          ps[(s == 0 ? kRShoulder : kLShoulder) + k] = to2d(pos[f][arm[s][k]]);
    }
    if (spine >= 0) ps[kLumbosacral] = to2d(pos[f][spine]);
  }
  // Sole line: flat when the foot is lowest (its median ankle->toe slope then).
  for (Side s : {kRight, kLeft}) {
    const Point ankle = leg_point(s, kAnkleOff), toe = leg_point(s, kToeOff);
    std::vector<std::pair<double, double>> low_slope;  // (toe height, axis angle)
    for (const PointSet& ps : out->frames) {
      const Eigen::Vector2d e = ps[toe] - ps[ankle];
      low_slope.push_back({ps[toe].y(), std::atan2(e.y(), e.x())});
    }
    std::sort(low_slope.begin(), low_slope.end());
    const double flat = low_slope[low_slope.size() / 20].second;  // 5th percentile height
    const double foot_len = (out->frames[0][toe] - out->frames[0][ankle]).norm();
    const Eigen::Vector2d e0(std::cos(flat), std::sin(flat)), n0(-e0.y(), e0.x());
    const double sole_y = foot_len * std::sin(flat) - 0.02;
    const Eigen::Vector2d heel_w(-0.30 * foot_len, sole_y);
    const Eigen::Vector2d tip_w(foot_len * std::cos(flat) + 0.06, sole_y);
    const Eigen::Vector2d heel_l(heel_w.dot(e0), heel_w.dot(n0)),
        tip_l(tip_w.dot(e0), tip_w.dot(n0));
    for (PointSet& ps : out->frames) {
      const Eigen::Vector2d e = (ps[toe] - ps[ankle]).normalized(), n(-e.y(), e.x());
      ps[leg_point(s, kHeelOff)] = ps[ankle] + heel_l.x() * e + heel_l.y() * n;
      ps[toe] = ps[ankle] + tip_l.x() * e + tip_l.y() * n;
    }
  }
  out->has_lumbosacral = spine >= 0;
  out->has_upper_body = upper;
  return Status::ok();
}

}  // namespace stridecam::synth
