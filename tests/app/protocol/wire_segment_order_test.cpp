// The wire's segment order is BodySegment's: the order stridecam_link.proto
// documents for every angle array, checked member by member against the enum.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "algo/body/body_model.hpp"
#include "app/protocol/frame_sample.hpp"

namespace stridecam::protocol {
namespace {

// "0 trunk, 1 pelvis, ..." from the line after the .proto's segment-order comment.
std::vector<std::pair<int, std::string>> proto_segment_order() {
  std::ifstream proto(STRIDECAM_LINK_PROTO);
  std::string line;
  while (std::getline(proto, line))
    if (line.find("Segment order of every angle array on the wire") != std::string::npos) break;
  std::getline(proto, line);
  std::vector<std::pair<int, std::string>> order;
  std::istringstream entries(line.substr(line.find_first_not_of("/ ")));
  std::string entry;
  while (std::getline(entries, entry, ',')) {
    std::istringstream fields(entry);
    int index = -1;
    std::string name;
    fields >> index >> name;
    order.emplace_back(index, name);
  }
  return order;
}

TEST(WireSegmentOrder, TheProtoListsEveryBodySegmentAtItsIndex) {
  const auto order = proto_segment_order();
  ASSERT_EQ(order.size(), static_cast<std::size_t>(kBodySegmentCount)) << STRIDECAM_LINK_PROTO;
  EXPECT_EQ(kSegmentCount, order.size());
  for (int i = 0; i < kBodySegmentCount; ++i) {
    EXPECT_EQ(order[i].first, i);
    EXPECT_EQ(order[i].second, segment_name(static_cast<BodySegment>(i))) << "wire index " << i;
  }
  EXPECT_EQ(index_of(BodySegment::kTrunk), 0);
  EXPECT_EQ(index_of(BodySegment::kLeftFoot), 7);
}

}  // namespace
}  // namespace stridecam::protocol
