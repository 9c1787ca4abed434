#include "app/device/session_state_machine.hpp"

#include <gtest/gtest.h>

namespace stridecam::device {
namespace {

using In = DeviceInput;
using St = DeviceState;

TEST(SessionStateMachine, AFullSession) {
  SessionStateMachine m;
  Reaction r = m.on(In::kShortPress);
  EXPECT_TRUE(r.start_session);
  EXPECT_EQ(m.state(), St::kLearningBackground);
  EXPECT_FALSE(m.on(In::kModelReady).accepted) << "no model before the background";
  EXPECT_TRUE(m.on(In::kBackgroundLearned).accepted);
  EXPECT_EQ(m.state(), St::kGeneratingModel);
  EXPECT_TRUE(m.on(In::kModelReady).accepted);
  EXPECT_EQ(m.state(), St::kTracking);
  r = m.on(In::kShortPress);
  EXPECT_TRUE(r.stop_session);
  EXPECT_EQ(r.end, SessionEnd::kButton);
  EXPECT_EQ(m.state(), St::kStopping);
  EXPECT_FALSE(m.on(In::kShortPress).accepted) << "presses while saving are ignored";
  EXPECT_TRUE(m.on(In::kStopped).accepted);
  EXPECT_EQ(m.state(), St::kIdle);
  EXPECT_EQ(m.ignored_inputs(), 2u);
}

TEST(SessionStateMachine, LongPressAndErrorsGoToSafeCameraLossToIdle) {
  SessionStateMachine m;
  (void)m.on(In::kShortPress);
  Reaction r = m.on(In::kLongPress);
  EXPECT_EQ(r.end, SessionEnd::kSafeStop);
  (void)m.on(In::kStopped);
  EXPECT_EQ(m.state(), St::kSafe);
  EXPECT_TRUE(m.on(In::kShortPress).accepted);
  EXPECT_EQ(m.state(), St::kIdle);

  (void)m.on(In::kShortPress);
  (void)m.on(In::kBackgroundLearned);
  r = m.on(In::kCameraLost);
  EXPECT_TRUE(r.stop_session);
  EXPECT_EQ(r.end, SessionEnd::kCameraLost);
  (void)m.on(In::kStopped);
  EXPECT_EQ(m.state(), St::kIdle);

  (void)m.on(In::kShortPress);
  r = m.on(In::kError);
  EXPECT_EQ(r.end, SessionEnd::kError);
  (void)m.on(In::kStopped);
  EXPECT_EQ(m.state(), St::kSafe);

  (void)m.on(In::kLongPress);
  EXPECT_EQ(m.state(), St::kIdle);
  (void)m.on(In::kShortPress);
  EXPECT_FALSE(m.on(In::kStartFailed).stop_session) << "nothing started: nothing to stop";
  EXPECT_EQ(m.state(), St::kSafe);
}

TEST(SessionStateMachine, EveryInputInEveryStateLeavesADefinedState) {
  for (int s = 0; s < 6; ++s) {
    for (int i = 0; i < 8; ++i) {
      SessionStateMachine m;
      // Reach state s through legal inputs.
      const In path[][4] = {{},
                            {In::kShortPress},
                            {In::kShortPress, In::kBackgroundLearned},
                            {In::kShortPress, In::kBackgroundLearned, In::kModelReady},
                            {In::kShortPress, In::kShortPress},
                            {In::kLongPress}};
      const int lengths[] = {0, 1, 2, 3, 2, 1};
      for (int k = 0; k < lengths[s]; ++k)
        (void)m.on(path[s][k]);
      ASSERT_EQ(static_cast<int>(m.state()), s);
      const Reaction r = m.on(static_cast<In>(i));
      EXPECT_LE(static_cast<int>(m.state()), 5);
      EXPECT_FALSE(r.start_session && r.stop_session);
      if (r.stop_session) {
        EXPECT_EQ(m.state(), St::kStopping);
      }
      if (r.start_session) {
        EXPECT_EQ(m.state(), St::kLearningBackground);
      }
    }
  }
}

}  // namespace
}  // namespace stridecam::device
