#include "test_support.hpp"

namespace p2p::bt::testing {
namespace {

TEST(Fallback, SucceedsAtTheFirstSuccessWithoutTickingLaterChildren) {
  Harness h;
  h.action("A", {kFailure});
  auto& b = h.action("B");
  auto& c = h.action("C");
  Tree tree = h.load("<Fallback><A/><B/><C/></Fallback>");
  EXPECT_EQ(tree.tickOnce(), kSuccess);
  EXPECT_EQ(b.ticks, 1);
  EXPECT_EQ(c.ticks, 0);
}

TEST(Fallback, FailsWhenEveryChildFails) {
  Harness h;
  auto& a = h.action("A", {kFailure});
  auto& b = h.action("B", {kFailure});
  Tree tree = h.load("<Fallback><A/><B/></Fallback>");
  EXPECT_EQ(tree.tickOnce(), kFailure);
  EXPECT_EQ(a.ticks, 1);
  EXPECT_EQ(b.ticks, 1);
}

TEST(Fallback, ResumesTheRunningChildWithoutReTickingEarlierOnes) {
  Harness h;
  auto& a = h.action("A", {kFailure});
  auto& b = h.action("B", {kRunning, kSuccess});
  Tree tree = h.load("<Fallback><A/><B/></Fallback>");
  EXPECT_EQ(tickTimes(tree, 2), (Statuses{kRunning, kSuccess}));
  EXPECT_EQ(a.ticks, 1);
  EXPECT_EQ(b.ticks, 2);
}

TEST(ReactiveFallback, HaltsTheRunningChildWhenAnEarlierChildSucceeds) {
  Harness h;
  auto& goal_reached = h.condition("GoalReached", {kFailure, kFailure, kSuccess});
  auto& drive = h.action("Drive", {kRunning});
  Tree tree = h.load("<ReactiveFallback><GoalReached/><Drive/></ReactiveFallback>");
  EXPECT_EQ(tickTimes(tree, 3), (Statuses{kRunning, kRunning, kSuccess}));
  EXPECT_EQ(goal_reached.ticks, 3);
  EXPECT_EQ(drive.ticks, 2);
  EXPECT_EQ(drive.halts, 1);
}

TEST(ReactiveFallback, FailsWhenEveryChildFails) {
  Harness h;
  h.condition("A", {kFailure});
  h.condition("B", {kFailure});
  Tree tree = h.load("<ReactiveFallback><A/><B/></ReactiveFallback>");
  EXPECT_EQ(tree.tickOnce(), kFailure);
}

}  // namespace
}  // namespace p2p::bt::testing
