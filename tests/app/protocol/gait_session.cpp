#include "tests/app/protocol/gait_session.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace stridecam::protocol::testing {
namespace {

std::vector<std::string> split(const std::string& line, char separator) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, separator))
    fields.push_back(field);
  return fields;
}

std::uint64_t to_us(double s) {
  return static_cast<std::uint64_t>(std::llround(s * 1e6));
}

}  // namespace

Result<GaitSession> GaitSession::load(const std::string& data_dir, double fps) {
  GaitSession session;
  session.fps_ = fps;
  std::ifstream events(data_dir + "/RBDS001runT35_events.csv");
  std::ifstream processed(data_dir + "/RBDS001processed.txt");
  if (!events || !processed) {
    return Status::error(StatusCode::kNotFound, "RBDS001 data not found in %s", data_dir.c_str());
  }
  std::string line;
  while (std::getline(events, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("step", 0) == 0) continue;
    const auto f = split(line, ',');
    if (f.size() < 4 || f[3].empty()) continue;
    session.steps_.push_back({f[1] == "R", std::stod(f[2]), std::stod(f[3])});
  }
  std::getline(processed, line);
  const auto header = split(line, '\t');
  const char* wanted[] = {"RhipAngZ35", "RkneeAngZ35", "RankleAngZ35",
                          "LhipAngZ35", "LkneeAngZ35", "LankleAngZ35"};
  std::vector<std::size_t> columns;
  for (const char* name : wanted) {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end()) return Status::error(StatusCode::kDataLoss, "no column %s", name);
    columns.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  while (std::getline(processed, line)) {
    const auto f = split(line, '\t');
    std::vector<double> row;
    for (std::size_t c : columns)
      row.push_back(std::stod(f.at(c)));
    session.cycle_.push_back(row);
  }
  if (session.steps_.size() < 4 || session.cycle_.size() != 101) {
    return Status::error(StatusCode::kDataLoss, "RBDS001 data incomplete");
  }
  session.duration_s_ = session.steps_.back().toe_off_s;

  // Events become known at their own time; a stride when its closing strike is seen.
  std::vector<TimedControl> events_list;
  std::vector<TimedControl> strides;
  for (std::size_t i = 0; i < session.steps_.size(); ++i) {
    const Step& s = session.steps_[i];
    const auto side = s.right ? stridecam_link_Side_SIDE_RIGHT : stridecam_link_Side_SIDE_LEFT;
    const struct {
      double t;
      stridecam_link_GaitEvent_Kind kind;
    } both[] = {{s.foot_strike_s, stridecam_link_GaitEvent_Kind_KIND_FOOT_STRIKE},
                {s.toe_off_s, stridecam_link_GaitEvent_Kind_KIND_TOE_OFF}};
    for (const auto& e : both) {
      TimedControl c{e.t, stridecam_link_Packet_init_zero};
      c.packet.which_body = stridecam_link_Packet_gait_event_tag;
      c.packet.body.gait_event = {side, e.kind, static_cast<std::uint32_t>(std::floor(e.t * fps)),
                                  to_us(e.t)};
      events_list.push_back(c);
    }
    if (i + 2 >= session.steps_.size()) continue;
    const Step& next_same = session.steps_[i + 2];
    const Step& other = session.steps_[i + 1];
    const double duration = next_same.foot_strike_s - s.foot_strike_s;
    const double contact = s.toe_off_s - s.foot_strike_s;
    const double flight =
        (other.foot_strike_s - s.toe_off_s) + (next_same.foot_strike_s - other.toe_off_s);
    TimedControl c{next_same.foot_strike_s, stridecam_link_Packet_init_zero};
    c.packet.which_body = stridecam_link_Packet_stride_tag;
    stridecam_link_StrideParameters& p = c.packet.body.stride;
    p.stride_index = static_cast<std::uint32_t>(i);
    p.side = side;
    p.start_time_us = to_us(s.foot_strike_s);
    p.duration_us = static_cast<std::uint32_t>(to_us(duration));
    p.contact_time_us = static_cast<std::uint32_t>(to_us(contact));
    p.flight_time_us = static_cast<std::uint32_t>(to_us(flight));
    p.cadence_centi_spm = static_cast<std::uint32_t>(std::lround(2.0 * 60.0 / duration * 100.0));
    p.stride_length_mm = static_cast<std::uint32_t>(std::lround(3.5 * duration * 1000.0));
    p.duty_factor_permille = static_cast<std::uint32_t>(std::lround(contact / duration * 1000.0));
    p.stride_angle_cdeg = 0;  // no foot trajectory in this data
    strides.push_back(c);
  }
  session.event_count_ = events_list.size();
  session.controls_ = events_list;
  session.controls_.insert(session.controls_.end(), strides.begin(), strides.end());
  std::stable_sort(
      session.controls_.begin(), session.controls_.end(),
      [](const TimedControl& a, const TimedControl& b) { return a.time_s < b.time_s; });
  return session;
}

double GaitSession::joint_deg(int column, bool right, double time_s) const {
  // Phase within this side's current stride, from its real foot strikes.
  double start = -1.0, end = -1.0;
  for (std::size_t i = 0; i < steps_.size(); ++i) {
    if (steps_[i].right != right) continue;
    if (steps_[i].foot_strike_s <= time_s) start = steps_[i].foot_strike_s;
    if (steps_[i].foot_strike_s > time_s) {
      end = steps_[i].foot_strike_s;
      break;
    }
  }
  if (start < 0.0 || end < 0.0) start = time_s, end = time_s + 0.7;
  const double phase = std::clamp((time_s - start) / (end - start), 0.0, 1.0) * 100.0;
  const auto below = static_cast<std::size_t>(std::floor(phase));
  const std::size_t above = std::min<std::size_t>(below + 1, 100);
  const double w = phase - static_cast<double>(below);
  const int c = column + (right ? 0 : 3);
  return cycle_[below][c] * (1.0 - w) + cycle_[above][c] * w;
}

FrameSample GaitSession::frame(std::uint32_t index) const {
  FrameSample s;
  s.frame = index;
  const double t = index / fps_;
  s.sensor_time_us = to_us(t);
  s.valid = true;
  constexpr double kTrunkDeg = 6.0;
  s.segment_deg[index_of(BodySegment::kTrunk)] = static_cast<float>(kTrunkDeg);
  s.segment_deg[index_of(BodySegment::kPelvis)] = 12.0F;
  for (bool right : {true, false}) {
    const double hip = joint_deg(0, right, t);
    const double knee = std::abs(joint_deg(1, right, t));
    const double ankle = joint_deg(2, right, t);
    const double thigh = hip - kTrunkDeg;
    const double shank = thigh - knee;
    const double foot = ankle + shank + 90.0;
    s.segment_deg[index_of(right ? BodySegment::kRightThigh : BodySegment::kLeftThigh)] =
        static_cast<float>(thigh);
    s.segment_deg[index_of(right ? BodySegment::kRightShank : BodySegment::kLeftShank)] =
        static_cast<float>(shank);
    s.segment_deg[index_of(right ? BodySegment::kRightFoot : BodySegment::kLeftFoot)] =
        static_cast<float>(foot);
  }
  return s;
}

}  // namespace stridecam::protocol::testing
