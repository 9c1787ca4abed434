// Human- and machine-readable forms of a decoded Packet, for
// `stridecam decode` and the interoperability tests.
//
// JSON: one object per packet, the protobuf JSON mapping with the .proto's own
// field names and enum value names, every field of the struct present (an
// unset optional or submessage is left out), raw wire units.
//
// CSV: one row per packet, or per frame for a FrameBatch; first column the
// packet type. Frame rows follow angles.csv (frame, time_s, valid, the eight
// segment angles in degrees, then fit in [0, 1], empty when the frame is
// invalid or its device older than the field); other types have their own columns,
// announced by a "#<type>,..." header row the first time the type appears.
#pragma once

#include <cstdint>

#include "app/protocol/packet_codec.hpp"
#include "app/protocol/stridecam_link.pb.h"
#include "app/protocol/text_sink.hpp"

namespace stridecam::protocol {

const char* packet_type_name(const stridecam_link_Packet& packet);  // "frame", "gait_event", ...

void append_packet_json(const stridecam_link_Packet& packet, TextSink& out);

// One CSV field as RFC 4180 writes it: quoted (inner quotes doubled) when it
// holds a comma, quote, CR or LF, else as it is. Sized for the packets'
// strings (kMaxWireStringBytes); use it inside the one append that writes
// the row: CsvField(s.device_id).c_str().
class CsvField {
 public:
  explicit CsvField(const char* text);
  const char* c_str() const { return field_; }

 private:
  char field_[2 * kMaxWireStringBytes + 3] = {};  // every byte a quote, plus the outer two
};

class CsvPacketWriter {
 public:
  // Appends the rows (and any first-time header row) of one packet.
  void append(const stridecam_link_Packet& packet, TextSink& out);

 private:
  void header_once(int type_index, const char* header, TextSink& out);
  bool header_written_[8] = {};
};

}  // namespace stridecam::protocol
