#include <gtest/gtest.h>

#include "prompts_to_pavement/sim/step_gate.hpp"

namespace p2p::sim {
namespace {

using Nodes = std::vector<std::string>;

constexpr SimNanos kMs = 1000000;

TEST(StepGate, StepsFreelyWithoutParticipants) {
  const StepGate gate;
  EXPECT_EQ(gate.waitingFor(0), Nodes{});
  EXPECT_EQ(gate.waitingFor(1000 * kMs), Nodes{});
}

TEST(StepGate, HoldsTheFirstStepUntilEachExpectedNodeReports) {
  StepGate gate({"/bt_navigator", "/controller_server"});
  EXPECT_EQ(gate.waitingFor(1000 * kMs), (Nodes{"/bt_navigator", "/controller_server"}));
  gate.report({"/controller_server", 0, 0});
  EXPECT_EQ(gate.waitingFor(1000 * kMs), Nodes{"/bt_navigator"});
  gate.report({"/bt_navigator", 1100 * kMs, 0});
  EXPECT_EQ(gate.waitingFor(1000 * kMs), Nodes{});
}

TEST(StepGate, WaitsForANodeFromItsDueTimeUntilItReportsAgain) {
  StepGate gate;
  gate.report({"/controller_server", 1050 * kMs, 0});
  EXPECT_EQ(gate.waitingFor(1040 * kMs), Nodes{});
  // 1050 is not on the 20 ms grid: the first state at or after it is the one it needs.
  EXPECT_EQ(gate.waitingFor(1060 * kMs), Nodes{"/controller_server"});
  gate.report({"/controller_server", 1100 * kMs, 0});
  EXPECT_EQ(gate.waitingFor(1060 * kMs), Nodes{});
  EXPECT_EQ(gate.waitingFor(1100 * kMs), Nodes{"/controller_server"});
}

TEST(StepGate, ANodeWithNothingDueIsNotWaitedFor) {
  StepGate gate;
  gate.report({"/controller_server", 1050 * kMs, 0});
  gate.report({"/controller_server", 0, 0});
  EXPECT_EQ(gate.waitingFor(5000 * kMs), Nodes{});
}

TEST(StepGate, WaitsUntilTheNodesNewestCommandHasArrived) {
  StepGate gate;
  gate.report({"/controller_server", 1100 * kMs, 1040 * kMs});
  EXPECT_EQ(gate.waitingFor(1040 * kMs), Nodes{"/controller_server"});
  gate.onCommand(1020 * kMs);  // an older command, still on its way before the newest
  EXPECT_EQ(gate.waitingFor(1040 * kMs), Nodes{"/controller_server"});
  gate.onCommand(1040 * kMs);
  EXPECT_EQ(gate.waitingFor(1040 * kMs), Nodes{});
  // A late older command does not undo it.
  gate.onCommand(1000 * kMs);
  EXPECT_EQ(gate.waitingFor(1040 * kMs), Nodes{});
}

TEST(StepGate, AReleasedNodeIsNotWaitedForUntilItReportsAgain) {
  StepGate gate({"/bt_navigator"});
  gate.report({"/controller_server", 1050 * kMs, 0});
  gate.release("/controller_server");
  gate.release("/bt_navigator");
  EXPECT_EQ(gate.waitingFor(2000 * kMs), Nodes{});
  gate.report({"/controller_server", 2000 * kMs, 0});
  EXPECT_EQ(gate.waitingFor(2000 * kMs), Nodes{"/controller_server"});
}

TEST(StepGate, ACommandGivenUpOnIsNotWaitedForAgain) {
  StepGate gate;
  gate.report({"/bt_navigator", 1100 * kMs, 1000 * kMs});
  EXPECT_EQ(gate.waitingFor(1000 * kMs), Nodes{"/bt_navigator"});
  gate.release("/bt_navigator");
  // The same stop in its next report: lost on the way, not waited for again.
  gate.report({"/bt_navigator", 1200 * kMs, 1000 * kMs});
  EXPECT_EQ(gate.waitingFor(1100 * kMs), Nodes{});
  // A newer one is.
  gate.report({"/bt_navigator", 1300 * kMs, 1200 * kMs});
  EXPECT_EQ(gate.waitingFor(1200 * kMs), Nodes{"/bt_navigator"});
}

}  // namespace
}  // namespace p2p::sim
