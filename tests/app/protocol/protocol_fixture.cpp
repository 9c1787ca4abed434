#include "tests/app/protocol/protocol_fixture.hpp"

#include <cstdint>
#include <cstring>

namespace stridecam::protocol::testing {
namespace {

stridecam_link_Packet packet_of(pb_size_t tag) {
  stridecam_link_Packet p = stridecam_link_Packet_init_zero;
  p.which_body = tag;
  return p;
}

stridecam_link_LinkStatus fixture_status() {
  stridecam_link_LinkStatus s = stridecam_link_LinkStatus_init_zero;
  s.frames_captured = 3601;
  s.frames_sent = 3590;
  s.frames_decimated = 5;
  s.frames_dropped = 4;
  s.frames_pending = 2;
  s.link_overruns = 3;
  s.link_disconnects = 1;
  s.bytes_sent = 5'000'000'123ULL;
  s.link_bytes_per_s = 6123;
  s.pipeline_frames_dropped = 7;
  s.error_count = 2;
  s.last_error_code = 9;
  s.has_soc_temperature_cdeg = true;
  s.soc_temperature_cdeg = -1250;
  s.uptime_us = 30'123'456ULL;
  s.control_packets_dropped = 11;
  return s;
}

stridecam_link_SideSummary side_summary(std::uint32_t seed) {
  return {12 + seed,     1430 + seed,   17200 + seed, 2450 + seed,
          233000 + seed, 116000 + seed, 330 + seed,   -150 - static_cast<std::int32_t>(seed)};
}

}  // namespace

std::vector<stridecam_link_Packet> make_fixture_packets() {
  std::vector<stridecam_link_Packet> packets;

  auto start = packet_of(stridecam_link_Packet_session_start_tag);
  stridecam_link_SessionStart& s = start.body.session_start;
  s.protocol_version = stridecam_link_ProtocolVersion_PROTOCOL_VERSION_CURRENT;
  std::strcpy(s.device_id, "stridecam-0042");
  std::strcpy(s.firmware_version, "0.1.0-test");
  s.fps_milli = 119'880;
  s.processing_width_px = 640;
  s.processing_height_px = 360;
  s.angle_unit = stridecam_link_AngleUnit_ANGLE_UNIT_CENTIDEGREE;
  s.angle_convention = stridecam_link_AngleConvention_ANGLE_CONVENTION_SAGITTAL_RUNNER_FRAME_V1;
  s.has_body_model = true;
  s.body_model.segment_count = 8;
  s.body_model.subject_height_mm = 1810;
  s.body_model.segment_length_mm_count = 8;
  const std::uint32_t lengths[8] = {520, 180, 430, 431, 420, 419, 250, 251};
  for (int i = 0; i < 8; ++i)
    s.body_model.segment_length_mm[i] = lengths[i];
  s.body_model.facing = stridecam_link_Facing_FACING_LEFT;
  s.session_id = 77;
  s.link_baud = 115200;
  s.frame_mode = stridecam_link_FrameMode_FRAME_MODE_FULL_RATE;
  s.frame_decimation = 1;
  s.frames_per_batch = 1;
  packets.push_back(start);

  auto frame = packet_of(stridecam_link_Packet_frame_tag);
  frame.body.frame.frame = 1234;
  frame.body.frame.sensor_time_us = 10'283'333ULL;
  frame.body.frame.valid = true;
  frame.body.frame.segment_cdeg_count = 8;
  const std::int32_t angles[8] = {612, -1205, 2533, -1799, -4321, 17999, 9001, -17999};
  for (int i = 0; i < 8; ++i)
    frame.body.frame.segment_cdeg[i] = angles[i];
  packets.push_back(frame);

  auto invalid = packet_of(stridecam_link_Packet_frame_tag);
  invalid.body.frame.frame = 1235;
  invalid.body.frame.sensor_time_us = 10'291'667ULL;
  packets.push_back(invalid);

  auto batch = packet_of(stridecam_link_Packet_frame_batch_tag);
  stridecam_link_FrameBatch& b = batch.body.frame_batch;
  b.first_frame = 2000;
  b.frame_step = 4;
  b.first_sensor_time_us = 16'666'667ULL;
  b.entry_count = 3;
  b.sensor_time_delta_us_count = 2;
  b.sensor_time_delta_us[0] = 33'333;
  b.sensor_time_delta_us[1] = 33'334;
  b.valid_mask = 0b101;
  b.segment_cdeg_count = 16;
  for (int i = 0; i < 16; ++i)
    b.segment_cdeg[i] = (i % 2 == 0 ? 1 : -1) * (i * 997 + 13);
  packets.push_back(batch);

  auto event = packet_of(stridecam_link_Packet_gait_event_tag);
  event.body.gait_event = {stridecam_link_Side_SIDE_LEFT,
                           stridecam_link_GaitEvent_Kind_KIND_TOE_OFF, 1240, 10'336'123ULL};
  packets.push_back(event);

  auto strike = packet_of(stridecam_link_Packet_gait_event_tag);
  strike.body.gait_event = {stridecam_link_Side_SIDE_RIGHT,
                            stridecam_link_GaitEvent_Kind_KIND_FOOT_STRIKE, 1290, 10'750'001ULL};
  packets.push_back(strike);

  auto stride = packet_of(stridecam_link_Packet_stride_tag);
  stride.body.stride = {41,
                        stridecam_link_Side_SIDE_RIGHT,
                        10'050'000ULL,
                        703'333,
                        233'333,
                        116'667,
                        17062,
                        2462,
                        332,
                        -321};
  packets.push_back(stride);

  auto status = packet_of(stridecam_link_Packet_status_tag);
  status.body.status = fixture_status();
  packets.push_back(status);

  auto summary = packet_of(stridecam_link_Packet_summary_tag);
  stridecam_link_SessionSummary& m = summary.body.summary;
  m.frames = 3601;
  m.valid_frames = 3550;
  m.has_both = m.has_right = m.has_left = true;
  m.both = side_summary(0);
  m.right = side_summary(1);
  m.left = side_summary(2);
  m.belt_speed_mmps = 3500;
  m.belt_speed_source = stridecam_link_BeltSpeedSource_BELT_SPEED_SOURCE_GIVEN;
  m.has_link = true;
  m.link = fixture_status();
  m.link.has_soc_temperature_cdeg = false;
  m.link.soc_temperature_cdeg = 0;
  packets.push_back(summary);
  return packets;
}

}  // namespace stridecam::protocol::testing
