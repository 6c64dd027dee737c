#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "prompts_to_pavement/agents/bt_validator.hpp"
#include "prompts_to_pavement/agents/catalog_text.hpp"
#include "prompts_to_pavement/agents/image.hpp"
#include "prompts_to_pavement/agents/pipeline.hpp"
#include "prompts_to_pavement/bt/validator.hpp"
#include "prompts_to_pavement/nav/catalog.hpp"
#include "prompts_to_pavement/nav/grounded_context.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/offline/backend.hpp"
#include "prompts_to_pavement/offline/rules.hpp"
#include "prompts_to_pavement/offline/scene_vision.hpp"
#include "prompts_to_pavement/sim/lidar.hpp"
#include "rendered_frames.hpp"

// Last: <httplib.h> brings <resolv.h>, whose `_res` macro breaks Eigen headers after it.
#include <httplib.h>

namespace p2p::offline {
namespace {

using testing::renderScenarioFrame;

// The pipeline over HTTP against the reference backend, validated against the navigation
// catalog: what `p2p_agents` does with the shipped configuration.
class OfflineEndToEnd : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    OfflineSettings settings;
    settings.port = 0;
    server_ = new OfflineServer(settings);
    ASSERT_TRUE(server_->start().ok());
    factory_ = new bt::BehaviorTreeFactory();
    nav::registerNodes(*factory_, nullptr);  // models only: no tree is built here
  }
  static void TearDownTestSuite() {
    delete server_;
    delete factory_;
  }

  agents::PipelineResult run(const cv::Mat& frame) {
    agents::AgentsConfig config;
    config.endpoint.base_url = server_->baseUrl();
    config.endpoint.api_key_env = "";
    auto prompts = agents::PromptLibrary::load(std::string(P2P_SOURCE_DIR) + "/prompts");
    EXPECT_TRUE(prompts.ok());
    auto pipeline = agents::Pipeline::create(config, prompts.value(), nav::catalogXml(),
                                             agents::makeBtValidator(*factory_));
    EXPECT_TRUE(pipeline.ok()) << pipeline.error().describe();
    agents::PipelineInput input;
    input.frame_bgr = frame;
    input.failure_context = {{"tree", "MainTree"},
                             {"failed_node", "MainTree/NavigateRecovery/ComputePathToPose"},
                             {"reason", "no path to the goal within the lane policy keep_lane"}};
    return pipeline->run(input);
  }

  static OfflineServer* server_;
  static bt::BehaviorTreeFactory* factory_;
};

OfflineServer* OfflineEndToEnd::server_ = nullptr;
bt::BehaviorTreeFactory* OfflineEndToEnd::factory_ = nullptr;

void expectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "missing " << part << " in\n" << text;
}

TEST_F(OfflineEndToEnd, FireTruckAt25mIsPatchedWithACheckedPassInTheOncomingLane) {
  const auto result = run(renderScenarioFrame("fire_truck_blockage", 25.0));
  ASSERT_EQ(result.outcome, agents::PipelineOutcome::kPatched) << result.reason;
  EXPECT_TRUE(result.report.scene["isCritical"].get<bool>());
  expectContains(result.report.scene["issueExplanation"], "blocked by a fire truck (F1)");
  EXPECT_EQ(result.report.plan["subgoals"].size(), 3u);
  EXPECT_TRUE(bt::validate(*factory_, result.xml).empty());
  EXPECT_TRUE(result.report.validator_messages.empty());
  expectContains(result.xml, "<SetLanePolicy policy=\"allow_oncoming\"/>");
  expectContains(result.xml,
                 "<PassObstacle lane=\"oncoming\" assumed_length=\"10.0\" wait_timeout=\"60.0\"/>");
  expectContains(result.xml, "<SetLanePolicy policy=\"keep_lane\"/>");
  // Five requests: Descriptor, Planner, one Generator per sub-goal. The backend sends no
  // `usage`, so every count is an estimate and marked so.
  ASSERT_EQ(result.report.calls.size(), 5u);
  EXPECT_TRUE(result.report.anyTokensEstimated());
  EXPECT_EQ(result.report.toJson()["tokens"], "estimated");
  for (const auto& call : result.report.toJson()["agents"]) EXPECT_EQ(call["tokens"], "estimated");
  EXPECT_EQ(result.report.calls[0].output["objects"][1]["type"], "fire_truck");
}

TEST_F(OfflineEndToEnd, FireTruckAt50mIsPatchedToo) {
  const auto result = run(renderScenarioFrame("fire_truck_blockage", 50.0));
  ASSERT_EQ(result.outcome, agents::PipelineOutcome::kPatched) << result.reason;
  EXPECT_TRUE(bt::validate(*factory_, result.xml).empty());
  expectContains(result.xml, "<PassObstacle lane=\"oncoming\"");
}

TEST_F(OfflineEndToEnd, OpenRoadIsNotCritical) {
  const auto result = run(renderScenarioFrame("open_road", 0.0));
  EXPECT_EQ(result.outcome, agents::PipelineOutcome::kNotCritical) << result.reason;
  EXPECT_TRUE(result.xml.empty());
  EXPECT_EQ(result.report.calls.size(), 1u);
}

TEST_F(OfflineEndToEnd, ModelsEndpointNamesTheRuleBasedModel) {
  httplib::Client client("127.0.0.1", server_->port());
  const auto response = client.Get("/v1/models");
  ASSERT_TRUE(response);
  EXPECT_EQ(response->status, 200);
  const auto body = nlohmann::json::parse(response->body);
  EXPECT_EQ(body["data"][0]["id"], "p2p-rules-v1");
}

TEST_F(OfflineEndToEnd, RequestOfAnUnknownAgentIsRejectedWithAReason) {
  agents::EndpointConfig config;
  config.base_url = server_->baseUrl();
  config.api_key_env = "";
  const agents::ChatClient client(config);
  agents::ChatRequest request;
  request.model = "p2p-rules-v1";
  request.messages = {{"system", "You are a poet.", {}}, {"user", "A haiku, please.", {}}};
  const auto result = client.complete(request);
  ASSERT_FALSE(result.ok());
  EXPECT_EQ(result.error().kind, agents::ErrorKind::kHttpStatus);
  EXPECT_EQ(result.error().http_status, 400);
  expectContains(result.error().message, "cannot tell which agent is asking");
}

TEST(OfflineGenerator, SubGoalWithoutARuleBecomesAnOperatorRequest) {
  const auto catalog = agents::parseCatalogXml(nav::catalogXml());
  ASSERT_TRUE(catalog.ok());
  const auto answer = generateSubtree("Fly over the truck.", catalog.value());
  EXPECT_EQ(answer["xml"],
            "<BehaviorTree ID=\"SubGoal\"><RequestOperator message=\"no rule of the reference "
            "backend matches the sub-goal: Fly over the truck.\"/></BehaviorTree>");
}

TEST(OfflineGenerator, WaitUntilClearRetriesTheCheck) {
  const auto catalog = agents::parseCatalogXml(nav::catalogXml());
  ASSERT_TRUE(catalog.ok());
  const auto answer =
      generateSubtree("Wait until the oncoming lane is clear for 40 m.", catalog.value());
  EXPECT_EQ(answer["xml"],
            "<BehaviorTree ID=\"SubGoal\"><RetryUntilSuccessful num_attempts=\"60\"><Fallback>"
            "<IsLaneClear lane=\"oncoming\" distance_ahead=\"40.0\"/><ForceFailure><Wait "
            "wait_duration=\"1.0\"/></ForceFailure></Fallback></RetryUntilSuccessful>"
            "</BehaviorTree>");
}

TEST(OfflineGenerator, PassSubGoalBecomesAPassObstacleWithItsLaneLengthAndWait) {
  const auto catalog = agents::parseCatalogXml(nav::catalogXml());
  ASSERT_TRUE(catalog.ok());
  const auto answer = generateSubtree(
      "Pass the fire truck through the oncoming lane once that lane is clear (at most 60 s), "
      "assuming 10 m of it, and get back into the ego lane behind it.",
      catalog.value());
  EXPECT_EQ(answer["xml"],
            "<BehaviorTree ID=\"SubGoal\"><PassObstacle lane=\"oncoming\" "
            "assumed_length=\"10.0\" wait_timeout=\"60.0\"/></BehaviorTree>");
}

TEST(OfflineGenerator, BackUpSubGoalBecomesABackUpWithItsDistanceAndSpeed) {
  const auto catalog = agents::parseCatalogXml(nav::catalogXml());
  ASSERT_TRUE(catalog.ok());
  const auto answer = generateSubtree(
      "Back up 8 m at 1.5 m/s to make room to steer around the fire truck.", catalog.value());
  EXPECT_EQ(answer["xml"],
            "<BehaviorTree ID=\"SubGoal\"><BackUp backup_dist=\"8.0\" backup_speed=\"1.5\"/>"
            "</BehaviorTree>");
}

TEST(OfflineGenerator, BoundedWaitsAndGraceWaitsLookOncePerSecond) {
  const auto catalog = agents::parseCatalogXml(nav::catalogXml());
  ASSERT_TRUE(catalog.ok());
  EXPECT_EQ(generateSubtree("Wait until the r1 lane is clear for 22 m, at most 30 s.",
                            catalog.value())["xml"],
            "<BehaviorTree ID=\"SubGoal\"><RetryUntilSuccessful num_attempts=\"30\"><Fallback>"
            "<IsLaneClear lane=\"r1\" distance_ahead=\"22.0\"/><ForceFailure><Wait "
            "wait_duration=\"1.0\"/></ForceFailure></Fallback></RetryUntilSuccessful>"
            "</BehaviorTree>");
  EXPECT_EQ(generateSubtree("Wait up to 10 s for the r2 lane to be clear for 35 m.",
                            catalog.value())["xml"],
            "<BehaviorTree ID=\"SubGoal\"><ForceSuccess><RetryUntilSuccessful num_attempts=\"10\">"
            "<Fallback><IsLaneClear lane=\"r2\" distance_ahead=\"35.0\"/><ForceFailure><Wait "
            "wait_duration=\"1.0\"/></ForceFailure></Fallback></RetryUntilSuccessful>"
            "</ForceSuccess></BehaviorTree>");
}

TEST(OfflineGenerator, MapLaneIdsAndTheSpeedLimitAreTakenFromTheSubGoal) {
  const auto catalog = agents::parseCatalogXml(nav::catalogXml());
  ASSERT_TRUE(catalog.ok());
  EXPECT_EQ(generateSubtree("Change to the r2 lane and drive 31 m at 2 m/s to pass the cones.",
                            catalog.value())["xml"],
            "<BehaviorTree ID=\"SubGoal\"><Sequence><ChangeLane lane=\"r2\"/><DriveOnHeading "
            "dist_to_travel=\"31.0\" speed=\"2.0\"/></Sequence></BehaviorTree>");
  EXPECT_EQ(generateSubtree("Remove the speed limit.", catalog.value())["xml"],
            "<BehaviorTree ID=\"SubGoal\"><SetSpeedLimit speed=\"0.0\"/></BehaviorTree>");
  EXPECT_EQ(generateSubtree("Set the speed limit to 2 m/s.", catalog.value())["xml"],
            "<BehaviorTree ID=\"SubGoal\"><SetSpeedLimit speed=\"2.0\"/></BehaviorTree>");
}

// The grounded context a car at the scene's pose would send: the map and the LiDAR scan.
nlohmann::json groundedOf(const testing::SensedScene& sensed) {
  nav::RoadPerception perception(sensed.road, sensed.own_direction, world::VehicleParams{}, 0.0);
  perception.setScanHits(geometry::position(sensed.vehicle_pose), sensed.scan_hits, 0.0,
                         sim::LidarConfig{}.max_range_m);
  return nav::groundedContext(perception, sensed.vehicle_pose, "blocked");
}

const std::string kMixedTraffic =
    std::string(P2P_SOURCE_DIR) + "/test/offline/data/mixed_traffic.yaml";
const std::string kFireTruck =
    std::string(P2P_SOURCE_DIR) + "/config/scenarios/fire_truck_blockage.yaml";

// The kind the backend reads for the track nearest to `gap_m` ahead, with the camera it
// assumes for the frame's size.
std::string kindNear(const cv::Mat& frame, const nlohmann::json& grounded, double gap_m) {
  const nlohmann::json* nearest = nullptr;
  for (const auto& track : grounded["tracks"]) {
    if (!nearest || std::abs(track["gap_ahead_m"].get<double>() - gap_m) <
                        std::abs((*nearest)["gap_ahead_m"].get<double>() - gap_m)) {
      nearest = &track;
    }
  }
  if (!nearest) return "no track";
  const auto shapes =
      readTrackShapes(frame, sim::CameraModel::withResolution(frame.cols, frame.rows), grounded);
  const auto found = shapes.find((*nearest)["id"].get<std::string>());
  return found == shapes.end() ? "not seen" : found->second.type;
}

struct Palette {
  int hue_deg;
  double brightness;
};
const Palette kPalettes[] = {{0, 1.0},   {-20, 1.0}, {20, 1.0}, {-20, 0.7}, {20, 0.7},
                             {-20, 1.3}, {20, 1.3},  {0, 0.7},  {0, 1.3}};
const sim::CameraMount kDefaultMount{3.8, 1.5};
const sim::CameraMount kHighMount{2.0, 2.2};  // a camera behind the windscreen of a van
const sim::CameraMount kLowMount{3.8, 1.1};   // a camera in the grille

sim::CameraModel cameraAt(const sim::CameraMount& mount) {
  return sim::CameraModel(sim::CameraModel::withResolution(640, 360).intrinsics(), mount);
}

void expectKindUnderEveryPalette(const std::string& path, double distance_m,
                                 const sim::CameraMount& mount, double gap_m,
                                 const std::string& kind,
                                 const std::vector<Palette>& palettes = {std::begin(kPalettes),
                                                                         std::end(kPalettes)}) {
  const auto sensed = testing::senseScenarioFile(path, distance_m, cameraAt(mount));
  const auto grounded = groundedOf(sensed);
  // `gap_m` is for a camera at the bumper; a camera further back puts the bumper nearer.
  gap_m -= kDefaultMount.forward_m - mount.forward_m;
  for (const auto& palette : palettes) {
    const double noise = palette.hue_deg == 0 && palette.brightness == 1.0 ? 0.0 : 6.0;
    EXPECT_EQ(
        kindNear(testing::shiftedPalette(sensed.frame, palette.hue_deg, palette.brightness, noise),
                 grounded, gap_m),
        kind)
        << path << " at " << distance_m << " m, mount " << mount.forward_m << "/" << mount.height_m
        << " m, hue " << palette.hue_deg << " deg, brightness " << palette.brightness;
  }
}

TEST(OfflineShapes, FireTruckIsReadAsAFireTruckUnderOtherPalettesAndMounts) {
  for (const double distance : {25.0, 45.0}) {
    expectKindUnderEveryPalette(kFireTruck, distance, kDefaultMount, distance, "fire_truck");
    expectKindUnderEveryPalette(kFireTruck, distance, kHighMount, distance, "fire_truck");
    // A camera low in the grille sees the darkened red body against the road: brightness
    // kept or raised.
    expectKindUnderEveryPalette(kFireTruck, distance, kLowMount, distance, "fire_truck",
                                {{0, 1.0}, {-20, 1.0}, {20, 1.0}, {-20, 1.3}, {20, 1.3}});
  }
}

TEST(OfflineShapes, BusCarAndPedestrianKeepTheirKinds) {
  for (const auto& mount : {kDefaultMount, kHighMount, kLowMount}) {
    expectKindUnderEveryPalette(kMixedTraffic, 20.0, mount, 20.0, "bus");
  }
  // The oncoming car, 19 m ahead when the bus is 30 m ahead; the pedestrian on the shoulder
  // 6 m ahead.
  for (const auto& mount : {kDefaultMount, kHighMount, kLowMount}) {
    expectKindUnderEveryPalette(kMixedTraffic, 30.0, mount, 18.7, "car");
  }
  for (const auto& mount : {kDefaultMount, kLowMount}) {
    expectKindUnderEveryPalette(kMixedTraffic, 30.0, mount, 5.7, "pedestrian");
  }
}

TEST(OfflineShapes, ThePipelineReadsTheSceneFromTheGroundedContext) {
  // The same request a car sends: the frame and its grounded failure context.
  const auto sensed = testing::senseScenarioFile(kFireTruck, 25.0, cameraAt(kDefaultMount));
  OfflineBackend backend;
  const auto frame = testing::shiftedPalette(sensed.frame, 20, 0.7, 6.0);
  const auto part = agents::encodeJpegPart(frame, 640, agents::ImageDetail::kLow);
  ASSERT_TRUE(part.ok());
  const nlohmann::json report = {{"reason", "blocked"}, {"grounded", groundedOf(sensed)}};
  const nlohmann::json request = {
      {"model", kModelName},
      {"messages",
       {{{"role", "system"}, {"content", "You are the Descriptor."}},
        {{"role", "user"},
         {"content",
          {{{"type", "text"}, {"text", "Failure report (JSON): " + report.dump()}},
           {{"type", "image_url"}, {"image_url", {{"url", part->data_url}}}}}}}}}};
  const auto reply = backend.complete(request);
  ASSERT_EQ(reply.status, 200) << reply.body.dump();
  const auto answer =
      nlohmann::json::parse(reply.body["choices"][0]["message"]["content"].get<std::string>());
  EXPECT_TRUE(answer["isCritical"].get<bool>());
  ASSERT_EQ(answer["objects"].size(), 2u);
  EXPECT_EQ(answer["objects"][1]["type"], "fire_truck");
  EXPECT_EQ(answer["objects"][1]["track"], "T1");
  EXPECT_EQ(answer["objects"][1]["lane"], "ego");
  EXPECT_EQ(answer["objects"][1]["distance_m"], 25.0);
  EXPECT_FALSE(reply.body.contains("usage"));
}

// The Descriptor's and the Planner's answers for the frame and the grounded context of a car
// `distance_m` behind the first obstacle of config/scenarios/<name>.yaml, as the backend
// reads a request.
struct RoadAnswers {
  nlohmann::json scene;
  nlohmann::json plan;
};
RoadAnswers answersFor(const std::string& name, double distance_m) {
  const auto sensed = testing::senseScenarioFile(
      std::string(P2P_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml", distance_m,
      cameraAt(kDefaultMount));
  const auto grounded = groundedOf(sensed);
  const auto camera = sim::CameraModel::withResolution(sensed.frame.cols, sensed.frame.rows);
  SceneGeometry geometry = analyseFrame(sensed.frame, camera);
  geometry.track_shapes = readTrackShapes(sensed.frame, camera, grounded);
  RoadAnswers answers;
  answers.scene = describeScene(geometry, grounded);
  answers.plan = planFromScene(answers.scene, grounded, "");
  return answers;
}

std::vector<std::string> planSteps(const RoadAnswers& answers) {
  return answers.plan["subgoals"].get<std::vector<std::string>>();
}

TEST(OfflineRoadLayouts, LeftHandTrafficIsPassedThroughTheOncomingLaneOnOurRight) {
  const auto answers = answersFor("traffic_side_left_hand_truck", 20.0);
  EXPECT_TRUE(answers.scene["isCritical"].get<bool>());
  EXPECT_EQ(answers.scene["objects"][1]["lane"], "ego");
  EXPECT_EQ(planSteps(answers),
            (std::vector<std::string>{
                "Wait up to 10 s for the ego lane to be clear for 25 m.",
                "Set the lane policy to allow_oncoming.",
                "Pass the truck through the oncoming lane once that lane is clear (at most 60 s), "
                "assuming 12 m of it, and get back into the ego lane behind it.",
                "Restore the keep_lane lane policy."}))
      << answers.plan.dump();
}

TEST(OfflineRoadLayouts, OurLaneAsTheMapsBackwardLaneIsPassedLikeAForwardOne) {
  const auto answers = answersFor("traffic_side_backward_lane_truck", 20.0);
  EXPECT_TRUE(answers.scene["isCritical"].get<bool>());
  EXPECT_EQ(answers.scene["objects"][1]["lane"], "westbound");
  const auto steps = planSteps(answers);
  ASSERT_EQ(steps.size(), 4u) << answers.plan.dump();
  EXPECT_EQ(steps[1], "Set the lane policy to allow_oncoming.");
  EXPECT_EQ(steps[2].rfind("Pass the truck through the eastbound lane once that lane is clear", 0),
            0u)
      << steps[2];
}

TEST(OfflineRoadLayouts, OnTwoPlusTwoLanesTheFreeLaneOfOursOnTheRightIsUsedBeforeTheOncomingOne) {
  const auto answers = answersFor("four_lane_right_free", 20.0);
  const auto steps = planSteps(answers);
  ASSERT_EQ(steps.size(), 4u) << answers.plan.dump();
  EXPECT_EQ(steps[1], "Set the lane policy to keep_lane.");
  EXPECT_EQ(steps[2].rfind("Pass the truck through the outer lane once that lane is clear", 0), 0u)
      << steps[2];
  EXPECT_EQ(steps[3], "Restore the keep_lane lane policy.");
}

TEST(OfflineRoadLayouts, OnTwoPlusTwoLanesTheFreeLaneOfOursOnTheLeftIsUsed) {
  const auto answers = answersFor("four_lane_left_free", 20.0);
  const auto steps = planSteps(answers);
  ASSERT_EQ(steps.size(), 4u) << answers.plan.dump();
  EXPECT_EQ(steps[1], "Set the lane policy to keep_lane.");
  EXPECT_EQ(steps[2].rfind("Pass the bus through the inner lane once that lane is clear", 0), 0u)
      << steps[2];
}

TEST(OfflineRoadLayouts, WithBothLanesOfOursTakenThePassUsesTheNearestOncomingLaneOnEitherSide) {
  for (const std::string name : {"four_lane_both_blocked", "four_lane_left_hand_both_blocked"}) {
    const auto answers = answersFor(name, 20.0);
    const auto steps = planSteps(answers);
    ASSERT_GE(steps.size(), 3u) << name << ": " << answers.plan.dump();
    const auto pass = std::find_if(steps.begin(), steps.end(), [](const std::string& step) {
      return step.rfind("Pass the ", 0) == 0;
    });
    ASSERT_NE(pass, steps.end()) << name << ": " << answers.plan.dump();
    EXPECT_NE(pass->find(" through the oncoming_inner lane "), std::string::npos)
        << name << ": " << *pass;
    EXPECT_NE(std::find(steps.begin(), steps.end(), "Set the lane policy to allow_oncoming."),
              steps.end())
        << name;
  }
}

}  // namespace
}  // namespace p2p::offline
