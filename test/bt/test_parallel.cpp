#include "test_support.hpp"

namespace p2p::bt::testing {
namespace {

TEST(Parallel, ByDefaultNeedsEverySuccessAndDoesNotReTickCompletedChildren) {
  Harness h;
  auto& a = h.action("A");
  auto& b = h.action("B", {kRunning, kSuccess});
  auto& c = h.action("C", {kRunning, kRunning, kSuccess});
  Tree tree = h.load("<Parallel><A/><B/><C/></Parallel>");
  EXPECT_EQ(tickTimes(tree, 3), (Statuses{kRunning, kRunning, kSuccess}));
  EXPECT_EQ(a.ticks, 1);
  EXPECT_EQ(b.ticks, 2);
  EXPECT_EQ(c.ticks, 3);
}

TEST(Parallel, ByDefaultOneFailureFailsAndHaltsTheRunningChildren) {
  Harness h;
  auto& a = h.action("A", {kRunning});
  h.action("B", {kFailure});
  Tree tree = h.load("<Parallel><A/><B/></Parallel>");
  EXPECT_EQ(tree.tickOnce(), kFailure);
  EXPECT_EQ(a.halts, 1);
}

TEST(Parallel, SucceedsAtSuccessCountAndHaltsTheOthers) {
  Harness h;
  auto& a = h.action("A", {kRunning});
  h.action("B");
  Tree tree = h.load("<Parallel success_count=\"1\"><A/><B/></Parallel>");
  EXPECT_EQ(tree.tickOnce(), kSuccess);
  EXPECT_EQ(a.halts, 1);
}

TEST(Parallel, FailsAtFailureCountBeforeTickingLaterChildren) {
  Harness h;
  h.action("A", {kFailure});
  h.action("B", {kFailure});
  auto& c = h.action("C", {kRunning});
  Tree tree = h.load("<Parallel success_count=\"1\" failure_count=\"2\"><A/><B/><C/></Parallel>");
  EXPECT_EQ(tree.tickOnce(), kFailure);
  EXPECT_EQ(c.ticks, 0);
}

TEST(Parallel, NegativeSuccessCountCountsBackFromTheNumberOfChildren) {
  Harness h;
  h.action("A");
  h.action("B");
  auto& c = h.action("C", {kRunning});
  Tree tree = h.load("<Parallel success_count=\"-2\"><A/><B/><C/></Parallel>");
  EXPECT_EQ(tree.tickOnce(), kSuccess);
  EXPECT_EQ(c.ticks, 0);
}

TEST(Parallel, FailsAsSoonAsSuccessBecomesImpossible) {
  Harness h;
  h.action("A", {kFailure});
  h.action("B", {kFailure});
  auto& c = h.action("C", {kRunning});
  Tree tree = h.load("<Parallel success_count=\"2\" failure_count=\"3\"><A/><B/><C/></Parallel>");
  EXPECT_EQ(tree.tickOnce(), kFailure);
  EXPECT_EQ(c.ticks, 0);
}

TEST(Parallel, StartsFreshAfterCompleting) {
  Harness h;
  auto& a = h.action("A");
  auto& b = h.action("B");
  Tree tree = h.load("<Parallel><A/><B/></Parallel>");
  EXPECT_EQ(tickTimes(tree, 2), (Statuses{kSuccess, kSuccess}));
  EXPECT_EQ(a.ticks, 2);
  EXPECT_EQ(b.ticks, 2);
}

}  // namespace
}  // namespace p2p::bt::testing
