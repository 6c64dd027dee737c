// The grounded failure context: the car's pose on the map, the lanes in its direction of
// travel and the tracks clustered from LiDAR returns, built from the map and the returns only.
#include <gtest/gtest.h>

#include "../planning/two_lane_road.hpp"
#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/nav/grounded_context.hpp"

namespace p2p::nav {
namespace {

using geometry::Vec2;
using nlohmann::json;

// Where the scans of these tests are taken from: the LiDAR of a car at x = 20 in the ego lane.
const Vec2 kSensor(21.5, -1.75);
constexpr double kRange_m = 250.0;

RoadPerception perceptionFor(world::LaneDirection own_direction) {
  return RoadPerception(planning::test::makeTwoLaneRoad(100.0), own_direction,
                        world::VehicleParams{}, /*shoulder_inset_m=*/1.5);
}

// A row of returns across the road at `x`, from `y_from` to `y_to` every 0.1 m.
std::vector<Vec2> faceAt(double x, double y_from, double y_to) {
  std::vector<Vec2> points;
  for (double y = y_from; y <= y_to + 1e-9; y += 0.1) points.push_back({x, y});
  return points;
}

double rounded(double value) {
  return std::round(value * 10.0) / 10.0;
}

TEST(GroundedContext, PlacesTheCarOnTheMapAndClustersTheReturnsIntoTracks) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward);
  auto hits = faceAt(40.0, -2.9, -0.6);
  const auto oncoming = faceAt(60.0, 1.0, 2.5);
  hits.insert(hits.end(), oncoming.begin(), oncoming.end());
  hits.push_back({40.0, 6.0});  // beyond the road edge: not an object
  perception.setScanHits(kSensor, hits, 0.0, kRange_m);
  const Pose2D car{20.0, -1.75, 0.05};
  const json context = groundedContext(perception, car, "blocked");

  EXPECT_EQ(context["reason"], "blocked");
  EXPECT_EQ(context["ego"]["lane"], "ego");
  EXPECT_EQ(context["ego"]["lane_direction"], "ours");
  EXPECT_EQ(context["ego"]["offset_from_lane_centre_m"], 0.0);
  EXPECT_EQ(context["ego"]["heading_to_lane_deg"], 2.9);
  const json& lanes = context["road"]["lanes_left_to_right"];
  ASSERT_EQ(lanes.size(), 2u);
  EXPECT_EQ(lanes[0]["id"], "oncoming");
  EXPECT_EQ(lanes[0]["direction"], "oncoming");
  EXPECT_EQ(lanes[0]["centre_left_of_car_lane_m"], 3.5);
  EXPECT_EQ(lanes[1]["id"], "ego");
  EXPECT_EQ(lanes[1]["is_current"], true);
  EXPECT_EQ(context["road"]["curvature_ahead_per_km"], 0.0);

  const double front = perception.vehicle().footprint().frontOffset();
  const json& tracks = context["tracks"];
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0]["id"], "T1");
  EXPECT_EQ(tracks[0]["gap_ahead_m"], rounded(20.0 - front));
  EXPECT_EQ(tracks[0]["left_of_car_lane_centre_m"], 0.0);
  EXPECT_EQ(tracks[0]["visible_width_m"], 2.3);
  EXPECT_EQ(tracks[0]["lanes"], json::array({"ego"}));
  EXPECT_EQ(tracks[0]["returns"], 24);
  EXPECT_EQ(tracks[1]["id"], "T2");
  EXPECT_EQ(tracks[1]["gap_ahead_m"], rounded(40.0 - front));
  EXPECT_EQ(tracks[1]["left_of_car_lane_centre_m"], 3.5);
  EXPECT_EQ(tracks[1]["lanes"], json::array({"oncoming"}));
}

TEST(GroundedContext, GivesEachTrackTheVelocityTheTrackerMeasured) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward);
  // A standing truck's rear in our lane, an oncoming car's front closing at 8 m/s.
  for (int scan = 0; scan < 11; ++scan) {
    auto hits = faceAt(40.0, -2.9, -0.6);
    const auto oncoming = faceAt(90.0 - 0.8 * scan, 1.0, 2.5);
    hits.insert(hits.end(), oncoming.begin(), oncoming.end());
    perception.setScanHits(kSensor, hits, 0.1 * scan, kRange_m);
  }
  const json context = groundedContext(perception, {20.0, -1.75, 0.0}, "blocked");
  const json& tracks = context["tracks"];
  ASSERT_EQ(tracks.size(), 2u);
  EXPECT_EQ(tracks[0]["velocity"]["speed_m_s"], 0.0);
  EXPECT_EQ(tracks[0]["velocity"]["tracked_for_s"], 1.0);
  EXPECT_EQ(tracks[1]["velocity"]["along_m_s"], -8.0);
  EXPECT_EQ(tracks[1]["velocity"]["left_m_s"], 0.0);
  EXPECT_EQ(tracks[1]["velocity"]["speed_m_s"], 8.0);
}

TEST(GroundedContext, AClusterNoTrackCoversYetSaysSo) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward);
  perception.setScanHits(kSensor, faceAt(40.0, -2.9, -0.6), 0.0, kRange_m);
  const json context = groundedContext(perception, {20.0, -1.75, 0.0}, "blocked");
  EXPECT_EQ(context["tracks"][0]["velocity"], "not tracked yet (seen in too few scans)");
}

TEST(GroundedContext, LanesAndSidesFollowTheCarsDirectionOfTravel) {
  RoadPerception perception = perceptionFor(world::LaneDirection::backward);
  perception.setScanHits(kSensor, faceAt(60.0, 1.0, 2.5), 0.0, kRange_m);
  const json context = groundedContext(perception, {80.0, 1.75, geometry::kPi}, "blocked");
  EXPECT_EQ(context["ego"]["lane"], "oncoming");
  EXPECT_EQ(context["ego"]["lane_direction"], "ours");
  const json& lanes = context["road"]["lanes_left_to_right"];
  EXPECT_EQ(lanes[0]["id"], "ego");
  EXPECT_EQ(lanes[0]["direction"], "oncoming");
  EXPECT_EQ(lanes[0]["centre_left_of_car_lane_m"], 3.5);
  ASSERT_EQ(context["tracks"].size(), 1u);
  EXPECT_EQ(context["tracks"][0]["lanes"], json::array({"oncoming"}));
  EXPECT_EQ(context["tracks"][0]["left_of_car_lane_centre_m"], 0.0);
}

TEST(GroundedContext, ACarOutsideEveryLaneSaysWhereItIs) {
  RoadPerception perception = perceptionFor(world::LaneDirection::forward);
  const json context = groundedContext(perception, {20.0, -4.0, 0.0}, "stuck");
  EXPECT_TRUE(context["ego"]["lane"].is_null());
  EXPECT_EQ(context["ego"]["surface"], "shoulder");
  EXPECT_TRUE(context["tracks"].empty());
}

}  // namespace
}  // namespace p2p::nav
