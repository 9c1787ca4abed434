// The runner's silhouette from the camera's frames (luma, and its 4:2:0
// colour when the source has it), frame by frame: reduce to the processing
// size, classify against the background mixture and the colour model, drop
// the encoder's noise and the runner's shadow, clean up on bit-packed masks,
// keep the runner's blob, fill its holes, and derive the maps the pose
// registration needs (docs/design/segmentation.md). All memory is sized in configure();
// process() never allocates.
//
//   Segmenter seg;
//   seg.configure(config, 640, 360);          // -> processing size 320x180
//   for (each frame) {
//     Result<SegmentationFrame> r = seg.process({luma, u, v});  // or luma alone
//     if (!r) report(r.status());              // bad frame, or no empty background
//     else if (r->phase == SegmentationPhase::kTracking && r->runner_found)
//     use(r->silhouette_bits);
//   }
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"
#include "algo/image/bit_mask.hpp"
#include "algo/segment/background_model.hpp"
#include "algo/segment/belt_slope_from_scene.hpp"
#include "algo/segment/blob_labeller.hpp"
#include "algo/segment/chroma_model.hpp"
#include "algo/segment/luma_downsampler.hpp"
#include "algo/segment/noise_floor.hpp"
#include "algo/segment/segmenter_config.hpp"

namespace stridecam {

enum class SegmentationPhase : std::uint8_t {
  kUnconfigured,
  kLearning,           // still learning the empty treadmill: no silhouette yet
  kTracking,           // silhouettes are valid
  kNoEmptyBackground,  // the runner was in view while learning: call set_background()
};

// Views into the segmenter's buffers, valid until the next process() call.
// All maps are at the processing size.
struct SegmentationFrame {
  SegmentationPhase phase = SegmentationPhase::kUnconfigured;
  std::int64_t frame_index = 0;  // counts process() calls that succeeded
  bool runner_found = false;
  int runner_area_px = 0;
  PixelBox runner_box;  // bounding box of the silhouette
  PixelBox search_box;  // where blobs were searched (the region of interest)
  // The brightness transform that matched the input to the learned
  // background: gain x luma + offset (luma levels).
  float brightness_gain = 1.0F;
  float brightness_offset = 0.0F;
  ConstGrayView luma;                // the reduced input
  ConstGrayView chroma_u, chroma_v;  // its chroma at the same size; empty without colour
  ConstGrayView raw_foreground;      // the model's classification before clean-up (0/255)
  ConstGrayView silhouette;          // 0/255
  BitMaskView silhouette_bits;
};

class Segmenter {
 public:
  // Sizes everything for luma frames of input_width x input_height.
  Status configure(const SegmenterConfig& config, int input_width, int input_height);

  // One luma frame at the configured input size. Errors: wrong size or an
  // empty view (kInvalidArgument), not configured (kFailedPrecondition), the
  // runner in view while learning (kFailedPrecondition, phase kNoEmptyBackground).
  Result<SegmentationFrame> process(ConstYuvView frame);
  Result<SegmentationFrame> process(ConstGrayView luma) { return process(ConstYuvView(luma)); }

  // The remedy for a session without empty frames: a known empty image at the
  // input size replaces the learning phase; tracking starts with the next frame.
  Status set_background(ConstYuvView frame);
  Status set_background(ConstGrayView luma) { return set_background(ConstYuvView(luma)); }
  // The remedy for a clip that shows a runner passing by from its first
  // frame: feed it frames from across the clip, then learn the background
  // from them (BackgroundModel::learn_from_samples: each pixel's median and
  // spread); tracking starts with the next frame. Any number of frames may
  // be fed: at most kMaxBackgroundSamples, evenly spaced, are kept (every
  // 2^n-th). Errors: those of process() for a bad frame; no frame fed.
  static constexpr int kMaxBackgroundSamples = 64;
  Status add_background_sample(ConstYuvView frame);
  Status add_background_sample(ConstGrayView luma) {
    return add_background_sample(ConstYuvView(luma));
  }
  Status set_background_from_samples();
  // Starts a new learning phase (a new session).
  void restart_learning();

  SegmentationPhase phase() const { return phase_; }
  int processing_width() const { return width_; }
  int processing_height() const { return height_; }
  int learning_frames() const { return learning_frames_; }
  // Learning frames that showed no motion before the first one that did (all
  // seen so far when none did): a background that failed after many still
  // frames had an empty lead-in too short for learning_frames().
  int still_frames_before_motion() const {
    return first_moving_frame_ < 0 ? learning_seen_ : first_moving_frame_;
  }
  const SegmenterConfig& config() const { return config_; }
  // Where the tracker last saw the runner's feet, for the next frames'
  // encoder-noise samples (BlockNoise::KeepOut): at most kMaxKeepOut discs
  // are kept; an empty span forgets them.
  static constexpr int kMaxKeepOut = 2;
  void set_noise_keep_out(std::span<const BlockNoise::KeepOut> discs);
  std::span<const BlockNoise::KeepOut> noise_keep_out() const {  // for tests
    return {keep_out_.data(), keep_out_count_};
  }
  // For diagnostics and tests: the model and the gate the next frame will use.
  const BackgroundModel& model() const { return model_; }
  // The belt's slope in the image (dy/dx) from the learnt background's
  // straight near-horizontal lines (belt_slope_from_scene.hpp): the camera's
  // roll. Empty when the scene shows none or nothing is learnt yet.
  std::optional<float> scene_belt_slope() const { return scene_slope_; }
  ConstGrayView gate() const { return {gate_.data(), width_, height_, width_}; }

 private:
  Status check_input(ConstYuvView frame) const;
  void reduce(ConstYuvView frame);
  void learn(ConstGrayView small);
  void track();
  void clean_up();
  void add_cues();
  void keep_cue_outside_dark_shadow(int y, int x_begin, int count);
  void add_two_sided_texture_cue(int y, const PixelBox& near);
  void refresh_background_edges(int first_row, int rows);
  void measure_scene_slope();  // from background_luma_
  void calibrate_texture_threshold(bool from_noise);
  void start_tracking_on_given_background();
  std::size_t emptiest_background_sample() const;
  void select_runner(const PixelBox& search);
  void fill_holes();
  bool bridge_part(int main, int part);
  void unpack_silhouette();
  void prepare_gate();
  void take_brightness_reference();
  void track_runner_zone();
  PixelBox runner_zone() const;
  void estimate_brightness();
  void drop_encoder_noise();
  void add_colour();
  void add_colour_foreground(const PixelBox& box);
  void clear_outputs();
  BitMaskView bits(std::vector<std::uint64_t>& storage) const;
  GrayView plane(std::vector<std::uint8_t>& storage) const;
  SegmentationFrame make_frame();

  SegmenterConfig config_;
  SegmentationPhase phase_ = SegmentationPhase::kUnconfigured;
  int input_width_ = 0, input_height_ = 0;
  int width_ = 0, height_ = 0;
  int words_per_row_ = 0;
  PixelBox frame_box_, configured_roi_;
  int min_runner_area_px_ = 0;
  int learning_frames_ = 1;

  LumaDownsampler downsampler_;
  BackgroundModel model_;
  BlobLabeller labeller_;
  BlockNoise noise_;
  // Colour: the reduced chroma planes, the model, its noise and contrast.
  LumaDownsampler chroma_downsampler_;
  ChromaModel chroma_;
  BlockNoise chroma_noise_;
  std::vector<std::uint8_t> chroma_u_, chroma_v_, chroma_contrast_;
  // What colour alone finds in the search box, before its fringe test.
  std::vector<std::uint8_t> colour_foreground_;
  std::vector<std::uint8_t> zero_row_;  // "not brighter": one side for every colour contrast
  bool frame_has_chroma_ = false;
  int chroma_learning_frames_ = 0;
  std::vector<std::uint8_t> background_chroma_samples_;  // u then v, per sample
  bool samples_have_chroma_ = true;
  std::vector<std::uint8_t> floor_row_;  // one row of the noise floor

  std::vector<std::uint8_t> luma_, previous_luma_, gate_, raw_, silhouette_;
  std::array<BlockNoise::KeepOut, kMaxKeepOut> keep_out_{};
  std::size_t keep_out_count_ = 0;
  std::vector<std::uint64_t> raw_bits_, clean_bits_, silhouette_bits_, scratch_bits_;

  // Brightness compensation: the learned background on a sparse grid.
  std::vector<std::uint8_t> reference_;
  // The brightness fit's samples (estimate_brightness), one per grid point.
  std::vector<float> fit_value_, fit_residual_, fit_scratch_;
  std::vector<std::uint8_t> fit_reference_, fit_keep_;
  std::vector<std::uint8_t> model_input_;  // the reduced luma, smoothed: what the model sees
  std::vector<std::uint8_t> smooth_rows_;
  // Extra cues: each pixel's distance from the background (half-luma steps),
  // the background as luma and its Sobel response (refreshed a few rows a
  // frame as the model adapts), and one row of the frame's Sobel response.
  std::vector<std::uint8_t> contrast_, background_luma_, background_edges_, frame_edges_;
  SceneSlopeFinder scene_slope_finder_;
  std::optional<float> scene_slope_;
  std::vector<std::uint8_t> brighter_;     // 0xFF where the frame is brighter than the background
  std::vector<std::uint8_t> cue_row_;      // the texture cue of one shadow-band row
  std::vector<std::uint8_t> rim_scratch_;  // two_sided_texture_cue_row_neon scratch, one row
  int edge_refresh_row_ = 0;
  std::uint8_t texture_min_drop_ = 5;
  // The brightness transform: gain_ x input + offset_ (luma levels).
  float gain_ = 1.0F;
  float offset_ = 0.0F;

  // Background samples (add_background_sample): reduced, smoothed frames.
  std::vector<std::uint8_t> background_samples_;
  int background_sample_count_ = 0;
  int background_sample_stride_ = 1;  // every this many fed frames is kept
  int background_frames_fed_ = 0;

  // Learning and presence detection.
  int learning_seen_ = 0;
  int moving_frames_ = 0;
  int first_moving_frame_ = -1;
  // Tracking state.
  std::int64_t frame_index_ = 0;
  bool runner_found_ = false;
  int runner_area_px_ = 0;
  PixelBox runner_box_, search_box_;
  PixelBox core_box_;  // the largest blob and the parts within its reach
  // Bridging (bridge_part): per column, the runner's blob's top and bottom
  // rows and a part's; per row, the bridge's leftmost and rightmost column.
  std::vector<std::int16_t> core_top_, core_bottom_, part_top_, part_bottom_;
  std::vector<std::int16_t> bridge_left_, bridge_right_;
  PixelBox drawn_box_, gated_box_;  // where last frame's maps and gate differ from the defaults
  int frames_since_runner_ = 1 << 20;
  int shadow_rim_begin_ = 0;  // where the shadow test runs next frame (ShadowRows)
  int shadow_row_begin_ = 0, shadow_row_end_ = 0;
  struct {
    float x0, y0, x1, y1;
  } zone_{};  // the held runner box (see track_runner_zone)
  bool zone_valid_ = false;
};

}  // namespace stridecam
