#include "app/analyze/analyze_options.hpp"

#include "app/cli/option_parser.hpp"

namespace stridecam {

Result<AnalyzeOptions> parse_analyze_options(int argc, char** argv) {
  const std::vector<cli::OptionSpec> specs = {
      {"out", true},         {"fps", true},    {"subject-height", true}, {"belt-speed", true},
      {"calibration", true}, {"facing", true}, {"background", true},     {"overlay", true},
  };
  auto parsed = cli::parse_options(argc, argv, specs);
  if (!parsed) return parsed.status();
  const cli::ParsedOptions& p = parsed.value();

  AnalyzeOptions o;
  if (p.positional.size() != 1) {
    return Status::error(StatusCode::kInvalidArgument,
                         p.positional.empty()
                             ? "no VIDEO given (usage: stridecam analyze VIDEO --out DIR)"
                             : "give exactly one VIDEO");
  }
  o.video_path = p.positional[0];
  if (!p.has("out") || p.get("out")->empty()) {
    return Status::error(StatusCode::kInvalidArgument, "no output directory given: add --out DIR");
  }
  o.out_dir = *p.get("out");
  if (auto v = p.get("fps")) {
    auto fps = cli::parse_number("fps", *v, 1, 2000, "frames per second");
    if (!fps) return fps.status();
    o.fps_override = fps.value();
  }
  if (auto v = p.get("subject-height")) {
    auto h = cli::parse_number("subject-height", *v, 0.8, 2.6, "metres");
    if (!h) return h.status();
    o.subject_height_m = h.value();
  }
  if (auto v = p.get("belt-speed")) {
    auto s = cli::parse_number("belt-speed", *v, 0.3, 12, "metres per second");
    if (!s) return s.status();
    o.belt_speed_mps = s.value();
  }
  if (auto v = p.get("facing")) {
    if (*v == "auto")
      o.facing = FacingChoice::kAuto;
    else if (*v == "left")
      o.facing = FacingChoice::kLeft;
    else if (*v == "right")
      o.facing = FacingChoice::kRight;
    else
      return Status::error(StatusCode::kInvalidArgument,
                           "--facing must be auto, left or right, not '%s'", v->c_str());
  }
  if (auto v = p.get("calibration")) o.calibration_path = *v;
  if (auto v = p.get("background")) o.background_path = *v;
  if (auto v = p.get("overlay")) o.overlay_path = *v;
  return o;
}

}  // namespace stridecam
