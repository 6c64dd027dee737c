#include <gtest/gtest.h>

#include "fake_server.hpp"
#include "prompts_to_pavement/agents/bt_validator.hpp"
#include "prompts_to_pavement/agents/pipeline.hpp"
#include "prompts_to_pavement/bt/catalog.hpp"

namespace p2p::agents {
namespace {

using nlohmann::json;
using testing::completionBody;
using testing::errorBody;
using testing::FakeChatServer;
using testing::ScriptedReply;

// Leaves with the shapes of the navigation catalog; only their models matter here.
void registerTestLeaves(bt::BehaviorTreeFactory& factory) {
  auto succeed = [](bt::TreeNode&) { return bt::NodeStatus::SUCCESS; };
  factory.registerSimpleAction(
      "ChangeLane", "Moves to another lane.", succeed,
      {bt::InputPort<std::string>("lane", "left", "Target lane id."),
       bt::InputPort<double>("distance", 25.0, "Manoeuvre length, m.").range(8.0, 100.0)});
  factory.registerSimpleAction(
      "DriveOnHeading", "Drives straight.", succeed,
      {bt::InputPort<double>("dist_to_travel", "Distance, m.").range(0.05, 200.0)});
  factory.registerSimpleAction("Stop", "Stops the car.", succeed);
}

std::string sceneAnswer(bool is_critical) {
  return json{{"objects",
               {{{"symbol", "F1"},
                 {"type", "fire_truck"},
                 {"lane", "ego"},
                 {"distance_m", 25},
                 {"lateral_m", 0},
                 {"description", "red truck"}}}},
              {"relations", {{{"expression", "F1 X E"}, {"meaning", "blocks"}}}},
              {"verification", "checked"},
              {"confidence", 90},
              {"isCritical", is_critical},
              {"issueExplanation", is_critical ? "ego lane blocked" : "road is open"},
              {"sceneDescription", "two-lane road"}}
      .dump();
}

std::string planAnswer() {
  return json{{"reasoning", "pass it"}, {"subgoals", {"Change to the oncoming lane."}}}.dump();
}

std::string xmlAnswer(const std::string& xml) {
  return json{{"xml", xml}}.dump();
}

const std::string kUnknownLeaf = "<BehaviorTree ID=\"Pass\"><FlyOver height=\"3\"/></BehaviorTree>";
const std::string kValidLeaf =
    "<BehaviorTree ID=\"Pass\"><ChangeLane lane=\"oncoming\"/></BehaviorTree>";

class PipelineTest : public ::testing::Test {
 protected:
  PipelineTest() {
    registerTestLeaves(factory_);
    auto prompts = PromptLibrary::load(std::string(P2P_SOURCE_DIR) + "/prompts");
    EXPECT_TRUE(prompts.ok()) << prompts.error().describe();
    prompts_ = prompts.value();
    config_.endpoint.api_key_env = "";
    config_.endpoint.max_retries = 0;
  }

  PipelineResult run(const std::vector<ScriptedReply>& script,
                     const std::string& operator_instruction = "") {
    server_ = std::make_unique<FakeChatServer>(script);
    config_.endpoint.base_url = server_->baseUrl();
    auto pipeline = Pipeline::create(config_, prompts_, bt::exportNodeModels(factory_),
                                     makeBtValidator(factory_));
    EXPECT_TRUE(pipeline.ok()) << pipeline.error().describe();
    PipelineInput input;
    input.frame_bgr = cv::Mat(36, 64, CV_8UC3, cv::Scalar(80, 80, 85));
    input.failure_context = {{"failed_node", "MainTree/NavigateRecovery/ComputePathToPose"}};
    input.operator_instruction = operator_instruction;
    return pipeline->run(input);
  }

  bt::BehaviorTreeFactory factory_;
  PromptLibrary prompts_;
  AgentsConfig config_;
  std::unique_ptr<FakeChatServer> server_;
};

TEST_F(PipelineTest, UnknownLeafIsReaskedOnceWithTheValidatorsMessage) {
  const auto result = run({{200, completionBody(sceneAnswer(true), "stop", 3000, 200)},
                           {200, completionBody(planAnswer(), "stop", 800, 40)},
                           {200, completionBody(xmlAnswer(kUnknownLeaf), "stop", 900, 30)},
                           {200, completionBody(xmlAnswer(kValidLeaf), "stop", 1000, 30)}});
  ASSERT_EQ(result.outcome, PipelineOutcome::kPatched) << result.reason;
  const auto requests = server_->requests();
  ASSERT_EQ(requests.size(), 4u);

  ASSERT_EQ(result.report.validator_messages.size(), 1u);
  const std::string& message = result.report.validator_messages[0];
  EXPECT_NE(message.find("FlyOver"), std::string::npos) << message;
  const json& reask = requests[3]["messages"];
  ASSERT_GE(reask.size(), 2u);
  EXPECT_EQ(reask[reask.size() - 2]["role"], "assistant");
  EXPECT_EQ(reask[reask.size() - 2]["content"], xmlAnswer(kUnknownLeaf));
  const std::string repair_text = reask.back()["content"];
  EXPECT_NE(repair_text.find("The validator rejected that subtree"), std::string::npos);
  // The re-ask carries the validator's own message; the report prefixes it with the sub-goal.
  const auto dash = repair_text.find("- ");
  ASSERT_NE(dash, std::string::npos);
  const std::string sent = repair_text.substr(dash + 2, repair_text.find('\n', dash) - dash - 2);
  EXPECT_NE(sent.find("FlyOver"), std::string::npos) << sent;
  EXPECT_EQ(message, "sub-goal 1 (answer 1): " + sent);

  EXPECT_EQ(result.xml,
            "<root BTCPP_format=\"4\" main_tree_to_execute=\"AgentPatch\">\n"
            "<BehaviorTree ID=\"AgentPatch\">\n<Sequence name=\"agent_patch\">\n"
            "<ChangeLane lane=\"oncoming\"/>\n</Sequence>\n</BehaviorTree>\n</root>\n");
  EXPECT_TRUE(bt::validate(factory_, result.xml).empty());
  EXPECT_EQ(result.report.final_xml, result.xml);
  ASSERT_EQ(result.report.calls.size(), 4u);
  EXPECT_EQ(result.report.calls[3].attempt, 1);
  EXPECT_EQ(result.report.totalTokens(), 3000 + 200 + 800 + 40 + 900 + 30 + 1000 + 30);
  EXPECT_FALSE(result.report.anyTokensEstimated());
}

TEST_F(PipelineTest, InvalidThreeTimesGivesAFailSafeResultWithoutATree) {
  const auto result = run({{200, completionBody(sceneAnswer(true))},
                           {200, completionBody(planAnswer())},
                           {200, completionBody(xmlAnswer(kUnknownLeaf))}});
  EXPECT_EQ(result.outcome, PipelineOutcome::kFailSafe);
  EXPECT_TRUE(result.xml.empty());
  EXPECT_EQ(server_->requests().size(), 2u + 3u);
  EXPECT_NE(result.reason.find("sub-goal 1 'Change to the oncoming lane.' still fails validation "
                               "after 2 re-asks"),
            std::string::npos)
      << result.reason;
  EXPECT_NE(result.reason.find("FlyOver"), std::string::npos);
  EXPECT_EQ(result.report.validator_messages.size(), 3u);
  EXPECT_EQ(result.reason.rfind("Generator: sub-goal 1", 0), 0u) << result.reason;
  EXPECT_EQ(result.report.toJson()["outcome"], "fail_safe");
  EXPECT_EQ(result.report.toJson()["final_xml"], "");
}

TEST_F(PipelineTest, MaxReasksIsConfigurable) {
  config_.pipeline.max_reasks = 0;
  const auto result = run({{200, completionBody(sceneAnswer(true))},
                           {200, completionBody(planAnswer())},
                           {200, completionBody(xmlAnswer(kUnknownLeaf))}});
  EXPECT_EQ(result.outcome, PipelineOutcome::kFailSafe);
  EXPECT_EQ(server_->requests().size(), 3u);
}

TEST_F(PipelineTest, MissingRequiredPortIsSentBackAndRepaired) {
  const auto result = run(
      {{200, completionBody(sceneAnswer(true))},
       {200, completionBody(planAnswer())},
       {200, completionBody(xmlAnswer("<BehaviorTree ID=\"D\"><DriveOnHeading/></BehaviorTree>"))},
       {200,
        completionBody(xmlAnswer(
            "<BehaviorTree ID=\"D\"><DriveOnHeading dist_to_travel=\"40\"/></BehaviorTree>"))}});
  ASSERT_EQ(result.outcome, PipelineOutcome::kPatched) << result.reason;
  ASSERT_EQ(result.report.validator_messages.size(), 1u);
  EXPECT_NE(result.report.validator_messages[0].find("dist_to_travel"), std::string::npos)
      << result.report.validator_messages[0];
}

TEST_F(PipelineTest, NotCriticalStopsAfterTheDescriptor) {
  const auto result = run({{200, completionBody(sceneAnswer(false))}});
  EXPECT_EQ(result.outcome, PipelineOutcome::kNotCritical);
  EXPECT_TRUE(result.xml.empty());
  EXPECT_EQ(server_->requests().size(), 1u);
  EXPECT_EQ(result.reason, "Descriptor: not critical (confidence 90): road is open");
  // Without `usage` the tokens are estimated and marked so.
  ASSERT_EQ(result.report.calls.size(), 1u);
  EXPECT_TRUE(result.report.calls[0].tokens_estimated);
  EXPECT_EQ(result.report.toJson()["agents"][0]["tokens"], "estimated");
  EXPECT_GT(result.report.calls[0].prompt_tokens, 85);
}

TEST_F(PipelineTest, OperatorInstructionIsPlannedEvenWhenTheSceneIsNotCritical) {
  const auto result = run({{200, completionBody(sceneAnswer(false))},
                           {200, completionBody(planAnswer())},
                           {200, completionBody(xmlAnswer(kValidLeaf))}},
                          "pull over and stop");
  ASSERT_EQ(result.outcome, PipelineOutcome::kPatched) << result.reason;
  const auto requests = server_->requests();
  ASSERT_EQ(requests.size(), 3u);
  EXPECT_NE(requests[1].dump().find("pull over and stop"), std::string::npos);
}

TEST_F(PipelineTest, AgentHttpErrorGivesFailSafeWithTheServerMessage) {
  const auto result = run(
      {{200, completionBody(sceneAnswer(true))}, {400, errorBody("model 'gpt-9' does not exist")}});
  EXPECT_EQ(result.outcome, PipelineOutcome::kFailSafe);
  EXPECT_NE(result.reason.find("Planner failed: http_status: HTTP 400"), std::string::npos)
      << result.reason;
  EXPECT_NE(result.reason.find("model 'gpt-9' does not exist"), std::string::npos);
}

TEST_F(PipelineTest, DescriptorRequestCarriesTheFrameAndTheFailureReport) {
  run({{200, completionBody(sceneAnswer(false))}});
  const auto request = server_->requests().at(0);
  EXPECT_EQ(request["response_format"]["json_schema"]["name"], "descriptor");
  const json& user = request["messages"].back();
  EXPECT_EQ(user["role"], "user");
  const std::string text = user["content"][0]["text"];
  EXPECT_NE(text.find("MainTree/NavigateRecovery/ComputePathToPose"), std::string::npos);
  const std::string url = user["content"][1]["image_url"]["url"];
  EXPECT_EQ(url.rfind("data:image/jpeg;base64,/9j/", 0), 0u);
  EXPECT_EQ(user["content"][1]["image_url"]["detail"], "low");
}

}  // namespace
}  // namespace p2p::agents
