// The tracker: silhouettes in, poses and the contract's angles out.
//
//   Tracker tracker;
//   STRIDECAM_RETURN_IF_ERROR(tracker.configure(config));   // sizes everything
//   // optional, the paper's manual route: tracker.set_model(labelled_model);
//   for (each segmented frame) {
//     Result<PoseEstimate> r = tracker.track({frame.silhouette, frame.luma});
//     if (!r) fail(r.status());                  // only on wrong sizes / unconfigured
//     else if (r->valid) write(r->angles, r->joints);   else write an invalid row
//   }
//   tracker.model();  // the model used (generated or given), for saving
//
// Without a given model, one is generated from a silhouette typical of the
// runner's first 0.25 s (TrackerConfig::generation_window_s;
// proportional_body_model fitted in scale, facing and pose); a silhouette
// that does not fit (runner gone, a second person) makes the frame invalid
// and tracking re-acquires by itself. track() never allocates.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "algo/body/body_angles.hpp"
#include "algo/body/body_model.hpp"
#include "algo/body/proportional_model.hpp"
#include "algo/core/image_view.hpp"
#include "algo/core/status.hpp"
#include "algo/track/belt_direction.hpp"
#include "algo/track/body_pose.hpp"
#include "algo/track/leg_identity.hpp"
#include "algo/track/leg_labelling.hpp"
#include "algo/track/pose_cost.hpp"
#include "algo/track/pose_search.hpp"
#include "algo/track/tracker_config.hpp"

namespace stridecam {

struct SilhouetteFrame {
  ConstGrayView silhouette;  // 0 = background, else runner; processing size
  ConstGrayView luma;        // optional, same size: tells the near leg where legs cross
  // Optional: the same silhouette already bit-packed (the segmenter's
  // silhouette_bits); used instead of packing `silhouette` again.
  BitMaskView silhouette_bits{};
};

enum class TrackState : std::uint8_t { kNoModel, kTracking, kLost };

struct PoseEstimate {
  bool valid = false;
  SegmentAngles angles;  // contract convention (runner's frame, anatomical sides)
  JointAngles joints;
  BodyPose pose;  // model parameters (chain 0 = the model's right leg)
  std::array<Point2f, kLandmarkCount> landmarks{};  // posed, model's labels, pixels
  bool right_is_model_right = true;                 // anatomical right = the model's right chain
  bool sides_decided = false;                       // near leg known from occlusion evidence yet
  int near_chain = 0;              // the chain (0: model's right) taken as the near leg this frame
  float side_vote = 0;             // this frame's own evidence, > 0: chain 0 is near (0: none seen)
  float mismatch_fraction = 1.0F;  // mismatched pixels / silhouette area
  // The frame's fit quality in [0, 1] (fit_quality.hpp) when registered,
  // else 0. A frame registered with a fit below TrackerConfig::min_fit is
  // not valid (its angles are not output) but still tracked from.
  float fit = 0;
  int cost_evaluations = 0;
  TrackState state = TrackState::kNoModel;
};

// With a facing given (not kAuto), model generation also screens the mirrored
// facing, for evidence only: the given one is used either way, and the
// random sequence is rewound so tracking is what it would be without it.
// What the whole-clip leg labelling (label_near_chains) needs of a frame.
LegLabelFrame leg_label_frame_of(const PoseEstimate& e);

struct FacingEvidence {
  bool screened = false;  // a facing was given and its mirror screened
  Facing given = Facing::kRight;
  float given_cost = 0;     // screening mismatch of the given facing's model
  float mirrored_cost = 0;  // ... and of the mirrored one
  // The mirrored model fits clearly better: the given facing is likely wrong.
  bool contradicts_given(float margin) const {
    return screened && mirrored_cost < (1.0F - margin) * given_cost;
  }
};

class Tracker {
 public:
  Tracker() : search_(cost_) {}
  Tracker(const Tracker&) = delete;
  Tracker& operator=(const Tracker&) = delete;

  // Sizes every buffer; the only place the tracker allocates.
  Status configure(const TrackerConfig& config);
  // A model to use instead of generating one; scaled to the processing size
  // from its own size.
  Status set_model(const BodyModel& model);
  // Forget the session (the model too, unless it was given).
  void reset();

  Result<PoseEstimate> track(const SilhouetteFrame& frame);

  bool has_model() const { return state_ != TrackState::kNoModel; }
  const BodyModel& model() const { return cost_.model(); }
  Facing facing() const { return cost_.model().facing; }
  const TrackerConfig& config() const { return config_; }
  int lost_leg_recoveries() const { return recoveries_; }
  // Registered frames refused because a joint was outside the range of
  // motion (output invalid, never clamped); the search should leave none.
  int out_of_range_frames() const { return out_of_range_frames_; }
  // The generated model's stature in processing pixels (after calibration,
  // the fitted one); 0 for a given model.
  float generated_stature_px() const { return model_given_ ? 0.0F : model_spec_.stature_px; }
  bool calibrated() const { return calibrated_; }
  const FacingEvidence& facing_evidence() const { return facing_evidence_; }

 private:
  void load_silhouette(const SilhouetteFrame& frame);
  bool register_frame(std::int64_t index, BodyPose* pose);
  void keep_pose(float fraction, ConstGrayView luma, BodyPose* pose);
  bool silhouette_plausible() const;
  bool area_like_reference() const;
  void forget_a_model_of_another_size();
  std::array<Point2f, kLandmarkCount> landmarks_of(const BodyPose& pose) const;  // posed
  bool within_range_of_motion(const BodyPose& pose) const;
  bool shaped_like_a_runner() const;  // fit to generate a model from
  void forget_a_model_that_fits_nothing(std::int64_t index);
  void forget_a_model_facing_the_wrong_way();
  void forget_model();
  void update_floor();
  void apply_floor();
  // Model generation's best screened candidate so far.
  struct ModelCandidate {
    bool found = false;
    float cost = 0;
    BodyModel model;
    ProportionalModelSpec spec;
    BodyPose pose;
  };
  bool generate_model();
  // True on the first silhouette after the generation window whose area is
  // typical of the window's (tracker_acquire.cpp).
  bool typical_after_generation_window(std::int64_t index);
  void screen_facings(float stature_px, float scale, ModelCandidate* best);
  void screen_mirrored_facing(Facing given, float stature_px, float given_cost);
  float screen_model(Facing facing, float stature_px, const BodyPose* from, ModelCandidate* best);
  SearchWindow acquisition_window(const AcquisitionWindow& w) const;
  float acquire(BodyPose* pose);
  // After an acquisition: the wide leg search, kept if it fits better.
  void recheck_legs(BodyPose* pose);
  float acquire_with(StageBudget budget, BodyPose* pose);
  // The medium and fine stages of an acquisition, around *pose.
  float settle(StageBudget budget, BodyPose* pose);
  void track_one_frame(BodyPose* pose);
  // True when a leg was found lost (and searched for).
  bool recover_lost_leg(BodyPose* pose);
  void search_a_leg_over_its_range(BodyPose* pose);
  // Each leg (or only `only_chain`, if >= 0) searched over its whole range
  // of motion from *pose; the best result replaces *pose if it lowers *cost
  // (the full mismatch) by more than `min_gain_px`.
  void wide_leg_search(BodyPose* pose, float* cost, StageBudget budget, int only_chain = -1,
                       float min_gain_px = 0.0F);
  SearchWindow window_for(const BodyPose& centre) const;
  BodyPose predicted_pose() const;
  PoseEstimate make_estimate(const BodyPose& pose, bool valid, float mismatch_fraction, float fit);
  int hip_row(const BodyPose& pose) const;  // the image row of the posed hips
  // fit_quality() of the pose drawn by the last cost_.full_mismatch().
  float fit_of_drawn(const BodyPose& pose) const;
  float model_area_px() const;
  void keep_for_calibration(const BodyPose& pose);
  void calibrate_stature(BodyPose* pose);
  float calibration_mismatch(const ProportionalModelSpec& spec, const BodyModel& tracked_with);
  // A trunk stage then one stage per leg, each around the pose it is given.
  void refine(const SearchWindow& window, StageBudget budget, BodyPose* pose);
  static SearchWindow calibration_window();

  TrackerConfig config_;
  FacingEvidence facing_evidence_;
  // Per-frame stage budgets: the configuration's, grown for a slow camera.
  StageBudget trunk_budget_, leg_budget_, foot_budget_;
  bool configured_ = false;
  bool model_given_ = false;
  PoseCost cost_;
  PoseSearch search_;
  LegIdentityResolver identity_;
  TrackState state_ = TrackState::kNoModel;
  BodyPose previous_;
  BodyPose before_previous_;
  int history_ = 0;  // consecutive tracked frames behind previous_ (0..2)
  std::int64_t frame_index_ = 0;
  std::int64_t lost_since_ = 0;
  float reference_area_px_ = 0;
  float unlike_area_rate_ = 0;     // running share of silhouettes unlike the reference area
  BeltDirection belt_;             // the facing the stance foot's travel shows
  float floor_row_ = -1;           // the floor's row (see TrackerConfig::floor_weight)
  float typical_mismatch_ = -1;    // running mean over valid frames; < 0 before the first
  float typical_deficit_px_ = -1;  // running mean of uncovered leg pixels
  int recoveries_ = 0;
  int out_of_range_frames_ = 0;
  // Scale calibration over the first stride (tracker_calibrate.cpp).
  ProportionalModelSpec model_spec_;
  bool calibrated_ = false;
  int kept_ = 0;                           // frames kept for calibration
  std::int64_t tracked_since_model_ = 0;   // tracked frames since generation
  std::vector<std::uint64_t> kept_words_;  // kept silhouettes, then the current one
  std::vector<BodyPose> kept_poses_;
  // Model generation's window: the silhouettes' areas, then their median.
  std::int64_t window_since_ = -1;  // < 0: no window open
  int window_count_ = 0;
  std::uint32_t window_median_px_ = 0;  // 0 until the window closes
  std::vector<std::uint32_t> window_areas_;
};

}  // namespace stridecam
