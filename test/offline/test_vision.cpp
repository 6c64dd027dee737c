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
  const auto answer = describeScene(
      analyse(testing::renderScenarioFileFrame(
          std::string(P2P_SOURCE_DIR) + "/test/offline/data/mixed_traffic.yaml", 30.0)),
      nullptr);
  EXPECT_TRUE(answer["isCritical"].get<bool>());
  std::vector<std::string> expressions;
  for (const auto& relation : answer["relations"]) expressions.push_back(relation["expression"]);
  EXPECT_NE(std::find(expressions.begin(), expressions.end(), "P1 ~ E"), expressions.end());
  EXPECT_NE(std::find(expressions.begin(), expressions.end(), "B1 X E"), expressions.end());
  const auto plan = planFromScene(answer, nullptr, "");
  // A bus may move on: a bounded grace wait comes before the pass.
  EXPECT_EQ(plan["subgoals"][0], "Wait up to 10 s for the ego lane to be clear for 35 m.");
  EXPECT_EQ(plan["subgoals"][2],
            "Pass the bus through the oncoming lane once that lane is clear (at most 60 s), "
            "assuming 12 m of it, and get back into the ego lane behind it.");
}

TEST(OfflineRules, FireTruckSceneIsCriticalAndExplainsTheBlockage) {
  const auto answer =
      describeScene(analyse(renderScenarioFrame("fire_truck_blockage", 25.0)), nullptr);
  EXPECT_TRUE(answer["isCritical"].get<bool>());
  ASSERT_EQ(answer["objects"].size(), 2u);
  EXPECT_EQ(answer["objects"][1]["symbol"], "F1");
  EXPECT_EQ(answer["objects"][1]["lane"], "ego");
  const std::string explanation = answer["issueExplanation"];
  EXPECT_NE(explanation.find("Our lane ego is blocked by a fire truck (F1)"), std::string::npos)
      << explanation;
  bool blocks = false;
  for (const auto& relation : answer["relations"]) blocks |= relation["expression"] == "F1 X E";
  EXPECT_TRUE(blocks);
  EXPECT_GE(answer["confidence"].get<int>(), 80);
}

TEST(OfflineRules, OpenRoadIsNotCritical) {
  const auto answer = describeScene(analyse(renderScenarioFrame("open_road", 0.0)), nullptr);
  EXPECT_FALSE(answer["isCritical"].get<bool>());
  EXPECT_EQ(answer["objects"].size(), 1u);
}

TEST(OfflineRules, PlanPassesInTheOncomingLaneOnceItIsClear) {
  const auto scene =
      describeScene(analyse(renderScenarioFrame("fire_truck_blockage", 25.0)), nullptr);
  const auto plan = planFromScene(scene, nullptr, "");
  const std::vector<std::string> expected = {
      "Set the lane policy to allow_oncoming.",
      "Pass the fire truck through the oncoming lane once that lane is clear (at most 60 s), "
      "assuming 10 m of it, and get back into the ego lane behind it.",
      "Restore the keep_lane lane policy."};
  EXPECT_EQ(plan["subgoals"].get<std::vector<std::string>>(), expected);
}

TEST(OfflineRules, OperatorInstructionToUseTheShoulderIsFollowed) {
  const auto scene =
      describeScene(analyse(renderScenarioFrame("fire_truck_blockage", 25.0)), nullptr);
  const auto plan = planFromScene(scene, nullptr, "Use the shoulder.");
  EXPECT_EQ(plan["subgoals"][0], "Set the lane policy to allow_shoulder.");
  EXPECT_EQ(plan["subgoals"][1], "Wait until the shoulder is clear for 75 m.");
  EXPECT_EQ(plan["subgoals"][2],
            "Change to the shoulder and drive 45 m at 4 m/s to pass the fire truck.");
}

TEST(OfflineRules, BlockerTooCloseToSteerAroundMakesThePlanBackUpFirst) {
  const auto scene =
      describeScene(analyse(renderScenarioFrame("fire_truck_blockage", 25.0)), nullptr);
  auto close_scene = scene;
  for (auto& object : close_scene["objects"]) {
    if (object["symbol"] != "E") object["distance_m"] = 2.7;
  }
  const auto plan = planFromScene(close_scene, nullptr, "");
  ASSERT_EQ(plan["subgoals"].size(), 4u);
  EXPECT_EQ(plan["subgoals"][0],
            "Back up 8 m at 1.5 m/s to make room to steer around the fire truck.");
  EXPECT_EQ(plan["subgoals"][2],
            "Pass the fire truck through the oncoming lane once that lane is clear (at most 60 s), "
            "assuming 10 m of it, and get back into the ego lane behind it.");
}

TEST(OfflineRules, OperatorInstructionToPullOverPlansTheShoulderAndAStop) {
  const auto scene = describeScene(analyse(renderScenarioFrame("open_road", 0.0)), nullptr);
  const auto plan = planFromScene(scene, nullptr, "pull over and stop");
  const std::vector<std::string> expected = {"Set the lane policy to allow_shoulder.",
                                             "Pull over onto the shoulder.", "Stop the car."};
  EXPECT_EQ(plan["subgoals"].get<std::vector<std::string>>(), expected);
}

// Grounded contexts as a request carries them, on a road whose lanes are named unlike the
// suite's scenarios: two lanes of ours (r1 right, r2 left) and one oncoming (o1).
nlohmann::json threeLaneRoad(const std::string& car_lane, const std::string& car_direction,
                             nlohmann::json tracks) {
  const double r2 = car_lane == "r1" ? 3.0 : car_lane == "r2" ? 0.0 : -3.0;
  return {{"ego",
           {{"lane", car_lane},
            {"lane_direction", car_direction},
            {"offset_from_lane_centre_m", 0.1},
            {"heading_to_lane_deg", 2.0}}},
          {"road",
           {{"lanes_left_to_right",
             {{{"id", "o1"},
               {"direction", "oncoming"},
               {"width_m", 3.0},
               {"centre_left_of_car_lane_m", r2 + 3.0}},
              {{"id", "r2"},
               {"direction", "ours"},
               {"width_m", 3.0},
               {"centre_left_of_car_lane_m", r2}},
              {{"id", "r1"},
               {"direction", "ours"},
               {"width_m", 3.0},
               {"centre_left_of_car_lane_m", r2 - 3.0}}}}}},
          {"tracks", std::move(tracks)}};
}

nlohmann::json track(const std::string& id, double gap_m, double lateral_m, double width_m) {
  return {{"id", id},
          {"gap_ahead_m", gap_m},
          {"left_of_car_lane_centre_m", lateral_m},
          {"right_edge_left_of_car_lane_centre_m", lateral_m - 0.5 * width_m},
          {"left_edge_left_of_car_lane_centre_m", lateral_m + 0.5 * width_m}};
}

nlohmann::json sceneWith(std::vector<nlohmann::json> objects) {
  nlohmann::json scene = {{"objects", nlohmann::json::array()}};
  for (auto& object : objects) scene["objects"].push_back(std::move(object));
  return scene;
}

nlohmann::json object(const std::string& type, const std::string& lane, double distance_m,
                      double lateral_m = 0.0) {
  return {{"symbol", "X1"},
          {"type", type},
          {"lane", lane},
          {"distance_m", distance_m},
          {"lateral_m", lateral_m}};
}

std::vector<std::string> subgoalsOf(const nlohmann::json& plan) {
  return plan["subgoals"].get<std::vector<std::string>>();
}

TEST(OfflineRules, TracksGiveGeometryAndTheMapGivesLanesEvenFromTheOncomingLane) {
  // The car stands in the oncoming lane o1; a fire truck seen 25 m ahead sits 3 m to its
  // right, in our lane r2 by the map (the camera alone would call it the ego lane).
  const auto frame = renderScenarioFrame("fire_truck_blockage", 25.0);
  auto vision = analyse(frame);
  ASSERT_EQ(vision.obstacles.size(), 1u);
  vision.obstacles[0].lateral_m = -3.0;
  const auto grounded = threeLaneRoad("o1", "oncoming", {track("T1", 25.2, -3.1, 2.4)});
  // threeLaneRoad puts r2 3 m right of o1's centre.
  const auto answer = describeScene(vision, grounded);
  ASSERT_EQ(answer["objects"].size(), 2u);
  EXPECT_EQ(answer["objects"][0]["lane"], "o1");
  EXPECT_EQ(answer["objects"][1]["type"], "fire_truck");
  EXPECT_EQ(answer["objects"][1]["track"], "T1");
  EXPECT_EQ(answer["objects"][1]["lane"], "r2");
  EXPECT_EQ(answer["objects"][1]["distance_m"], 25.2);
  EXPECT_TRUE(answer["isCritical"].get<bool>());
  const std::string explanation = answer["issueExplanation"];
  EXPECT_EQ(explanation,
            "The car stands outside a lane of its direction (in lane o1); it must return to lane "
            "r2 first.");
  const std::string description = answer["sceneDescription"];
  EXPECT_EQ(description.rfind("Road from the map: 3 lane(s) left to right: o1 (oncoming, 3.0 m), "
                              "r2 (ours, 3.0 m), r1 (ours, 3.0 m); the car is in lane o1.",
                              0),
            0u)
      << description;
}

TEST(OfflineRules, ACarOutsideItsLaneReturnsFirst) {
  const auto grounded = threeLaneRoad("o1", "oncoming", nlohmann::json::array());
  const auto plan = planFromScene(sceneWith({object("fire_truck", "r2", 20.0)}), grounded, "");
  EXPECT_EQ(subgoalsOf(plan), (std::vector<std::string>{"Set the lane policy to allow_oncoming.",
                                                        "Return to the r2 lane.",
                                                        "Restore the keep_lane lane policy."}));
}

TEST(OfflineRules, APedestrianWhoMayLeaveGetsABoundedWait) {
  const auto grounded = threeLaneRoad("r1", "ours", nlohmann::json::array());
  const auto plan = planFromScene(sceneWith({object("pedestrian", "r1", 12.0)}), grounded, "");
  EXPECT_EQ(subgoalsOf(plan),
            std::vector<std::string>{"Wait until the r1 lane is clear for 22 m, at most 30 s."});
}

TEST(OfflineRules, ACyclistBesideOurLaneGetsTheSameWait) {
  const auto grounded = threeLaneRoad("r1", "ours", nlohmann::json::array());
  const auto plan =
      planFromScene(sceneWith({object("cyclist", "shoulder", 8.0, -2.0)}), grounded, "");
  EXPECT_EQ(subgoalsOf(plan),
            std::vector<std::string>{"Wait until the r1 lane is clear for 18 m, at most 30 s."});
}

TEST(OfflineRules, ALaneOfOursTakenBesideTheBlockageIsCrossedToTheOncomingOne) {
  const auto grounded = threeLaneRoad("r1", "ours", nlohmann::json::array());
  const auto both = planFromScene(
      sceneWith({object("fire_truck", "r1", 20.0), object("bus", "r2", 22.0, 3.0)}), grounded, "");
  EXPECT_EQ(subgoalsOf(both),
            (std::vector<std::string>{
                "Set the lane policy to allow_oncoming.",
                "Pass the fire truck through the o1 lane once that lane is clear (at most 60 s), "
                "assuming 10 m of it, and get back into the r1 lane behind it.",
                "Restore the keep_lane lane policy."}));
  // A car far beyond the truck in r2 does not take that lane beside the blockage.
  const auto far = planFromScene(
      sceneWith({object("fire_truck", "r1", 20.0), object("car", "r2", 60.0, 3.0)}), grounded, "");
  EXPECT_EQ(subgoalsOf(far)[0], "Set the lane policy to keep_lane.");
  EXPECT_NE(subgoalsOf(far)[1].find("through the r2 lane"), std::string::npos)
      << subgoalsOf(far)[1];
  // One track over both lanes of ours (two vehicles side by side, clustered as one): r2 is
  // taken as well.
  auto merged = object("truck", "r1", 2.7, 0.7);
  merged["track"] = "T1";
  const auto wide = threeLaneRoad("r1", "ours", {track("T1", 2.7, 1.2, 5.0)});
  const auto across = subgoalsOf(planFromScene(sceneWith({merged}), wide, ""));
  ASSERT_EQ(across.size(), 4u);
  EXPECT_EQ(across[1], "Set the lane policy to allow_oncoming.");
  EXPECT_EQ(across[2].rfind("Pass the truck through the o1 lane", 0), 0u) << across[2];
  // A one-way road with both lanes taken leaves the operator.
  auto one_way = grounded;
  one_way["road"]["lanes_left_to_right"].erase(0);
  const auto none = planFromScene(
      sceneWith({object("fire_truck", "r1", 20.0), object("bus", "r2", 22.0, 3.0)}), one_way, "");
  ASSERT_EQ(subgoalsOf(none).size(), 2u);
  EXPECT_EQ(subgoalsOf(none)[1],
            "Request an operator: lane r1 is blocked and every other lane is taken beside the "
            "blockage.");
}

TEST(OfflineRules, ARoadClosedInEveryLaneCallsTheOperator) {
  const auto grounded = threeLaneRoad("r1", "ours", nlohmann::json::array());
  const auto plan =
      planFromScene(sceneWith({object("barrier", "r1", 15.0), object("barrier", "r2", 15.0, 3.0),
                               object("barrier", "o1", 15.0, 6.0)}),
                    grounded, "");
  const auto subgoals = subgoalsOf(plan);
  ASSERT_EQ(subgoals.size(), 2u);
  EXPECT_EQ(subgoals[0], "Stop the car.");
  EXPECT_EQ(subgoals[1].rfind("Request an operator: the road is closed in every lane", 0), 0u)
      << subgoals[1];
}

TEST(OfflineRules, AStaggeredClosureWithRoomToReturnBetweenIsPassedOneCloserIsNot) {
  // Two-lane road (r1 ours, o1 oncoming): cones close r1 from 20 to 40 m, a barrier o1 24 m
  // beyond the last cone. The car passes the cones in o1 and is back in r1 before the
  // barrier, which it then passes in its own lane.
  auto grounded = threeLaneRoad("r1", "ours", nlohmann::json::array());
  grounded["road"]["lanes_left_to_right"].erase(1);
  grounded["road"]["lanes_left_to_right"][0]["centre_left_of_car_lane_m"] = 3.0;
  const auto staggered = [](double barrier_m) {
    std::vector<nlohmann::json> objects;
    for (int i = 0; i < 5; ++i) objects.push_back(object("cone", "r1", 20.0 + 5.0 * i));
    objects.push_back(object("barrier", "o1", barrier_m, 3.0));
    return sceneWith(objects);
  };
  const auto open = subgoalsOf(planFromScene(staggered(40.5 + 24.0), grounded, ""));
  ASSERT_EQ(open.size(), 5u);
  EXPECT_EQ(open[1], "Set the lane policy to allow_oncoming.");
  EXPECT_EQ(open[2].rfind("Pass the cones through the o1 lane", 0), 0u) << open[2];
  // 6 m beyond the cones the car cannot get back in between: the two close the road.
  const auto closed = subgoalsOf(planFromScene(staggered(40.5 + 6.0), grounded, ""));
  ASSERT_EQ(closed.size(), 2u);
  EXPECT_EQ(closed[1].rfind("Request an operator: the road is closed in every lane", 0), 0u)
      << closed[1];
}

TEST(OfflineRules, ATrackFromBesideTheCarToAheadOfItIsAnObjectAtTheCarsFront) {
  auto beside = track("T1", -2.0, 1.2, 5.0);
  beside["visible_length_m"] = 6.8;
  auto behind = track("T2", -9.0, 3.0, 2.0);
  behind["visible_length_m"] = 6.8;
  const auto answer = describeScene(SceneGeometry{}, threeLaneRoad("r1", "ours", {beside, behind}));
  ASSERT_EQ(answer["objects"].size(), 2u) << answer.dump();
  EXPECT_EQ(answer["objects"][1]["track"], "T1");
  EXPECT_EQ(answer["objects"][1]["distance_m"], 0.0);
}

TEST(OfflineRules, ABarrierTrackedAcrossEveryLaneClosesThemAllButOneThatLeavesALaneOpenDoesNot) {
  // The car in r1 (lane centres r1 0, r2 3, o1 6; 3 m wide): one track of a barrier row.
  auto barrier = object("barrier", "r2", 15.0, 2.5);
  barrier["track"] = "T1";
  const auto across = threeLaneRoad("r1", "ours", {track("T1", 15.0, 2.5, 9.0)});
  const auto closed = subgoalsOf(planFromScene(sceneWith({barrier}), across, ""));
  ASSERT_EQ(closed.size(), 2u);
  EXPECT_EQ(closed[1].rfind("Request an operator: the road is closed in every lane", 0), 0u)
      << closed[1];
  // Reaching 1 m into o1 leaves 2 m of it: closed too.
  const auto narrow = threeLaneRoad("r1", "ours", {track("T1", 15.0, 2.5, 7.0)});
  EXPECT_EQ(subgoalsOf(planFromScene(sceneWith({barrier}), narrow, "")).size(), 2u);
  // 0.2 m into o1 leaves it open, while r2 is closed too: the pass goes through o1.
  const auto open = threeLaneRoad("r1", "ours", {track("T1", 15.0, 1.9, 5.6)});
  const auto pass = subgoalsOf(planFromScene(sceneWith({barrier}), open, ""));
  ASSERT_EQ(pass.size(), 3u);
  EXPECT_EQ(pass[0], "Set the lane policy to allow_oncoming.");
  EXPECT_EQ(pass[1].rfind("Pass the barrier through the o1 lane", 0), 0u) << pass[1];
}

TEST(OfflineRules, ConesNarrowingOurLaneArePassedSlowlyInTheNextLaneOfOurs) {
  const auto grounded = threeLaneRoad("r1", "ours", nlohmann::json::array());
  const auto plan = planFromScene(
      sceneWith({object("cone", "r1", 15.0, 0.8), object("cone", "r1", 20.0, 0.8)}), grounded, "");
  EXPECT_EQ(subgoalsOf(plan),
            (std::vector<std::string>{
                "Set the speed limit to 2 m/s.", "Set the lane policy to keep_lane.",
                "Pass the cones through the r2 lane once that lane is clear (at most 60 s), "
                "assuming 6 m of it, and get back into the r1 lane behind it.",
                "Restore the keep_lane lane policy.", "Remove the speed limit."}));
}

TEST(OfflineRules, ASlowVehicleAheadGetsAGraceWaitBeforeThePassInTheFreeLaneOfOursOnTheRight) {
  const auto grounded = threeLaneRoad("r2", "ours", nlohmann::json::array());
  const auto plan = planFromScene(sceneWith({object("car", "r2", 30.0)}), grounded, "");
  const auto subgoals = subgoalsOf(plan);
  ASSERT_EQ(subgoals.size(), 4u);
  EXPECT_EQ(subgoals[0], "Wait up to 10 s for the r2 lane to be clear for 35 m.");
  EXPECT_EQ(subgoals[1], "Set the lane policy to keep_lane.");
  EXPECT_EQ(subgoals[2],
            "Pass the car through the r1 lane once that lane is clear (at most 60 s), assuming "
            "5 m of it, and get back into the r2 lane behind it.");
}

TEST(OfflineRules, WithTheLaneOfOursOnTheRightTakenTooThePassGoesToTheOncomingLane) {
  const auto grounded = threeLaneRoad("r2", "ours", nlohmann::json::array());
  auto beside = object("truck", "r1", 31.0, -3.0);
  beside["symbol"] = "T1";
  const auto plan = planFromScene(sceneWith({object("car", "r2", 30.0), beside}), grounded, "");
  const auto subgoals = subgoalsOf(plan);
  ASSERT_EQ(subgoals.size(), 4u);
  EXPECT_EQ(subgoals[1], "Set the lane policy to allow_oncoming.");
  EXPECT_EQ(subgoals[2],
            "Pass the car through the o1 lane once that lane is clear (at most 60 s), assuming "
            "5 m of it, and get back into the r2 lane behind it.");
}

// Left-hand traffic as the map gives it: our lane left of the centre line, the oncoming one
// on our right; the lanes' directions name the pass lane.
TEST(OfflineRules, InLeftHandTrafficTheOncomingLaneOnOurRightIsThePassLane) {
  const nlohmann::json grounded = {
      {"ego", {{"lane", "near"}, {"lane_direction", "ours"}, {"offset_from_lane_centre_m", 0.0}}},
      {"road",
       {{"lanes_left_to_right",
         {{{"id", "near"},
           {"direction", "ours"},
           {"width_m", 3.5},
           {"centre_left_of_car_lane_m", 0.0}},
          {{"id", "far"},
           {"direction", "oncoming"},
           {"width_m", 3.5},
           {"centre_left_of_car_lane_m", -3.5}}}}}},
      {"tracks", nlohmann::json::array()}};
  const auto plan = planFromScene(sceneWith({object("fire_truck", "near", 25.0)}), grounded, "");
  EXPECT_EQ(subgoalsOf(plan),
            (std::vector<std::string>{
                "Set the lane policy to allow_oncoming.",
                "Pass the fire truck through the far lane once that lane is clear (at most 60 s), "
                "assuming 10 m of it, and get back into the near lane behind it.",
                "Restore the keep_lane lane policy."}));
}

TEST(OfflineRules, WithTheGroundedContextABlockedLaneStaysCriticalUnderAnotherPalette) {
  // Whatever the vision makes of the colours, the LiDAR track and the map say where the
  // obstacle is and which lane it closes.
  const auto grounded = threeLaneRoad("r1", "ours", {track("T1", 25.0, 0.0, 2.4)});
  for (const int hue : {-20, 20}) {
    for (const double brightness : {0.7, 1.3}) {
      const auto frame = testing::shiftedPalette(renderScenarioFrame("fire_truck_blockage", 25.0),
                                                 hue, brightness, 6.0);
      const auto answer = describeScene(analyse(frame), grounded);
      SCOPED_TRACE("hue " + std::to_string(hue) + ", brightness " + std::to_string(brightness));
      EXPECT_TRUE(answer["isCritical"].get<bool>());
      ASSERT_GE(answer["objects"].size(), 2u);
      EXPECT_EQ(answer["objects"][1]["track"], "T1");
      EXPECT_EQ(answer["objects"][1]["lane"], "r1");
      EXPECT_EQ(answer["objects"][1]["distance_m"], 25.0);
      // The kind may be misread under another palette; the plan still passes in lane r2.
      const std::string plan = planFromScene(answer, grounded, "")["subgoals"].dump();
      EXPECT_NE(plan.find("through the r2 lane once that lane is clear"), std::string::npos)
          << plan;
    }
  }
}

}  // namespace
}  // namespace p2p::offline
