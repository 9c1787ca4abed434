// Everything the segmenter can be told, in the units a person thinks in. The
// segmenter turns these into fixed-point parameters once, in configure().
#pragma once

#include <cstdint>

namespace stridecam {

// A rectangle in fractions of the frame (0..1), so one setting fits every
// processing size. The default is the whole frame.
struct RoiFractions {
  float left = 0.0F;
  float top = 0.0F;
  float right = 1.0F;
  float bottom = 1.0F;
};

struct SegmenterConfig {
  // Processing size: the camera's luma is reduced to this width; height 0 keeps
  // the input's aspect ratio (640x360 -> 320x180, 640x480 -> 320x240).
  int processing_width = 320;
  int processing_height = 0;

  // Times below are in seconds of video at this frame rate.
  float frame_rate_hz = 120.0F;

  // Learning phase: the first learning_s of the empty treadmill build the
  // model (learning_frames > 0 overrides it with a frame count).
  float learning_s = 1.0F;
  int learning_frames = 0;
  // During learning, a frame counts as "moving" when more than this fraction of
  // its pixels changed by more than presence_change_luma since the previous
  // frame; when more than presence_moving_frames_fraction of the learning frames
  // move, someone is in view and the background cannot be learned.
  float presence_moving_pixels_fraction = 0.004F;
  int presence_change_luma = 24;
  float presence_moving_frames_fraction = 0.25F;

  // The model sees the reduced luma smoothed by a 3x3 binomial: noise drops
  // to 0.375 of itself, so a grey shirt a few levels off a grey wall shows.
  bool smooth_input = true;

  // Mixture model (two Gaussians per pixel on luma).
  float match_sigmas = 2.5F;  // a pixel matches a component within this many sigmas
  // Floor (after smoothing): camera noise, compression. With 2.5 sigmas it
  // makes a 2-level difference foreground: the few background pixels that
  // pass are single specks, which the neighbourhood vote removes.
  float min_sigma_luma = 0.8F;
  float max_sigma_luma = 15.0F;  // ceiling: keeps a busy pixel from matching everything
  float new_component_sigma_luma = 10.0F;
  float new_component_weight = 0.05F;
  float secondary_background_weight = 0.3F;  // a second component this heavy is background too
  // Means and variances follow the scene (lighting) with this time constant;
  // a new steady value away from the runner (a moved object) becomes
  // background after about absorption_time_s. Both round to rates 2^-n per frame.
  float adaptation_time_s = 1.0F;
  float absorption_time_s = 4.0F;

  // Global brightness: each frame is scaled back to the brightness the
  // background was learned at (estimated on background pixels), so light
  // that changes while the runner covers the same pixels for minutes leaves
  // the model under the runner valid.
  bool compensate_brightness = true;

  // Encoder noise (algo/segment/noise_floor.hpp): a luma difference below
  // noise_floor_per_level x its 16 x 16 block's 98th percentile of the
  // differences from the background (measured away from the runner) is
  // noise. 0 turns it off. 2 (dev set: F1 median 0.910, worst 0.807) over
  // 3 (0.907, 0.789).
  float noise_floor_per_level = 2.0F;
  float noise_floor_max_luma = 20.0F;  // the floor's cap, luma levels

  // Colour (algo/segment/chroma_model.hpp), when frames bring chroma: a pixel
  // whose |dCb| + |dCr| from the background exceeds chroma_match_sigmas x
  // its learnt spread, chroma_min_limit levels, and chroma_noise_floor_per_level
  // x its block's encoder noise is runner, whatever its luma says.
  bool use_chroma = true;
  float chroma_min_limit = 8.0F;
  float chroma_match_sigmas = 3.0F;
  float chroma_noise_floor_per_level = 6.0F;
  float chroma_noise_floor_max = 20.0F;  // the floor's cap, |dCb| + |dCr| levels

  // Shadows: a pixel darker than the background by a ratio in [min, max] (luma
  // only) is a shadow, which is background.
  bool suppress_shadows = true;
  // A luma-only test cannot tell a shadow from skin or a grey shirt darker
  // than the wall, so by default it applies only where the runner's shadow
  // falls: on the belt, in the rows from shadow_band_above_fraction of the
  // runner's height above the floor line (the lowest the feet reach) to
  // shadow_band_below_fraction below it. The feet themselves stay out of it.
  bool shadows_only_near_feet = true;
  float shadow_band_above_fraction = 0.03F;
  float shadow_band_below_fraction = 0.10F;
  // The upper ratio takes in the shadow's soft rim, which is only a few
  // levels darker than the belt.
  float shadow_ratio_min = 0.55F;
  float shadow_ratio_max = 0.95F;
  // Just above the band, where the deck meets the wall, only the shadow's
  // soft rim falls: the rows shadow_rim_above_fraction of the runner's height
  // above the band take a pixel for shadow only from shadow_rim_ratio_min up.
  // A darker pixel there is the shoe's sole, which the full band's range
  // would erase with its shadow. The texture cue is two-sided in these rows
  // (two_sided_texture_cue_row_neon): a landing sole must not pull the deck's edge
  // below it into the silhouette.
  float shadow_rim_above_fraction = 0.03F;
  float shadow_rim_ratio_min = 0.85F;

  // Texture: where the learned background has grain or edges (a gradient
  // response) well above 1.5 times the frame's, something plain covers it, such as a grey
  // shirt in front of a grey wall whose luma alone matches. Tested near the
  // runner only (its last box grown by texture_margin_px) and outside
  // the shadow band, since a shadow dims texture too.
  // The drop needed is at least texture_min_drop, and at least the drop that
  // noise alone gives more than texture_noise_fraction of the pixels of the
  // last learning frame (so a noisy camera does not see texture everywhere).
  bool texture_cue = true;
  int texture_min_drop = 2;  // luma steps of |dx| + |dy| (central differences), >= 1
  float texture_noise_fraction = 0.10F;
  int texture_margin_px = 4;
  // Smoothing and partly covered edge pixels spread a contrasty runner by a
  // pixel: a foreground pixel that differs from the background by less than
  // half as much as the most different pixel of its 3x3 neighbourhood is
  // such a fringe and is dropped. Unlike an erosion, this leaves faint
  // regions (where there is no fringe) whole.
  bool reject_fringe = true;
  // The fringe's share of the neighbourhood's largest contrast, in sixteenths
  // (8: half). Colour, blurrier than luma (4:2:0, the camera's and the
  // encoder's filters), bleeds further onto the background: dev F1 median
  // with 8 / 12 / 16 sixteenths 0.938 / 0.943 / 0.916 (luma's at 10: 0.940).
  int fringe_ratio_sixteenths = 8;
  int colour_fringe_ratio_sixteenths = 12;

  // Clean-up on the bit-packed mask: a pixel is kept when at least
  // min_neighbours_set of its 3x3 neighbourhood (itself included) are
  // foreground (5 = majority: removes specks, fills one-pixel gaps, keeps
  // straight edges), then a closing by a square of this radius joins the
  // pieces a faint part breaks into.
  int min_neighbours_set = 5;
  int close_radius_px = 1;
  // Holes enclosed by the runner up to this fraction of the runner's area are filled.
  float max_hole_fraction = 0.05F;
  // The runner's blob must cover at least this fraction of the frame.
  float min_runner_area_fraction = 0.002F;
  // Other blobs join the runner when at least this fraction of its area and
  // within join_margin_fraction of its box (a hand or foot cut off by a gap).
  float min_part_area_fraction = 0.015F;  // dev set: 0.015 F1 worst 0.858, 0.01 0.849, 0.005 0.810
  float join_margin_fraction = 0.35F;
  // Blobs of at least this fraction of its area also join where they meet
  // the zone the runner was held in, and are bridged to it across a gap of
  // at most max_bridge_fraction of the zone's height (bridge_part): loose
  // shorts of the wall's grey cut the legs off the trunk by more than the
  // reach. tune11-14 (240 fps, CRF 28): F1 0.54 -> 0.80, `analyze` tracked
  // 354 -> 574 frames (1 -> 5 strides); bridging 0.2 / 0.4 of the zone 0.73 /
  // 0.83. Bridging the parts joined by reach too cost tune-02 0.07 and
  // tune9-14's analysis 11 of 27 strides. 0 turns it off.
  float min_held_part_area_fraction = 0.15F;
  float max_bridge_fraction = 0.3F;

  // Region of interest: blobs are searched inside `roi` only. With auto_roi
  // the search also narrows to the runner's previous box grown by
  // auto_roi_margin_fraction of its larger side on each side, so the treadmill
  // console, rails and passers-by away from the runner never join the silhouette.
  RoiFractions roi;
  bool auto_roi = true;
  float auto_roi_margin_fraction = 0.5F;

  // Selective update: the model never learns inside the runner's box grown
  // by frozen_margin_px; in a further protect_margin_px around it, it learns
  // only where it already sees background (lighting), never new foreground.
  int frozen_margin_px = 2;
  int protect_margin_px = 6;
};

}  // namespace stridecam
