// The link's books, shared by the pipeline thread (frames offered, decimated,
// rejected by a full queue) and the writer thread (frames and bytes written,
// frames lost to a vanished port). Every offered frame ends in exactly one of
// sent / decimated / dropped, or is still pending.
#pragma once

#include <atomic>
#include <cstdint>

#include "app/protocol/stridecam_link.pb.h"

namespace stridecam::protocol {

struct LinkCounters {
  std::atomic<std::uint32_t> frames_captured{0};
  std::atomic<std::uint32_t> frames_sent{0};
  std::atomic<std::uint32_t> frames_decimated{0};
  std::atomic<std::uint32_t> frames_dropped{0};
  std::atomic<std::uint32_t> link_overruns{0};
  std::atomic<std::uint32_t> link_disconnects{0};
  std::atomic<std::uint32_t> control_packets_dropped{0};
  std::atomic<std::uint32_t> control_packets_sent{0};
  std::atomic<std::uint64_t> bytes_sent{0};
  std::atomic<std::uint32_t> link_bytes_per_s{0};
  std::atomic<std::uint32_t> pipeline_frames_dropped{0};
  std::atomic<std::uint32_t> error_count{0};
  std::atomic<std::uint32_t> last_error_code{0};

  void reset();
  // A consistent-enough copy for a status packet (each field read once).
  stridecam_link_LinkStatus snapshot(std::uint64_t uptime_us) const;
};

}  // namespace stridecam::protocol
