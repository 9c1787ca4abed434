// The randomised domain (issue 22): a short, low-resolution clip through
// H.264 with its truth, byte-for-byte reproducibility from the seed, the
// body shape keeping the angles, the sets' coverage, and the RBDS0041 truth
// (Fukuchi et al. 2017, PeerJ 5:e3298, CC BY 4.0).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "tests/synth/angles.hpp"
#include "tests/synth/domain.hpp"
#include "tests/synth/test_support.hpp"

namespace stridecam::synth {
namespace {

namespace fs = std::filesystem;
using testing::csv_rows;
using testing::json_number;
using testing::slurp;

void require_rbds0041() {
  testing::require_data();
  if (!fs::exists(trial_motion_path(DomainTrial::kRbds0041At35))) {
    std::fprintf(stderr, "skipping: RBDS0041 is not in the shared data\n");
    std::exit(77);
  }
}

// 320x240, 60 fps, 3.5 s (1.5 s of running), H.264 CRF 23, a shadow that shows.
DomainClip smoke_clip() {
  DomainClip c;
  c.name = "smoke";
  c.trial = DomainTrial::kRbds0041At35;
  c.options = draw_domain_clip(4242, 3, c.trial);
  c.options.width = 320;
  c.options.height = 240;
  c.options.fps = 60.0;
  c.options.seconds = 3.5;
  c.options.k1 = c.options.k2 = 0.0;
  c.options.look.encoding = Encoding::kH264Crf23;
  c.options.look.contact_shadow = 0.4;
  c.options.runner_scale = 0.6;
  c.options.look.offset_x_fraction = 0.0;
  return c;
}

// Count of non-zero bytes per frame of a Cmono y4m.
std::vector<int> mono_frame_counts(const fs::path& file, int w, int h) {
  const std::string s = slurp(file);
  std::vector<int> counts;
  std::size_t at = s.find('\n') + 1;
  const std::size_t frame = static_cast<std::size_t>(w) * h;
  while (at < s.size()) {
    at = s.find('\n', at) + 1;  // FRAME
    int n = 0;
    for (std::size_t i = 0; i < frame; ++i)
      n += s[at + i] != 0;
    counts.push_back(n);
    at += frame;
  }
  return counts;
}

TEST(SynthDomain, SmokeClipThroughH264HasItsTruth) {
  require_rbds0041();
  const DomainClip c = smoke_clip();
  const fs::path dir = testing::tmp_dir("domain-smoke");
  ASSERT_TRUE(ensure_domain_clip(c, dir));
  for (const char* f : {"video.mp4", "masks.mkv", "shadows.mkv", "angles.csv", "events.csv",
                        "joints.csv", "scene.json", "summary.json"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "video.y4m")) << "packed: no decoded copy kept";
  ASSERT_TRUE(unpack_domain_clip(dir));
  // The lossless shadow masks decoded back.
  ASSERT_EQ(std::system(("ffmpeg -nostdin -v error -y -i '" + (dir / "shadows.mkv").string() +
                         "' -pix_fmt gray -strict -1 -f yuv4mpegpipe '" +
                         (dir / "shadows.y4m").string() + "'")
                            .c_str()),
            0);
  const std::string video = slurp(dir / "video.y4m");
  EXPECT_EQ(video.rfind("YUV4MPEG2 W320 H240 F60:1", 0), 0u) << video.substr(0, 60);
  const std::size_t frame_bytes = 320 * 240 * 3 / 2;
  std::size_t frames = 0;
  for (std::size_t at = video.find("FRAME"); at != std::string::npos;
       at = video.find("FRAME", at + frame_bytes))
    ++frames;
  EXPECT_EQ(frames, 210u);  // decoded H.264: every frame, none dropped or repeated

  const std::string summary = slurp(dir / "summary.json");
  EXPECT_EQ(json_number(summary, "frames"), 210);
  EXPECT_EQ(json_number(summary, "valid_frames"), 90);
  // RBDS0041 at 3.5 m/s scaled to the drawn stature: the belt speed scales with it.
  const std::string scene = slurp(dir / "scene.json");
  const double stature = json_number(scene, "stature_m");
  EXPECT_NEAR(json_number(scene, "belt_speed_mps"), 3.5 * stature / 1.87, 1e-3);
  EXPECT_NE(scene.find("\"encoding\": \"h264-crf23\""), std::string::npos);
  EXPECT_NE(scene.find("\"generator_version\": " + std::to_string(kDomainGeneratorVersion) + ","),
            std::string::npos);

  const auto events = csv_rows(dir / "events.csv");
  std::set<std::string> kinds;
  for (const auto& e : events)
    kinds.insert(e[0] + e[1]);
  EXPECT_EQ(kinds.size(), 4u) << "strikes and toe-offs of both feet in 1.5 s of running";

  const auto masks = mono_frame_counts(dir / "masks.y4m", 320, 240);
  const auto shadows = mono_frame_counts(dir / "shadows.y4m", 320, 240);
  ASSERT_EQ(masks.size(), 210u);
  ASSERT_EQ(shadows.size(), 210u);
  for (int i = 0; i < 210; ++i) {
    if (i < 120) {
      EXPECT_EQ(masks[i], 0) << i;
      EXPECT_EQ(shadows[i], 0) << i;
    } else {
      // A 0.6-height runner at 240 rows covers several hundred pixels.
      EXPECT_GT(masks[i], 500) << i;
      EXPECT_GT(shadows[i], 20) << i;
    }
  }
  // Truth angles of the running frames: a running knee flexes 10-130 degrees.
  const auto angles = csv_rows(dir / "angles.csv");
  double knee_min = 1e9, knee_max = -1e9;
  for (const auto& a : angles) {
    if (a[2] != "1") continue;
    const double k = std::stod(a[3 + kRKneeJoint]);
    knee_min = std::min(knee_min, k), knee_max = std::max(knee_max, k);
  }
  EXPECT_LT(knee_min, 30);
  EXPECT_GT(knee_max, 80);
  // Every joint in the picture.
  for (const auto& j : csv_rows(dir / "joints.csv")) {
    if (j[2] != "1") continue;
    for (std::size_t k = 3; k + 1 < j.size(); k += 2) {
      EXPECT_GT(std::stod(j[k]), 0.0);
      EXPECT_LT(std::stod(j[k]), 320.0);
      EXPECT_GT(std::stod(j[k + 1]), 0.0);
      EXPECT_LT(std::stod(j[k + 1]), 240.0);
    }
  }
}

TEST(SynthDomain, SameSeedSameBytesThroughTheEncoder) {
  require_rbds0041();
  DomainClip c = smoke_clip();
  c.options.seconds = 2.5;
  const fs::path a = testing::tmp_dir("domain-repro-a"), b = testing::tmp_dir("domain-repro-b");
  ASSERT_TRUE(ensure_domain_clip(c, a));
  ASSERT_TRUE(ensure_domain_clip(c, b));
  ASSERT_TRUE(unpack_domain_clip(a));
  ASSERT_TRUE(unpack_domain_clip(b));
  for (const char* f : {"video.mp4", "video.y4m", "masks.mkv", "masks.y4m", "shadows.mkv",
                        "angles.csv", "events.csv", "joints.csv", "scene.json", "summary.json"})
    EXPECT_TRUE(slurp(a / f) == slurp(b / f)) << f << " differs between two renders";
  c.options.look.encoding = Encoding::kMjpeg;
  const fs::path m1 = testing::tmp_dir("domain-repro-m1"), m2 = testing::tmp_dir("domain-repro-m2");
  ASSERT_TRUE(ensure_domain_clip(c, m1));
  ASSERT_TRUE(ensure_domain_clip(c, m2));
  EXPECT_TRUE(slurp(m1 / "video.avi") == slurp(m2 / "video.avi"));
  // Unpacked, the MJPEG clip is the frames encode_clip_video() decoded, close to the render.
  const fs::path m3 = testing::tmp_dir("domain-repro-m3");
  ASSERT_TRUE(generate_clip(c.options, m3));
  ASSERT_TRUE(unpack_domain_clip(m1));
  const std::string raw = slurp(m3 / "video.y4m"), mjpeg = slurp(m1 / "video.y4m");
  ASSERT_EQ(raw.size() - raw.find("FRAME"), mjpeg.size() - mjpeg.find("FRAME"));
  double diff = 0;
  const std::size_t r0 = raw.find("FRAME"), j0 = mjpeg.find("FRAME");
  for (std::size_t i = 0; i < 320 * 240; ++i)
    diff += std::abs(static_cast<unsigned char>(raw[r0 + 6 + i]) -
                     static_cast<unsigned char>(mjpeg[j0 + 6 + i]));
  EXPECT_LT(diff / (320 * 240), 3.0) << "mean luma difference of the first frame";
  // Raw: stored losslessly; unpacked, exactly the frames the renderer wrote.
  c.options.look.encoding = Encoding::kRaw;
  const fs::path r1 = testing::tmp_dir("domain-repro-r1"), r2 = testing::tmp_dir("domain-repro-r2");
  ASSERT_TRUE(generate_clip(c.options, r1));
  ASSERT_TRUE(ensure_domain_clip(c, r2));
  EXPECT_TRUE(fs::exists(r2 / "video.mkv"));
  ASSERT_TRUE(unpack_domain_clip(r2));
  const std::string rendered = slurp(r1 / "video.y4m"), unpacked = slurp(r2 / "video.y4m");
  ASSERT_GT(rendered.size(), 1000u);
  EXPECT_TRUE(rendered.substr(rendered.find("FRAME")) == unpacked.substr(unpacked.find("FRAME")));
  remove_unpacked(r2);
  EXPECT_FALSE(fs::exists(r2 / "video.y4m"));
  EXPECT_TRUE(ensure_domain_clip(c, r2));  // cached: nothing rendered
  bool rendered_again = true;
  ASSERT_TRUE(ensure_domain_clip(c, r2, &rendered_again));
  EXPECT_FALSE(rendered_again);
  // Another seed, other bytes.
  DomainClip other = smoke_clip();
  other.options = draw_domain_clip(4243, 3, other.trial);
  EXPECT_NE(other.options.look.wall, c.options.look.wall);
}

TEST(SynthDomain, BodyShapeKeepsTheSegmentAnglesAndScalesTheStature) {
  require_rbds0041();
  Motion m;
  ASSERT_TRUE(load_motion(trial_motion_path(DomainTrial::kRbds0041At25), &m));
  ASSERT_TRUE(prepare_motion(&m));
  Motion shaped = m;
  DomainLook look;
  look.enabled = true;
  look.stature_m = 1.55;
  look.segment_scale = {1.08, 0.92, 1.05, 0.95, 1.07};
  apply_body_shape(look, &shaped);
  EXPECT_NEAR(shaped.subject_height_m, 1.55, 1e-12);
  EXPECT_NEAR(shaped.belt_speed_mps, 2.5 * 1.55 / 1.87, 1e-9);
  for (std::size_t i = 0; i < m.frames.size(); i += 37) {
    const Angles a = compute_angles(m.frames[i]), b = compute_angles(shaped.frames[i]);
    for (int k = 0; k < kNumAngles; ++k)
      ASSERT_NEAR(a[k], b[k], 1e-6) << "frame " << i << " angle " << k;
    const PointSet& p = m.frames[i];
    const PointSet& q = shaped.frames[i];
    EXPECT_NEAR((q[kRKnee] - q[kRHip]).norm(), (p[kRKnee] - p[kRHip]).norm() * 1.55 / 1.87 * 1.08,
                1e-9);
    EXPECT_NEAR((q[kLAnkle] - q[kLKnee]).norm(),
                (p[kLAnkle] - p[kLKnee]).norm() * 1.55 / 1.87 * 0.92, 1e-9);
  }
}

TEST(SynthDomain, SetsCoverEveryAxisAndTheHoldoutMotionIsNotInDev) {
  auto dev = domain_set("dev");
  auto holdout = domain_set("holdout");
  ASSERT_TRUE(dev);
  ASSERT_TRUE(holdout);
  EXPECT_FALSE(domain_set("train"));
  std::set<DomainTrial> dev_trials;
  std::set<std::uint64_t> seeds;
  for (const auto* set : {&dev.value(), &holdout.value()}) {
    ASSERT_GE(set->size(), 16u);
    std::set<int> encodings, scenes, legs, tops, fps;
    bool luma_matched = false, big = false, small = false, left = false, right = false;
    for (const DomainClip& c : *set) {
      const ClipOptions& o = c.options;
      EXPECT_TRUE(validate_options(o)) << c.name;
      EXPECT_TRUE(seeds.insert(o.seed).second) << c.name << ": seed reused";
      EXPECT_GE(o.seconds, 8.0) << c.name;
      EXPECT_LE(o.seconds, 20.0) << c.name;
      EXPECT_GE(o.runner_scale, 0.40);
      EXPECT_LE(o.runner_scale, 0.85);
      EXPECT_LE(std::fabs(o.look.tilt_deg), 6.0);
      EXPECT_GE(o.look.far_shade, 0.6);
      EXPECT_GE(o.look.stature_m, 1.5);
      EXPECT_LE(o.look.stature_m, 2.0);
      EXPECT_GE(o.look.exposure_s, 1.0 / 1000 - 1e-12);
      EXPECT_LE(o.look.exposure_s, 1.0 / 120 + 1e-12);
      encodings.insert(static_cast<int>(o.look.encoding));
      scenes.insert(static_cast<int>(o.look.scene));
      legs.insert(static_cast<int>(o.look.legs));
      tops.insert(static_cast<int>(o.look.top));
      fps.insert(static_cast<int>(o.fps));
      const auto luma = [](const Bgr& v) { return 0.114 * v[0] + 0.587 * v[1] + 0.299 * v[2]; };
      luma_matched |= std::fabs(luma(o.look.shirt) - luma(o.look.wall)) < 1.0;
      big |= o.width == 1920;
      small |= o.width == 320;
      (o.facing == Facing::kLeft ? left : right) = true;
      if (set == &dev.value()) dev_trials.insert(c.trial);
    }
    EXPECT_EQ(encodings.size(), 5u);
    EXPECT_EQ(scenes.size(), 2u);
    EXPECT_EQ(legs.size(), 4u);
    EXPECT_EQ(tops.size(), 4u);
    EXPECT_EQ(fps.size(), 3u);
    EXPECT_TRUE(luma_matched && big && small && left && right);
  }
  for (const DomainClip& c : holdout.value())
    EXPECT_EQ(dev_trials.count(c.trial), 0u) << c.name << " uses a dev motion";
  // Drawn again, the same.
  EXPECT_EQ(domain_set("holdout").value()[7].options.look.shirt,
            holdout.value()[7].options.look.shirt);
}

// tune2 ... tune99: tune's kind (dev's motions), each draw its own seeds,
// none of them holdout's.
TEST(SynthDomain, FurtherTuningDrawsHaveTheirOwnSeedsAndDevsMotions) {
  auto dev = domain_set("dev");
  auto holdout = domain_set("holdout");
  ASSERT_TRUE(dev);
  ASSERT_TRUE(holdout);
  std::set<DomainTrial> dev_trials;
  for (const DomainClip& c : dev.value())
    dev_trials.insert(c.trial);
  std::set<std::uint64_t> seeds;
  for (const DomainClip& c : holdout.value())
    seeds.insert(c.options.seed);
  for (const char* name : {"tune", "tune2", "tune11", "tune99"}) {
    auto set = domain_set(name);
    ASSERT_TRUE(set) << name;
    ASSERT_EQ(set->size(), 16u) << name;
    for (const DomainClip& c : set.value()) {
      EXPECT_TRUE(seeds.insert(c.options.seed).second) << c.name << ": seed reused";
      EXPECT_EQ(dev_trials.count(c.trial), 1u) << c.name << " uses a motion dev does not";
    }
  }
  EXPECT_EQ(domain_set("tune11").value()[14].name, "tune11-14");
  EXPECT_EQ(domain_set("tune11").value()[14].options.seed, 22511014u);
  for (const char* bad : {"tune0", "tune1", "tune01", "tune100", "tunex", "tune-3"})
    EXPECT_FALSE(domain_set(bad)) << bad;
}

TEST(SynthDomain, Rbds0041TruthMatchesTheForcePlateAndTheCycles) {
  require_rbds0041();
  ValidationReport v;
  ASSERT_TRUE(validate_domain_trial(DomainTrial::kRbds0041At25, &v));
  // Data README: 78 steps, contact 0.297 +- 0.007 s, flight 0.084 +- 0.009 s.
  EXPECT_NEAR(v.contact_s, 0.297, 0.003);
  EXPECT_NEAR(v.flight_s, 0.084, 0.003);
  EXPECT_LT(v.max_event_error_s, 0.005);
  for (int s = 0; s < 2; ++s) {
    EXPECT_GE(v.cycles[s], 37);
    EXPECT_GE(v.knee[s].r, 0.95) << "against RBDS001's 2.5 m/s cycle";
  }
  // The detector used at 3.5 and 4.5 m/s, on this trial, against its force plate.
  KinematicEventCheck k;
  ASSERT_TRUE(check_kinematic_events(DomainTrial::kRbds0041At25, &k));
  EXPECT_EQ(k.matched, k.force_plate_events);
  EXPECT_LT(std::fabs(k.strike_mean_s), 0.002);
  EXPECT_LT(std::fabs(k.toe_off_mean_s), 0.002);
  EXPECT_LT(k.strike_sd_s, 0.006);
  EXPECT_LT(k.toe_off_sd_s, 0.006);
  for (DomainTrial t : {DomainTrial::kRbds0041At35, DomainTrial::kRbds0041At45}) {
    ASSERT_TRUE(validate_domain_trial(t, &v)) << trial_name(t);
    EXPECT_GE(v.knee[0].r, 0.95);
    EXPECT_GE(v.cycles[0], 37);
    EXPECT_GT(v.contact_s, 0.18);
    EXPECT_LT(v.contact_s, 0.29);
  }
}

}  // namespace
}  // namespace stridecam::synth
