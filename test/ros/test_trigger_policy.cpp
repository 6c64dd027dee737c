// The trigger's rules for inputs and runs: bounds, per-incident budgets, coalescing of
// arrivals during a run, the rate limit. No roscore needed.
#include <string>

#include <gtest/gtest.h>

#include "prompts_to_pavement/ros/trigger_policy.hpp"

namespace p2p::ros_nodes {
namespace {

using Kind = IncidentGate::Kind;

const geometry::Pose2D kGoal{120.0, -1.75, 0.0};

Incident at(double x, geometry::Pose2D goal = kGoal) {
  return {goal, {x, -1.75, 0.0}};
}

TEST(InstructionRefusal, AcceptsUpToTheLimitAndNamesTheLengthBeyondIt) {
  const TriggerLimits limits;
  EXPECT_FALSE(instructionRefusal("pull over and stop", limits).has_value());
  EXPECT_FALSE(instructionRefusal(std::string(500, 'a'), limits).has_value());
  const auto refusal = instructionRefusal(std::string(1000000, 'a'), limits);
  ASSERT_TRUE(refusal.has_value());
  EXPECT_EQ(*refusal, "the instruction has 1000000 characters; the limit is 500");
}

TEST(InstructionRefusal, RefusesBlankText) {
  const auto refusal = instructionRefusal(" \t\n", TriggerLimits{});
  ASSERT_TRUE(refusal.has_value());
  EXPECT_EQ(refusal->rfind("the instruction is empty", 0), 0U);
}

TEST(FailureSizeRefusal, NamesSizeAndLimit) {
  TriggerLimits limits;
  limits.max_failure_bytes = 100;
  EXPECT_FALSE(failureSizeRefusal(100, limits).has_value());
  EXPECT_EQ(failureSizeRefusal(101, limits).value(),
            "the failure report has 101 bytes; the limit is 100");
}

TEST(ServerUnavailable, RecognisesBothServersInsideALeafMessage) {
  EXPECT_EQ(serverUnavailableReason("planner_server"), "planner_server unavailable");
  EXPECT_TRUE(isServerUnavailable("no_path_within_budget: planner_server unavailable"));
  EXPECT_TRUE(isServerUnavailable("controller_server unavailable"));
  EXPECT_FALSE(isServerUnavailable("no_path_within_budget: no path within 200 ms"));
  EXPECT_FALSE(isServerUnavailable("camera unavailable"));
}

TEST(IncidentGate, BudgetCountsPerIncidentThenAsksTheOperatorOnce) {
  IncidentGate gate{TriggerLimits{}, repair::BudgetSettings{}};
  EXPECT_EQ(gate.offerFailure(at(50.0), 0.0), Admission::run);
  EXPECT_EQ(gate.finishRun(1), std::nullopt);
  // The car moved a few metres under the patch and failed again: the same incident.
  EXPECT_EQ(gate.offerFailure(at(54.0), 20.0), Admission::run);
  EXPECT_EQ(gate.finishRun(1), std::nullopt);
  EXPECT_EQ(gate.incidentRuns(), 2);
  EXPECT_EQ(gate.offerFailure(at(55.0), 40.0), Admission::budget_spent);
  EXPECT_EQ(gate.offerFailure(at(55.0), 60.0), Admission::budget_spent_again);
  EXPECT_FALSE(gate.running());
}

TEST(IncidentGate, AFailureFarAwayOrForAnotherGoalIsANewIncident) {
  IncidentGate gate{TriggerLimits{}, repair::BudgetSettings{}};
  for (double t : {0.0, 20.0}) {
    ASSERT_EQ(gate.offerFailure(at(50.0), t), Admission::run);
    gate.finishRun(1);
  }
  EXPECT_EQ(gate.offerFailure(at(90.0), 40.0), Admission::run);
  EXPECT_EQ(gate.incidentRuns(), 0);
  EXPECT_EQ(gate.incidentRunsLeft(), 2);
  gate.finishRun(1);
  EXPECT_EQ(gate.incidentRuns(), 1);
  EXPECT_EQ(gate.offerFailure(at(90.0, {200.0, -1.75, 0.0}), 60.0), Admission::run);
  EXPECT_EQ(gate.incidentRunsLeft(), 2);
}

TEST(IncidentGate, ResetStartsTheBudgetOver) {
  IncidentGate gate{TriggerLimits{}, repair::BudgetSettings{}};
  for (double t : {0.0, 20.0}) {
    ASSERT_EQ(gate.offerFailure(at(50.0), t), Admission::run);
    gate.finishRun(1);
  }
  ASSERT_EQ(gate.offerFailure(at(50.0), 40.0), Admission::budget_spent);
  gate.reset();
  EXPECT_EQ(gate.offerFailure(at(50.0), 60.0), Admission::run);
  EXPECT_EQ(gate.incidentRunsLeft(), 2);
}

TEST(IncidentGate, InstructionsNeverUseTheBudgetAndRunAfterItIsSpent) {
  IncidentGate gate{TriggerLimits{}, repair::BudgetSettings{}};
  for (double t : {0.0, 11.0, 22.0, 33.0}) {
    ASSERT_EQ(gate.offerInstruction(t), Admission::run);
    gate.finishRun(1);
  }
  EXPECT_EQ(gate.incidentRuns(), 0);
  for (double t : {44.0, 55.0}) {
    ASSERT_EQ(gate.offerFailure(at(50.0), t), Admission::run);
    gate.finishRun(1);
  }
  ASSERT_EQ(gate.offerFailure(at(50.0), 66.0), Admission::budget_spent);
  EXPECT_EQ(gate.offerInstruction(77.0), Admission::run);
}

TEST(IncidentGate, ArrivalsDuringARunCoalesceIntoOneFollowUp) {
  TriggerLimits limits;
  limits.max_arrivals_per_window = 100;
  IncidentGate gate{limits, repair::BudgetSettings{}};
  ASSERT_EQ(gate.offerInstruction(0.0), Admission::run);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(gate.offerInstruction(0.1), Admission::follow_up);
  EXPECT_EQ(gate.finishRun(1), Kind::instruction);
  EXPECT_TRUE(gate.running());
  EXPECT_EQ(gate.finishRun(1), std::nullopt);
  EXPECT_FALSE(gate.running());
}

TEST(IncidentGate, AWaitingInstructionIsKeptOverALaterFailure) {
  IncidentGate gate{TriggerLimits{}, repair::BudgetSettings{}};
  ASSERT_EQ(gate.offerFailure(at(50.0), 0.0), Admission::run);
  EXPECT_EQ(gate.offerInstruction(1.0), Admission::follow_up);
  EXPECT_EQ(gate.offerFailure(at(50.0), 2.0), Admission::superseded);
  EXPECT_EQ(gate.finishRun(1), Kind::instruction);
  EXPECT_EQ(gate.incidentRuns(), 1);
}

TEST(IncidentGate, AFailureFollowUpHasWhatTheRunBeforeItLeft) {
  IncidentGate gate{TriggerLimits{}, repair::BudgetSettings{}};
  ASSERT_EQ(gate.offerFailure(at(50.0), 0.0), Admission::run);
  EXPECT_EQ(gate.offerFailure(at(51.0), 1.0), Admission::follow_up);
  EXPECT_EQ(gate.incidentRuns(), 0);
  EXPECT_EQ(gate.finishRun(1), Kind::failure);
  EXPECT_EQ(gate.incidentRuns(), 1);
  EXPECT_EQ(gate.incidentRunsLeft(), 1);
  EXPECT_EQ(gate.finishRun(1), std::nullopt);
  EXPECT_EQ(gate.offerFailure(at(51.0), 2.0), Admission::budget_spent);
}

TEST(IncidentGate, ARunThatReAskedSpendsEveryPipelineRunItUsed) {
  IncidentGate gate{TriggerLimits{}, repair::BudgetSettings{}};
  ASSERT_EQ(gate.offerFailure(at(50.0), 0.0), Admission::run);
  EXPECT_EQ(gate.offerFailure(at(52.0), 1.0), Admission::follow_up);
  // The first patch failed verification and the agents were asked again: two runs.
  EXPECT_EQ(gate.finishRun(2), Kind::failure);
  EXPECT_EQ(gate.incidentRunsLeft(), 0);
  EXPECT_EQ(gate.finishRun(0), std::nullopt);
  EXPECT_EQ(gate.offerFailure(at(52.0), 3.0), Admission::budget_spent);
}

TEST(IncidentGate, FloodsAreRateLimitedPerWindow) {
  IncidentGate gate{TriggerLimits{}, repair::BudgetSettings{}};  // 5 arrivals per 10 s
  int admitted = 0;
  int limited = 0;
  for (int i = 0; i < 100; ++i) {
    const Admission admission = gate.offerInstruction(i * 0.019);
    if (admission == Admission::rate_limited) {
      ++limited;
    } else {
      ++admitted;
    }
    if (i == 50) gate.finishRun(1);
  }
  EXPECT_EQ(admitted, 5);
  EXPECT_EQ(limited, 95);
  // The window has passed: arrivals are admitted again.
  EXPECT_NE(gate.offerInstruction(12.0), Admission::rate_limited);
}

}  // namespace
}  // namespace p2p::ros_nodes
