#include "app/protocol/packet_text.hpp"

#include "app/protocol/packet_codec.hpp"

#include <gtest/gtest.h>

#include <string>

#include "tests/app/protocol/protocol_fixture.hpp"

namespace stridecam::protocol {
namespace {

const stridecam_link_Packet& fixture_of(pb_size_t tag, int nth = 0) {
  static const auto packets = testing::make_fixture_packets();
  for (const auto& p : packets) {
    if (p.which_body == tag && nth-- == 0) return p;
  }
  static const stridecam_link_Packet none = stridecam_link_Packet_init_zero;
  return none;
}

TEST(PacketJson, UsesTheProtoFieldNamesAndRawValues) {
  TextSink out;
  append_packet_json(fixture_of(stridecam_link_Packet_frame_tag), out);
  EXPECT_EQ(std::string(out.view()),
            "{\"frame\":{\"frame\":1234,\"sensor_time_us\":10283333,\"valid\":true,"
            "\"segment_cdeg\":[612,-1205,2533,-1799,-4321,17999,9001,-17999]}}");
  out.clear();
  append_packet_json(fixture_of(stridecam_link_Packet_gait_event_tag), out);
  EXPECT_EQ(std::string(out.view()),
            "{\"gait_event\":{\"side\":\"SIDE_LEFT\",\"kind\":\"KIND_TOE_OFF\",\"frame\":1240,"
            "\"time_us\":10336123}}");
}

TEST(PacketJson, LeavesOutAnAbsentTemperature) {
  TextSink out;
  append_packet_json(fixture_of(stridecam_link_Packet_status_tag), out);
  EXPECT_NE(out.view().find("\"soc_temperature_cdeg\":-1250"), std::string_view::npos);
  out.clear();
  append_packet_json(fixture_of(stridecam_link_Packet_summary_tag), out);
  EXPECT_EQ(out.view().find("soc_temperature_cdeg"), std::string_view::npos);
  EXPECT_FALSE(out.truncated());
}

TEST(PacketCsv, ExpandsABatchIntoFrameRowsLikeAnglesCsv) {
  CsvPacketWriter csv;
  TextSink out;
  csv.append(fixture_of(stridecam_link_Packet_frame_batch_tag), out);
  EXPECT_EQ(std::string(out.view()),
            "#frame,frame,time_s,valid,trunk,pelvis,r_thigh,l_thigh,r_shank,l_shank,r_foot,l_foot,"
            "fit\n"
            "frame,2000,16.666667,1,0.13,-10.10,20.07,-30.04,40.01,-49.98,59.95,-69.92,\n"
            "frame,2004,16.700000,0,,,,,,,,,\n"
            "frame,2008,16.733334,1,79.89,-89.86,99.83,-109.80,119.77,-129.74,139.71,-149.68,\n");
  out.clear();
  csv.append(fixture_of(stridecam_link_Packet_frame_tag), out);
  EXPECT_EQ(out.view().substr(0, 5), "frame") << "the header is written once";
}

stridecam_link_Packet session_start_with(const char* device_id, const char* firmware) {
  stridecam_link_Packet p = fixture_of(stridecam_link_Packet_session_start_tag);
  EXPECT_EQ(p.which_body, stridecam_link_Packet_session_start_tag);
  EXPECT_TRUE(set_wire_string(p.body.session_start.device_id, device_id));
  EXPECT_TRUE(set_wire_string(p.body.session_start.firmware_version, firmware));
  return p;
}

TEST(PacketJson, EscapesControlCharactersInStrings) {
  TextSink out;
  append_packet_json(session_start_with("a\nb\x01"
                                        "c\t\"\\",
                                        "v\r1"),
                     out);
  EXPECT_NE(out.view().find(R"("device_id":"a\nb\u0001c\t\"\\")"), std::string_view::npos)
      << out.view();
  EXPECT_NE(out.view().find(R"("firmware_version":"v\r1")"), std::string_view::npos) << out.view();
  for (char c : out.view())
    EXPECT_GE(static_cast<unsigned char>(c), 0x20) << "no raw control character in JSON";
}

TEST(PacketCsv, QuotesStringsWithCommasQuotesAndNewlines) {
  CsvPacketWriter csv;
  TextSink out;
  csv.append(session_start_with("rig, left", "say \"hi\"\nnow"), out);
  const std::string text(out.view());
  const std::string row = text.substr(text.find("\nsession_start,") + 1);
  EXPECT_EQ(row.substr(0, row.find(",\"say")), "session_start,1,\"rig, left\"");
  EXPECT_NE(row.find(",\"say \"\"hi\"\"\nnow\","), std::string::npos) << row;
  EXPECT_EQ(std::string(CsvField("plain-id").c_str()), "plain-id") << "quoted only when needed";
}

}  // namespace
}  // namespace stridecam::protocol
