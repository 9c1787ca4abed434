// write_gait_outputs on frames made from real treadmill mocap (RBDS001),
// checked against the force plate, and its refusals on bad input.
#include "app/analyze/gait_outputs.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "algo/gait/gait_analysis.hpp"
#include "tests/algo/gait/fukuchi_trial.hpp"
#include "tests/app/analyze/mocap_frames.hpp"
#include "tests/support/run_command.hpp"

namespace stridecam {
namespace {

namespace fs = std::filesystem;

double json_number(const std::string& text, const std::string& key) {
  const auto at = text.find("\"" + key + "\": ");
  if (at == std::string::npos) return NAN;
  return std::strtod(text.c_str() + at + key.size() + 4, nullptr);
}

AnalysisScene scene_for(const testing::MocapClip& clip) {
  AnalysisScene scene;
  scene.fps = clip.fps;
  scene.video_name = "RBDS001 markers";
  return scene;
}

#define SKIP_WITHOUT_DATA() \
  if (!testing::fukuchi_available()) GTEST_SKIP() << "no ../shared/data/fukuchi-rbds001"

// The clip analysed at the trial's belt speed: every event found within the
// force plate's timing, none invented, and the contact time right.
struct ForcePlateCheck {
  GaitAnalysis analysis;
  std::vector<GaitEvent> truth;
  testing::EventMatch match;
};
bool check_against_the_force_plate(const testing::MocapClip& clip, ForcePlateCheck* out) {
  AnalysisScene scene = scene_for(clip);
  scene.belt_speed_mps = 3.5;
  auto a = analyze_gait(clip.frames, scene);
  EXPECT_TRUE(a.is_ok()) << a.status().message();
  if (!a.is_ok()) return false;
  out->analysis = std::move(a.value());
  out->truth =
      testing::load_force_plate_events(testing::fukuchi_dir() + "/RBDS001runT35_events.csv");
  out->match = testing::match_events(out->truth, out->analysis.events, 0.06, 0.05, 11.95);
  EXPECT_EQ(out->match.missed, 0);
  EXPECT_EQ(out->match.false_events, 0);
  EXPECT_LT(out->match.mae_s(), 0.008) << 1e3 * out->match.mae_s() << " ms";
  EXPECT_NEAR(out->analysis.all.contact_time_s.mean / 0.233, 1, 0.05);
  return true;
}

// The clip as a camera rolled by `roll_deg` sees it (the runner faces right):
// the joints turned about the first frame's hip, the image's segment angles
// with them (the trunk leans forward by the roll, the legs back by it).
testing::MocapClip rolled(testing::MocapClip clip, double roll_deg) {
  const double c = std::cos(roll_deg * M_PI / 180), s = std::sin(roll_deg * M_PI / 180);
  const PixelPoint centre = clip.frames[0].joint(Joint::kRightHip);
  for (TrackedFrame& f : clip.frames) {
    for (PixelPoint& p : f.joints_px) {
      const double dx = p.x - centre.x, dy = p.y - centre.y;
      p = {static_cast<float>(centre.x + c * dx - s * dy),
           static_cast<float>(centre.y + s * dx + c * dy)};
    }
    for (int ch = 0; ch < kSegmentAngleChannels; ++ch)
      segment_angle(f.angles, ch) += static_cast<float>(ch < 2 ? roll_deg : -roll_deg);
  }
  return clip;
}

TEST(GaitOutputs, EventsAndParametersOfRealRunningMatchTheForcePlate) {
  SKIP_WITHOUT_DATA();
  const auto clip = testing::mocap_clip(0, 12);
  ForcePlateCheck check;
  ASSERT_TRUE(check_against_the_force_plate(clip, &check));
  const GaitAnalysis* a = &check.analysis;
  const auto& m = check.match;
  const GaitParameters t = summarize_strides(strides_from_events(check.truth, 3.5), std::nullopt);
  EXPECT_NEAR(a->all.flight_time_s.mean / 0.116, 1, 0.05);
  EXPECT_NEAR(a->all.stride_frequency_hz.mean / t.stride_frequency_hz.mean, 1, 0.01);
  EXPECT_NEAR(a->all.stride_length_m.mean, 3.5 / a->all.stride_frequency_hz.mean, 1e-9);
  EXPECT_EQ(a->belt_speed_source, BeltSpeedSource::kGiven);
  EXPECT_TRUE(a->treadmill);
  std::printf("mocap frames vs force plate: MAE %.2f ms over %zu events\n", 1e3 * m.mae_s(),
              m.errors_s.size());
}

// Seen from the side by a camera above the belt, the far foot lands further
// away and so higher in the image (10 px at 320x240 in the generator's
// scenes): each foot has its own stance level, or the far foot never lands.
TEST(GaitOutputs, AFarFootLandingHigherInTheImageStillMatchesTheForcePlate) {
  SKIP_WITHOUT_DATA();
  auto clip = testing::mocap_clip(0, 12);
  // 6 cm, several times the contact threshold (5 % of a foot length).
  const auto raise_px = static_cast<float>(0.06 * clip.px_per_m);
  for (TrackedFrame& f : clip.frames)
    for (const Joint j :
         {Joint::kLeftHip, Joint::kLeftKnee, Joint::kLeftAnkle, Joint::kLeftHeel, Joint::kLeftToe})
      f.joint(j).y -= raise_px;
  ForcePlateCheck check;
  EXPECT_TRUE(check_against_the_force_plate(clip, &check));
}

// A camera clipped beside the belt with a roll: the belt runs at a slant
// across the image and a stance foot carried back along it rises (or sinks)
// by 7 cm over one stance at 5 degrees. Measured against a level line, the
// contacts ended tens of ms early (or late) and flight times were far off;
// against the belt's own slope they match the force plate.
// The segment angles come back measured from the belt's vertical (the
// image's trunk leans forward by the roll, its legs back by it).
TEST(GaitOutputs, ACameraRolledByFiveDegreesStillMatchesTheForcePlate) {
  SKIP_WITHOUT_DATA();
  const auto level = testing::mocap_clip(0, 12);
  ForcePlateCheck level_check;
  ASSERT_TRUE(check_against_the_force_plate(level, &level_check));
  for (const double roll_deg : {5.0, -5.0}) {
    SCOPED_TRACE(roll_deg);
    const auto clip = rolled(level, roll_deg);  // the runner faces right
    ForcePlateCheck check;
    ASSERT_TRUE(check_against_the_force_plate(clip, &check));
    const GaitAnalysis& a = check.analysis;
    EXPECT_NEAR(std::atan(a.belt_slope) * 180 / M_PI, roll_deg, 0.3);
    EXPECT_NEAR(a.all.flight_time_s.mean / 0.116, 1, 0.08);
    double worst = 0;
    for (std::size_t i = 0; i < a.angles.size(); ++i)
      if (a.angles_valid[i] && level_check.analysis.angles_valid[i])
        for (int ch = 0; ch < kSegmentAngleChannels; ++ch)
          worst = std::max(worst, static_cast<double>(
                                      std::abs(segment_angle(a.angles[i], ch) -
                                               segment_angle(level_check.analysis.angles[i], ch))));
    EXPECT_LT(worst, 0.3) << "degrees from the level camera's angles";
    EXPECT_NE(a.notes.end(), std::find_if(a.notes.begin(), a.notes.end(), [](const auto& n) {
                return n.find("off level") != std::string::npos;
              }));
  }
}

// The scene's lines (the segmenter's slope of the empty treadmill's edges)
// give the camera's roll: the segment angles are levelled by it, while the
// feet's rows stay levelled by the slope the tracked feet travel along, so
// the events are the same with or without it.
TEST(GaitOutputs, TheScenesSlopeLevelsTheAnglesAndTheFeetsSlopeTheirRows) {
  SKIP_WITHOUT_DATA();
  constexpr double kRollDeg = 5.0;
  const auto clip = rolled(testing::mocap_clip(0, 12), kRollDeg);
  AnalysisScene scene = scene_for(clip);
  scene.belt_speed_mps = 3.5;
  const auto feet_only = analyze_gait(clip.frames, scene);
  ASSERT_TRUE(feet_only.is_ok()) << feet_only.status().message();
  // A scene whose lines say 6 degrees: the angles follow the scene, by the
  // one degree it differs from the feet's belt.
  scene.scene_slope = std::tan((kRollDeg + 1.0) * M_PI / 180);
  const auto with_scene = analyze_gait(clip.frames, scene);
  ASSERT_TRUE(with_scene.is_ok()) << with_scene.status().message();
  EXPECT_NEAR(belt_roll_deg(*with_scene), kRollDeg + 1.0, 1e-6);
  EXPECT_NEAR(belt_roll_deg(*feet_only), kRollDeg, 0.3);
  EXPECT_EQ(with_scene->belt_slope, feet_only->belt_slope);
  ASSERT_EQ(with_scene->events.size(), feet_only->events.size());
  for (std::size_t i = 0; i < feet_only->events.size(); ++i)
    EXPECT_EQ(with_scene->events[i].time_s, feet_only->events[i].time_s) << i;
  int compared = 0;
  for (std::size_t i = 0; i < clip.frames.size(); ++i) {
    if (!with_scene->angles_valid[i] || !feet_only->angles_valid[i]) continue;
    ++compared;
    // Trunk and pelvis lean back by the scene's extra roll, the legs forward.
    const double shift = belt_roll_deg(*with_scene) - belt_roll_deg(*feet_only);
    for (int ch = 0; ch < kSegmentAngleChannels; ++ch) {
      const double d =
          segment_angle(with_scene->angles[i], ch) - segment_angle(feet_only->angles[i], ch);
      ASSERT_NEAR(d, ch < 2 ? -shift : shift, 1e-3) << i << " " << ch;
    }
  }
  EXPECT_GT(compared, 500);
}

TEST(GaitOutputs, BeltSpeedIsEstimatedFromTheStanceFootWithACalibratedScale) {
  SKIP_WITHOUT_DATA();
  const auto clip = testing::mocap_clip(0, 12);
  AnalysisScene scene = scene_for(clip);
  scene.px_per_m = clip.px_per_m;
  auto a = analyze_gait(clip.frames, scene);
  ASSERT_TRUE(a.is_ok()) << a.status().message();
  EXPECT_EQ(a->belt_speed_source, BeltSpeedSource::kEstimated);
  EXPECT_EQ(a->scale_source, ScaleSource::kCalibration);
  EXPECT_NEAR(a->belt_speed_mps, 3.5, 0.1);
  EXPECT_NEAR(a->all.stride_length_m.mean, a->belt_speed_mps / a->all.stride_frequency_hz.mean,
              1e-9);
}

TEST(GaitOutputs, WritesTheContractFilesAndAReport) {
  SKIP_WITHOUT_DATA();
  const std::string dir = testing::fresh_test_dir("gait_outputs_ok");
  const auto clip = testing::mocap_clip(1, 8);
  AnalysisScene scene = scene_for(clip);
  scene.belt_speed_mps = 3.5;
  auto r = write_gait_outputs(clip.frames, scene, dir);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  for (const char* f : {"angles.csv", "events.csv", "summary.json", "report.html"})
    EXPECT_TRUE(fs::exists(fs::path(dir) / f)) << f;
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_NE(e.path().filename().string()[0], '.') << "left over: " << e.path();

  std::istringstream angles(stridecam::testing::read_file(fs::path(dir) / "angles.csv"));
  std::string line;
  std::getline(angles, line);
  EXPECT_EQ(line,
            "frame,time_s,valid,trunk,pelvis,r_thigh,l_thigh,r_shank,l_shank,r_foot,l_foot,"
            "r_hip,l_hip,r_knee,l_knee,r_ankle,l_ankle,fit");
  int rows = 0;
  while (std::getline(angles, line))
    ++rows;
  EXPECT_EQ(rows, static_cast<int>(clip.frames.size()));

  const std::string events = stridecam::testing::read_file(fs::path(dir) / "events.csv");
  EXPECT_EQ(events.rfind("side,event,frame,time_s\n", 0), 0U);
  EXPECT_NE(events.find("r,foot_strike,"), std::string::npos);
  EXPECT_NE(events.find("l,toe_off,"), std::string::npos);
  EXPECT_EQ(r->events, static_cast<int>(std::count(events.begin(), events.end(), '\n')) - 1);

  const std::string summary = stridecam::testing::read_file(fs::path(dir) / "summary.json");
  for (const char* key :
       {"fps", "frames", "valid_frames", "strides", "stride_frequency_hz", "cadence_spm",
        "stride_length_m", "contact_time_s", "flight_time_s", "duty_factor", "stride_angle_deg",
        "belt_speed_mps", "belt_speed_source", "per_side"})
    EXPECT_NE(summary.find(std::string("\"") + key + "\":"), std::string::npos) << key;
  EXPECT_NE(summary.find("\"belt_speed_source\": \"given\""), std::string::npos);
  EXPECT_NE(summary.find("\"r\": {"), std::string::npos);
  int listed = 0;  // one per_stride entry per complete stride
  for (auto at = summary.find("\"foot_strike_s\""); at != std::string::npos;
       at = summary.find("\"foot_strike_s\"", at + 1))
    ++listed;
  EXPECT_EQ(listed, static_cast<int>(json_number(summary, "strides")));
  EXPECT_NE(summary.find("\"l\": {"), std::string::npos);
  const double f = json_number(summary, "stride_frequency_hz");
  EXPECT_NEAR(json_number(summary, "cadence_spm"), 120 * f, 0.05);
  EXPECT_NEAR(json_number(summary, "stride_length_m"), 3.5 / f, 0.001);
  EXPECT_NEAR(json_number(summary, "duty_factor"), json_number(summary, "contact_time_s") * f,
              0.001);
  const double h = 9.80665 * std::pow(json_number(summary, "flight_time_s"), 2) / 8;
  EXPECT_NEAR(json_number(summary, "stride_angle_deg"),
              std::atan(4 * h / json_number(summary, "step_length_m")) * 180 / M_PI, 0.01);
  EXPECT_NEAR(json_number(summary, "contact_time_s"), 0.233, 0.233 * 0.05);

  const std::string html = stridecam::testing::read_file(fs::path(dir) / "report.html");
  EXPECT_NE(html.find("<table id=\"parameters\">"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_NE(html.find("<svg xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_EQ(html.find("http", html.find("<body")), html.find("http://www.w3.org/2000/svg"))
      << "the report must not load anything";
  int plots = 0;
  for (std::size_t at = html.find("<svg"); at != std::string::npos; at = html.find("<svg", at + 1))
    ++plots;
  EXPECT_EQ(plots, 9);  // 5 segment + 3 joint angle plots, and the session's timeline
  EXPECT_NE(html.find("class=\"plot timeline\""), std::string::npos);
  EXPECT_EQ(html.find("class=\"lowfit\""), std::string::npos) << "markers fit everywhere";
  EXPECT_NE(html.find("data-side=\"r\""), std::string::npos);
  EXPECT_NE(html.find("data-side=\"l\""), std::string::npos);
  // The table's 3 decimals of the mean the summary gives to 4 (either way
  // of a 5 in the fourth).
  const double mean_contact = json_number(summary, "contact_time_s");
  char low[32], high[32];
  std::snprintf(low, sizeof low, "%.3f &plusmn;", mean_contact - 0.00005);
  std::snprintf(high, sizeof high, "%.3f &plusmn;", mean_contact + 0.00005);
  EXPECT_TRUE(html.find(low) != std::string::npos || html.find(high) != std::string::npos)
      << low << " / " << high;
  // Kept for the headless-browser test (report_screenshot_test.sh).
  fs::copy_file(fs::path(dir) / "report.html",
                fs::path(STRIDECAM_TEST_TMP_DIR) / "sample_report.html",
                fs::copy_options::overwrite_existing);
}

TEST(GaitOutputs, NoRunnerIsAnErrorAndWritesNothing) {
  const std::string dir = testing::fresh_test_dir("gait_outputs_empty");
  std::vector<TrackedFrame> frames(300);
  AnalysisScene scene;
  scene.fps = 120;
  auto r = write_gait_outputs(frames, scene, dir);
  ASSERT_FALSE(r.is_ok());
  EXPECT_EQ(r.status().message(), "no runner was found in the video");
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(GaitOutputs, ARunnerTrackedInTooFewFramesIsAnErrorThatCountsThem) {
  SKIP_WITHOUT_DATA();
  const std::string dir = testing::fresh_test_dir("gait_outputs_few_frames");
  auto clip = testing::mocap_clip(0.3, 4);
  for (std::size_t i = 3; i < clip.frames.size(); ++i)
    clip.frames[i].valid = false;  // three tracked frames: no belt line to find
  auto r = write_gait_outputs(clip.frames, scene_for(clip), dir);
  ASSERT_FALSE(r.is_ok());
  EXPECT_EQ(r.status().message(), "the runner was tracked in only 3 of " +
                                      std::to_string(clip.frames.size()) +
                                      " frames, too few to find the line the feet land on");
  EXPECT_TRUE(fs::is_empty(dir));
}

TEST(GaitOutputs, NoWholeStepIsAnErrorAndWritesNothing) {
  SKIP_WITHOUT_DATA();
  const std::string dir = testing::fresh_test_dir("gait_outputs_no_step");
  // 0.3-0.8 s: a right toe-off and a left strike, but no strike with its
  // toe-off and the other foot's next strike.
  const auto clip = testing::mocap_clip(0.3, 0.5);
  auto r = write_gait_outputs(clip.frames, scene_for(clip), dir);
  ASSERT_FALSE(r.is_ok());
  EXPECT_NE(r.status().message().find("never completes a step"), std::string::npos)
      << r.status().message();
  EXPECT_TRUE(fs::is_empty(dir));
}

// A runner passing by (the bundled outdoor clip) can show a whole step and
// no complete stride: its timing is reported, from the steps, and said so.
TEST(GaitOutputs, AWholeStepWithoutACompleteStrideGivesItsTimingAgainstTheForcePlate) {
  SKIP_WITHOUT_DATA();
  const std::string dir = testing::fresh_test_dir("gait_outputs_one_step");
  // 0.05-0.9 s: right strike 0.260, toe-off 0.493, left strike 0.617 (force
  // plate); the next right strike (0.967) is outside.
  const auto clip = testing::mocap_clip(0.05, 0.85);
  auto r = write_gait_outputs(clip.frames, scene_for(clip), dir);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  EXPECT_EQ(r->strides, 0);
  const std::string summary = stridecam::testing::read_file(fs::path(dir) / "summary.json");
  EXPECT_EQ(json_number(summary, "strides"), 0);
  EXPECT_EQ(json_number(summary, "steps"), 1);
  // The markers put this trial's right strikes 19 ms before the plate's
  // (0.241 s for 0.260, 0.948 for 0.967, however the clip is cut), which
  // lengthens this contact and step by as much.
  EXPECT_NEAR(json_number(summary, "contact_time_s"), 0.4933 - 0.2600, 0.025);
  EXPECT_NEAR(json_number(summary, "flight_time_s"), 0.6167 - 0.4933, 0.008);
  const double step_s = 0.6167 - 0.2600;
  EXPECT_NEAR(json_number(summary, "cadence_spm") / (60.0 / step_s), 1, 0.08);
  EXPECT_NEAR(json_number(summary, "stride_frequency_hz"),
              json_number(summary, "cadence_spm") / 120.0, 1e-3);
  EXPECT_NEAR(json_number(summary, "duty_factor"),
              json_number(summary, "contact_time_s") / json_number(summary, "stride_time_s"), 1e-3);
  EXPECT_NE(summary.find("no complete stride in the video"), std::string::npos);
  EXPECT_NE(summary.find("\"per_stride\": []"), std::string::npos);
  const std::string html = stridecam::testing::read_file(fs::path(dir) / "report.html");
  EXPECT_NE(html.find("<td>Whole steps</td><td>1</td><td>0</td><td>1</td>"), std::string::npos);
  EXPECT_NE(html.find("over whole steps"), std::string::npos);
  EXPECT_NE(html.find("id=\"no-curves\""), std::string::npos);
  EXPECT_EQ(html.find("class=\"plot\""), std::string::npos);           // no empty cycle plots
  EXPECT_NE(html.find("class=\"plot timeline\""), std::string::npos);  // but the session's
}

TEST(GaitOutputs, OvergroundRunningReportsNoTreadmillParameters) {
  SKIP_WITHOUT_DATA();
  const std::string dir = testing::fresh_test_dir("gait_outputs_overground");
  const auto clip = testing::mocap_clip(0, 4, 3.5);  // the body crosses the image
  AnalysisScene scene = scene_for(clip);
  scene.px_per_m = clip.px_per_m;
  auto r = write_gait_outputs(clip.frames, scene, dir);
  ASSERT_TRUE(r.is_ok()) << r.status().message();
  const std::string summary = stridecam::testing::read_file(fs::path(dir) / "summary.json");
  EXPECT_NE(summary.find("\"treadmill\": false"), std::string::npos);
  EXPECT_NE(summary.find("\"belt_speed_mps\": null"), std::string::npos);
  EXPECT_NE(summary.find("\"stride_length_m\": null"), std::string::npos);
  EXPECT_NE(summary.find("\"stride_angle_deg\": null"), std::string::npos);
  EXPECT_NE(summary.find("not a treadmill"), std::string::npos);
  EXPECT_GT(json_number(summary, "contact_time_s"), 0.2);  // timing still holds
}

}  // namespace
}  // namespace stridecam
