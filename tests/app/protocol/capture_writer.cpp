// Writes link capture files for the tests that read them:
//   protocol_capture_writer fixture STREAM.bin EXPECTED.jsonl
//       every message type (protocol_fixture), and one JSON line per packet
//       formatted from the structs that went in;
//   protocol_capture_writer session STREAM.bin [SECONDS] [BAUD]
//       a realistic session (RBDS001 gait events and strides, 120 fps angles)
//       through the device's LinkStreamer, packets in the writer's order;
//   protocol_capture_writer seeds DIR
//       libFuzzer seeds: each fixture frame as a stream, each payload bare.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "app/protocol/link_streamer.hpp"
#include "app/protocol/packet_text.hpp"
#include "tests/app/protocol/gait_session.hpp"
#include "tests/app/protocol/protocol_fixture.hpp"
#include "tests/app/protocol/stream_builder.hpp"

namespace {

using namespace stridecam::protocol;

bool write_file(const std::string& path, const void* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (f == nullptr) return false;
  const bool ok = std::fwrite(data, 1, size, f) == size;
  return std::fclose(f) == 0 && ok;
}

int write_fixture(const std::string& stream_path, const std::string& json_path) {
  testing::StreamBuilder stream;
  std::string json;
  for (const auto& p : testing::make_fixture_packets()) {
    stream.append(p);
    TextSink line;
    append_packet_json(p, line);
    json.append(line.view());
    json.push_back('\n');
  }
  return write_file(stream_path, stream.bytes().data(), stream.bytes().size()) &&
                 write_file(json_path, json.data(), json.size())
             ? 0
             : 1;
}

void drain(LinkStreamer& streamer, testing::StreamBuilder& stream) {
  for (;;) {
    if (const QueuedPacket* p = streamer.control_queue().front()) {
      stream.append_payload(p->bytes());
      streamer.control_queue().pop();
    } else if (const QueuedPacket* f = streamer.frame_queue().front()) {
      stream.append_payload(f->bytes());
      streamer.counters().frames_sent.fetch_add(f->frames);
      streamer.frame_queue().pop();
    } else {
      return;
    }
  }
}

stridecam_link_SideSummary mean_of(const std::vector<stridecam_link_StrideParameters>& strides) {
  stridecam_link_SideSummary s = stridecam_link_SideSummary_init_zero;
  if (strides.empty()) return s;
  double duration = 0, contact = 0, flight = 0, length = 0;
  for (const auto& p : strides) {
    duration += p.duration_us;
    contact += p.contact_time_us;
    flight += p.flight_time_us;
    length += p.stride_length_mm;
  }
  const double n = static_cast<double>(strides.size());
  s.strides = static_cast<std::uint32_t>(strides.size());
  s.stride_frequency_mhz = static_cast<std::uint32_t>(std::lround(1e9 / (duration / n)));
  s.cadence_centi_spm = static_cast<std::uint32_t>(std::lround(2 * 60e8 / (duration / n)));
  s.stride_length_mm = static_cast<std::uint32_t>(std::lround(length / n));
  s.contact_time_us = static_cast<std::uint32_t>(std::lround(contact / n));
  s.flight_time_us = static_cast<std::uint32_t>(std::lround(flight / n));
  s.duty_factor_permille = static_cast<std::uint32_t>(std::lround(1000.0 * contact / duration));
  return s;
}

int write_session(const std::string& path, double seconds, std::uint32_t baud) {
  auto session = testing::GaitSession::load(STRIDECAM_SHARED_DIR "/data/fukuchi-rbds001", 120.0);
  if (!session.is_ok()) {
    std::fprintf(stderr, "%s\n", session.status().message().data());
    return 77;
  }
  auto streamer = std::make_unique<LinkStreamer>();
  streamer->configure({.baud = baud, .fps = 120.0});
  testing::StreamBuilder stream;
  stridecam_link_SessionStart start = stridecam_link_SessionStart_init_zero;
  std::strcpy(start.device_id, "capture-writer");
  std::strcpy(start.firmware_version, STRIDECAM_VERSION);
  start.fps_milli = 120000;
  start.processing_width_px = 640;
  start.processing_height_px = 360;
  start.session_id = 1;
  start.has_body_model = true;
  start.body_model.segment_count = 8;
  start.body_model.subject_height_mm = 1810;
  start.body_model.facing = stridecam_link_Facing_FACING_RIGHT;
  streamer->post_session_start(start);

  const auto frames = static_cast<std::uint32_t>(seconds * 120.0);
  std::size_t next_control = 0;
  std::vector<stridecam_link_StrideParameters> all, right, left;
  const auto& controls = session->controls();
  for (std::uint32_t f = 0; f < frames; ++f) {
    const double t = f / 120.0;
    for (; next_control < controls.size() && controls[next_control].time_s <= t; ++next_control) {
      const stridecam_link_Packet& c = controls[next_control].packet;
      if (c.which_body == stridecam_link_Packet_gait_event_tag) {
        streamer->post_gait_event(c.body.gait_event);
      } else {
        streamer->post_stride(c.body.stride);
        all.push_back(c.body.stride);
        (c.body.stride.side == stridecam_link_Side_SIDE_RIGHT ? right : left)
            .push_back(c.body.stride);
      }
    }
    streamer->post_frame(session->frame(f));
    drain(*streamer, stream);
  }
  stridecam_link_SessionSummary summary = stridecam_link_SessionSummary_init_zero;
  summary.frames = frames;
  summary.valid_frames = frames;
  summary.has_both = summary.has_right = summary.has_left = true;
  summary.both = mean_of(all);
  summary.right = mean_of(right);
  summary.left = mean_of(left);
  summary.belt_speed_mmps = 3500;
  summary.belt_speed_source = stridecam_link_BeltSpeedSource_BELT_SPEED_SOURCE_GIVEN;
  drain(*streamer, stream);
  streamer->post_summary(summary, static_cast<std::uint64_t>(frames) * 1'000'000 / 120);
  drain(*streamer, stream);
  return write_file(path, stream.bytes().data(), stream.bytes().size()) ? 0 : 1;
}

int write_seeds(const std::string& dir) {
  int index = 0;
  for (const auto& p : testing::make_fixture_packets()) {
    testing::StreamBuilder stream;
    stream.append(p);
    std::vector<std::uint8_t> as_stream{0x00};
    as_stream.insert(as_stream.end(), stream.bytes().begin(), stream.bytes().end());
    std::vector<std::uint8_t> as_payload{0x01};
    const auto payload = testing::payload_of(p);
    as_payload.insert(as_payload.end(), payload.begin(), payload.end());
    const std::string base = dir + "/seed-" + std::to_string(index++);
    if (!write_file(base + "-stream", as_stream.data(), as_stream.size()) ||
        !write_file(base + "-payload", as_payload.data(), as_payload.size())) {
      return 1;
    }
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::string_view mode = argc > 1 ? argv[1] : "";
  if (mode == "fixture" && argc == 4) return write_fixture(argv[2], argv[3]);
  if (mode == "session" && argc >= 3) {
    return write_session(argv[2], argc > 3 ? std::atof(argv[3]) : 30.0,
                         argc > 4 ? static_cast<std::uint32_t>(std::atoi(argv[4])) : 115200);
  }
  if (mode == "seeds" && argc == 3) return write_seeds(argv[2]);
  std::fprintf(stderr, "usage: %s fixture STREAM JSONL | session STREAM [S] [BAUD] | seeds DIR\n",
               argv[0]);
  return 2;
}
