// One packet of every type the device emits, every field set to a value that
// is not its default (negative angles, 64-bit times, a partial batch, the
// optional temperature), so a client that drops or misreads any field fails.
#pragma once

#include <vector>

#include "app/protocol/stridecam_link.pb.h"

namespace stridecam::protocol::testing {

std::vector<stridecam_link_Packet> make_fixture_packets();

}  // namespace stridecam::protocol::testing
