// events.csv from both writers: analyze's nearest frame and 4 decimals, the
// device's session-relative frame and 6 decimals.
#include "app/contract/events_csv.hpp"

#include <gtest/gtest.h>

#include <array>
#include <vector>

namespace stridecam::contract {
namespace {

TEST(EventsCsv, AnalyzeWritesTheHeaderAndOneRowPerEvent) {
  const std::vector<GaitEvent> events = {{kRight, GaitEventType::kFootStrike, 1.23456, 148.1475},
                                         {kLeft, GaitEventType::kToeOff, 1.5, 179.6}};
  EXPECT_EQ(format_events_csv(events),
            "side,event,frame,time_s\n"
            "r,foot_strike,148,1.2346\n"
            "l,toe_off,180,1.5000\n");
  EXPECT_EQ(format_events_csv({}), kEventsCsvHeader);
}

TEST(EventsCsv, TheDeviceWritesOneRowIntoItsBuffer) {
  std::array<char, 64> buffer{};
  const GaitEvent e{kLeft, GaitEventType::kToeOff, 8.5, 680.0};
  EXPECT_EQ(format_live_event_row(buffer, e, 180, 1.2345678), "l,toe_off,180,1.234568\n");
  std::array<char, 8> small{};
  EXPECT_TRUE(format_live_event_row(small, e, 180, 1.5).empty());
}

}  // namespace
}  // namespace stridecam::contract
