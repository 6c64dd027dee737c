#include <gtest/gtest.h>

#include <algorithm>
#include <condition_variable>
#include <mutex>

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
using testing::sceneAnswer;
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
    return runAgainstServer(operator_instruction);
  }

  PipelineResult run(FakeChatServer::Responder responder) {
    server_ = std::make_unique<FakeChatServer>(std::move(responder));
    return runAgainstServer("");
  }

  PipelineResult runAgainstServer(const std::string& operator_instruction) {
    config_.endpoint.base_url = server_->baseUrl();
    bt::CatalogOptions catalog;
    catalog.include_builtin_nodes = true;
    auto pipeline = Pipeline::create(config_, prompts_, bt::exportNodeModels(factory_, catalog),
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

TEST_F(PipelineTest, InvalidUntilTheBudgetIsSpentGivesAFailSafeResultWithoutATree) {
  const auto result = run({{200, completionBody(sceneAnswer(true))},
                           {200, completionBody(planAnswer())},
                           {200, completionBody(xmlAnswer(kUnknownLeaf))}});
  EXPECT_EQ(result.outcome, PipelineOutcome::kFailSafe);
  EXPECT_TRUE(result.xml.empty());
  EXPECT_EQ(server_->requests().size(), 2u + 5u);
  EXPECT_NE(result.reason.find("sub-goal 1 'Change to the oncoming lane.': sub-goal 1 answer "
                               "still has problems after 4 re-asks (the budget of 4 is shared by "
                               "all agents and spent)"),
            std::string::npos)
      << result.reason;
  EXPECT_NE(result.reason.find("FlyOver"), std::string::npos);
  EXPECT_EQ(result.report.validator_messages.size(), 5u);
  EXPECT_EQ(result.reason.rfind("Generator failed: invalid_answer: sub-goal 1", 0), 0u)
      << result.reason;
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

// The agent a request is for, from its system message's role line.
std::string agentOf(const json& request) {
  const std::string system = request["messages"][0]["content"];
  for (const char* agent : {"Descriptor", "Planner", "Generator"}) {
    if (system.find(std::string("You are the ") + agent) != std::string::npos) return agent;
  }
  return "";
}

std::string lastUserText(const json& request) {
  const json& content = request["messages"].back()["content"];
  return content.is_string() ? content.get<std::string>() : content[0]["text"].get<std::string>();
}

int countRequestsFor(const std::vector<json>& requests, const std::string& agent) {
  return static_cast<int>(std::count_if(requests.begin(), requests.end(),
                                        [&](const json& r) { return agentOf(r) == agent; }));
}

TEST_F(PipelineTest, FencedJsonWithTrailingCommasAndStringScalarsIsRecoveredWithoutReasks) {
  const std::string fenced_scene =
      "Here is my analysis.\n```json\n{\"objects\": [{\"symbol\": \"F1\", \"type\": "
      "\"fire_truck\", \"track\": \"T1\", \"lane\": \"ego\", \"distance_m\": \"12 m\", "
      "\"lateral_m\": 0, "
      "\"description\": \"red truck\",},], \"relations\": [], \"verification\": \"checked\", "
      "\"confidence\": \"85%\", \"isCritical\": \"true\", \"issueExplanation\": \"blocked\", "
      "\"sceneDescription\": \"two lanes\", \"mood\": \"calm\",}\n```\nLet me know!";
  const auto result = run({{200, completionBody(fenced_scene)},
                           {200, completionBody("Plan:\n" + planAnswer() + "\nDone.")},
                           {200, completionBody(xmlAnswer(kValidLeaf))}});
  ASSERT_EQ(result.outcome, PipelineOutcome::kPatched) << result.reason;
  EXPECT_EQ(server_->requests().size(), 3u);
  EXPECT_TRUE(result.report.validator_messages.empty());
  EXPECT_EQ(result.report.scene["confidence"], 85);
  EXPECT_EQ(result.report.scene["isCritical"], true);
  EXPECT_EQ(result.report.scene["objects"][0]["distance_m"], 12.0);
  EXPECT_FALSE(result.report.scene.contains("mood"));
  const std::vector<std::string> expected = {
      "descriptor (answer 1): took the JSON out of a code fence",
      "descriptor (answer 1): removed trailing commas",
      "descriptor (answer 1): $.confidence: read the string \"85%\" as 85.0",
      "descriptor (answer 1): $.isCritical: read the string \"true\" as true",
      "descriptor (answer 1): $: dropped the key \"mood\" the schema does not have",
      "descriptor (answer 1): $.objects[0].distance_m: read the string \"12 m\" as 12.0",
      "planner (answer 1): dropped the text around the JSON value"};
  EXPECT_EQ(result.report.corrections, expected);
  EXPECT_EQ(result.report.toJson()["corrections"].size(), expected.size());
  // The Planner sees the checked scene, not the Descriptor's text.
  const std::string planner_text = lastUserText(server_->requests()[1]);
  EXPECT_NE(planner_text.find("\"confidence\":85"), std::string::npos) << planner_text;
  EXPECT_EQ(planner_text.find("mood"), std::string::npos);
}

TEST_F(PipelineTest, DescriptorWithAWrongTypeIsReaskedWithTheExactProblem) {
  json scene = json::parse(sceneAnswer(true));
  scene["confidence"] = "high";
  const auto result = run({{200, completionBody(scene.dump())},
                           {200, completionBody(sceneAnswer(true))},
                           {200, completionBody(planAnswer())},
                           {200, completionBody(xmlAnswer(kValidLeaf))}});
  ASSERT_EQ(result.outcome, PipelineOutcome::kPatched) << result.reason;
  const auto requests = server_->requests();
  ASSERT_EQ(requests.size(), 4u);
  EXPECT_EQ(agentOf(requests[1]), "Descriptor");
  EXPECT_EQ(requests[1]["messages"][requests[1]["messages"].size() - 2]["content"], scene.dump());
  EXPECT_EQ(lastUserText(requests[1]),
            "That answer could not be used:\n- $.confidence: expected an integer, got the string "
            "\"high\"\nFix these problems and reply with the corrected JSON object only.");
  EXPECT_EQ(result.report.validator_messages,
            std::vector<std::string>{
                "descriptor (answer 1): $.confidence: expected an integer, got the string "
                "\"high\""});
  EXPECT_EQ(result.report.calls[1].attempt, 1);
}

TEST_F(PipelineTest, ProseInsteadOfJsonEndsFailSafeWhenTheBudgetIsSpent) {
  config_.pipeline.max_reasks = 1;
  const auto result = run({{200, completionBody("The truck blocks the lane, I think.")}});
  EXPECT_EQ(result.outcome, PipelineOutcome::kFailSafe);
  EXPECT_EQ(server_->requests().size(), 2u);
  EXPECT_EQ(result.reason,
            "Descriptor failed: invalid_answer: descriptor answer still has problems after 1 "
            "re-asks (the budget of 1 is shared by all agents and spent): the answer holds no "
            "complete JSON object; reply with the JSON object only");
}

TEST_F(PipelineTest, StepsAsOneStringAreReaskedAsAnArray) {
  const std::string one_string =
      json{{"reasoning", "pass"}, {"subgoals", "Change lane, then drive."}}.dump();
  const auto result = run({{200, completionBody(sceneAnswer(true))},
                           {200, completionBody(one_string)},
                           {200, completionBody(planAnswer())},
                           {200, completionBody(xmlAnswer(kValidLeaf))}});
  ASSERT_EQ(result.outcome, PipelineOutcome::kPatched) << result.reason;
  EXPECT_EQ(result.report.validator_messages,
            std::vector<std::string>{"planner (answer 1): $.subgoals: expected an array, got the "
                                     "string \"Change lane, then drive.\""});
}

TEST_F(PipelineTest, FiveHundredStepPlanIsRefusedBeforeAnyGeneratorCall) {
  json plan = {{"reasoning", "many"}, {"subgoals", json::array()}};
  for (int i = 0; i < 500; ++i) plan["subgoals"].push_back("Wait 1 s.");
  const auto result =
      run({{200, completionBody(sceneAnswer(true))}, {200, completionBody(plan.dump())}});
  EXPECT_EQ(result.outcome, PipelineOutcome::kFailSafe);
  const auto requests = server_->requests();
  EXPECT_EQ(countRequestsFor(requests, "Generator"), 0);
  EXPECT_EQ(countRequestsFor(requests, "Planner"), 5);
  EXPECT_NE(result.reason.find("$.subgoals: 500 items, at most 8 allowed"), std::string::npos)
      << result.reason;
  // The bound the model is told is the one enforced.
  EXPECT_EQ(
      requests[1]["response_format"]["json_schema"]["schema"]["properties"]["subgoals"]["maxItems"],
      8);
}

TEST_F(PipelineTest, EmptyPlanIsRefused) {
  config_.pipeline.max_reasks = 0;
  const auto result = run({{200, completionBody(sceneAnswer(true))},
                           {200, completionBody(R"({"reasoning": "none", "subgoals": []})")}});
  EXPECT_EQ(result.outcome, PipelineOutcome::kFailSafe);
  EXPECT_NE(result.reason.find("$.subgoals: 0 items, at least 1 needed"), std::string::npos)
      << result.reason;
}

TEST_F(PipelineTest, ReaskBudgetIsSharedByAllAgents) {
  config_.pipeline.max_reasks = 2;
  const auto result = run({{200, completionBody("no json")},
                           {200, completionBody(sceneAnswer(true))},
                           {200, completionBody(planAnswer())},
                           {200, completionBody(xmlAnswer(kUnknownLeaf))}});
  EXPECT_EQ(result.outcome, PipelineOutcome::kFailSafe);
  // One re-ask went to the Descriptor, so the Generator had only one left.
  EXPECT_EQ(countRequestsFor(server_->requests(), "Generator"), 2);
  EXPECT_NE(result.reason.find("after 1 re-asks (the budget of 2 is shared"), std::string::npos)
      << result.reason;
}

TEST_F(PipelineTest, XmlInsteadOfTheJsonWrapperIsTakenAsTheXml) {
  const auto result = run({{200, completionBody(sceneAnswer(true))},
                           {200, completionBody(planAnswer())},
                           {200, completionBody("```xml\n" + kValidLeaf + "\n```")}});
  ASSERT_EQ(result.outcome, PipelineOutcome::kPatched) << result.reason;
  EXPECT_EQ(server_->requests().size(), 3u);
  EXPECT_EQ(result.report.corrections,
            std::vector<std::string>{
                "sub-goal 1 (answer 1): the answer is the XML itself; taken as the xml field"});
}

TEST_F(PipelineTest, V3SyntaxAndCaseSlipsAreRepairedAndLogged) {
  const std::string v3 =
      "<root main_tree_to_execute=\"P\"><BehaviorTree ID=\"P\">"
      "<RetryUntilSuccesful num_attempts=\"2\"><changelane LANE=\"oncoming\"/>"
      "</RetryUntilSuccesful></BehaviorTree></root>";
  const auto result = run({{200, completionBody(sceneAnswer(true))},
                           {200, completionBody(planAnswer())},
                           {200, completionBody(xmlAnswer(v3))}});
  ASSERT_EQ(result.outcome, PipelineOutcome::kPatched) << result.reason;
  EXPECT_EQ(server_->requests().size(), 3u);
  EXPECT_NE(result.xml.find("<RetryUntilSuccessful num_attempts=\"2\"><ChangeLane "
                            "lane=\"oncoming\"/></RetryUntilSuccessful>"),
            std::string::npos)
      << result.xml;
  const std::vector<std::string> expected = {
      "sub-goal 1 (answer 1): line 1: BehaviorTree.CPP v3 node RetryUntilSuccesful written as "
      "RetryUntilSuccessful",
      "sub-goal 1 (answer 1): line 1: node changelane written as ChangeLane (letter case)",
      "sub-goal 1 (answer 1): line 1: port ChangeLane.LANE written as lane (letter case)"};
  EXPECT_EQ(result.report.corrections, expected);
}

TEST_F(PipelineTest, DoctypeInTheModelsOwnTextIsRefusedBeforeAnyReprint) {
  const std::string with_entity =
      "<!DOCTYPE t [<!ENTITY leaf \"ChangeLane\">]><BehaviorTree ID=\"P\">"
      "<ChangeLane lane=\"oncoming\"/></BehaviorTree>";
  const auto result = run({{200, completionBody(sceneAnswer(true))},
                           {200, completionBody(planAnswer())},
                           {200, completionBody(xmlAnswer(with_entity))},
                           {200, completionBody(xmlAnswer(kValidLeaf))}});
  ASSERT_EQ(result.outcome, PipelineOutcome::kPatched) << result.reason;
  EXPECT_EQ(result.report.validator_messages,
            std::vector<std::string>{"sub-goal 1 (answer 1): document type and entity "
                                     "declarations (<!DOCTYPE>, <!ENTITY>) are not allowed; "
                                     "remove them"});
}

TEST_F(PipelineTest, TooDeepAndTooLargeSubtreesAreRefusedWithTheirBounds) {
  std::string deep = "<ChangeLane lane=\"oncoming\"/>";
  for (int i = 0; i < 12; ++i) deep = "<Sequence>" + deep + "</Sequence>";
  std::string wide;
  for (int i = 0; i < 200; ++i) wide += "<ChangeLane lane=\"oncoming\"/>";
  config_.pipeline.max_reasks = 1;
  const auto result =
      run({{200, completionBody(sceneAnswer(true))},
           {200, completionBody(planAnswer())},
           {200, completionBody(xmlAnswer("<BehaviorTree ID=\"P\">" + deep + "</BehaviorTree>"))},
           {200, completionBody(xmlAnswer("<BehaviorTree ID=\"P\"><Sequence>" + wide +
                                          "</Sequence></BehaviorTree>"))}});
  EXPECT_EQ(result.outcome, PipelineOutcome::kFailSafe);
  EXPECT_EQ(result.report.validator_messages,
            (std::vector<std::string>{
                "sub-goal 1 (answer 1): the subtree nests 13 levels deep, more than the limit "
                "of 12; flatten it",
                "sub-goal 1 (answer 2): the subtree has 201 nodes, more than the limit of 200; "
                "keep it minimal"}));
}

TEST_F(PipelineTest, GeneratorRequestsRunConcurrentlyAndJoinInPlanOrder) {
  config_.pipeline.generator_concurrency = 4;
  json plan = {{"reasoning", "six steps"}, {"subgoals", json::array()}};
  for (int i = 1; i <= 6; ++i) plan["subgoals"].push_back("Drive " + std::to_string(i) + " m.");
  std::mutex mutex;
  std::condition_variable changed;
  int in_flight = 0;
  int peak = 0;
  const auto result = run([&](const json& request) -> ScriptedReply {
    const std::string agent = agentOf(request);
    if (agent == "Descriptor") return {200, completionBody(sceneAnswer(true))};
    if (agent == "Planner") return {200, completionBody(plan.dump())};
    const std::string text = lastUserText(request);
    const std::string metres = text.substr(text.find("Drive ") + 6, 1);
    std::unique_lock<std::mutex> lock(mutex);
    peak = std::max(peak, ++in_flight);
    changed.notify_all();
    // Hold each answer until four requests overlap (or a generous bound passes).
    changed.wait_for(lock, std::chrono::seconds(5), [&] { return peak >= 4; });
    --in_flight;
    return {200, completionBody(xmlAnswer("<BehaviorTree ID=\"D\"><DriveOnHeading "
                                          "dist_to_travel=\"" +
                                          metres + "\"/></BehaviorTree>"))};
  });
  ASSERT_EQ(result.outcome, PipelineOutcome::kPatched) << result.reason;
  EXPECT_EQ(peak, 4);
  size_t position = 0;
  for (int i = 1; i <= 6; ++i) {
    const std::string leaf = "dist_to_travel=\"" + std::to_string(i) + "\"";
    const auto at = result.xml.find(leaf, position);
    ASSERT_NE(at, std::string::npos) << leaf << " in order in " << result.xml;
    position = at;
  }
  ASSERT_EQ(result.report.calls.size(), 8u);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(result.report.calls[2 + i].subgoal_index, i);
}

TEST_F(PipelineTest, SlowServerEndsAtTheDeadline) {
  config_.pipeline.deadline_ms = 300;
  const auto result = run({{200, completionBody(sceneAnswer(true)), {}, 1000}});
  EXPECT_EQ(result.outcome, PipelineOutcome::kFailSafe);
  EXPECT_EQ(result.reason.rfind("deadline of 300 ms passed in the Descriptor: ", 0), 0u)
      << result.reason;
  EXPECT_EQ(server_->requests().size(), 1u);
}

TEST_F(PipelineTest, OutOfRangeValueAndNestedWrongTypeAreReaskedWithTheirPaths) {
  json scene = json::parse(sceneAnswer(true));
  scene["objects"][0]["distance_m"] = "far";
  const auto result =
      run({{200, completionBody(scene.dump())},
           {200, completionBody(sceneAnswer(true))},
           {200, completionBody(planAnswer())},
           {200, completionBody(xmlAnswer(
                     "<BehaviorTree ID=\"P\"><ChangeLane lane=\"oncoming\" distance=\"500\"/>"
                     "</BehaviorTree>"))},
           {200, completionBody(xmlAnswer(kValidLeaf))}});
  ASSERT_EQ(result.outcome, PipelineOutcome::kPatched) << result.reason;
  ASSERT_EQ(result.report.validator_messages.size(), 2u);
  EXPECT_EQ(result.report.validator_messages[0],
            "descriptor (answer 1): $.objects[0].distance_m: expected a number, got the string "
            "\"far\"");
  EXPECT_EQ(result.report.validator_messages[1].rfind("sub-goal 1 (answer 1): ", 0), 0u);
  EXPECT_NE(result.report.validator_messages[1].find("distance"), std::string::npos)
      << result.report.validator_messages[1];
  EXPECT_NE(result.report.validator_messages[1].find("100"), std::string::npos)
      << result.report.validator_messages[1];
  EXPECT_EQ(result.xml.find("500"), std::string::npos);
}

}  // namespace
}  // namespace p2p::agents
