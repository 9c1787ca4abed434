// A rolled camera in device mode: the pipeline posts segment angles
// measured from the belt's vertical, as `analyze` writes them, the roll from
// the scene's lines (the segmenter's) from the first frame or, without them,
// from the belt's slope the live gait detector finds from the feet. The feet are
// RBDS001's real markers (Fukuchi et al. 2017) in an image rolled by 5
// degrees; the angles a tracker would measure in that image come from a
// level pose's segment axes turned by the same roll, not from the
// correction's own formula. Last, the far leg lost for part of every stride
// is posted from the near one (live_far_leg_repair.hpp).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <thread>
#include <vector>

#include "algo/body/body_model.hpp"
#include "algo/gait/gait_defaults.hpp"
#include "app/device/session_pipeline.hpp"
#include "drivers/camera/video_file_device_camera.hpp"
#include "tests/algo/gait/fukuchi_trial.hpp"
#include "tests/app/device/pipeline_rig.hpp"

namespace stridecam::device {
namespace {

using namespace stridecam::device::testing;

constexpr double kRollDeg = 5.0;
// The level pose (the contract's segment angles).
constexpr double kTrunkDeg = 10, kThighDeg = 25, kShankDeg = -15, kFootDeg = 95;

struct Rolled {
  double facing;  // +1: the runner faces right in the image
  double c = std::cos(kRollDeg * M_PI / 180), s = std::sin(kRollDeg * M_PI / 180);
  // A point of the runner's sagittal plane (x forward, y up, mm) as image
  // pixels (y down), facing `facing`, then rolled.
  Point2f image(double forward, double up) const {
    const double x = facing * forward, y = -up;
    return {static_cast<float>(c * x - s * y), static_cast<float>(s * x + c * y)};
  }
  // The contract angle of a segment whose axis makes `level_deg` with the
  // vertical (up for the trunk, down for the legs) as the rolled image shows it.
  float image_angle(double level_deg, bool axis_up) const {
    const double a = level_deg * M_PI / 180;
    const Point2f from = image(0, 0);
    const Point2f to = axis_up ? image(std::sin(a), std::cos(a)) : image(std::sin(a), -std::cos(a));
    const double dx = facing * (to.x - from.x), dy = to.y - from.y;
    return static_cast<float>((axis_up ? std::atan2(dx, -dy) : std::atan2(dx, dy)) * 180 / M_PI);
  }
};

SegmentAngles level_pose() {
  SegmentAngles a;
  for (int side = 0; side < 2; ++side) {
    a.thigh_deg[side] = kThighDeg;
    a.shank_deg[side] = kShankDeg;
    a.foot_deg[side] = kFootDeg;
  }
  return a;
}

// Each leg's level angles from its heel's travel (see moving_legs), the
// heels' mean positions taken once.
class HeelTravel {
 public:
  explicit HeelTravel(const stridecam::testing::MarkerTable& m)
      : x_{&m.column("R.Heel.Bottom_X"), &m.column("L.Heel.Bottom_X")} {
    for (int side = 0; side < 2; ++side) {
      double sum = 0;
      int n = 0;
      for (double v : *x_[side])
        if (std::isfinite(v)) sum += v, ++n;
      mean_[side] = sum / n;
    }
  }
  double forward_mm(std::size_t i, int side) const {
    const double x = (*x_[side])[i];
    return std::isfinite(x) ? x - mean_[side] : 0.0;
  }
  SegmentAngles legs(std::size_t i) const {
    SegmentAngles a;
    for (int side = 0; side < 2; ++side) {
      a.thigh_deg[side] = static_cast<float>(10 + 0.08 * forward_mm(i, side));
      a.shank_deg[side] = a.thigh_deg[side] - 40;
      a.foot_deg[side] = a.shank_deg[side] + 90;
    }
    return a;
  }
  bool far_lost(std::size_t i, int side) const { return forward_mm(i, side) < -150; }

 private:
  const std::vector<double>* x_[2];
  double mean_[2] = {};
};

// Stands in for the segmenter and tracker: every frame tracked, the feet
// RBDS001's markers at the frame's index, the angles the rolled level pose's.
class RolledMarkersProcessor final : public FrameProcessor {
 public:
  // `scene_shows_lines`: the frames report the scene's slope, as the
  // segmenter does once it has learnt a background with straight lines.
  // `moving_legs`: each leg's angles follow its own heel (the level pose's
  // thigh swings with the heel's travel, the knee bent 40°, the foot square
  // to the shank), and the far shank reads 60° off while its heel is more
  // than 150 mm behind (lost, as a far leg that matches the background is).
  // `consumed`: the link's count of frames handled; the stand-in waits while
  // more than kInFlight frames are queued for it, so that a loaded machine
  // (the sink thread starved) loses no frame from the queue (SinkWorker's
  // kFrameLimit).
  static constexpr std::uint64_t kInFlight = 100;
  RolledMarkersProcessor(const stridecam::testing::MarkerTable& markers, Rolled rolled,
                         bool scene_shows_lines, bool moving_legs,
                         const std::atomic<std::uint64_t>& consumed)
      : markers_(markers),
        heels_(markers),
        rolled_(rolled),
        scene_shows_lines_(scene_shows_lines),
        moving_legs_(moving_legs),
        consumed_(consumed) {}
  Status configure(int, int) override { return Status::ok(); }
  void begin_session() override {}
  void process(const Frame& frame, FrameResult& result) override {
    for (int waited_ms = 0; frame.sequence > consumed_.load() + kInFlight && waited_ms < 10'000;
         ++waited_ms)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    result = FrameResult{};
    result.sequence = frame.sequence;
    result.timestamp_ns = frame.timestamp_ns;
    result.phase = ProcessingPhase::kTracking;
    // A level line of the runner's plane, turned by the roll.
    if (scene_shows_lines_) result.scene_slope = static_cast<float>(rolled_.s / rolled_.c);
    const std::size_t i = std::min<std::size_t>(frame.sequence, markers_.frames() - 1);
    result.valid = true;
    for (int side = 0; side < 2; ++side) {
      const std::string p = side == kRight ? "R." : "L.";
      auto at = [&](const char* m, const char* axis) { return markers_.column(p + m + axis)[i]; };
      const double heel_x = at("Heel.Bottom", "_X"), heel_y = at("Heel.Bottom", "_Y");
      const double ball_x = 0.5 * (at("MT1", "_X") + at("MT5", "_X"));
      const double ball_y = std::min(at("MT1", "_Y"), at("MT5", "_Y"));
      if (!std::isfinite(heel_x + heel_y + ball_x + ball_y)) result.valid = false;
      // The toe tip beyond the ball, so that the ball of foot_points() is the markers'.
      const double toe_x = heel_x + (ball_x - heel_x) / kBallOfFootFraction;
      const double toe_y = heel_y + (ball_y - heel_y) / kBallOfFootFraction;
      result.joints_px[index_of(Landmark::kRightHeel) + side] = rolled_.image(heel_x, heel_y);
      result.joints_px[index_of(Landmark::kRightToe) + side] = rolled_.image(toe_x, toe_y);
    }
    SegmentAngles& a = result.angles;
    a.trunk_deg = a.pelvis_deg = rolled_.image_angle(kTrunkDeg, true);
    result.near_side = rolled_.facing > 0 ? kRight : kLeft;
    const SegmentAngles level = moving_legs_ ? heels_.legs(i) : level_pose();
    for (int side = 0; side < 2; ++side) {
      a.thigh_deg[side] = rolled_.image_angle(level.thigh_deg[side], false);
      a.shank_deg[side] = rolled_.image_angle(level.shank_deg[side], false);
      a.foot_deg[side] = rolled_.image_angle(level.foot_deg[side], false);
      if (moving_legs_ && side != result.near_side && heels_.far_lost(i, side))
        a.shank_deg[side] += 60;
    }
  }
  std::size_t describe_model(std::span<char>) const override { return 0; }

 private:
  const stridecam::testing::MarkerTable& markers_;
  HeelTravel heels_;
  Rolled rolled_;
  bool scene_shows_lines_, moving_legs_;
  const std::atomic<std::uint64_t>& consumed_;
};

// Keeps every posted frame's time and angles.
class AngleSink final : public CountingSink {
 public:
  void on_frame(const FrameResult& r) override {
    CountingSink::on_frame(r);
    std::lock_guard<std::mutex> lock(mutex);
    if (r.valid)
      posted.push_back({static_cast<double>(r.timestamp_ns) * 1e-9, r.angles, r.sequence});
  }
  struct Posted {
    double time_s;
    SegmentAngles angles;
    std::uint64_t sequence;
  };
  std::mutex mutex;
  std::vector<Posted> posted;
};

// The posted angles of `seconds` of RBDS001 in an image rolled by kRollDeg.
std::vector<AngleSink::Posted> posted_angles(const stridecam::testing::MarkerTable& markers,
                                             double facing, double seconds,
                                             bool scene_shows_lines = false,
                                             bool moving_legs = false) {
  GeneratedCameraSettings cam;
  cam.fps = markers.rate_hz;
  GeneratedCamera generated(cam);
  const auto frames = static_cast<std::uint64_t>(seconds * cam.fps);
  VideoFileDeviceCamera camera(std::make_unique<GeneratedClip>(generated, frames), false);
  AngleSink link;
  RolledMarkersProcessor processor(markers, Rolled{facing}, scene_shows_lines, moving_legs,
                                   link.frames);
  CountingSink storage;
  SessionPipeline pipeline(camera, processor, link, storage, replay_settings_for(cam));
  EXPECT_TRUE(pipeline.configure().is_ok());
  EXPECT_TRUE(pipeline.start_session().is_ok());
  EXPECT_TRUE(wait_for([&] { return pipeline.progress().source_ended; }));
  const SessionSummary summary = pipeline.finish_session(SessionEnd::kShutdown);
  // The session's summary tells the roll the angles were levelled by.
  EXPECT_NEAR(summary.belt_roll_deg, kRollDeg * facing, 0.3);
  EXPECT_TRUE(pipeline.wait_sinks_finished(10'000));
  std::lock_guard<std::mutex> lock(link.mutex);
  return link.posted;
}

// Every angle within 0.3 degrees of the level pose's.
void expect_level(const SegmentAngles& a, double time_s) {
  EXPECT_NEAR(a.trunk_deg, kTrunkDeg, 0.3) << time_s;
  EXPECT_NEAR(a.pelvis_deg, kTrunkDeg, 0.3) << time_s;
  for (int side = 0; side < 2; ++side) {
    EXPECT_NEAR(a.thigh_deg[side], kThighDeg, 0.3) << time_s;
    EXPECT_NEAR(a.shank_deg[side], kShankDeg, 0.3) << time_s;
    EXPECT_NEAR(a.foot_deg[side], kFootDeg, 0.3) << time_s;
  }
}

stridecam::testing::MarkerTable rbds001_markers() {
  return stridecam::testing::load_markers(stridecam::testing::fukuchi_dir() +
                                          "/RBDS001runT35_markers.csv");
}

TEST(RolledCamera, TheDevicePostsAnglesFromTheBeltsVerticalOnceItsSlopeIsFound) {
  if (!stridecam::testing::fukuchi_available()) GTEST_SKIP() << "no fukuchi-rbds001 data";
  const auto markers = rbds001_markers();
  for (const double facing : {1.0, -1.0}) {
    SCOPED_TRACE(facing > 0 ? "facing right" : "facing left");
    const auto posted = posted_angles(markers, facing, 6.0);
    ASSERT_GT(posted.size(), 800u);
    // In the first second the slope is not known yet: the image's angles, off
    // by the roll (the trunk leans more facing right, the image turned
    // clockwise carries its top forward).
    const SegmentAngles& early = posted.front().angles;
    EXPECT_NEAR(early.trunk_deg, kTrunkDeg + facing * kRollDeg, 0.01);
    EXPECT_NEAR(early.thigh_deg[kRight], kThighDeg - facing * kRollDeg, 0.01);
    int late = 0;
    for (const AngleSink::Posted& p : posted) {
      if (p.time_s - posted.front().time_s < 4.5) continue;
      ++late;
      expect_level(p.angles, p.time_s);
      if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(late, 150);
  }
}

TEST(RolledCamera, WithTheScenesLinesTheAnglesAreLevelFromTheFirstFrame) {
  if (!stridecam::testing::fukuchi_available()) GTEST_SKIP() << "no fukuchi-rbds001 data";
  const auto markers = rbds001_markers();
  for (const double facing : {1.0, -1.0}) {
    SCOPED_TRACE(facing > 0 ? "facing right" : "facing left");
    const auto posted = posted_angles(markers, facing, 2.0, true);
    ASSERT_GT(posted.size(), 200u);
    for (const AngleSink::Posted& p : posted) {
      expect_level(p.angles, p.time_s);
      if (::testing::Test::HasFailure()) return;
    }
  }
}

TEST(RolledCamera, AFarShankLostInEveryStrideIsPostedFromTheNearLeg) {
  if (!stridecam::testing::fukuchi_available()) GTEST_SKIP() << "no fukuchi-rbds001 data";
  const auto markers = rbds001_markers();
  const HeelTravel heels(markers);
  for (const double facing : {1.0, -1.0}) {
    SCOPED_TRACE(facing > 0 ? "facing right" : "facing left");
    const int far = facing > 0 ? kLeft : kRight, near = 1 - far;
    const auto posted = posted_angles(markers, facing, 8.0, true, true);
    ASSERT_GT(posted.size(), 1000u);
    int lost_early = 0, posted_lost_early = 0, lost_late = 0, repaired_late = 0;
    for (const AngleSink::Posted& p : posted) {
      const SegmentAngles truth = heels.legs(p.sequence);
      // The near leg is posted as tracked.
      ASSERT_NEAR(p.angles.shank_deg[near], truth.shank_deg[near], 0.3) << p.time_s;
      if (!heels.far_lost(p.sequence, far)) continue;
      const double off = std::fabs(p.angles.shank_deg[far] - truth.shank_deg[far]);
      if (p.time_s - posted.front().time_s < 0.8) {  // before the first stride closes
        ++lost_early;
        posted_lost_early += off > 55;
      } else if (p.time_s - posted.front().time_s > 3.0) {
        ++lost_late;
        repaired_late += off < 8;
      }
    }
    EXPECT_GT(lost_early, 20);
    EXPECT_EQ(posted_lost_early, lost_early);
    EXPECT_GT(lost_late, 150);
    EXPECT_GE(repaired_late, 0.95 * lost_late);
  }
}

}  // namespace
}  // namespace stridecam::device
