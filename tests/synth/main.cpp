// stridecam-synth: thin command line over the stridecam_synth library.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <string_view>

#include "tests/synth/domain.hpp"
#include "tests/synth/generator.hpp"

namespace synth = stridecam::synth;

namespace {

constexpr const char* kUsage = R"(usage: stridecam-synth --scenario NAME --out DIR [options]
       stridecam-synth --scenario list
       stridecam-synth --validate [--data DIR]
       stridecam-synth --scenario NAME --contact-sheet FILE.png [options]
       stridecam-synth --set dev|tune|tuneN|holdout --out DIR [--only CLIP] [--encoding NAME]
       stridecam-synth --set dev|tune|tuneN|holdout --contact-sheet FILE.png
       stridecam-synth --set dev|tune|tuneN|holdout --list

Renders a synthetic side-view treadmill video with exact truth from real
running kinematics (default: Fukuchi et al. 2017 RBDS001, PeerJ 5:e3298, CC BY 4.0).
DIR receives video.mp4 (or video.y4m), masks.y4m, angles.csv, events.csv,
summary.json (contract formats), joints.csv and scene.json.

  --scenario NAME     named scenario (see --scenario list); default nominal
  --out DIR           output directory (created)
  --seconds S         clip length including the empty lead-in
  --fps F             60..240 (kinematics are resampled, never frames repeated)
  --size WxH          320x240..1920x1080, even
  --facing left|right runner's facing direction (right shows the right side)
  --motion FILE       Fukuchi markers file or directory, 2D-trajectory .csv, or .bvh
  --data DIR          Fukuchi trial directory (default: env STRIDECAM_DATA_DIR or build's)
  --seed N            random seed (same seed and options: same bytes)
  --format mp4|y4m|both   video container (default mp4; y4m is uncompressed)
  --no-masks          do not write masks.y4m
  --contact-sheet PNG write 8 frames over one stride instead of a clip
  --export-motion CSV write the prepared 2D motion in the --motion CSV format
  --validate          print the truth-vs-dataset validation figures
  --set NAME          the randomised domain's fixed sets (README): renders each
                      clip into DIR/<clip> (cached by seed), or its contact sheet;
                      --encoding raw|mjpeg|h264-crf18|h264-crf23|h264-crf28 renders the
                      same clips (same seeds, same pictures) in that encoding instead
realism switches:
  --empty-seconds S   empty treadmill at the start (default 2)
  --noise SIGMA       sensor noise in grey levels (0 = off)
  --drift A           brightness drift amplitude (0 = off); --drift-period S
  --no-shadow --no-texture --palette normal|low-contrast --body full|simple
  --distortion K1,K2  radial lens distortion (e.g. -0.22,0.04 like a wide action camera)
  --runner-scale F    subject height / image height (default 0.62)
  --belt-speed MPS    override the motion's belt speed
)";

int usage_error(const char* what, const char* arg) {
  std::fprintf(stderr, "stridecam-synth: %s%s%s (see --help)\n", what, arg ? " " : "",
               arg ? arg : "");
  return 2;
}

void print_cycle(const char* name, const synth::CycleComparison& c) {
  std::printf(
      "  %-6s r = %.3f  peak truth %6.1f ref %6.1f (diff %+5.1f)  min truth %6.1f ref %6.1f"
      "  mean offset (dataset - truth) %+5.1f deg\n",
      name, c.r, c.peak_truth_deg, c.peak_ref_deg, c.peak_truth_deg - c.peak_ref_deg,
      c.min_truth_deg, c.min_ref_deg, c.mean_offset_deg);
}

int validate(const std::filesystem::path& data) {
  synth::ValidationReport v;
  const stridecam::Status s = synth::validate_trial(data, &v);
  if (!s) {
    std::fprintf(stderr, "stridecam-synth: %.*s\n", static_cast<int>(s.message().size()),
                 s.message().data());
    return 1;
  }
  std::printf(
      "Truth vs RBDS001processed.txt (3.5 m/s mean cycle), Fukuchi et al. 2017 PeerJ 5:e3298\n");
  for (int side = 0; side < 2; ++side) {
    std::printf(" %s side, %d gait cycles from force-plate foot strikes:\n",
                side ? "left" : "right", v.cycles[side]);
    print_cycle("knee", v.knee[side]);
    print_cycle("hip", v.hip[side]);
    print_cycle("ankle", v.ankle[side]);
  }
  std::printf(
      " zero conventions: pelvis ASIS-PSIS tilt %.1f deg anterior (the dataset's hip is thigh vs "
      "pelvis),\n"
      "   synthesised trunk lean %.1f deg (the contract's hip is thigh + trunk);\n"
      "   standing (static trial) contract ankle %.1f deg (the dataset's ankle is 0 standing)\n",
      v.pelvic_tilt_deg, v.trunk_lean_deg, v.standing_ankle_deg);
  std::printf(
      " force plate: contact %.4f s, flight %.4f s, step frequency %.3f /s, stride frequency %.3f "
      "Hz\n",
      v.contact_s, v.flight_s, v.step_frequency_hz, v.stride_frequency_hz);
  std::printf(" looped truth: contact %.4f s, flight %.4f s, max event time error %.6f s\n",
              v.clip_contact_s, v.clip_flight_s, v.max_event_error_s);
  std::printf(" belt speed %.3f m/s (dataset), %.3f m/s from the stance foot's velocity\n",
              v.belt_speed_mps, v.belt_speed_stance_mps);
  std::printf(" README: ~0.233 s contact, ~0.116 s flight, ~2.86 steps/s, 3.5 m/s\n");
  std::printf(
      "Domain trials vs RBDS001processed.txt at their speed (RBDS0041 is another runner: a "
      "plausibility check)\n");
  for (synth::DomainTrial t :
       {synth::DomainTrial::kRbds001At35, synth::DomainTrial::kRbds0041At25,
        synth::DomainTrial::kRbds0041At35, synth::DomainTrial::kRbds0041At45}) {
    const stridecam::Status d = synth::validate_domain_trial(t, &v);
    if (!d) {
      std::printf(" %s: %.*s\n", synth::trial_name(t), static_cast<int>(d.message().size()),
                  d.message().data());
      continue;
    }
    std::printf(
        " %-13s knee r %.3f/%.3f (peak %.1f/%.1f vs %.1f/%.1f deg), hip r %.3f/%.3f, ankle r "
        "%.3f/%.3f, cycles %d/%d, contact %.4f s, flight %.4f s, looped events max error %.6f s\n",
        synth::trial_name(t), v.knee[0].r, v.knee[1].r, v.knee[0].peak_truth_deg,
        v.knee[1].peak_truth_deg, v.knee[0].peak_ref_deg, v.knee[1].peak_ref_deg, v.hip[0].r,
        v.hip[1].r, v.ankle[0].r, v.ankle[1].r, v.cycles[0], v.cycles[1], v.contact_s, v.flight_s,
        v.max_event_error_s);
  }
  synth::KinematicEventCheck k;
  if (synth::check_kinematic_events(synth::DomainTrial::kRbds0041At25, &k))
    std::printf(
        " RBDS0041 2.5 m/s, the 3.5/4.5 m/s event detector vs the force plate: %d/%d matched, "
        "strikes %+.1f ms (sd %.1f), toe-offs %+.1f ms (sd %.1f)\n",
        k.matched, k.force_plate_events, 1e3 * k.strike_mean_s, 1e3 * k.strike_sd_s,
        1e3 * k.toe_off_mean_s, 1e3 * k.toe_off_sd_s);
  return 0;
}

int run_set(int argc, char** argv) {
  std::string name, only, encoding;
  std::filesystem::path out, sheet;
  bool list = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    const char* v = i + 1 < argc ? argv[i + 1] : nullptr;
    if (a == "--list") {
      list = true;
      continue;
    }
    if (!v) return usage_error("missing value for", argv[i]);
    ++i;
    if (a == "--set")
      name = v;
    else if (a == "--out")
      out = v;
    else if (a == "--only")
      only = v;
    else if (a == "--encoding")
      encoding = v;
    else if (a == "--contact-sheet")
      sheet = v;
    else
      return usage_error("unknown option with --set:", argv[i - 1]);
  }
  auto set = synth::domain_set(name);
  if (!set) return usage_error("unknown set", name.c_str());
  if (!encoding.empty()) {
    const synth::Encoding all[] = {synth::Encoding::kRaw, synth::Encoding::kMjpeg,
                                   synth::Encoding::kH264Crf18, synth::Encoding::kH264Crf23,
                                   synth::Encoding::kH264Crf28};
    const synth::Encoding* e = std::find_if(std::begin(all), std::end(all), [&](synth::Encoding x) {
      return encoding == synth::encoding_name(x);
    });
    if (e == std::end(all)) return usage_error("unknown encoding", encoding.c_str());
    for (synth::DomainClip& c : set.value())
      c.options.look.encoding = *e;
  }
  if (list) {
    for (const synth::DomainClip& c : set.value()) {
      const synth::ClipOptions& o = c.options;
      std::printf("%s seed %llu %s %dx%d %.0f fps %.1f s %s %s %s facing %s\n", c.name.c_str(),
                  static_cast<unsigned long long>(o.seed), synth::trial_name(c.trial), o.width,
                  o.height, o.fps, o.seconds, synth::encoding_name(o.look.encoding),
                  o.look.scene_kind.c_str(), o.look.body_kind.c_str(),
                  o.facing == synth::Facing::kRight ? "right" : "left");
    }
    return 0;
  }
  stridecam::Status s = stridecam::Status::ok();
  if (!sheet.empty()) {
    s = synth::write_set_contact_sheet(set.value(), sheet);
  } else {
    if (out.empty()) return usage_error("--out DIR is required", nullptr);
    for (const synth::DomainClip& c : set.value()) {
      if (!only.empty() && c.name != only) continue;
      const auto start = std::chrono::steady_clock::now();
      bool rendered = false;
      s = synth::ensure_domain_clip(c, out / c.name, &rendered);
      if (!s) break;
      std::fprintf(stderr, "stridecam-synth: %s: %s in %.1f s\n", c.name.c_str(),
                   rendered ? "rendered" : "cached (or packed)",
                   std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    }
  }
  if (!s) {
    std::fprintf(stderr, "stridecam-synth: %.*s\n", static_cast<int>(s.message().size()),
                 s.message().data());
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--set") == 0) return run_set(argc, argv);
  std::string scenario = "nominal";
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], "--scenario") == 0) scenario = argv[i + 1];
  for (int i = 1; i < argc; ++i)
    if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
      std::fputs(kUsage, stdout);
      return 0;
    }
  if (scenario == "list") {
    for (const synth::Scenario& s : synth::scenarios())
      std::printf("%-15s %s\n", s.name, s.description);
    return 0;
  }
  auto found = synth::scenario_by_name(scenario);
  if (!found) return usage_error("unknown scenario", scenario.c_str());
  synth::ClipOptions o = found.value();
  std::filesystem::path out, sheet, export_csv;
  bool do_validate = false;
  for (int i = 1; i < argc; ++i) {
    const int opt = i;
    const std::string_view a = argv[i];
    const auto value = [&]() -> const char* { return i + 1 < argc ? argv[++i] : nullptr; };
    const auto number = [&](double* v) {
      const char* s = value();
      char* end = nullptr;
      if (s) *v = std::strtod(s, &end);
      return s && end && *end == '\0';
    };
    bool ok = true;
    if (a == "--scenario") {
      value();
    } else if (a == "--out") {
      const char* v = value();
      ok = v != nullptr;
      if (ok) out = v;
    } else if (a == "--seconds") {
      ok = number(&o.seconds);
    } else if (a == "--fps") {
      ok = number(&o.fps);
    } else if (a == "--empty-seconds") {
      ok = number(&o.empty_s);
    } else if (a == "--noise") {
      ok = number(&o.noise_sigma);
    } else if (a == "--drift") {
      ok = number(&o.drift_amplitude);
    } else if (a == "--drift-period") {
      ok = number(&o.drift_period_s);
    } else if (a == "--runner-scale") {
      ok = number(&o.runner_scale);
    } else if (a == "--belt-speed") {
      ok = number(&o.belt_speed_mps);
    } else if (a == "--seed") {
      double s = 0;
      ok = number(&s) && s >= 0;
      o.seed = static_cast<std::uint64_t>(s);
    } else if (a == "--size") {
      const char* v = value();
      ok = v && std::sscanf(v, "%dx%d", &o.width, &o.height) == 2;
    } else if (a == "--distortion") {
      const char* v = value();
      ok = v && std::sscanf(v, "%lf,%lf", &o.k1, &o.k2) >= 1;
    } else if (a == "--facing") {
      const char* v = value();
      ok = v && (std::strcmp(v, "left") == 0 || std::strcmp(v, "right") == 0);
      if (ok) o.facing = std::strcmp(v, "left") == 0 ? synth::Facing::kLeft : synth::Facing::kRight;
    } else if (a == "--format") {
      const char* v = value();
      ok = v && (!std::strcmp(v, "mp4") || !std::strcmp(v, "y4m") || !std::strcmp(v, "both"));
      if (ok)
        o.format = !std::strcmp(v, "mp4")   ? synth::VideoFormat::kMp4
                   : !std::strcmp(v, "y4m") ? synth::VideoFormat::kY4m
                                            : synth::VideoFormat::kBoth;
    } else if (a == "--palette") {
      const char* v = value();
      ok = v && (!std::strcmp(v, "normal") || !std::strcmp(v, "low-contrast"));
      if (ok)
        o.palette =
            !std::strcmp(v, "normal") ? synth::Palette::kNormal : synth::Palette::kLowContrast;
    } else if (a == "--body") {
      const char* v = value();
      ok = v && (!std::strcmp(v, "full") || !std::strcmp(v, "simple"));
      if (ok)
        o.body = !std::strcmp(v, "full") ? synth::BodyStyle::kFull : synth::BodyStyle::kSimple;
    } else if (a == "--motion" || a == "--data" || a == "--contact-sheet" ||
               a == "--export-motion") {
      const char* v = value();
      ok = v != nullptr;
      if (ok)
        (a == "--motion"          ? o.motion
         : a == "--data"          ? o.data_dir
         : a == "--contact-sheet" ? sheet
                                  : export_csv) = v;
    } else if (a == "--no-masks") {
      o.write_masks = false;
    } else if (a == "--no-shadow") {
      o.shadow = false;
    } else if (a == "--no-texture") {
      o.textured_background = false;
    } else if (a == "--validate") {
      do_validate = true;
    } else {
      return usage_error("unknown option", argv[i]);
    }
    if (!ok) return usage_error("missing or bad value for", argv[opt]);
  }
  if (do_validate) return validate(o.data_dir.empty() ? synth::default_data_dir() : o.data_dir);
  stridecam::Status s = synth::validate_options(o);
  if (s && !export_csv.empty()) s = synth::export_motion_csv(o, export_csv);
  if (s && !sheet.empty()) s = synth::write_contact_sheet(o, sheet);
  if (s && sheet.empty() && export_csv.empty()) {
    if (out.empty()) return usage_error("--out DIR is required", nullptr);
    synth::ClipReport rep;
    s = synth::generate_clip(o, out, &rep);
    if (s)
      std::fprintf(stderr,
                   "stridecam-synth: %s: %d frames (%d with the runner), %d events, %.1f s\n",
                   o.scenario.c_str(), rep.frames, rep.valid_frames, rep.events, rep.render_s);
  }
  if (!s) {
    std::fprintf(stderr, "stridecam-synth: %.*s\n", static_cast<int>(s.message().size()),
                 s.message().data());
    return 1;
  }
  return 0;
}
