// Applies a LinkPlan to the frame stream: decides per frame whether it is
// sent or left out by design (decimation), and packs sent frames into
// FrameAngles packets (full rate) or FrameBatch packets. Runs on the pipeline
// thread; fixed memory.
#pragma once

#include <cstdint>

#include "app/protocol/frame_sample.hpp"
#include "app/protocol/link_budget.hpp"
#include "app/protocol/stridecam_link.pb.h"

namespace stridecam::protocol {

class FramePacker {
 public:
  void configure(const LinkPlan& plan);

  // Calls emit(const stridecam_link_Packet&, std::uint32_t frames_in_packet)
  // for every packet this frame completes (at most two: a frame-number gap
  // closes the open batch first). Returns false when the frame is decimated.
  template <typename Emit>
  bool add(const FrameSample& sample, Emit&& emit) {
    if (!keeps(sample.frame)) return false;
    if (plan_.frames_per_batch <= 1) {
      fill_frame(sample);
      emit(packet_, 1U);
      return true;
    }
    if (batch_entries_ > 0 && sample.frame != next_batch_frame()) emit_batch(emit);
    append_to_batch(sample);
    if (batch_entries_ == plan_.frames_per_batch) emit_batch(emit);
    return true;
  }

  // Emits the open batch, if any (end of session).
  template <typename Emit>
  void flush(Emit&& emit) {
    if (batch_entries_ > 0) emit_batch(emit);
  }

  std::uint32_t pending_frames() const { return batch_entries_; }
  const LinkPlan& plan() const { return plan_; }

 private:
  bool keeps(std::uint32_t frame);
  void fill_frame(const FrameSample& sample);
  void append_to_batch(const FrameSample& sample);
  std::uint32_t next_batch_frame() const;
  template <typename Emit>
  void emit_batch(Emit& emit) {
    const std::uint32_t entries = batch_entries_;
    batch_entries_ = 0;  // the next append starts a new batch
    emit(packet_, entries);
  }

  LinkPlan plan_;
  bool have_origin_ = false;
  std::uint32_t origin_frame_ = 0;
  std::uint64_t last_entry_time_us_ = 0;
  std::uint32_t batch_entries_ = 0;
  stridecam_link_Packet packet_ = stridecam_link_Packet_init_zero;
};

}  // namespace stridecam::protocol
