// Which tracked chain is the near leg, decided over a whole clip (offline).
//
// Live, LegIdentityResolver keeps a leaky sum of each frame's evidence: when
// the optimiser exchanges the chains where the legs cross, the labels stay
// wrong until enough contrary evidence has come in, and then only the frames
// after it are right. Offline the whole clip is known, so the decision is
// taken per stretch of frames in which the chains cannot have exchanged:
// between two crossings (thighs close together), a jump (a thigh moving
// further in one frame than a leg can, i.e. onto the other leg) and a gap
// (frames not tracked, after which the chains are new). Each stretch's
// evidence votes for its near chain; keeping the same near chain across a
// crossing or a jump is free, exchanging it has a cost (on dev the chains
// exchanged at 3 % of crossings and 37 % of jumps), across a gap either is
// free. The labelling of least total cost is found by dynamic programming
// (Viterbi over the stretches). A crossing's frames keep the label of the
// stretch before it.
#pragma once

#include <cstdint>
#include <span>

#include "algo/core/status.hpp"

namespace stridecam {

struct LegLabelFrame {
  bool tracked = false;  // registered and tracked from (its pose follows the last one's)
  bool posed = false;    // its pose is known (a valid estimate); tracked but not posed: a boundary
  float thigh_rad[2] = {0, 0};       // chain 0's and chain 1's thigh rotation (BodyPose)
  float vote = 0;                    // PoseEstimate::side_vote: > 0 says chain 0 is the near leg
  std::uint8_t live_near_chain = 0;  // PoseEstimate::near_chain: the label the frame was given
};

struct LegLabellingConfig {
  // Chosen on the dev set, tracker seeds 1-3 (docs/design/tracking.md).
  float crossing_gap_rad = 0.21F;  // 12 degrees: thighs closer than this are crossing
  float jump_rad = 0.26F;          // 15 degrees in one frame: a chain may have jumped legs
  // A stretch's evidence: its votes' sum over (its frames + prior_frames),
  // a mean that a short stretch cannot make large (votes within a stretch
  // are not independent: their mean, not their sum, predicts its label).
  float prior_frames = 5.0F;
  float crossing_exchange_cost = 0.33F;  // exchanging the near chain at a crossing
  float jump_exchange_cost = 0.067F;     // ... at a jump (over a third of jumps exchange)
};

// Writes each frame's near chain (0 or 1) to `near_chain` (as many as
// `frames`). Frames not tracked take their neighbours' label (it is not used).
Status label_near_chains(std::span<const LegLabelFrame> frames, const LegLabellingConfig& config,
                         std::span<std::uint8_t> near_chain);

// The same decision as what to do with each frame's output: `swap` is 1
// where the whole-clip near chain is not the frame's live one (its sides are
// to be exchanged), 0 elsewhere.
Status sides_to_swap(std::span<const LegLabelFrame> frames, const LegLabellingConfig& config,
                     std::span<std::uint8_t> swap);

}  // namespace stridecam
