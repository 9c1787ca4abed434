// libFuzzer target for everything that reads untrusted link bytes.
// First input byte selects the path:
//   even: the rest is a raw byte stream for StreamDecoder (COBS, CRC, resync);
//   odd:  the rest is a protobuf payload, decoded directly and also wrapped in
//         a valid link frame, so nanopb and the packet checks are reached
//         without the fuzzer having to forge CRC-32s.
// Invariants: no crash, and every packet the decoder accepts is well formed
// and re-encodes within the generated Packet_size bound.
#include <array>
#include <cstdint>
#include <cstdlib>
#include <span>

#include "app/protocol/link_frame.hpp"
#include "app/protocol/packet_codec.hpp"
#include "app/protocol/stream_decoder.hpp"

namespace {

using namespace stridecam::protocol;

void require(bool condition) {
  if (!condition) std::abort();
}

void check_accepted(const stridecam_link_Packet& packet, std::uint32_t /*sequence*/) {
  require(is_well_formed(packet));
  std::array<std::uint8_t, kMaxPayloadBytes> reencoded;
  require(encode_packet(packet, reencoded).has_value());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::span<const std::uint8_t> rest(data + 1, size - 1);
  StreamDecoder decoder;
  if ((data[0] & 1U) == 0) {
    decoder.feed(rest, check_accepted);
    const std::array<std::uint8_t, 1> delimiter{kFrameDelimiter};
    decoder.feed(delimiter, check_accepted);
    const DecoderCounters& c = decoder.counters();
    require(c.bytes == size);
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
