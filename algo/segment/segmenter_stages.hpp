// Constants shared by the segmenter's stages (segmenter.cpp, segmenter_stages.cpp).
#pragma once

namespace stridecam::segmenter_detail {

// After this many frames without a runner, search everywhere again.
inline constexpr int kAutoRoiMemoryFrames = 15;
// Brightness is sampled on every 4th row and column.
inline constexpr int kBrightnessGridStep = 4;
// The brightness fit needs this many background samples (of a grid of ~900).
inline constexpr int kBrightnessMinSamples = 64;
// Outside the search box, colour learns on every this many'th row a frame.
inline constexpr int kColourLearningStride = 4;
// At most this many parts join through the held zone (select_runner, bridge_part).
inline constexpr int kMaxBridgedParts = 4;
// Pixels per vector step of the colour kernel (classify_chroma_neon).
inline constexpr int kColourVectorPx = 8;
// The brightness fit takes an offset only when the visible background's luma
// spreads by at least this standard deviation, and keeps it within +-max.
inline constexpr float kBrightnessMinSpread = 12.0F;
inline constexpr float kBrightnessMaxOffset = 48.0F;
// The background's edge map is recomputed this many rows a frame (all of a
// 180-row frame in 30 frames: quick beside the model's adaptation).
inline constexpr int kBackgroundEdgeRowsPerFrame = 6;

}  // namespace stridecam::segmenter_detail
