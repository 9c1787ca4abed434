#include "app/protocol/link_counters.hpp"

namespace stridecam::protocol {

void LinkCounters::reset() {
  for (auto* c :
       {&frames_captured, &frames_sent, &frames_decimated, &frames_dropped, &link_overruns,
        &link_disconnects, &control_packets_dropped, &control_packets_sent, &link_bytes_per_s,
        &pipeline_frames_dropped, &error_count, &last_error_code}) {
    c->store(0);
  }
  bytes_sent.store(0);
}

stridecam_link_LinkStatus LinkCounters::snapshot(std::uint64_t uptime_us) const {
  stridecam_link_LinkStatus s = stridecam_link_LinkStatus_init_zero;
  // Read the outcome counters before the total, so pending never goes negative.
  s.frames_sent = frames_sent.load();
  s.frames_dropped = frames_dropped.load();
  s.frames_decimated = frames_decimated.load();
  s.frames_captured = frames_captured.load();
  const std::uint32_t accounted = s.frames_sent + s.frames_dropped + s.frames_decimated;
  s.frames_pending = s.frames_captured > accounted ? s.frames_captured - accounted : 0;
  s.link_overruns = link_overruns.load();
  s.link_disconnects = link_disconnects.load();
  s.control_packets_dropped = control_packets_dropped.load();
  s.bytes_sent = bytes_sent.load();
  s.link_bytes_per_s = link_bytes_per_s.load();
  s.pipeline_frames_dropped = pipeline_frames_dropped.load();
  s.error_count = error_count.load();
  s.last_error_code = last_error_code.load();
  s.uptime_us = uptime_us;
  return s;
}

}  // namespace stridecam::protocol
