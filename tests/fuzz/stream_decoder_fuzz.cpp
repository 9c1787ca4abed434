// Fuzz target: everything that reads untrusted link bytes (`stridecam
// decode`, the device's reader). First input byte selects the path:
//   even: the rest is a raw byte stream for StreamDecoder (COBS, CRC, resync,
//         sequence tracking, the end of input);
//   odd:  the rest is a protobuf payload, decoded directly and also wrapped in
//         a valid link frame, so nanopb and the packet checks are reached
//         without the fuzzer having to forge CRC-32s.
// Invariants: no crash; every packet the decoder hands out is well formed,
// re-encodes within Packet_size, and prints as JSON that is UTF-8 without a
// raw control character; every byte is counted.
#include <array>
#include <cstdint>
#include <span>

#include "app/protocol/link_frame.hpp"
#include "app/protocol/packet_codec.hpp"
#include "app/protocol/packet_text.hpp"
#include "app/protocol/stream_decoder.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace {

using namespace stridecam::protocol;
using stridecam::fuzz::require;

void check_accepted(const stridecam_link_Packet& packet, std::uint32_t /*sequence*/) {
  require(is_well_formed(packet));
  std::array<std::uint8_t, kMaxPayloadBytes> reencoded;
  require(encode_packet(packet, reencoded).has_value());
  TextSink json;
  append_packet_json(packet, json);
  require(is_utf8(json.view()));
  for (char c : json.view())
    require(static_cast<unsigned char>(c) >= 0x20);
  TextSink csv;
  CsvPacketWriter().append(packet, csv);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::span<const std::uint8_t> rest(data + 1, size - 1);
  StreamDecoder decoder;
  if ((data[0] & 1U) == 0) {
    decoder.feed(rest, check_accepted);
    decoder.finish();
    const DecoderCounters& c = decoder.counters();
    require(c.bytes == size - 1);
    // Each gap is below 2^31: a larger count is an underflow (a late packet
    // taken off a gap that was never counted).
    require(c.packets_missed <= (std::uint64_t{1} << 31) * c.packets);
    return 0;
  }
  stridecam_link_Packet packet;
  if (decode_packet(rest, packet)) check_accepted(packet, 0);
  std::array<std::uint8_t, kMaxWireFrameBytes + 1> wire;
  wire[0] = kFrameDelimiter;
  const auto length = write_link_frame(data[0], rest, std::span(wire).subspan(1));
  if (!length) return 0;
  decoder.feed(std::span(wire.data(), *length + 1), check_accepted);
  return 0;
}
