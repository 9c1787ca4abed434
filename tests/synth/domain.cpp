#include "tests/synth/domain.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/core.hpp>

namespace stridecam::synth {

const char* encoding_name(Encoding e) {
  switch (e) {
    case Encoding::kRaw:
      return "raw";
    case Encoding::kMjpeg:
      return "mjpeg";
    case Encoding::kH264Crf18:
      return "h264-crf18";
    case Encoding::kH264Crf23:
      return "h264-crf23";
    case Encoding::kH264Crf28:
      return "h264-crf28";
  }
  return "?";
}

const char* trial_name(DomainTrial t) {
  switch (t) {
    case DomainTrial::kRbds001At35:
      return "rbds001-3.5";
    case DomainTrial::kRbds0041At25:
      return "rbds0041-2.5";
    case DomainTrial::kRbds0041At35:
      return "rbds0041-3.5";
    case DomainTrial::kRbds0041At45:
      return "rbds0041-4.5";
  }
  return "?";
}

std::filesystem::path trial_motion_path(DomainTrial t) {
  const std::filesystem::path data = default_data_dir().parent_path();
  switch (t) {
    case DomainTrial::kRbds001At35:
      return data / "fukuchi-rbds001";
    case DomainTrial::kRbds0041At25:
      return data / "fukuchi-rbds0041" / "RBDS0041runT252.txt";
    case DomainTrial::kRbds0041At35:
      return data / "fukuchi-rbds0041" / "RBDS0041runT352.txt";
    case DomainTrial::kRbds0041At45:
      return data / "fukuchi-rbds0041" / "RBDS0041runT452.txt";
  }
  return {};
}

namespace {

double luma(const Bgr& c) {
  return 0.114 * c[0] + 0.587 * c[1] + 0.299 * c[2];
}

Bgr random_colour(cv::RNG& rng, double lo, double hi) {
  return {rng.uniform(lo, hi), rng.uniform(lo, hi), rng.uniform(lo, hi)};
}

// A random hue whose luma equals `target`'s (what a luma-only segmenter cannot separate).
Bgr with_luma_of(const Bgr& target, cv::RNG& rng) {
  Bgr c = random_colour(rng, 30, 230);
  const double k = luma(target) / std::max(1.0, luma(c));
  for (double& v : c)
    v = std::clamp(v * k, 0.0, 255.0);
  return c;
}

Bgr grey(double v, cv::RNG& rng, double tint) {
  return {v + rng.uniform(-tint, tint), v + rng.uniform(-tint, tint), v + rng.uniform(-tint, tint)};
}

constexpr Bgr kSkinTones[] = {{178, 200, 236}, {140, 172, 222}, {120, 155, 205},
                              {90, 125, 175},  {60, 90, 135},   {40, 58, 90}};
constexpr const char* kLegNames[] = {"short-shorts", "long-shorts", "loose-shorts", "tights"};

struct Size {
  int width, height;
};

}  // namespace

ClipOptions draw_domain_clip(std::uint64_t seed, int slot, DomainTrial trial) {
  cv::RNG rng(seed * 0x2545F4914F6CDD1DULL + 11);
  ClipOptions o;
  o.scenario = "domain";
  o.seed = seed;
  o.motion = trial_motion_path(trial);
  o.format = VideoFormat::kY4m;
  o.write_masks = true;
  o.empty_s = 2.0;  // the segmenter learns the empty treadmill
  o.seconds = rng.uniform(8.0, 14.0);
  if (slot % 8 == 5) o.seconds = rng.uniform(16.0, 20.0);
  o.phase_offset_s = rng.uniform(0.0, 1.0);
  o.facing = rng.uniform(0, 2) ? Facing::kLeft : Facing::kRight;
  // Frame rate and size strided by slot; big frames only at 60 fps and short.
  constexpr double kFps[] = {120.0, 60.0, 240.0};
  constexpr Size kSizes[] = {{640, 360}, {320, 240}, {960, 540},  {640, 480},
                             {800, 450}, {480, 270}, {1280, 720}, {640, 360}};
  o.fps = kFps[slot % 3];
  Size size = kSizes[(slot * 5) % 8];
  if (o.fps == 240.0) size = {slot % 2 ? 320 : 640, slot % 2 ? 240 : 360};
  if (slot % 16 == 15) size = {1920, 1080}, o.fps = 60.0;
  if (size.width >= 1280) o.fps = 60.0, o.seconds = std::min(o.seconds, 9.0);
  o.width = size.width;
  o.height = size.height;

  DomainLook& l = o.look;
  l.enabled = true;
  // Body.
  l.stature_m = rng.uniform(1.50, 2.00);
  for (double& k : l.segment_scale)
    k = rng.uniform(0.92, 1.08);
  l.limb_width = rng.uniform(0.75, 1.25);
  l.torso_width = rng.uniform(0.75, 1.25);
  l.legs = static_cast<LegWear>(slot % 4);
  l.top = static_cast<TopWear>((slot / 2 + slot) % 4);
  l.hair = static_cast<HairStyle>(rng.uniform(0, 3));
  l.skin = kSkinTones[rng.uniform(0, 6)];
  l.hair_color = rng.uniform(0, 3) ? grey(rng.uniform(15.0, 70.0), rng, 8)
                                   : Bgr{rng.uniform(40.0, 120.0), rng.uniform(90.0, 170.0),
                                         rng.uniform(140.0, 220.0)};
  l.far_shade = rng.uniform(0.6, 1.0);
  // Scene.
  l.scene = (slot / 4 + slot) % 2 ? SceneKind::kGym : SceneKind::kPlainWall;
  l.wall = grey(rng.uniform(60.0, 225.0), rng, 25);
  l.floor = grey(rng.uniform(50.0, 160.0), rng, 15);
  l.deck = grey(rng.uniform(35.0, 120.0), rng, 6);
  l.belt = grey(rng.uniform(18.0, 80.0), rng, 4);
  // Clothing: wide palettes, and every third clip clothes with the luma of what is behind them.
  l.shirt = random_colour(rng, 10, 245);
  l.shorts = random_colour(rng, 10, 200);
  if (slot % 3 == 2) {
    l.shirt = with_luma_of(l.wall, rng);
    l.shorts = rng.uniform(0, 2) ? with_luma_of(l.wall, rng) : with_luma_of(l.deck, rng);
  }
  const int shoe = rng.uniform(0, 3);
  l.shoe = shoe == 0 ? grey(rng.uniform(215.0, 245.0), rng, 5)
           : shoe == 1
               ? grey(rng.uniform(20.0, 60.0), rng, 5)
               : Bgr{rng.uniform(0.0, 80.0), rng.uniform(120.0, 255.0), rng.uniform(150.0, 255.0)};
  l.contact_shadow = rng.uniform(0.0, 0.5);
  l.shadow_softness = rng.uniform(0.5, 2.5);
  o.shadow = true;
  o.textured_background = true;
  o.drift_amplitude = rng.uniform(0.0, 0.15);
  o.drift_period_s = rng.uniform(8.0, 40.0);
  if (rng.uniform(0, 2)) {
    l.flicker_amplitude = rng.uniform(0.01, 0.08);
    l.flicker_hz = rng.uniform(0, 2) ? 100.0 : 120.0;
  }
  // Camera.
  l.belt_y_fraction = rng.uniform(0.76, 0.92);
  o.runner_scale = std::min(rng.uniform(0.40, 0.85), l.belt_y_fraction - 0.04);
  const double ppm = o.runner_scale * o.height / l.stature_m;
  const double room = std::max(0.0, 0.5 - (1.0 * ppm + 4.0) / o.width);  // 1 m either side
  l.offset_x_fraction = rng.uniform(-1.0, 1.0) * std::min(0.12, room);
  l.tilt_deg = rng.uniform(-6.0, 6.0);
  l.far_depth_m = rng.uniform(0.25, 0.35);
  const double fov_rad = rng.uniform(45.0, 75.0) * M_PI / 180.0;
  l.camera_distance_m = 0.5 * (o.width / ppm) / std::tan(0.5 * fov_rad);
  l.exposure_s = std::exp(rng.uniform(std::log(1.0 / 1000.0), std::log(1.0 / 120.0)));
  o.noise_sigma = rng.uniform(0.5, 4.0);
  l.white_balance = {rng.uniform(0.9, 1.1), rng.uniform(0.95, 1.05), rng.uniform(0.9, 1.1)};
  l.gain = rng.uniform(0.85, 1.15);
  if (slot % 4 == 3) {
    o.k1 = -rng.uniform(0.05, 0.25);
    o.k2 = rng.uniform(0.0, 0.05);
  }
  l.encoding = static_cast<Encoding>(slot % 5);
  l.body_kind = kLegNames[static_cast<int>(l.legs)];
  l.scene_kind = l.scene == SceneKind::kGym ? "gym" : "plain";
  return o;
}

namespace {

// The tuning draw a set's name asks for: "tune" is draw 1, "tune2" ...
// "tune99" draws 2 to 99; any other name 0.
int tune_draw(std::string_view name) {
  if (name == "tune") return 1;
  if (name.size() < 5 || name.size() > 6 || name.substr(0, 4) != "tune") return 0;
  int n = 0;
  for (const char c : name.substr(4)) {
    if (c < '0' || c > '9') return 0;
    n = n * 10 + (c - '0');
  }
  return n >= 2 && name[4] != '0' ? n : 0;
}

}  // namespace

Result<std::vector<DomainClip>> domain_set(std::string_view name) {
  const std::vector<DomainTrial> dev_trials = {
      DomainTrial::kRbds001At35, DomainTrial::kRbds0041At25, DomainTrial::kRbds0041At45};
  std::uint64_t base = 0;
  std::vector<DomainTrial> trials;
  if (name == "dev") {
    base = 22001;
    trials = dev_trials;
  } else if (const int draw = tune_draw(name); draw > 0) {
    // More clips like dev's (its trials, other seeds): for a failure that dev
    // shows too rarely to tune on (tune2 ... tune99: further draws, when tune
    // shows it too rarely as well). Tuning data, like dev.
    base = 22500 + static_cast<std::uint64_t>(draw);
    trials = dev_trials;
  } else if (name == "holdout") {
    base = 22901;
    trials = {DomainTrial::kRbds0041At35};
  } else {
    return Status::error(StatusCode::kNotFound,
                         "no set named '%.*s' (dev, tune, tune2 ... tune99 or holdout)",
                         static_cast<int>(name.size()), name.data());
  }
  std::vector<DomainClip> set;
  for (int slot = 0; slot < 16; ++slot) {
    DomainClip c;
    char label[32];
    std::snprintf(label, sizeof label, "%.*s-%02d", static_cast<int>(name.size()), name.data(),
                  slot);
    c.name = label;
    c.trial = trials[static_cast<std::size_t>(slot) % trials.size()];
    c.options = draw_domain_clip(base * 1000 + static_cast<std::uint64_t>(slot), slot, c.trial);
    c.options.scenario = c.name;
    set.push_back(std::move(c));
  }
  return set;
}

void apply_body_shape(const DomainLook& l, Motion* m) {
  const double k = l.stature_m > 0 ? l.stature_m / m->subject_height_m : 1.0;
  const auto& f = l.segment_scale;
  std::vector<double> lows;
  for (PointSet& p : m->frames) {
    const PointSet q = p;  // the original pose
    for (auto& v : p)
      v *= k;
    const Eigen::Vector2d hip_mid = 0.5 * (p[kRHip] + p[kLHip]);
    for (Side s : {kRight, kLeft}) {
      const auto at = [&](int off) { return leg_point(s, off); };
      p[at(kKneeOff)] = p[at(kHipOff)] + k * f[kThighScale] * (q[at(kKneeOff)] - q[at(kHipOff)]);
      p[at(kAnkleOff)] =
          p[at(kKneeOff)] + k * f[kShankScale] * (q[at(kAnkleOff)] - q[at(kKneeOff)]);
      for (int off : {kHeelOff, kToeOff})
        p[at(off)] = p[at(kAnkleOff)] + k * f[kFootScale] * (q[at(off)] - q[at(kAnkleOff)]);
      lows.push_back(std::min(p[at(kHeelOff)].y(), p[at(kToeOff)].y()));
    }
    const Eigen::Vector2d q_mid = 0.5 * (q[kRHip] + q[kLHip]);
    const double t = f[kTrunkScale], a = f[kArmScale];
    p[kLumbosacral] = hip_mid + k * t * (q[kLumbosacral] - q_mid);
    p[kNeck] = hip_mid + k * t * (q[kNeck] - q_mid);
    p[kHead] = p[kNeck] + k * t * (q[kHead] - q[kNeck]);
    for (int sh : {kRShoulder, kLShoulder}) {
      p[sh] = hip_mid + k * t * (q[sh] - q_mid);
      p[sh + 1] = p[sh] + k * a * (q[sh + 1] - q[sh]);
      p[sh + 2] = p[sh + 1] + k * a * (q[sh + 2] - q[sh + 1]);
    }
  }
  // The belt back at the soles' lowest points (3rd percentile, as prepare_motion()).
  const std::size_t n = static_cast<std::size_t>(0.03 * static_cast<double>(lows.size() - 1));
  std::nth_element(lows.begin(), lows.begin() + static_cast<std::ptrdiff_t>(n), lows.end());
  const double ground = lows[n];
  for (PointSet& p : m->frames)
    for (auto& v : p)
      v.y() -= ground;
  m->belt_speed_mps *= k;  // the same timing at a scaled size
  m->subject_height_m *= k;
}

Status validate_domain_trial(DomainTrial t, ValidationReport* rep) {
  Motion m;
  STRIDECAM_RETURN_IF_ERROR(load_motion(trial_motion_path(t), &m));
  STRIDECAM_RETURN_IF_ERROR(prepare_motion(&m));
  char code[8];
  std::snprintf(code, sizeof code, "%.0f", 10.0 * m.belt_speed_mps);
  return validate_prepared_motion(
      m, default_data_dir().parent_path() / "fukuchi-rbds001" / "RBDS001processed.txt", code, rep);
}

Status check_kinematic_events(DomainTrial t, KinematicEventCheck* c) {
  *c = KinematicEventCheck{};
  Motion plate;
  STRIDECAM_RETURN_IF_ERROR(load_motion(trial_motion_path(t), &plate));
  STRIDECAM_RETURN_IF_ERROR(prepare_motion(&plate));
  if (!plate.events_from_force_plate)
    return Status::error(StatusCode::kInvalidArgument, "%s has no force plate", trial_name(t));
  Motion detected = plate;
  detected.events.clear();
  detected.events_from_force_plate = false;
  STRIDECAM_RETURN_IF_ERROR(prepare_motion(&detected));  // prepared already: detects only
  double sum[2] = {0, 0}, sum2[2] = {0, 0};
  int n[2] = {0, 0};
  for (const GaitEvent& e : plate.events) {
    ++c->force_plate_events;
    double best = 1e9;
    for (const GaitEvent& d : detected.events)
      if (d.side == e.side && d.foot_strike == e.foot_strike &&
          std::fabs(d.time_s - e.time_s) < std::fabs(best))
        best = d.time_s - e.time_s;
    if (std::fabs(best) > 0.06) continue;
    const int k = e.foot_strike ? 0 : 1;
    sum[k] += best, sum2[k] += best * best, ++n[k], ++c->matched;
  }
  const auto mean = [&](int k) { return n[k] ? sum[k] / n[k] : 0.0; };
  const auto sd = [&](int k) {
    return n[k] ? std::sqrt(std::max(0.0, sum2[k] / n[k] - mean(k) * mean(k))) : 0.0;
  };
  c->strike_mean_s = mean(0), c->strike_sd_s = sd(0);
  c->toe_off_mean_s = mean(1), c->toe_off_sd_s = sd(1);
  return Status::ok();
}

}  // namespace stridecam::synth
