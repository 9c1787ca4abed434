// Measured choices of the gait analysis, in one place (docs/design/gait.md;
// the measurements: docs/experiments.md).
#pragma once

#include <algorithm>
#include <cmath>

namespace stridecam {

// Half-gain frequency of the angle smoothing spline. Chosen by
// tests/algo/gait/smoothing_accuracy_test.cpp: real RBDS001 joint-angle cycles
// with tracker-like noise; near the RMSE minimum at 60, 120 and 240 fps. The
// paper's MATLAB csaps p = 0.8 on frame numbers is 0.225 * fps (27 Hz at 120).
inline constexpr double kAngleSmoothingCutoffHz = 10.0;

// Live latency of the fixed-lag smoother: beyond ~1/(2.5 * cutoff) seconds
// the newest samples no longer move the estimate (same test).
inline constexpr double kLiveSmoothingLagS = 0.075;
inline int live_smoothing_lag_frames(double fps) {
  return std::max(1, static_cast<int>(std::lround(kLiveSmoothingLagS * fps)));
}

// Gaps of invalid frames up to this long are bridged by the spline.
inline constexpr double kMaxFilledGapS = 0.1;

// A foot is on the belt while its heel or its ball is within this fraction of
// the foot length of that point's stance level: 13 mm for a 26 cm foot, near
// the best on the RBDS001 markers (fukuchi_events_test.cpp) and the best of
// those tried on the generator's nominal clip.
inline constexpr double kContactThresholdPerFootLength = 0.05;
// ... and at least this many sigmas of the smoothed foot points' noise (MAD
// of second differences, scaled by the smoothing), so tracking jitter does
// not chop one stance into several.
inline constexpr double kContactThresholdNoiseSigmas = 3.0;
// A contact ends once the clearance exceeds the threshold plus this many
// sigmas of the smoothed foot points' noise (a Schmitt trigger): the
// segmenter's silhouettes lift a stance foot's sole by a processing pixel now
// and then, which split one stance into several and ended contacts early.
// On clean markers the noise, and so the margin, all but vanishes. Each
// point's stance level is the belt line of the kStanceLevelHalfWindowS before
// and after (about 1.4 strides each way), so a level that drifts with the
// light is followed.
inline constexpr double kContactLeaveNoiseSigmas = 3.0;
inline constexpr double kStanceLevelHalfWindowS = 1.0;
// A toe-off is timed where the clearance rises through this fraction of the
// foot length (or the contact threshold, if higher), not where it passes the
// leave threshold: that threshold's noise margin grows with the tracked
// points' noise, so toe-offs followed the frame rate (late at 60 fps, early
// at 240). 0.08 sits just above nominal's leave threshold; higher shortened
// flight on the markers.
inline constexpr double kToeOffClearancePerFootLength = 0.08;
// On a belt a strike is timed where the foot takes on the belt's motion,
// its backward speed reaching kLandedSpeedPerBeltSpeed of the belt's
// (GaitEventOptions::landed_speed): after the clearance crossing for a foot
// still faster than that there (a tracked heel a pixel low skims the belt in
// late swing: such crossings came tens of ms before the force plate's
// strike), before it, by up to kLandedLeadS, for one already carried back
// (a tracked foot sinking in stance puts its level low and reaches it late:
// strikes 12-21 ms late on five dev clips). A strike timed where the foot
// merely stops moving forwards is still early. The live detector times both,
// but waits for the landed speed only after a crossing while the foot moves
// forwards faster than kSkimmingSpeedPerBeltSpeed of the belt's speed.
inline constexpr double kSkimmingSpeedPerBeltSpeed = 0.3;
inline constexpr double kLandedSpeedPerBeltSpeed = 0.6;
inline constexpr double kLandedLeadS = 0.06;
// The rule needs a moving belt: stance feet carried back at least this many
// foot lengths a second (0.26 m/s for a 26 cm foot; treadmills run at 2 m/s
// and up, a foot on the ground stands still).
inline constexpr double kMinBeltSpeedFootLengthsPerS = 1.0;
// The ball of the foot at this fraction of the heel-toe sole line (the
// metatarsal heads; the generator's and RBDS001's feet put them at 0.78-0.85).
inline constexpr double kBallOfFootFraction = 0.85;
// The lowest frame rate the tracker and the event detector were measured at
// (the benchmark's 60 fps clip). Below it analyze says its numbers are rough:
// on the real 30 fps outdoor clip the result depends on the tracker's seed.
inline constexpr double kMinMeasuredFps = 60.0;

// The ball of the foot on the heel-toe sole line: one coordinate (x or y, any
// unit) from the heel's and the toe's.
inline double ball_of_foot(double heel, double toe) {
  return heel + kBallOfFootFraction * (toe - heel);
}
// Foot points are smoothed lightly before contact detection (bridging short
// gaps); 20 Hz keeps the landing's corner.
inline constexpr double kFootSmoothingCutoffHz = 20.0;
// ... but at most a fifth of the frame rate (0.4 x Nyquist): at 60 fps 20 Hz
// is two thirds of Nyquist and passes most of the tracked points' noise,
// which widened the thresholds and lengthened every contact; from 100 fps up
// the cap changes nothing.
inline double foot_smoothing_cutoff_hz(double fps) {
  return std::min(kFootSmoothingCutoffHz, fps / 5.0);
}

// Shorter dips are a swinging foot brushing the line; shorter lifts are noise
// inside one stance (offline and live detectors alike).
inline constexpr double kMinContactS = 0.08;
inline constexpr double kMinSwingS = 0.12;

}  // namespace stridecam
