// The randomised domain's appearance of one clip: body, clothing, scene,
// camera and encoding. `enabled = false` (every named scenario) leaves the
// generator's fixed look untouched, byte for byte; domain.cpp draws these
// from a seed.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace stridecam::synth {

using Bgr = std::array<double, 3>;

enum class LegWear : std::uint8_t { kShortShorts, kLongShorts, kLooseShorts, kTights };
enum class TopWear : std::uint8_t { kShortSleeves, kLongSleeves, kSleeveless, kTankTop };
enum class HairStyle : std::uint8_t { kShort, kLong, kBald };
enum class SceneKind : std::uint8_t { kPlainWall, kGym };
enum class Encoding : std::uint8_t { kRaw, kMjpeg, kH264Crf18, kH264Crf23, kH264Crf28 };

const char* encoding_name(Encoding e);  // "raw", "mjpeg", "h264-crf18", ...

enum SegmentScale : int { kThighScale, kShankScale, kFootScale, kTrunkScale, kArmScale, kScales };

struct DomainLook {
  bool enabled = false;
  // Body: stature (0: the motion's own) and per-segment length factors.
  double stature_m = 0.0;
  std::array<double, kScales> segment_scale{1, 1, 1, 1, 1};
  double limb_width = 1.0, torso_width = 1.0;  // drawing widths, relative
  LegWear legs = LegWear::kShortShorts;
  TopWear top = TopWear::kShortSleeves;
  HairStyle hair = HairStyle::kShort;
  Bgr shirt{}, shorts{}, skin{}, hair_color{}, shoe{};
  double far_shade = 0.68;  // far-side limbs' brightness factor
  // Scene.
  SceneKind scene = SceneKind::kPlainWall;
  Bgr wall{}, floor{}, deck{}, belt{};
  double contact_shadow = 0.45;    // darkening at the shadow's centre, 0..0.5
  double shadow_softness = 1.0;    // blur relative to the default
  double flicker_amplitude = 0.0;  // relative, before the exposure averages it
  double flicker_hz = 100.0;       // twice the mains frequency
  // Camera.
  double tilt_deg = 0.0;
  double belt_y_fraction = 0.84;   // image row of the belt / height (camera height)
  double offset_x_fraction = 0.0;  // runner off-centre, of the width
  double far_depth_m = 0.0;        // far limbs this much further away (0: orthographic)
  double camera_distance_m = 0.0;  // for the far-limb perspective
  double exposure_s = 0.0;         // 0: instantaneous (no motion blur)
  Bgr white_balance{1, 1, 1};
  double gain = 1.0;
  Encoding encoding = Encoding::kRaw;
  // Labels for the benchmarks' per-axis breakdown.
  std::string body_kind, scene_kind;
};

}  // namespace stridecam::synth
