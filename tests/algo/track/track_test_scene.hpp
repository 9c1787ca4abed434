// What the tracking tests share: the processing size they draw at and the
// model they draw (published proportions, 118 px tall, feet on the belt
// rows 160-172 below the hip).
#pragma once

#include <cstdint>
#include <vector>

#include "algo/body/body_model.hpp"
#include "algo/body/proportional_model.hpp"
#include "algo/track/pose_cost.hpp"

namespace stridecam::track_test {

inline constexpr int kWidth = 320;
inline constexpr int kHeight = 180;
inline constexpr float kRad = 0.017453292F;
inline constexpr BodySegment kAll[] = {BodySegment::kTrunk,      BodySegment::kPelvis,
                                       BodySegment::kRightThigh, BodySegment::kLeftThigh,
                                       BodySegment::kRightShank, BodySegment::kLeftShank,
                                       BodySegment::kRightFoot,  BodySegment::kLeftFoot};

inline BodyModel test_model(Facing facing = Facing::kRight) {
  ProportionalModelSpec spec;
  spec.stature_px = 118;
  spec.facing = facing;
  spec.floor_below_hip_px = {160, 172};
  spec.width_px = kWidth;
  spec.height_px = kHeight;
  return proportional_body_model(spec);
}

// Silhouettes of a model's poses, as the segmenter's byte masks.
class SilhouetteCanvas {
 public:
  explicit SilhouetteCanvas(const BodyModel& model)
      : words_(BitMaskView::words_for(kWidth, kHeight), 0), bytes_(kWidth * kHeight, 0) {
    ok_ = drawer_.configure(kWidth, kHeight).is_ok();
    drawer_.set_model(model);
    bits_ = BitMaskView::over(words_, kWidth, kHeight);
  }
  bool ok() const { return ok_; }
  const PoseCost& drawer() const { return drawer_; }
  ConstGrayView draw(const BodyPose& pose) {
    RowRange rows;
    drawer_.draw_segments(pose, kAll, bits_, &rows);
    for (int y = 0; y < kHeight; ++y)
      for (int x = 0; x < kWidth; ++x)
        bytes_[y * kWidth + x] = bits_.get(x, y) ? 255 : 0;
    return {bytes_.data(), kWidth, kHeight, kWidth};
  }

 private:
  PoseCost drawer_;
  std::vector<std::uint64_t> words_;
  BitMaskView bits_;
  std::vector<std::uint8_t> bytes_;
  bool ok_ = false;
};

}  // namespace stridecam::track_test
