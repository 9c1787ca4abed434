// The randomised domain (issue 22): clips drawn from runners, bodies,
// clothing, scenes, cameras and encodings, each fully determined by its seed,
// and the two fixed sets drawn from it: `dev` (for tuning) and `holdout`
// (never used to choose a threshold or a design; only to report).
//
//   auto set = stridecam::synth::domain_set("holdout");
//   for (const DomainClip& c : set.value()) ensure_domain_clip(c, cache / c.name);
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "algo/core/status.hpp"
#include "tests/synth/generator.hpp"
#include "tests/synth/motion.hpp"

namespace stridecam::synth {

// A motion-capture trial of the shared data (Fukuchi, Fukuchi & Duarte 2017,
// PeerJ 5:e3298, CC BY 4.0).
enum class DomainTrial : std::uint8_t { kRbds001At35, kRbds0041At25, kRbds0041At35, kRbds0041At45 };
const char* trial_name(DomainTrial t);  // "rbds001-3.5", ...
// The trial's motion path under the shared data folder (data/ of STRIDECAM_SHARED_DIR).
std::filesystem::path trial_motion_path(DomainTrial t);

// Part of a domain clip's cache key with its seed: raise it with any change
// to what a seed renders, so cached sets are rendered again.
inline constexpr int kDomainGeneratorVersion = 1;

struct DomainClip {
  std::string name;  // "dev-03"
  DomainTrial trial = DomainTrial::kRbds001At35;
  ClipOptions options;
};

// One clip of the domain: everything drawn from `seed`; `slot` strides the
// categorical axes (encoding, scene kind, clothing, frame rate, size) so a
// set of 16 consecutive slots covers each of them.
ClipOptions draw_domain_clip(std::uint64_t seed, int slot, DomainTrial trial);

// "dev" or "holdout": 16 clips each.
Result<std::vector<DomainClip>> domain_set(std::string_view name);

// Renders the clip into dir unless dir already holds it (scene.json with the
// same seed and a summary.json), and packs it: the video as the camera
// delivered it (video.mp4 / video.avi, or lossless FFV1 video.mkv for raw
// clips), masks.mkv and shadows.mkv (FFV1 gray, lossless). Packed, a set
// takes a fraction of its y4m size.
Status ensure_domain_clip(const DomainClip& clip, const std::filesystem::path& dir,
                          bool* rendered = nullptr);
Status pack_domain_clip(const std::filesystem::path& dir);
// video.y4m (for MJPEG/H.264, the encoded file decoded) and masks.y4m, for
// the readers; remove_unpacked() deletes them again.
Status unpack_domain_clip(const std::filesystem::path& dir);
void remove_unpacked(const std::filesystem::path& dir);

// One frame from the middle of each clip, tiled, labelled, written as PNG.
Status write_set_contact_sheet(const std::vector<DomainClip>& set,
                               const std::filesystem::path& png);

// Applies options.look's stature and segment proportions to a prepared
// motion (segment angles unchanged), and puts the belt back under the soles.
void apply_body_shape(const DomainLook& look, Motion* motion);

// Encodes dir/video.y4m with ffmpeg (libx264 -preset medium, yuv420p, CRF
// 18/23/28, or MJPEG) into video.mp4 / video.avi, single-threaded so the bytes
// are reproducible, and replaces video.y4m by the decoded frames.
Status encode_clip_video(Encoding encoding, const std::filesystem::path& dir,
                         std::vector<std::string>* files);

// A trial's truth against the dataset's processed mean cycles at its speed
// (RBDS001processed.txt, *AngZ25/35/45: RBDS001's curves, so for RBDS0041 a
// different runner's, a plausibility check) and its events carried through
// the loop against the source's.
Status validate_prepared_motion(const Motion& motion, const std::filesystem::path& processed,
                                const std::string& speed_code, ValidationReport* report);
Status validate_domain_trial(DomainTrial trial, ValidationReport* report);

// The kinematic event detector of a trial without a force plate, run on a
// trial that has one, against it.
struct KinematicEventCheck {
  int force_plate_events = 0, matched = 0;       // within 60 ms, same side and kind
  double strike_mean_s = 0, toe_off_mean_s = 0;  // detected - force plate
  double strike_sd_s = 0, toe_off_sd_s = 0;
};
Status check_kinematic_events(DomainTrial trial, KinematicEventCheck* check);

}  // namespace stridecam::synth
