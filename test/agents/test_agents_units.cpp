#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "prompts_to_pavement/agents/agents.hpp"
#include "prompts_to_pavement/agents/catalog_text.hpp"
#include "prompts_to_pavement/agents/config.hpp"
#include "prompts_to_pavement/agents/image.hpp"
#include "prompts_to_pavement/agents/prompts.hpp"
#include "prompts_to_pavement/agents/subtree.hpp"
#include "prompts_to_pavement/agents/tokens.hpp"

namespace p2p::agents {
namespace {

const std::string kSourceDir = P2P_SOURCE_DIR;

TEST(TokenEstimate, HighDetailFullHdOnGpt4oMiniFollowsOpenAisTileRule) {
  // 1920x1080 -> shorter side to 768 -> 1366x768 -> 3 x 2 tiles.
  EXPECT_EQ(estimateImageTokens(1920, 1080, ImageDetail::kHigh, "gpt-4o-mini"), 36835);
  EXPECT_EQ(estimateImageTokens(1920, 1080, ImageDetail::kHigh, "gpt-4o"), 85 + 170 * 6);
}

TEST(TokenEstimate, LargeImagesAreFittedIn2048First) {
  // OpenAI's documented example: 2048x4096 high detail costs 1105 tokens on gpt-4o.
  EXPECT_EQ(estimateImageTokens(2048, 4096, ImageDetail::kHigh, "gpt-4o"), 1105);
  EXPECT_EQ(estimateImageTokens(640, 360, ImageDetail::kHigh, "gpt-4o-mini"), 2833 + 2 * 5667);
}

TEST(TokenEstimate, LowDetailCostsOnlyTheBase) {
  EXPECT_EQ(estimateImageTokens(1920, 1080, ImageDetail::kLow, "gpt-4o-mini"), 2833);
  EXPECT_EQ(estimateImageTokens(640, 360, ImageDetail::kLow, "gpt-4o"), 85);
}

TEST(TokenEstimate, TextIsAboutFourCharactersPerToken) {
  EXPECT_EQ(estimateTextTokens(""), 0);
  EXPECT_EQ(estimateTextTokens("abcd"), 1);
  EXPECT_EQ(estimateTextTokens("abcde"), 2);
  ChatRequest request;
  request.model = "gpt-4o-mini";
  request.messages = {{"system", std::string(400, 'x'), {}},
                      {"user", std::string(40, 'y'), {{"data:", 640, 360, ImageDetail::kLow}}}};
  EXPECT_EQ(estimatePromptTokens(request), 100 + 10 + 2833);
}

const char* kCatalogXml = R"(<root BTCPP_format="4"><TreeNodesModel>
  <Action ID="SetLanePolicy" description="Sets which lanes the planner may use.">
    <input_port name="policy" type="LanePolicy" values="keep_lane|allow_oncoming|allow_shoulder">keep_lane or allow_oncoming</input_port>
  </Action>
  <Condition ID="IsLaneClear">
    <input_port name="lane" type="std::string" default="left">A lane id</input_port>
    <input_port name="distance_ahead" type="double" default="40" min="0" max="50">Stretch ahead, m.</input_port>
  </Condition>
</TreeNodesModel></root>)";

TEST(CatalogText, RendersLeafSignaturesAndDetailsForTheFocusAndParsesBack) {
  const auto nodes = parseCatalogXml(kCatalogXml);
  ASSERT_TRUE(nodes.ok()) << nodes.error().describe();
  const std::string text = renderCatalogText(nodes.value(), "Check that the lane is clear.");
  EXPECT_EQ(text,
            "Actions:\n"
            "SetLanePolicy(policy*:LanePolicy[keep_lane|allow_oncoming|allow_shoulder])\n"
            "Conditions:\n"
            "IsLaneClear(lane:std::string=left, distance_ahead:double=40[0..50])\n"
            "Details:\n"
            "IsLaneClear: lane: A lane id; distance_ahead: Stretch ahead, m.\n"
            "SetLanePolicy: Sets which lanes the planner may use. policy: keep_lane or "
            "allow_oncoming\n");
  const auto parsed = parseCatalogText("Leaves:\n" + text + "Reply in JSON.\n");
  ASSERT_EQ(parsed.size(), 2u);
  EXPECT_EQ(parsed[0].id, "SetLanePolicy");
  EXPECT_EQ(parsed[0].kind, "Action");
  EXPECT_EQ(parsed[0].ports[0].constraint("values"), "keep_lane|allow_oncoming|allow_shoulder");
  EXPECT_FALSE(parsed[0].ports[0].has_default);
  EXPECT_EQ(parsed[1].kind, "Condition");
  ASSERT_NE(parsed[1].port("distance_ahead"), nullptr);
  EXPECT_EQ(parsed[1].port("distance_ahead")->default_value, "40");
  EXPECT_EQ(parsed[1].port("distance_ahead")->constraint("min"), "0");
  EXPECT_EQ(parsed[1].port("distance_ahead")->constraint("max"), "50");
  EXPECT_EQ(renderCatalogText(parsed), renderCatalogText(nodes.value()));
}

TEST(CatalogText, ControlsAndOutputPortsAreLeftOut) {
  const auto nodes = parseCatalogXml(R"(<TreeNodesModel>
    <Control ID="Sequence"/>
    <Action ID="ComputePathToPose"><input_port name="goal" type="Pose2D"/>
      <output_port name="path" type="Path" default="{path}"/></Action>
  </TreeNodesModel>)");
  ASSERT_TRUE(nodes.ok());
  EXPECT_EQ(renderCatalogText(nodes.value()),
            "Actions:\nComputePathToPose(goal*:Pose2D)\nConditions:\n");
}

TEST(CatalogText, MissingTreeNodesModelIsAnError) {
  const auto nodes = parseCatalogXml("<root BTCPP_format=\"4\"/>");
  ASSERT_FALSE(nodes.ok());
  EXPECT_EQ(nodes.error().message, "catalog has no <TreeNodesModel> element");
}

TEST(Subtree, ExtractsTheSingleRootOfABehaviorTree) {
  std::vector<ValidationProblem> problems;
  const auto root = extractSubtreeRoot(
      "<BehaviorTree ID=\"X\">\n  <Sequence><Stop/><Wait wait_duration=\"2\"/></Sequence>\n"
      "</BehaviorTree>",
      problems);
  ASSERT_TRUE(root.ok());
  EXPECT_EQ(root.value(), "<Sequence><Stop/><Wait wait_duration=\"2\"/></Sequence>");
  EXPECT_TRUE(problems.empty());
}

TEST(Subtree, TwoRootChildrenAndMalformedXmlAreProblems) {
  std::vector<ValidationProblem> problems;
  EXPECT_FALSE(
      extractSubtreeRoot("<BehaviorTree ID=\"X\"><Stop/><Stop/></BehaviorTree>", problems).ok());
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems[0].describe(),
            "line 1, BehaviorTree[X]: a BehaviorTree must have exactly one root child, found 2");
  EXPECT_FALSE(extractSubtreeRoot("<Sequence><Stop></Sequence>", problems).ok());
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[1].message.find("not well-formed"), std::string::npos);
}

TEST(Subtree, JoinsRootsUnderOneSequenceInAgentPatch) {
  EXPECT_EQ(joinSubtrees({"<Stop/>", "<Wait/>"}),
            "<root BTCPP_format=\"4\" main_tree_to_execute=\"AgentPatch\">\n"
            "<BehaviorTree ID=\"AgentPatch\">\n<Sequence name=\"agent_patch\">\n<Stop/>\n<Wait/>\n"
            "</Sequence>\n</BehaviorTree>\n</root>\n");
}

TEST(Prompts, ShippedPromptsLoadWithTheirSchemasAndExamples) {
  const auto library = PromptLibrary::load(kSourceDir + "/prompts");
  ASSERT_TRUE(library.ok()) << library.error().describe();
  EXPECT_EQ(library->descriptor.system_template.rfind("You are the Descriptor", 0), 0u);
  EXPECT_EQ(library->planner.system_template.rfind("You are the Planner", 0), 0u);
  EXPECT_EQ(library->generator.system_template.rfind("You are the Generator", 0), 0u);
  EXPECT_NE(library->generator.system_template.find("{{catalog}}"), std::string::npos);
  EXPECT_NE(library->descriptor.system_template.find("6 ft"), std::string::npos);
  EXPECT_EQ(library->descriptor.schema["required"].size(), 7u);
  EXPECT_FALSE(library->generator.examples.empty());
  EXPECT_EQ(library->generator.examples.back().role, "assistant");
}

TEST(Prompts, GeneratorShowsAtMostThreeEarlierPatchesOfBoundedSizeBeforeTheSubgoal) {
  const auto library = PromptLibrary::load(kSourceDir + "/prompts");
  ASSERT_TRUE(library.ok()) << library.error().describe();
  const AgentPrompt& generator = library->generator;
  ASSERT_FALSE(generator.library_template.empty());
  EXPECT_EQ(generator.user_template.find("Patches that repaired"), std::string::npos);
  EXPECT_EQ(generator.repair_template.find("Patches that repaired"), std::string::npos);
  const AgentSettings settings;
  const auto plain = buildGeneratorRequest(generator, "m", settings, "Wait(wait_duration:double)",
                                           "Wait 2 seconds.");
  ASSERT_TRUE(plain.ok());
  const std::string plain_user = plain->messages.back().text;
  EXPECT_EQ(plain_user, "Sub-goal: Wait 2 seconds.\nReply with the JSON object.");

  const auto patch = [](int k) {
    return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"AgentPatch\"><Wait wait_duration=\"" +
           std::to_string(k) + "\"/></BehaviorTree></root>";
  };
  const std::string oversized = "<root>" + std::string(kMaxPatchExampleBytes, ' ') + "</root>";
  const auto shown =
      buildGeneratorRequest(generator, "m", settings, "Wait(wait_duration:double)",
                            "Wait 2 seconds.", {patch(1), oversized, patch(2), patch(3), patch(4)});
  ASSERT_TRUE(shown.ok());
  ASSERT_EQ(shown->messages.size(), plain->messages.size());
  const std::string user = shown->messages.back().text;
  EXPECT_EQ(user.rfind("Patches that repaired similar failures", 0), 0u) << user;
  EXPECT_NE(user.find("Patch 1:\n" + patch(1) + "\nPatch 2:\n" + patch(2) + "\nPatch 3:\n" +
                      patch(3) + "\n\n" + plain_user),
            std::string::npos)
      << user;
  EXPECT_EQ(user.find(patch(4)), std::string::npos) << "at most three";
  EXPECT_EQ(user.find("<root> "), std::string::npos) << "a patch over the byte bound is left out";
  EXPECT_EQ(user.substr(user.size() - plain_user.size()), plain_user);
}

TEST(Prompts, MissingFolderNamesTheFile) {
  const auto library = PromptLibrary::load("/nonexistent");
  ASSERT_FALSE(library.ok());
  EXPECT_EQ(library.error().message, "cannot read prompt file /nonexistent/descriptor.md");
}

TEST(Prompts, UnknownPlaceholderIsAnError) {
  EXPECT_EQ(fillTemplate("a {{x}} b", {{"x", "1"}}).value(), "a 1 b");
  const auto filled = fillTemplate("a {{y}}", {{"x", "1"}});
  ASSERT_FALSE(filled.ok());
  EXPECT_EQ(filled.error().message, "prompt placeholder {{y}} has no value");
}

TEST(Prompts, APlaceholderNoRequestFillsFailsTheLoadNamingTheFileAndSection) {
  // The shipped prompts, with the Generator's library placeholder moved into its user turn.
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() / "p2p_prompts_misplaced_placeholder";
  std::filesystem::remove_all(folder);
  std::filesystem::copy(kSourceDir + "/prompts", folder);
  std::string generator;
  {
    std::ifstream in(folder / "generator.md");
    generator.assign(std::istreambuf_iterator<char>(in), {});
  }
  const auto user = generator.find("<!-- user -->");
  ASSERT_NE(user, std::string::npos);
  generator.insert(user + std::string("<!-- user -->").size(), "\n{{patches}}");
  std::ofstream(folder / "generator.md") << generator;
  const auto library = PromptLibrary::load(folder.string());
  ASSERT_FALSE(library.ok());
  EXPECT_EQ(library.error().kind, ErrorKind::kConfig);
  EXPECT_EQ(library.error().message,
            (folder / "generator").string() +
                ".md: the user section holds {{patches}}, which its requests never fill (it "
                "may hold {{subgoal}})");
  std::filesystem::remove_all(folder);
}

TEST(Config, ShippedConfigPointsAtTheOfflineBackend) {
  const auto config = loadAgentsConfig(kSourceDir + "/config/agents.yaml");
  ASSERT_TRUE(config.ok()) << config.error().describe();
  EXPECT_EQ(config->endpoint.base_url, "http://127.0.0.1:8765/v1");
  EXPECT_EQ(config->endpoint.model, "p2p-rules-v1");
  EXPECT_EQ(config->endpoint.max_retries, 2);
  EXPECT_EQ(config->pipeline.max_reasks, 4);
  EXPECT_EQ(config->pipeline.deadline_ms, 30000);
  EXPECT_EQ(config->pipeline.max_subgoals, 8);
  EXPECT_EQ(config->pipeline.max_subtree_depth, 12);
  EXPECT_EQ(config->pipeline.max_subtree_nodes, 200);
  EXPECT_EQ(config->pipeline.generator_concurrency, 8);
  EXPECT_EQ(config->endpoint.max_response_bytes, 1048576u);
  EXPECT_EQ(config->descriptor.image_detail, ImageDetail::kLow);
  EXPECT_EQ(config->descriptor.image_width, 640);
  EXPECT_EQ(config->generator.temperature, 0.0);
  EXPECT_EQ(config->modelFor(config->planner), "p2p-rules-v1");
  EXPECT_EQ(config->offline_port, 8765);
  EXPECT_TRUE(config->verification.verify) << "on by default";
  EXPECT_EQ(config->verification.copies, 16);
  EXPECT_EQ(config->verification.seed, 1u);
  EXPECT_EQ(config->verification.rollout_batch_size, 0) << "the drive's own controller";
  EXPECT_EQ(config->verification.screen_batch_size, 400);
  EXPECT_FALSE(config->verification.audit_screen);
  EXPECT_EQ(config->verification.max_search_candidates, 8);
  EXPECT_TRUE(config->verification.unseen_traffic);
}

TEST(Config, VerificationIsOnWithoutTheBlockCanBeSwitchedOffAndRefusesUnknownKeys) {
  const std::string path = ::testing::TempDir() + "/agents_verification.yaml";
  std::ofstream(path) << "verification:\n  copies: 4\n";
  const auto on = loadAgentsConfig(path);
  ASSERT_TRUE(on.ok()) << on.error().describe();
  EXPECT_TRUE(on->verification.verify);
  EXPECT_EQ(on->verification.copies, 4);
  EXPECT_EQ(on->verification.horizon_s, 60.0);

  std::ofstream(path) << "verification:\n  verify: false\n";
  const auto off = loadAgentsConfig(path);
  ASSERT_TRUE(off.ok()) << off.error().describe();
  EXPECT_FALSE(off->verification.verify);

  std::ofstream(path) << "verification:\n  copies: 0\n";
  const auto no_copies = loadAgentsConfig(path);
  ASSERT_FALSE(no_copies.ok());
  EXPECT_EQ(no_copies.error().message,
            path + ":2: verification.copies: expected a positive integer");

  std::ofstream(path) << "verification:\n  screen_batch_size: 0\n  audit_screen: true\n";
  const auto unscreened = loadAgentsConfig(path);
  ASSERT_TRUE(unscreened.ok()) << unscreened.error().describe();
  EXPECT_EQ(unscreened->verification.screen_batch_size, 0);
  EXPECT_TRUE(unscreened->verification.audit_screen);

  std::ofstream(path) << "verification:\n  rollout_batch_size: 400\n  screen_batch_size: 400\n";
  const auto not_cheaper = loadAgentsConfig(path);
  ASSERT_FALSE(not_cheaper.ok());
  EXPECT_EQ(not_cheaper.error().message,
            path +
                ":3: verification.screen_batch_size: 400 must be below rollout_batch_size "
                "(400): the screen is the cheaper rollout; 0 turns it off");
}

/// The error of loading `text` as an agents configuration ("" when it loads).
std::string agentsConfigError(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/agents_strict.yaml";
  std::ofstream(path) << text;
  const auto config = loadAgentsConfig(path);
  return config.ok() ? "" : config.error().message;
}

TEST(Config, MisspeltKeysAnywhereNameTheFileLineAndKey) {
  const std::string path = ::testing::TempDir() + "/agents_strict.yaml";
  EXPECT_EQ(agentsConfigError("endpoint:\n  model: m\npipline:\n  max_reasks: 1\n"),
            path +
                ":3: pipline: unknown key (expected one of: endpoint, pipeline, agents, "
                "verification, offline)");
  EXPECT_EQ(agentsConfigError("agents:\n  planner:\n    temperature: 0\n    max_token: 600\n"),
            path +
                ":4: agents.planner.max_token: unknown key (expected one of: model, "
                "temperature, max_tokens, image_detail, image_width)");
  EXPECT_EQ(agentsConfigError("agents:\n  planer:\n    max_tokens: 600\n"),
            path +
                ":2: agents.planer: unknown key (expected one of: descriptor, planner, "
                "generator)");
  EXPECT_EQ(agentsConfigError("verification:\n  verify: true\n  copys: 4\n"),
            path +
                ":3: verification.copys: unknown key (expected one of: verify, copies, seed, "
                "horizon_s, rollout_batch_size, screen_batch_size, audit_screen, "
                "max_search_candidates, unseen_traffic, threads)");
}

TEST(Config, BadValuesNameTheFileLineAndKey) {
  const std::string path = ::testing::TempDir() + "/agents_strict.yaml";
  EXPECT_EQ(agentsConfigError("endpoint:\n  max_retries: -1\n"),
            path + ":2: endpoint.max_retries: expected a non-negative integer");
  EXPECT_EQ(agentsConfigError("pipeline:\n  deadline_ms: 0\n"),
            path + ":2: pipeline.deadline_ms: expected a positive integer");
  EXPECT_EQ(agentsConfigError("verification:\n  seed: -1\n"),
            path + ":2: verification.seed: expected a non-negative integer");
  EXPECT_EQ(agentsConfigError("agents:\n  generator:\n    max_tokens: 1.5\n"),
            path + ":3: agents.generator.max_tokens: expected an integer");
  EXPECT_EQ(agentsConfigError("verification:\n  verify: maybe\n"),
            path + ":2: verification.verify: expected true or false");
  EXPECT_EQ(agentsConfigError("offline:\n  port: eighty\n"),
            path + ":2: offline.port: expected a non-negative integer");
  EXPECT_EQ(agentsConfigError("endpoint: [1, 2]\n"), path + ":1: endpoint: expected a map");
  EXPECT_EQ(agentsConfigError("endpoint:\n  model: m\n  model: n\n"),
            path + ":3: endpoint.model: duplicate key (expected each key once)");
}

TEST(Config, MissingFileNamesIt) {
  const auto config = loadAgentsConfig("/nonexistent/agents.yaml");
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.error().describe(),
            "config: cannot read agents config /nonexistent/agents.yaml");
}

TEST(Config, BadImageDetailSaysWhatIsExpected) {
  const std::string path = ::testing::TempDir() + "/agents_bad.yaml";
  std::ofstream(path) << "agents:\n  descriptor:\n    image_detail: ultra\n";
  const auto config = loadAgentsConfig(path);
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.error().message,
            path + ":3: agents.descriptor.image_detail: 'ultra', expected low or high");
}

TEST(Image, EncodesAResizedJpegDataUrl) {
  const cv::Mat frame(1080, 1920, CV_8UC3, cv::Scalar(10, 200, 30));
  const auto part = encodeJpegPart(frame, 640, ImageDetail::kLow);
  ASSERT_TRUE(part.ok());
  EXPECT_EQ(part->width_px, 640);
  EXPECT_EQ(part->height_px, 360);
  EXPECT_EQ(part->data_url.rfind("data:image/jpeg;base64,/9j/", 0), 0u);
}

TEST(Image, Base64RoundTrips) {
  const std::string text = "any carnal pleasure.";
  const auto encoded =
      base64Encode(reinterpret_cast<const unsigned char*>(text.data()), text.size());
  EXPECT_EQ(encoded, "YW55IGNhcm5hbCBwbGVhc3VyZS4=");
  const auto decoded = base64Decode(encoded);
  EXPECT_EQ(std::string(decoded.begin(), decoded.end()), text);
}

}  // namespace
}  // namespace p2p::agents
