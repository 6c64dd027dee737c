// The repair loop both stacks share: its budget per incident, the failure context it sends,
// the lines it reports, and how each way a repair can end comes out of it. The agents answer
// from a fake chat-completions server over loopback HTTP.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "prompts_to_pavement/agents/bt_validator.hpp"
#include "prompts_to_pavement/agents/pipeline.hpp"
#include "prompts_to_pavement/bt/catalog.hpp"
#include "prompts_to_pavement/library/patch_library.hpp"
#include "prompts_to_pavement/repair/failure_context.hpp"
#include "prompts_to_pavement/repair/incident_budget.hpp"
#include "prompts_to_pavement/repair/repair_loop.hpp"
// After the repair headers: httplib's headers must not precede Eigen's.
#include "../agents/fake_server.hpp"

namespace p2p::repair {
namespace {

using agents::testing::completionBody;
using agents::testing::errorBody;
using agents::testing::FakeChatServer;
using agents::testing::sceneAnswer;
using agents::testing::ScriptedReply;
using nlohmann::json;

const geometry::Pose2D kGoal{120.0, -1.75, 0.0};

Incident at(double x, geometry::Pose2D goal = kGoal) {
  return {goal, {x, -1.75, 0.0}};
}

TEST(IncidentBudget, ANewIncidentHasTheWholeBudgetAndTheSameOneSharesIt) {
  IncidentBudget budget(BudgetSettings{3, 10.0});
  EXPECT_EQ(budget.runsLeftFor(at(50.0)), 3);
  EXPECT_EQ(budget.enter(at(50.0)), 3);
  budget.spend(2);
  // A few metres on, under the patch: the same blockage.
  EXPECT_TRUE(budget.sameIncident(at(59.0)));
  EXPECT_EQ(budget.enter(at(59.0)), 1);
  EXPECT_EQ(budget.spent(), 2);
  // Farther than the radius from the incident's first failure, or for another goal: new.
  EXPECT_EQ(budget.runsLeftFor(at(60.5)), 3);
  EXPECT_EQ(budget.runsLeftFor(at(50.0, {300.0, -1.75, 0.0})), 3);
  EXPECT_EQ(budget.spent(), 2) << "runsLeftFor changes nothing";
  EXPECT_EQ(budget.enter(at(170.0)), 3);
  EXPECT_EQ(budget.spent(), 0);
}

TEST(IncidentBudget, SpendingBeyondTheBudgetLeavesNoneAndResetForgetsTheIncident) {
  IncidentBudget budget;
  budget.enter(at(50.0));
  budget.spend(5);
  EXPECT_EQ(budget.runsLeft(), 0);
  EXPECT_EQ(budget.runsLeftFor(at(50.0)), 0);
  budget.reset();
  EXPECT_FALSE(budget.sameIncident(at(50.0)));
  EXPECT_EQ(budget.enter(at(50.0)), 2);
}

TEST(FailureContext, SplitsTheRootFailureAtItsFirstSeparator) {
  const NodePathAndReason split =
      splitFailureReason("/MainTree/FollowPath: blocked: obstacle 4.1 m ahead");
  EXPECT_EQ(split.failed_node_path, "/MainTree/FollowPath");
  EXPECT_EQ(split.reason, "blocked: obstacle 4.1 m ahead");
  const NodePathAndReason bare = splitFailureReason("no progress");
  EXPECT_EQ(bare.failed_node_path, "");
  EXPECT_EQ(bare.reason, "no progress");
}

TEST(FailureContext, CarriesTheFieldsOfBtFailureAndTheGroundedContextOnlyWhenSensed) {
  FailureContext context;
  context.tree_id = "MainTree";
  context.failed_node_path = "/MainTree/FollowPath";
  context.reason = "blocked";
  context.goal = kGoal;
  context.pose = {30.0, -1.75, 0.1};
  context.stamp_s = 33.2;
  context.blackboard["goal"] = "120;-1.75;0";
  const json sent = context.toJson();
  EXPECT_EQ(sent.dump(),
            R"({"blackboard":{"goal":"120;-1.75;0"},"failed_node_path":"/MainTree/FollowPath",)"
            R"("goal":{"x":120.0,"y":-1.75,"yaw":0.0},"pose":{"x":30.0,"y":-1.75,"yaw":0.1},)"
            R"("reason":"blocked","stamp_s":33.2,"tree_id":"MainTree"})");
  context.grounded = {{"lanes", json::array()}};
  EXPECT_EQ(context.toJson()["grounded"], context.grounded);
  EXPECT_EQ(instructionOnlyContext(), (json{{"reason", "operator instruction"}}));
}

TEST(DescribeAgentCall, NamesTheSubGoalAndReAskAndLabelsEstimatedTokens) {
  agents::AgentCall call;
  call.agent = "generator";
  call.subgoal_index = 1;
  call.attempt = 2;
  call.latency_ms = 12.345;
  call.prompt_tokens = 900;
  call.completion_tokens = 120;
  call.tokens_estimated = true;
  EXPECT_EQ(describeAgentCall(call),
            "generator [sub-goal 2, re-ask 2]: 12.3 ms, 900 + 120 tokens (estimated)");
  agents::AgentCall failed;
  failed.agent = "descriptor";
  failed.latency_ms = 3.0;
  failed.error = "HTTP 500";
  EXPECT_EQ(describeAgentCall(failed), "descriptor: 3.0 ms, 0 + 0 tokens, error: HTTP 500");
}

const std::string kPatch = "<BehaviorTree ID=\"Pass\"><Stop/></BehaviorTree>";

/// A Descriptor, a Planner of one sub-goal and a Generator that answer correctly.
std::vector<ScriptedReply> patchingConversation() {
  return {ScriptedReply(200, completionBody(sceneAnswer(true))),
          ScriptedReply(
              200, completionBody(json{{"reasoning", "stop"}, {"subgoals", {"Stop."}}}.dump())),
          ScriptedReply(200, completionBody(json{{"xml", kPatch}}.dump()))};
}

/// Records what the loop reports.
class RecordingListener final : public RepairListener {
 public:
  void progress(const std::string& line) override { lines.push_back(line); }
  void pipelineRunStarting(const cv::Mat& frame) override { frames.push_back(frame.cols); }
  void attemptFinished(const RepairAttempt& attempt) override { attempts.push_back(attempt); }

  std::vector<std::string> lines;
  std::vector<int> frames;
  std::vector<RepairAttempt> attempts;
};

class RepairLoopTest : public ::testing::Test {
 protected:
  RepairLoopTest() {
    factory_.registerSimpleAction("Stop", "Stops the car.",
                                  [](bt::TreeNode&) { return bt::NodeStatus::SUCCESS; });
    auto prompts = agents::PromptLibrary::load(std::string(P2P_SOURCE_DIR) + "/prompts");
    EXPECT_TRUE(prompts.ok()) << prompts.error().describe();
    prompts_ = prompts.value();
    config_.endpoint.api_key_env = "";
    config_.endpoint.max_retries = 0;
    request_.frame_bgr = cv::Mat(36, 64, CV_8UC3, cv::Scalar(80, 80, 85));
    request_.failure_context = {{"reason", "blocked"}};
    request_.pipeline_runs_left = 2;
  }

  RepairOutcome repair(std::vector<ScriptedReply> script, bool verify,
                       const PerceiveWorld& perceive) {
    const RepairLoop loop = makeLoop(std::move(script), verify);
    return loop.run(request_, perceive, listener_);
  }

  RepairLoop makeLoop(std::vector<ScriptedReply> script, bool verify) {
    server_ = std::make_unique<FakeChatServer>(std::move(script));
    config_.endpoint.base_url = server_->baseUrl();
    bt::CatalogOptions catalog;
    catalog.include_builtin_nodes = true;
    auto pipeline =
        agents::Pipeline::create(config_, prompts_, bt::exportNodeModels(factory_, catalog),
                                 agents::makeBtValidator(factory_));
    EXPECT_TRUE(pipeline.ok()) << pipeline.error().describe();
    pipeline_ = std::make_unique<agents::Pipeline>(std::move(pipeline.value()));
    verify::VerifierSettings verifier;
    verifier.enabled = verify;
    RepairLoop loop(*pipeline_, factory_, verifier);
    EXPECT_EQ(loop.verifies(), verify);
    return loop;
  }

  static std::optional<verify::PerceivedWorld> nothingPerceived() { return std::nullopt; }

  bt::BehaviorTreeFactory factory_;
  agents::PromptLibrary prompts_;
  agents::AgentsConfig config_;
  std::unique_ptr<FakeChatServer> server_;
  std::unique_ptr<agents::Pipeline> pipeline_;
  RepairRequest request_;
  RecordingListener listener_;
};

TEST_F(RepairLoopTest, AnUnverifiedPatchIsReturnedAfterOnePipelineRun) {
  const RepairOutcome outcome = repair(patchingConversation(), false, nothingPerceived);
  ASSERT_TRUE(outcome.patched());
  EXPECT_NE(outcome.patch_xml.find("<Stop"), std::string::npos) << outcome.patch_xml;
  EXPECT_FALSE(outcome.operator_call);
  EXPECT_EQ(outcome.pipeline_runs, 1);
  EXPECT_EQ(listener_.frames, std::vector<int>{64});
  ASSERT_EQ(listener_.attempts.size(), 1u);
  EXPECT_FALSE(listener_.attempts[0].verification);
  EXPECT_EQ(listener_.attempts[0].report["outcome"], "patched");
  // One line per agent call, then the validator's.
  ASSERT_EQ(listener_.lines.size(), 4u);
  EXPECT_EQ(listener_.lines[0].rfind("descriptor: ", 0), 0u) << listener_.lines[0];
  EXPECT_EQ(listener_.lines[2].rfind("generator [sub-goal 1]: ", 0), 0u) << listener_.lines[2];
  EXPECT_EQ(listener_.lines[3].rfind("validator: patch accepted (0 problems fixed by re-asks)", 0),
            0u)
      << listener_.lines[3];
}

TEST_F(RepairLoopTest, ASpentBudgetCallsTheOperatorWithoutAskingTheAgents) {
  request_.pipeline_runs_spent = 2;
  request_.pipeline_runs_left = 0;
  const RepairOutcome outcome = repair(patchingConversation(), false, nothingPerceived);
  EXPECT_FALSE(outcome.patched());
  ASSERT_TRUE(outcome.operator_call);
  EXPECT_EQ(outcome.operator_call->cause, OperatorCause::budget);
  EXPECT_EQ(outcome.operator_call->message,
            "no patch after 2 pipeline runs for this incident; stopped and waiting for an "
            "operator");
  EXPECT_EQ(outcome.pipeline_runs, 0);
  EXPECT_TRUE(server_->requests().empty());
  EXPECT_TRUE(listener_.attempts.empty());
}

TEST_F(RepairLoopTest, AServerErrorEndsInAnOperatorCallWithThePipelinesReason) {
  const RepairOutcome outcome =
      repair({ScriptedReply(500, errorBody("model overloaded"))}, true, nothingPerceived);
  EXPECT_FALSE(outcome.patched());
  ASSERT_TRUE(outcome.operator_call);
  EXPECT_EQ(outcome.operator_call->cause, OperatorCause::endpoint);
  EXPECT_EQ(outcome.operator_call->message.rfind("agents: fail_safe: Descriptor failed: ", 0), 0u)
      << outcome.operator_call->message;
  EXPECT_NE(outcome.operator_call->message.find("model overloaded"), std::string::npos);
  EXPECT_EQ(outcome.pipeline_runs, 1) << "no re-run without a patch to learn from";
  ASSERT_EQ(listener_.attempts.size(), 1u);
  EXPECT_EQ(listener_.attempts[0].report["outcome"], "fail_safe");
  EXPECT_EQ(listener_.attempts[0].report["operator_call"]["cause"], "endpoint");
  EXPECT_EQ(listener_.attempts[0].report["operator_call"]["message"],
            outcome.operator_call->message);
}

TEST_F(RepairLoopTest, ProseUntilTheReAsksAreSpentIsAnInvalidAnswer) {
  const RepairOutcome outcome =
      repair({ScriptedReply(200, completionBody("I think it is fine."))}, true, nothingPerceived);
  ASSERT_TRUE(outcome.operator_call);
  EXPECT_EQ(outcome.operator_call->cause, OperatorCause::invalid_answer)
      << outcome.operator_call->message;
}

TEST_F(RepairLoopTest, ASceneJudgedNotCriticalIsNotAPlannedStop) {
  json scene = json::parse(sceneAnswer(true));
  scene["isCritical"] = false;
  const RepairOutcome outcome =
      repair({ScriptedReply(200, completionBody(scene.dump()))}, true, nothingPerceived);
  ASSERT_TRUE(outcome.operator_call);
  EXPECT_EQ(outcome.operator_call->cause, OperatorCause::not_critical);
  EXPECT_EQ(
      outcome.operator_call->message.rfind("agents: not_critical: Descriptor: not critical", 0), 0u)
      << outcome.operator_call->message;
  EXPECT_FALSE(isExpectedOperatorCause(outcome.operator_call->cause));
}

TEST_F(RepairLoopTest, ASlowServerEndsAtTheDeadline) {
  config_.pipeline.deadline_ms = 50;
  const RepairOutcome outcome = repair(
      {ScriptedReply(200, completionBody(sceneAnswer(true)), {}, 400)}, true, nothingPerceived);
  ASSERT_TRUE(outcome.operator_call);
  EXPECT_EQ(outcome.operator_call->cause, OperatorCause::deadline)
      << outcome.operator_call->message;
}

TEST_F(RepairLoopTest, APatchThatCannotBeVerifiedIsNeverReturned) {
  const RepairOutcome outcome = repair(patchingConversation(), true, nothingPerceived);
  EXPECT_FALSE(outcome.patched());
  ASSERT_TRUE(outcome.operator_call);
  EXPECT_EQ(outcome.operator_call->cause, OperatorCause::no_perception);
  EXPECT_EQ(outcome.operator_call->message,
            "the patch cannot be verified: no pose of the car in the map frame");
  ASSERT_EQ(listener_.attempts.size(), 1u);
  EXPECT_FALSE(listener_.attempts[0].verification);
}

TEST_F(RepairLoopTest, ACollisionSinceTheSwapEndsAPatchAsACollisionWhateverElseEndedIt) {
  const std::string path = ::testing::TempDir() + "repair_loop_collision_ending.sqlite";
  std::remove(path.c_str());
  library::PatchLibrary::Opened opened = library::PatchLibrary::open(path);
  ASSERT_TRUE(opened.library) << opened.warning;
  library::NewEntry entry;
  entry.patch_xml = kPatch;
  entry.catalog_version = "catalog";
  const auto id = opened.library->store(entry);
  ASSERT_TRUE(id.ok()) << id.error();
  RepairLoop loop = makeLoop({}, true);
  LibrarySettings use;
  use.library = opened.library.get();
  use.catalog_version = "catalog";
  loop.useLibrary(use);
  RepairOutcome reused;
  reused.patch_xml = kPatch;
  reused.source = PatchSource::library;
  reused.library_entry = id.value();

  EXPECT_EQ(
      loop.patchEnded(reused, library::ReuseEnding::succeeded, "the goal was reached", 0).line,
      "patch library: entry #" + std::to_string(id.value()) + " reuse ended succeeded");
  EXPECT_EQ(
      loop.patchEnded(reused, library::ReuseEnding::succeeded, "the goal was reached", 2).line,
      "patch library: entry #" + std::to_string(id.value()) + " reuse ended collision: demoted");
  const auto after = opened.library->get(id.value());
  ASSERT_TRUE(after.ok()) << after.error();
  EXPECT_EQ(after.value().reuses, 2);
  EXPECT_EQ(after.value().good_ends, 1);
  EXPECT_EQ(after.value().bad_ends, 1);
  ASSERT_EQ(after.value().history.size(), 2u);
  EXPECT_EQ(after.value().history[1].ending, "collision");
  EXPECT_EQ(after.value().history[1].detail,
            "2 collision(s) since the swap; then the goal was reached");

  // The agents' patch that reached its goal through a collision is not stored.
  RepairOutcome generated;
  generated.patch_xml = kPatch;
  generated.to_store = entry;
  EXPECT_EQ(
      loop.patchEnded(generated, library::ReuseEnding::succeeded, "the goal was reached", 1).stored,
      std::nullopt);
  const auto entries = opened.library->list();
  ASSERT_TRUE(entries.ok()) << entries.error();
  EXPECT_EQ(entries.value().size(), 1u);
  std::remove(path.c_str());
}

TEST(OperatorCause, HasTextForReportsAndOnlyTheStacksOwnChoicesAreExpected) {
  const std::vector<std::pair<OperatorCause, const char*>> causes = {
      {OperatorCause::planned, "planned"},
      {OperatorCause::no_verified_patch, "no_verified_patch"},
      {OperatorCause::not_critical, "not_critical"},
      {OperatorCause::endpoint, "endpoint"},
      {OperatorCause::invalid_answer, "invalid_answer"},
      {OperatorCause::deadline, "deadline"},
      {OperatorCause::budget, "budget"},
      {OperatorCause::no_perception, "no_perception"}};
  for (const auto& [cause, text] : causes) {
    EXPECT_STREQ(toString(cause), text);
    EXPECT_EQ(isExpectedOperatorCause(cause),
              cause == OperatorCause::planned || cause == OperatorCause::no_verified_patch)
        << text;
  }
}

}  // namespace
}  // namespace p2p::repair
