#include <gtest/gtest.h>

#include <algorithm>

#include "prompts_to_pavement/offline/rules.hpp"
#include "prompts_to_pavement/offline/scene_vision.hpp"
#include "rendered_frames.hpp"

namespace p2p::offline {
namespace {

using testing::renderScenarioFrame;

SceneGeometry analyse(const cv::Mat& frame) {
  return analyseFrame(frame, sim::CameraModel::withResolution(frame.cols, frame.rows));
}

TEST(OfflineVision, FireTruckAt25mStandsInTheEgoLane) {
  const auto scene = analyse(renderScenarioFrame("fire_truck_blockage", 25.0));
  ASSERT_EQ(scene.obstacles.size(), 1u);
  const auto& truck = scene.obstacles[0];
  EXPECT_EQ(truck.type, "fire_truck");
  EXPECT_NEAR(truck.distance_m, 25.0, 1.0);
  EXPECT_NEAR(truck.lateral_m, 0.0, 0.3);
  EXPECT_NEAR(truck.width_m, 2.5, 0.4);
  EXPECT_NEAR(truck.height_m, 3.5, 0.5);
  EXPECT_EQ(truck.lane, "ego");
  EXPECT_TRUE(scene.centre_line_seen);
  EXPECT_NEAR(scene.centre_line_lateral_m, 1.75, 0.2);
}

TEST(OfflineVision, FireTruckAt50mIsStillMeasured) {
  const auto scene = analyse(renderScenarioFrame("fire_truck_blockage", 50.0));
  ASSERT_EQ(scene.obstacles.size(), 1u);
  EXPECT_EQ(scene.obstacles[0].type, "fire_truck");
  EXPECT_NEAR(scene.obstacles[0].distance_m, 50.0, 3.0);
  EXPECT_EQ(scene.obstacles[0].lane, "ego");
}

TEST(OfflineVision, FullHdFrameGivesTheSameDistance) {
  const auto scene = analyse(renderScenarioFrame("fire_truck_blockage", 25.0, 1920, 1080));
  ASSERT_EQ(scene.obstacles.size(), 1u);
  EXPECT_NEAR(scene.obstacles[0].distance_m, 25.0, 0.5);
}

TEST(OfflineVision, OpenRoadHasNoObstacles) {
  const auto scene = analyse(renderScenarioFrame("open_road", 0.0));
  EXPECT_TRUE(scene.obstacles.empty());
  EXPECT_TRUE(scene.centre_line_seen);
}

TEST(OfflineVision, MixedTrafficIsMeasuredNearToFarWithLanes) {
  const auto scene = analyse(testing::renderScenarioFileFrame(
      std::string(P2P_SOURCE_DIR) + "/test/offline/data/mixed_traffic.yaml", 30.0));
  ASSERT_EQ(scene.obstacles.size(), 4u);  // the cone stands below the field of view
  EXPECT_EQ(scene.obstacles[0].type, "pedestrian");
  EXPECT_NEAR(scene.obstacles[0].distance_m, 6.0, 0.8);
  EXPECT_NEAR(scene.obstacles[0].lateral_m, -2.25, 0.3);
  EXPECT_EQ(scene.obstacles[0].lane, "shoulder");
  EXPECT_EQ(scene.obstacles[1].type, "car");
  EXPECT_NEAR(scene.obstacles[1].distance_m, 18.75, 1.5);
  EXPECT_EQ(scene.obstacles[1].lane, "oncoming");
  EXPECT_EQ(scene.obstacles[2].type, "bus");
  EXPECT_NEAR(scene.obstacles[2].distance_m, 30.0, 1.0);
  EXPECT_EQ(scene.obstacles[2].lane, "ego");
  EXPECT_EQ(scene.obstacles[3].type, "truck");
  EXPECT_EQ(scene.obstacles[3].lane, "oncoming");
}

TEST(OfflineRules, OncomingTrafficWithinTheCheckRangeMakesThePlanWaitForIt) {
  const auto answer = describeScene(analyse(testing::renderScenarioFileFrame(
      std::string(P2P_SOURCE_DIR) + "/test/offline/data/mixed_traffic.yaml", 30.0)));
  EXPECT_TRUE(answer["isCritical"].get<bool>());
  std::vector<std::string> expressions;
  for (const auto& relation : answer["relations"]) expressions.push_back(relation["expression"]);
  EXPECT_NE(std::find(expressions.begin(), expressions.end(), "P1 ~ E"), expressions.end());
  EXPECT_NE(std::find(expressions.begin(), expressions.end(), "B1 X E"), expressions.end());
  const auto plan = planFromScene(answer, "");
  EXPECT_EQ(plan["subgoals"][1], "Wait until the oncoming lane is clear for 82 m.");
}

TEST(OfflineRules, FireTruckSceneIsCriticalAndExplainsTheBlockage) {
  const auto answer = describeScene(analyse(renderScenarioFrame("fire_truck_blockage", 25.0)));
  EXPECT_TRUE(answer["isCritical"].get<bool>());
  ASSERT_EQ(answer["objects"].size(), 2u);
  EXPECT_EQ(answer["objects"][1]["symbol"], "F1");
  EXPECT_EQ(answer["objects"][1]["lane"], "ego");
  const std::string explanation = answer["issueExplanation"];
  EXPECT_NE(explanation.find("The ego lane is blocked by a fire truck (F1)"), std::string::npos)
      << explanation;
  bool blocks = false;
  for (const auto& relation : answer["relations"]) blocks |= relation["expression"] == "F1 X E";
  EXPECT_TRUE(blocks);
  EXPECT_GE(answer["confidence"].get<int>(), 80);
}

TEST(OfflineRules, OpenRoadIsNotCritical) {
  const auto answer = describeScene(analyse(renderScenarioFrame("open_road", 0.0)));
  EXPECT_FALSE(answer["isCritical"].get<bool>());
  EXPECT_EQ(answer["objects"].size(), 1u);
}

TEST(OfflineRules, PlanPassesInTheOncomingLaneOnceItIsClear) {
  const auto scene = describeScene(analyse(renderScenarioFrame("fire_truck_blockage", 25.0)));
  const auto plan = planFromScene(scene, "");
  const std::vector<std::string> expected = {
      "Set the lane policy to allow_oncoming.", "Wait until the oncoming lane is clear for 75 m.",
      "Change to the oncoming lane and drive 45 m at 4 m/s to pass the fire truck.",
      "Return to the ego lane.", "Restore the keep_lane lane policy."};
  EXPECT_EQ(plan["subgoals"].get<std::vector<std::string>>(), expected);
}

TEST(OfflineRules, OperatorInstructionToUseTheShoulderIsFollowed) {
  const auto scene = describeScene(analyse(renderScenarioFrame("fire_truck_blockage", 25.0)));
  const auto plan = planFromScene(scene, "Use the shoulder.");
  EXPECT_EQ(plan["subgoals"][0], "Set the lane policy to allow_shoulder.");
  EXPECT_EQ(plan["subgoals"][2],
            "Change to the shoulder and drive 45 m at 4 m/s to pass the fire truck.");
}

TEST(OfflineRules, BlockerTooCloseToSteerAroundMakesThePlanBackUpFirst) {
  const auto scene = describeScene(analyse(renderScenarioFrame("fire_truck_blockage", 25.0)));
  auto close_scene = scene;
  for (auto& object : close_scene["objects"]) {
    if (object["symbol"] != "E") object["distance_m"] = 2.7;
  }
  const auto plan = planFromScene(close_scene, "");
  ASSERT_EQ(plan["subgoals"].size(), 6u);
  EXPECT_EQ(plan["subgoals"][0],
            "Back up 8 m at 1.5 m/s to make room to steer around the fire truck.");
  // The pass covers the backed-up stretch too: 2.7 + 8 + 10 (truck) + 10 (margin).
  EXPECT_EQ(plan["subgoals"][3],
            "Change to the oncoming lane and drive 31 m at 4 m/s to pass the fire truck.");
}

TEST(OfflineRules, OperatorInstructionToPullOverPlansTheShoulderAndAStop) {
  const auto scene = describeScene(analyse(renderScenarioFrame("open_road", 0.0)));
  const auto plan = planFromScene(scene, "pull over and stop");
  const std::vector<std::string> expected = {"Set the lane policy to allow_shoulder.",
                                             "Pull over onto the shoulder.", "Stop the car."};
  EXPECT_EQ(plan["subgoals"].get<std::vector<std::string>>(), expected);
}

}  // namespace
}  // namespace p2p::offline
