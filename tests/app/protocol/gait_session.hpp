// A realistic 120 fps session stream for transport tests, from real data:
// gait events and strides from the force-plate events of Fukuchi et al.
// (2017) subject RBDS001 at 3.5 m/s, segment angles shaped by that subject's
// mean hip/knee/ankle cycle (RBDS001processed.txt), phased by the real foot
// strikes. The angles are plausible, not tracked: these tests check the link.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "algo/core/status.hpp"
#include "app/protocol/frame_sample.hpp"
#include "app/protocol/stridecam_link.pb.h"

namespace stridecam::protocol::testing {

struct TimedControl {
  double time_s = 0.0;           // when the pipeline would know it
  stridecam_link_Packet packet;  // a gait event or a stride
};

class GaitSession {
 public:
  // Loads shared/data/fukuchi-rbds001; kNotFound when the data is absent.
  static Result<GaitSession> load(const std::string& data_dir, double fps);

  double fps() const { return fps_; }
  double duration_s() const { return duration_s_; }
  FrameSample frame(std::uint32_t index) const;
  // Events and strides in time order.
  const std::vector<TimedControl>& controls() const { return controls_; }
  std::size_t event_count() const { return event_count_; }
  std::size_t stride_count() const { return controls_.size() - event_count_; }

 private:
  struct Step {
    bool right = false;
    double foot_strike_s = 0.0;
    double toe_off_s = 0.0;
  };
  double joint_deg(int column, bool right, double time_s) const;

  double fps_ = 120.0;
  double duration_s_ = 0.0;
  std::vector<Step> steps_;
  std::vector<std::vector<double>> cycle_;  // 101 rows: r hip, knee, ankle, l hip, knee, ankle
  std::vector<TimedControl> controls_;
  std::size_t event_count_ = 0;
};

}  // namespace stridecam::protocol::testing
