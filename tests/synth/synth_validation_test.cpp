// Acceptance of the generator's truth against the data it came from
// (Fukuchi et al. 2017, PeerJ 5:e3298, CC BY 4.0).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "tests/support/pearson.hpp"
#include "tests/synth/test_support.hpp"

namespace stridecam::synth {
namespace {

using testing::csv_rows;
using testing::json_number;

TEST(SynthValidation, KneeMeanCycleMatchesTheDatasetsProcessedCycle) {
  testing::require_data();
  ValidationReport v;
  ASSERT_TRUE(validate_trial(testing::data_dir(), &v));
  for (int s = 0; s < 2; ++s) {
    EXPECT_GE(v.cycles[s], 40);
    EXPECT_GE(v.knee[s].r, 0.95) << "side " << s;
    EXPECT_LE(std::fabs(v.knee[s].peak_truth_deg - v.knee[s].peak_ref_deg), 8.0) << "side " << s;
    // Hip and ankle: same shape, shifted by the zero conventions.
    EXPECT_GE(v.hip[s].r, 0.95);
    EXPECT_GE(v.ankle[s].r, 0.95);
    // Dataset hip = thigh vs an anteriorly tilted pelvis; contract hip = thigh + trunk lean.
    EXPECT_NEAR(v.hip[s].mean_offset_deg, v.pelvic_tilt_deg - v.trunk_lean_deg, 3.0);
    // Dataset ankle = 0 standing; the contract's reads standing_ankle_deg then.
    EXPECT_NEAR(v.ankle[s].mean_offset_deg, -v.standing_ankle_deg, 2.0);
  }
  EXPECT_NEAR(v.contact_s, 0.233, 0.003);
  EXPECT_NEAR(v.flight_s, 0.116, 0.003);
  EXPECT_NEAR(v.step_frequency_hz, 2.86, 0.02);
  EXPECT_NEAR(v.stride_frequency_hz, 1.43, 0.01);
  EXPECT_DOUBLE_EQ(v.belt_speed_mps, 3.5);
  EXPECT_NEAR(v.belt_speed_stance_mps, 3.5, 0.2);
  EXPECT_LT(v.max_event_error_s, 1e-9);
  EXPECT_NEAR(v.clip_contact_s, v.contact_s, 0.002);
}

struct FpStep {
  char side;
  double strike, off;
};

std::vector<FpStep> force_plate_steps() {
  std::vector<FpStep> steps;
  std::ifstream in(testing::data_dir() / "RBDS001runT35_events.csv");
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("step", 0) == 0) continue;
    std::stringstream ss(line);
    std::string c[4];
    for (auto& x : c)
      std::getline(ss, x, ',');
    steps.push_back({static_cast<char>(std::tolower(c[1][0])), std::stod(c[2]), std::stod(c[3])});
  }
  return steps;
}

TEST(SynthValidation, ClipTruthEventsAreTheForcePlateEvents) {
  testing::require_data();
  auto o = scenario_by_name("quick");
  ASSERT_TRUE(o);
  o->seconds = 12.0;
  const auto dir = testing::tmp_dir("events");
  ASSERT_TRUE(generate_clip(o.value(), dir));
  const std::string scene = testing::slurp(dir / "scene.json");
  const double period = json_number(scene, "loop_period_s");
  const double start = json_number(scene, "loop_start_source_s");
  const double empty = json_number(scene, "empty_s"), phase = json_number(scene, "phase_offset_s");
  const std::vector<FpStep> steps = force_plate_steps();
  std::string header;
  const auto rows = csv_rows(dir / "events.csv", &header);
  ASSERT_EQ(header, "side,event,frame,time_s");
  ASSERT_GE(rows.size(), 40u);
  std::map<std::string, double> last_strike;
  std::vector<double> contacts;
  for (const auto& r : rows) {
    const double t = std::stod(r[3]);
    EXPECT_EQ(std::stol(r[2]), std::lround(t * o->fps));
    EXPECT_GE(t, empty);
    double tau = t - empty + phase;
    tau -= std::floor(tau / period) * period;
    const double src = start + tau;
    bool found = false;
    for (const FpStep& s : steps) {
      if (s.side != r[0][0]) continue;
      const double fp = r[1] == "foot_strike" ? s.strike : s.off;
      if (std::fabs(fp - src) < 1e-5) found = true;
      if (found && r[1] == "toe_off" && last_strike.count(r[0])) {
        // Contact time in the clip equals this force-plate step's contact.
        EXPECT_NEAR(t - last_strike[r[0]], s.off - s.strike, 1e-5);
        contacts.push_back(t - last_strike[r[0]]);
        last_strike.erase(r[0]);
      }
      if (found) break;
    }
    EXPECT_TRUE(found) << "event at clip time " << t << " is no force-plate event";
    if (r[1] == "foot_strike") last_strike[r[0]] = t;
  }
  double mean = 0;
  for (double c : contacts)
    mean += c;
  mean /= static_cast<double>(contacts.size());
  const std::string summary = testing::slurp(dir / "summary.json");
  EXPECT_NEAR(json_number(summary, "contact_time_s"), mean, 1e-4);
  EXPECT_NEAR(json_number(summary, "belt_speed_mps"), 3.5, 1e-9);
  EXPECT_NEAR(json_number(summary, "stride_frequency_hz"), 1.43, 0.02);
  EXPECT_NEAR(json_number(summary, "cadence_spm"), 171.5, 2.0);
}

TEST(SynthValidation, ClipAnglesReproduceTheKneeCycle) {
  testing::require_data();
  auto o = scenario_by_name("quick");
  ASSERT_TRUE(o);
  o->seconds = 12.0;
  o->write_masks = false;
  const auto dir = testing::tmp_dir("knee");
  ASSERT_TRUE(generate_clip(o.value(), dir));
  std::string header;
  const auto angles = csv_rows(dir / "angles.csv", &header);
  ASSERT_EQ(header,
            "frame,time_s,valid,trunk,pelvis,r_thigh,l_thigh,r_shank,l_shank,r_foot,l_foot,r_hip,"
            "l_hip,r_knee,l_knee,r_ankle,l_ankle");
  ASSERT_EQ(angles.size(), 720u);
  for (int i = 0; i < 120; ++i)
    EXPECT_EQ(angles[i][2], "0") << i;  // 2 s of empty treadmill
  EXPECT_EQ(angles[120][2], "1");
  std::vector<double> strikes;
  for (const auto& r : csv_rows(dir / "events.csv"))
    if (r[0] == "r" && r[1] == "foot_strike") strikes.push_back(std::stod(r[3]));
  ASSERT_GE(strikes.size(), 6u);
  // Reference: RkneeAngZ35, the dataset's own mean cycle.
  std::ifstream in(testing::data_dir() / "RBDS001processed.txt");
  std::string line, cell;
  std::getline(in, line);
  int col = 0;
  for (std::stringstream hs(line); std::getline(hs, cell, '\t') && cell != "RkneeAngZ35";)
    ++col;
  std::vector<double> ref;
  while (std::getline(in, line) && ref.size() < 101) {
    std::stringstream ss(line);
    for (int c = 0; c <= col; ++c)
      std::getline(ss, cell, '\t');
    ref.push_back(std::stod(cell));
  }
  ASSERT_EQ(ref.size(), 101u);
  std::vector<double> mean(101, 0.0);
  const int knee = 13;  // r_knee column
  for (std::size_t k = 0; k + 1 < strikes.size(); ++k)
    for (int i = 0; i < 101; ++i) {
      const double f = (strikes[k] + (strikes[k + 1] - strikes[k]) * i / 100.0) * o->fps;
      const int a = static_cast<int>(f);
      const double w = f - a;
      mean[i] += ((1 - w) * std::stod(angles[a][knee]) + w * std::stod(angles[a + 1][knee])) /
                 static_cast<double>(strikes.size() - 1);
    }
  EXPECT_GE(stridecam::testing::pearson_r(mean, ref), 0.95);
  EXPECT_NEAR(*std::max_element(mean.begin(), mean.end()),
              *std::max_element(ref.begin(), ref.end()), 8.0);
}

}  // namespace
}  // namespace stridecam::synth
