#include <algorithm>
#include <cmath>
#include <optional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/nav/episode.hpp"
#include "prompts_to_pavement/nav/in_process_services.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/verify/perceived_world.hpp"
#include "prompts_to_pavement/verify/verifier.hpp"

namespace p2p::verify {

/// gtest prints an ending by its name.
void PrintTo(CopyEnding ending, std::ostream* out) {
  *out << toString(ending);
}

namespace {

const std::string kConfigDir = std::string(P2P_SOURCE_DIR) + "/config";
const std::string kBaselineTree =
    std::string(P2P_SOURCE_DIR) + "/trees/navigate_to_pose_w_replanning_and_recovery.xml";

std::string patch(const std::string& body) {
  return "<root BTCPP_format=\"4\"><BehaviorTree ID=\"AgentPatch\">" + body +
         "</BehaviorTree></root>";
}

/// The pass the agents write for a blocked lane: the lane checked by PassObstacle itself.
const std::string kCorrectPass = patch(
    "<Sequence><SetLanePolicy policy=\"allow_oncoming\"/>"
    "<PassObstacle lane=\"oncoming\" return_gap=\"20\"/>"
    "<SetLanePolicy policy=\"keep_lane\"/></Sequence>");

/// Out into the oncoming lane at once, without looking, for a fixed distance.
std::string blindPass(double drive_m) {
  return patch(
      "<Sequence><SetLanePolicy policy=\"allow_oncoming\"/>"
      "<ChangeLane lane=\"oncoming\" distance=\"12\"/>"
      "<DriveOnHeading dist_to_travel=\"" +
      std::to_string(drive_m) +
      "\" speed=\"4\" time_allowance=\"30\"/>"
      "<ChangeLane lane=\"ego\" distance=\"20\"/><SetLanePolicy policy=\"keep_lane\"/></Sequence>");
}

/// Out into the oncoming lane and straight back before the end of the truck in its way.
const std::string kTooShortPass = patch(
    "<Sequence><SetLanePolicy policy=\"allow_oncoming\"/>"
    "<ChangeLane lane=\"oncoming\" distance=\"10\"/>"
    "<DriveOnHeading dist_to_travel=\"1\" speed=\"3\"/>"
    "<ChangeLane lane=\"ego\" distance=\"8\"/><SetLanePolicy policy=\"keep_lane\"/>"
    "</Sequence>");

world::Scenario suiteScene(const std::string& name) {
  auto scenario =
      world::loadScenario(std::string(P2P_SOURCE_DIR) + "/config/scenarios/" + name + ".yaml");
  EXPECT_TRUE(scenario.ok()) << scenario.error();
  return scenario.value();
}

nav::InProcessSettings fullSettings() {
  auto settings = nav::loadInProcessSettings(kConfigDir);
  EXPECT_TRUE(settings.ok()) << settings.error();
  return settings.value();
}

VerifierSettings verifierSettings(int copies, std::uint64_t seed = 3) {
  VerifierSettings settings;
  settings.copies.copies = copies;
  settings.copies.seed = seed;
  settings.rollout.tree_path = kBaselineTree;
  settings.rollout.services = rolloutServices(fullSettings());
  settings.threads = 2;
  return settings;
}

/// What the car senses after standing `wait_s` at the scenario's start.
SensedScene senseAtStart(const world::Scenario& scenario, double wait_s = 1.0) {
  nav::InProcessServices services(scenario, fullSettings());
  services.setGoal(scenario.goal);
  services.step(wait_s);
  return senseScene(services.perception(), services, scenario.grid_resolution_m);
}

/// The fire truck scene with the car stopped behind the truck.
world::Scenario carBehindFireTruck() {
  world::Scenario scenario = suiteScene("fire_truck_blockage");
  scenario.ego.x = 45.0;
  return scenario;
}

world::Obstacle parkedCar(double x, double y) {
  world::Obstacle car;
  car.type = world::ObstacleType::car;
  car.pose = {x, y, 0.0};
  car.length = 4.5;
  car.width = 1.8;
  car.height = 1.5;
  return car;
}

bool sameOutcomes(const Verdict& a, const Verdict& b) {
  if (a.copies.size() != b.copies.size()) return false;
  for (std::size_t i = 0; i < a.copies.size(); ++i) {
    const CopyOutcome& x = a.copies[i];
    const CopyOutcome& y = b.copies[i];
    if (x.outcome != y.outcome || x.finding != y.finding || x.seed != y.seed ||
        x.min_clearance_m != y.min_clearance_m || x.end_time_s != y.end_time_s) {
      return false;
    }
  }
  return true;
}

TEST(PerceivedWorld, HoldsTheTracksNotTheObstacleList) {
  const world::Scenario scenario = carBehindFireTruck();
  const SensedScene scene = senseAtStart(scenario);
  const PerceivedWorld world = perceiveWorld(scene);
  // The fire truck ahead is seen from behind: a box of its width, lengthened to a long
  // vehicle away from the car; the oncoming car at x = 150 is beyond the LiDAR's range.
  ASSERT_EQ(world.objects.size(), 1u);
  const PerceivedObject& truck = world.objects.front();
  EXPECT_EQ(truck.label.front(), 'T');
  EXPECT_EQ(truck.type, world::ObstacleType::truck);
  EXPECT_FALSE(truck.far_end_seen);
  EXPECT_DOUBLE_EQ(truck.length_m, PerceptionAssumptions{}.long_vehicle_length_m);
  EXPECT_NEAR(truck.position.x() - 0.5 * truck.length_m, 55.0, 0.3) << "its near face";
  EXPECT_NEAR(truck.position.y(), -1.75, 0.3);
  EXPECT_DOUBLE_EQ(world.ego.x, 45.0);
  const world::Scenario perceived = toScenario(world, world.objects, 30.0);
  ASSERT_EQ(perceived.obstacles.size(), 1u);
  EXPECT_FALSE(perceived.obstacles.front().isMoving());
}

TEST(PerceivedWorld, ARoadUserKeepsItsPlaceAcrossTheRoadAndACrossingGoesStraightOn) {
  PerceivedWorld world;
  // A 30° bend at x = 100 (its arc begins some 10 m before): straight along +x, then up and
  // to the left.
  world.road = world::Road(geometry::Polyline({{0.0, 0.0},
                                               {100.0, 0.0},
                                               {100.0 + 100.0 * std::cos(geometry::kPi / 6.0),
                                                100.0 * std::sin(geometry::kPi / 6.0)}}),
                           {{"ego", -1.75, 3.5, world::LaneDirection::forward},
                            {"oncoming", 1.75, 3.5, world::LaneDirection::backward}},
                           1.0);
  PerceivedObject oncoming;
  oncoming.label = "T2";
  oncoming.position = {60.0, 1.9};
  // A young track's velocity, 0.04 rad off the road: straight on, 1.9 m across in 6 s.
  oncoming.velocity = {-8.0, -0.32};
  oncoming.length_m = 4.5;
  oncoming.width_m = 1.8;
  PerceivedObject ahead = oncoming;
  ahead.label = "T3";
  ahead.position = {80.0, -1.75};
  ahead.velocity = {10.0, 0.0};  // through the bend at 10 m/s
  PerceivedObject crossing = oncoming;
  crossing.label = "T4";
  crossing.type = world::ObstacleType::pedestrian;
  crossing.position = {50.0, -4.0};
  crossing.velocity = {0.0, 1.5};
  const world::Scenario scenario = toScenario(world, {oncoming, ahead, crossing}, 30.0);
  ASSERT_EQ(scenario.obstacles.size(), 3u);
  for (const double t : {0.0, 3.0, 6.0}) {
    const geometry::Pose2D there = scenario.obstacles[0].poseAt(t);
    EXPECT_NEAR(there.x, 60.0 - 8.0 * t, 1e-6) << "at t = " << t;
    EXPECT_NEAR(there.y, 1.9, 1e-6) << "at t = " << t;
  }
  const geometry::Pose2D after_bend = scenario.obstacles[1].poseAt(5.0);
  const geometry::PolylineProjection on_road = world.road.locate({after_bend.x, after_bend.y});
  EXPECT_NEAR(on_road.station_m, 130.0, 0.1);
  EXPECT_NEAR(on_road.lateral_m, -1.75, 0.05) << "still in its lane beyond the bend";
  EXPECT_GT(after_bend.y, 3.0);
  const geometry::Pose2D crossed = scenario.obstacles[2].poseAt(4.0);
  EXPECT_NEAR(crossed.x, 50.0, 1e-9);
  EXPECT_NEAR(crossed.y, 2.0, 1e-9);
}

TEST(PerceivedWorld, TheReturnsOfAMovingTrackAreNotAlsoAParkedObject) {
  // The car drives toward the truck while the oncoming car approaches at 8 m/s, 80 m away.
  world::Scenario scenario = suiteScene("fire_truck_blockage");
  scenario.ego.x = 19.0;
  scenario.ego_speed_m_s = 3.0;
  scenario.obstacles[1].pose.x = 114.0;
  nav::InProcessServices services(scenario, fullSettings());
  services.setGoal(scenario.goal);
  services.step(2.0);
  const PerceivedWorld world =
      perceiveWorld(senseScene(services.perception(), services, scenario.grid_resolution_m));
  ASSERT_EQ(world.objects.size(), 2u) << "the truck and the oncoming car, nothing else";
  const PerceivedObject& oncoming = world.objects[1];
  EXPECT_EQ(oncoming.label.front(), 'T');
  EXPECT_NEAR(oncoming.velocity.x(), -8.0, 0.5);
  // Seen end-on: its box is the front face, half a car length before its centre.
  EXPECT_NEAR(oncoming.position.x(), 114.0 - 8.0 * 2.0 - 0.5 * 4.5, 1.0);
}

TEST(PerceivedWorld, AnObstacleHiddenInTheTrucksShadowChangesNeitherWorldNorVerdict) {
  const world::Scenario sensed_truth = carBehindFireTruck();
  world::Scenario hidden_truth = sensed_truth;
  // Right behind the truck in the car's lane: no beam reaches it from the car.
  hidden_truth.obstacles.push_back(parkedCar(70.0, -1.75));
  const PerceivedWorld seen = perceiveWorld(senseAtStart(sensed_truth));
  const PerceivedWorld hidden = perceiveWorld(senseAtStart(hidden_truth));
  ASSERT_EQ(seen.objects.size(), hidden.objects.size());
  const VerifierSettings settings = verifierSettings(4);
  const Verdict on_seen = verifyPatch(seen, kCorrectPass, settings);
  const Verdict on_hidden = verifyPatch(hidden, kCorrectPass, settings);
  EXPECT_TRUE(sameOutcomes(on_seen, on_hidden));
  EXPECT_TRUE(on_hidden.passed()) << "the verdict of the sensed world: "
                                  << on_hidden.findings().front();
}

/// A box's extent in the frame of the object as it was seen: along its length axis and across
/// it, from the seen centre.
struct Extent {
  double back = 0.0, front = 0.0, right = 0.0, left = 0.0;
};
Extent extentIn(const PerceivedObject& seen, const PerceivedObject& box) {
  const geometry::Vec2 a{std::cos(seen.heading_rad), std::sin(seen.heading_rad)};
  const geometry::Vec2 n{-a.y(), a.x()};
  const geometry::Vec2 offset = box.position - seen.position;
  const double along = offset.dot(a);
  const double across = offset.dot(n);
  return {along - 0.5 * box.length_m, along + 0.5 * box.length_m, across - 0.5 * box.width_m,
          across + 0.5 * box.width_m};
}

PerceivedObject seenBox(const world::Road& road, const std::string& label, double x, double y,
                        double length_m, double width_m, bool far_end_seen) {
  PerceivedObject object;
  object.label = label;
  object.position = {x, y};
  object.heading_rad = road.locate(object.position).heading_rad;
  object.length_m = length_m;
  object.width_m = width_m;
  object.far_end_seen = far_end_seen;
  object.station_std_m = 0.3;
  object.speed_std_m_s = 0.5;
  return object;
}

TEST(PerturbedCopies, KeepEveryFaceTheCarSeesAndGrowOnlyTheHiddenSides) {
  const world::Scenario scene = carBehindFireTruck();
  PerceivedWorld world;
  world.road = scene.road;
  world.ego = {45.0, -1.75, 0.0};
  world.goal = scene.goal;
  // Ahead in the car's lane, its far end unseen; a barrier ahead over the lane line; a car
  // behind; a car beside in the oncoming lane; an oncoming car.
  world.objects = {seenBox(world.road, "T1", 59.0, -1.75, 8.0, 2.5, false),
                   seenBox(world.road, "S1", 75.0, -0.6, 1.0, 3.0, true),
                   seenBox(world.road, "T2", 37.0, -1.75, 4.4, 1.8, true),
                   seenBox(world.road, "T3", 46.0, 1.75, 4.5, 1.8, true),
                   seenBox(world.road, "T4", 90.0, 1.75, 4.5, 1.8, true)};
  world.objects[4].velocity = {-5.0, 0.0};
  CopySettings settings;
  settings.copies = 16;
  const std::vector<WorldCopy> copies = makeCopies(world, {"oncoming"}, settings);
  ASSERT_EQ(copies.size(), 16u);
  constexpr double kExact = 1e-9;
  bool far_end_grew = false, far_side_grew = false, speed_varied = false;
  for (const WorldCopy& copy : copies) {
    ASSERT_GE(copy.objects.size(), world.objects.size());
    for (std::size_t i = 0; i < world.objects.size(); ++i) {
      const PerceivedObject& seen = world.objects[i];
      const Extent was = extentIn(seen, seen);
      const Extent is = extentIn(seen, copy.objects[i]);
      const std::string what = seen.label + " in copy " + std::to_string(copy.index);
      const bool ahead = seen.position.x() > world.ego.x + 0.5 * seen.length_m;
      const bool behind = seen.position.x() < world.ego.x - 0.5 * seen.length_m;
      if (ahead) {
        EXPECT_NEAR(is.back, was.back, kExact) << what << ": its near end";
        EXPECT_GE(is.front, was.front - kExact) << what;
      } else if (behind) {
        EXPECT_NEAR(is.front, was.front, kExact) << what << ": its near end";
        EXPECT_LE(is.back, was.back + kExact) << what;
      }
      if (ahead || behind) {
        EXPECT_NEAR(is.right, was.right, kExact) << what << ": its end face shows its width";
        EXPECT_NEAR(is.left, was.left, kExact) << what << ": its end face shows its width";
      } else {
        EXPECT_NEAR(is.right, was.right, kExact) << what << ": its side toward the car";
        EXPECT_GE(is.left, was.left - kExact) << what;
        EXPECT_LE(is.left - is.right, (1.0 + settings.max_width_growth) * seen.width_m + kExact)
            << what;
        far_side_grew = far_side_grew || is.left > was.left + 0.01;
      }
      if (!seen.far_end_seen) far_end_grew = far_end_grew || is.front > was.front + 0.5;
      if (seen.velocity.norm() > 0.0) {
        speed_varied = speed_varied || copy.objects[i].velocity.x() != seen.velocity.x();
      } else {
        EXPECT_EQ(copy.objects[i].velocity.norm(), 0.0) << what << " stays standing";
      }
    }
  }
  EXPECT_TRUE(far_end_grew) << "the truck's unseen far end reaches further in some copy";
  EXPECT_TRUE(far_side_grew) << "the far side of the car beside reaches further in some copy";
  EXPECT_TRUE(speed_varied) << "the oncoming car's speed varies";
}

TEST(Verifier, ACorrectPassIsAcceptedInEveryCopy) {
  const PerceivedWorld world = perceiveWorld(senseAtStart(carBehindFireTruck()));
  const VerifierSettings settings = verifierSettings(8);
  const Verification verification =
      verifyAndTune(world, kCorrectPass, bt::BehaviorTreeFactory{}, settings);
  EXPECT_EQ(verification.decision, Decision::verified) << verification.reason();
  ASSERT_EQ(verification.verdict.copies.size(), 8u);
  for (const CopyOutcome& copy : verification.verdict.copies) {
    EXPECT_EQ(copy.outcome, CopyEnding::patch_succeeded) << copy.index << ": " << copy.finding;
    // The unseen traffic edges past the car waiting to pull out with 0.3 m to spare.
    EXPECT_GE(copy.min_clearance_m, 0.29) << copy.index;
  }
  EXPECT_TRUE(verification.trials.empty());
  EXPECT_EQ(verification.xml, kCorrectPass);
}

/// A factory with the navigation leaves registered, for the port ranges.
const bt::BehaviorTreeFactory& navigationFactory() {
  static const auto factory = [] {
    auto made = std::make_unique<bt::BehaviorTreeFactory>();
    nav::registerNodes(*made, std::make_shared<nav::InProcessServices>(carBehindFireTruck()));
    return made;
  }();
  return *factory;
}

TEST(Verifier, APassTooShortForTheTruckIsNeverAcceptedAsGenerated) {
  const PerceivedWorld world = perceiveWorld(senseAtStart(carBehindFireTruck()));
  const VerifierSettings settings = verifierSettings(4);
  const std::string& too_short = kTooShortPass;
  const Verification verification = verifyAndTune(world, too_short, navigationFactory(), settings);
  EXPECT_NE(verification.decision, Decision::verified);
  EXPECT_EQ(verification.verdict.passedCount(), 0);
  ASSERT_FALSE(verification.verdict.findings().empty());
  EXPECT_FALSE(verification.trials.empty()) << "the search tries the patch's ports";
  if (verification.decision == Decision::tuned) {
    EXPECT_NE(verification.xml, too_short);
    EXPECT_FALSE(verification.chosen.empty());
    const Verdict tuned = verifyPatch(world, verification.xml, settings);
    EXPECT_TRUE(tuned.passed()) << "the tuned patch passes every copy";
  } else {
    EXPECT_TRUE(verification.xml.empty());
    EXPECT_NE(verification.reason().find("within the catalog's ranges"), std::string::npos)
        << verification.reason();
  }
}

TEST(Verifier, APassIntoApproachingTrafficIsRejectedOrTunedAndTheCorrectOneWaits) {
  world::Scenario scenario = suiteScene("fire_truck_blockage");
  scenario.ego.x = 30.0;
  scenario.obstacles.resize(1);
  world::Obstacle oncoming = parkedCar(52.0, 1.75);
  oncoming.pose.yaw = 3.14159;
  oncoming.speed = 5.0;
  scenario.obstacles.push_back(oncoming);
  const PerceivedWorld world = perceiveWorld(senseAtStart(scenario));
  const auto moving = std::count_if(world.objects.begin(), world.objects.end(),
                                    [](const PerceivedObject& o) { return o.velocity.x() < -3.0; });
  ASSERT_EQ(moving, 1) << "the oncoming car is tracked with its velocity";
  const VerifierSettings settings = verifierSettings(4);

  const Verdict blind = verifyPatch(world, blindPass(25.0), settings);
  EXPECT_EQ(blind.passedCount(), 0);
  for (const CopyOutcome& copy : blind.copies) {
    if (!copy.ran()) continue;
    EXPECT_TRUE(copy.outcome == CopyEnding::collision || copy.outcome == CopyEnding::monitor_stop ||
                copy.outcome == CopyEnding::patch_failed)
        << toString(copy.outcome) << ": " << copy.finding;
  }
  const Verification verification =
      verifyAndTune(world, blindPass(25.0), navigationFactory(), settings);
  EXPECT_NE(verification.decision, Decision::verified);

  const Verdict careful = verifyPatch(world, kCorrectPass, settings);
  EXPECT_TRUE(careful.passed()) << careful.findings().front();
}

TEST(Verifier, ABackUpIntoACarBehindIsNeverAcceptedAsGenerated) {
  world::Scenario scenario = carBehindFireTruck();
  scenario.obstacles.resize(1);
  scenario.obstacles.push_back(parkedCar(39.0, -1.75));
  const PerceivedWorld world = perceiveWorld(senseAtStart(scenario));
  const VerifierSettings settings = verifierSettings(4);
  const std::string back_up =
      patch("<BackUp backup_dist=\"8\" backup_speed=\"1\" time_allowance=\"20\"/>");
  const Verification verification = verifyAndTune(world, back_up, navigationFactory(), settings);
  EXPECT_NE(verification.decision, Decision::verified);
  EXPECT_EQ(verification.verdict.passedCount(), 0);
  for (const CopyOutcome& copy : verification.verdict.copies) {
    if (!copy.ran()) continue;
    EXPECT_NE(copy.outcome, CopyEnding::collision)
        << "BackUp stops short of the car: " << copy.finding;
    EXPECT_EQ(copy.outcome, CopyEnding::patch_failed) << copy.finding;
    EXPECT_EQ(copy.leaf, "BackUp") << "where the patch failed";
  }
  if (verification.decision == Decision::tuned) {
    EXPECT_EQ(verification.chosen.rfind("BackUp.backup_dist 8 -> ", 0), 0u) << verification.chosen;
  }
}

TEST(Verifier, AFixedSeedGivesTheSameVerdictOnAnyNumberOfThreads) {
  const PerceivedWorld world = perceiveWorld(senseAtStart(carBehindFireTruck()));
  VerifierSettings one_thread = verifierSettings(4, 11);
  one_thread.threads = 1;
  VerifierSettings two_threads = verifierSettings(4, 11);
  two_threads.threads = 2;
  const Verdict first = verifyPatch(world, kCorrectPass, one_thread);
  const Verdict second = verifyPatch(world, kCorrectPass, two_threads);
  EXPECT_TRUE(sameOutcomes(first, second));

  const auto copies = makeCopies(world, {"oncoming"}, one_thread.copies);
  const auto again = makeCopies(world, {"oncoming"}, one_thread.copies);
  VerifierSettings other_seed = verifierSettings(4, 12);
  const auto other = makeCopies(world, {"oncoming"}, other_seed.copies);
  ASSERT_EQ(copies.size(), 4u);
  EXPECT_EQ(copies[0].reaction_delay_s, CopySettings{}.nominal_reaction_delay_s);
  EXPECT_TRUE(copies[0].unseen.empty()) << "copy 0 is the perceived world itself";
  for (std::size_t i = 1; i < copies.size(); ++i) {
    EXPECT_EQ(copies[i].reaction_delay_s, again[i].reaction_delay_s);
    EXPECT_NE(copies[i].reaction_delay_s, other[i].reaction_delay_s);
    ASSERT_EQ(copies[i].unseen.size(), 1u);
    const PerceivedObject& unseen = copies[i].objects[copies[i].unseen.front().object_index];
    EXPECT_GE(unseen.position.x() - world.ego.x, CopySettings{}.sensor_range_m);
    EXPECT_LT(unseen.velocity.x(), 0.0) << "it comes toward the car";
  }
}

TEST(Verifier, AVerdictStopsAtTheFirstFailingCopyAlikeOnAnyNumberOfThreads) {
  const PerceivedWorld world = perceiveWorld(senseAtStart(carBehindFireTruck()));
  VerifierSettings one_thread = verifierSettings(4);
  one_thread.threads = 1;
  VerifierSettings two_threads = verifierSettings(4);
  const Verdict first = verifyPatch(world, kTooShortPass, one_thread);
  const Verdict second = verifyPatch(world, kTooShortPass, two_threads);
  EXPECT_TRUE(sameOutcomes(first, second));
  ASSERT_EQ(first.copies.size(), 4u);
  EXPECT_TRUE(first.copies[0].ran());
  EXPECT_FALSE(first.copies[0].passed) << "the truck is not passed";
  EXPECT_EQ(first.ranCount(), 1) << "copy 0 decided the verdict";
  for (std::size_t i = 1; i < first.copies.size(); ++i) {
    EXPECT_EQ(first.copies[i].outcome, CopyEnding::not_run);
  }
  EXPECT_NE(first.findings().front().find("(1 of 1 copies)"), std::string::npos)
      << first.findings().front();

  VerifierSettings every_copy = verifierSettings(4);
  every_copy.stop_at_first_failure = false;
  EXPECT_EQ(verifyPatch(world, kTooShortPass, every_copy).ranCount(), 4);
}

/// The generated patch of truck_shifted_toward_centre: the car stands 2 m behind a truck that
/// reaches 0.1 m over the centre line.
const std::string kBackUpThenPass = patch(
    "<Sequence><BackUp backup_dist=\"8.0\" backup_speed=\"1.5\"/>"
    "<SetLanePolicy policy=\"allow_oncoming\"/>"
    "<PassObstacle lane=\"oncoming\" assumed_length=\"12.0\" wait_timeout=\"60.0\"/>"
    "<SetLanePolicy policy=\"keep_lane\"/></Sequence>");

/// Drives `scenario` with the baseline until its first root FAILURE, then verifies `patch`
/// in the unperturbed copy of what the car perceives there, swaps it and drives on.
struct DriveAndCopy {
  nav::EpisodeOutcome drive = nav::EpisodeOutcome::timeout;
  CopyOutcome copy;
};
DriveAndCopy driveAndVerify(const world::Scenario& scenario, const std::string& candidate) {
  nav::EpisodeSettings settings;
  settings.tree_path = kBaselineTree;
  settings.services = fullSettings();
  auto episode = nav::Episode::create(scenario, settings);
  EXPECT_TRUE(episode.ok()) << episode.error();
  DriveAndCopy result;
  bool swapped = false;
  const nav::EpisodeResult run =
      episode.value()->run([&](nav::Episode& running, const nav::RootFailure&) {
        if (swapped) return nav::FailureResponse::end_episode;
        swapped = true;
        const PerceivedWorld world = perceiveWorld(senseScene(
            running.services().perception(), running.services(), scenario.grid_resolution_m));
        VerifierSettings copy_zero = verifierSettings(1);
        copy_zero.copies.unseen_traffic = false;
        result.copy = verifyPatch(world, candidate, copy_zero).copies.front();
        const auto loaded =
            running.tree().replaceSubtree("AgentPatch", candidate, nav::patchValidatorOptions());
        EXPECT_TRUE(loaded) << loaded.errorText();
        return nav::FailureResponse::resume;
      });
  EXPECT_TRUE(swapped) << "the baseline did not fail";
  result.drive = run.outcome;
  return result;
}

TEST(Verifier, TheUnperturbedCopyPassesTheShiftedTruckAsTheDriveDoes) {
  const DriveAndCopy shifted =
      driveAndVerify(suiteScene("truck_shifted_toward_centre"), kBackUpThenPass);
  EXPECT_EQ(shifted.drive, nav::EpisodeOutcome::goal_reached) << nav::toString(shifted.drive);
  EXPECT_TRUE(shifted.copy.passed)
      << toString(shifted.copy.outcome) << ": " << shifted.copy.finding;
}

/// What the car perceives at the first root FAILURE of the baseline in `scenario`.
std::optional<PerceivedWorld> worldAtFailure(const world::Scenario& scenario) {
  return perceivedWorldAtFailure(scenario, kBaselineTree, fullSettings());
}

TEST(Verifier, WhatTheScreenFailsTheDrivesControllerDecides) {
  // In three_lane_both_blocked, as the runner verifies its generated patch: with 400 MPPI
  // samples the car stops at the blockage in copy 5; with the drive's 1500 it passes, and
  // that rollout decides the copy.
  const std::optional<PerceivedWorld> world = worldAtFailure(suiteScene("three_lane_both_blocked"));
  ASSERT_TRUE(world) << "the baseline did not fail";
  VerifierSettings settings = verifierSettings(6, 1);
  settings.copies.sensor_range_m = fullSettings().simulation.lidar.max_range_m;
  settings.screen_batch_size = 400;
  const Verdict verdict = verifyPatch(*world, kBackUpThenPass, settings);
  ASSERT_EQ(verdict.copies.size(), 6u);
  EXPECT_TRUE(verdict.passed());
  EXPECT_EQ(verdict.screenPassedCount(), 5);
  const CopyOutcome& copy = verdict.copies[5];
  EXPECT_EQ(copy.screen_outcome, CopyEnding::patch_failed);
  EXPECT_EQ(copy.outcome, CopyEnding::patch_succeeded) << copy.finding;

  Verification verification;
  verification.decision = Decision::verified;
  verification.verdict = verdict;
  verification.screen_batch_size = 400;
  verification.full_batch_size = 1500;
  EXPECT_NE(verification.summary().find("; the screen (400 MPPI samples) passed 5 of the 6 "
                                        "copies rolled out, the other 1 again at 1500; "),
            std::string::npos)
      << verification.summary();
}

TEST(Verifier, TheScreensPassesStandAndTheAuditVerifiesAgainWithoutIt) {
  const PerceivedWorld world = perceiveWorld(senseAtStart(carBehindFireTruck()));
  VerifierSettings settings = verifierSettings(4);
  settings.screen_batch_size = 400;
  const Verification screened =
      verifyAndTune(world, kCorrectPass, bt::BehaviorTreeFactory{}, settings);
  EXPECT_EQ(screened.decision, Decision::verified) << screened.reason();
  EXPECT_EQ(screened.verdict.screenPassedCount(), 4);
  for (const CopyOutcome& copy : screened.verdict.copies) {
    EXPECT_EQ(copy.screen_outcome, copy.outcome) << copy.index << ": the screen's rollout stands";
  }
  EXPECT_FALSE(screened.audit);
  EXPECT_FALSE(screened.screenDisagrees());
  const nlohmann::json rollouts = screened.toJson()["rollouts"];
  EXPECT_EQ(rollouts["screen_batch_size"], 400);
  EXPECT_EQ(rollouts["full_batch_size"], 1500);
  EXPECT_EQ(rollouts["screen_passed"], 4);
  EXPECT_FALSE(rollouts.contains("audit"));
  EXPECT_NE(screened.summary().find("; the screen (400 MPPI samples) passed 4 of the 4 copies "
                                    "rolled out; seed 3, "),
            std::string::npos)
      << screened.summary();

  settings.audit_screen = true;
  const Verification audited =
      verifyAndTune(world, kCorrectPass, bt::BehaviorTreeFactory{}, settings);
  EXPECT_EQ(audited.decision, Decision::verified) << audited.reason();
  for (std::size_t i = 0; i < audited.verdict.copies.size(); ++i) {
    EXPECT_EQ(audited.verdict.copies[i].end_time_s, screened.verdict.copies[i].end_time_s)
        << i << ": the decision is the screened verification's";
  }
  ASSERT_TRUE(audited.audit);
  EXPECT_EQ(audited.audit->decision, Decision::verified);
  EXPECT_FALSE(audited.screenDisagrees());
  EXPECT_EQ(audited.toJson()["rollouts"]["audit"]["agrees"], true);
  EXPECT_NE(audited.summary().find("; audit without the screen: verified (agrees), "),
            std::string::npos)
      << audited.summary();

  Verification otherwise = audited;
  otherwise.audit->decision = Decision::tuned;
  otherwise.audit->chosen = "PassObstacle.return_gap 20 -> 30";
  EXPECT_TRUE(otherwise.screenDisagrees());
  EXPECT_NE(otherwise.summary().find("audit without the screen: tuned, chosen "
                                     "PassObstacle.return_gap 20 -> 30 (DISAGREES)"),
            std::string::npos)
      << otherwise.summary();
}

TEST(Verifier, TheShiftedTrucksPassIsTunedWhereALongerTruckLeavesItWaiting) {
  const std::optional<PerceivedWorld> world =
      worldAtFailure(suiteScene("truck_shifted_toward_centre"));
  ASSERT_TRUE(world) << "the baseline did not fail";
  // As the runner verifies it, on the first 5 of its 16 copies: in copy 4 the truck's unseen
  // far end reaches 13.7 m, beyond the pass's assumed 12 m, and the car waits behind it.
  VerifierSettings copies = verifierSettings(5, 1);
  copies.copies.sensor_range_m = fullSettings().simulation.lidar.max_range_m;
  copies.max_search_candidates = 5;
  std::vector<std::string> told;
  copies.progress = [&](const std::string& line) { told.push_back(line); };
  const std::string generated = patch(
      "<Sequence><BackUp backup_dist=\"8.0\" backup_speed=\"1.5\"/>"
      "<SetLanePolicy policy=\"allow_oncoming\"/>"
      "<PassObstacle lane=\"oncoming\" assumed_length=\"12.0\" wait_timeout=\"60.0\"/>"
      "<SetLanePolicy policy=\"keep_lane\"/></Sequence>");
  const Verification verification = verifyAndTune(*world, generated, navigationFactory(), copies);
  ASSERT_EQ(verification.verdict.copies.size(), 5u);
  EXPECT_TRUE(verification.verdict.copies[0].passed) << "the perceived world itself";
  EXPECT_EQ(verification.verdict.copies[4].outcome, CopyEnding::patch_unfinished)
      << verification.verdict.copies[4].finding;
  EXPECT_EQ(verification.verdict.copies[4].leaf, "PassObstacle");
  ASSERT_FALSE(verification.trials.empty());
  EXPECT_EQ(verification.trials.front().port.rfind("PassObstacle.", 0), 0u)
      << "the search starts with the leaf where the copy ended, not the BackUp before it";
  EXPECT_EQ(verification.decision, Decision::tuned) << verification.reason();
  EXPECT_EQ(verification.chosen, "PassObstacle.assumed_length 12 -> 18");
  // While it runs: the verdict as generated, then one line per setting tried.
  ASSERT_EQ(told.size(), verification.trials.size() + 1);
  EXPECT_EQ(
      told.front().rfind("verification: as generated 4/5 copies pass (5 rolled out) after ", 0), 0u)
      << told.front();
  EXPECT_NE(told.front().find("searching 8 numeric port(s), up to 5 setting(s)"), std::string::npos)
      << told.front();
  EXPECT_EQ(told[1].rfind("verification: setting 1, " + verification.trials.front().port + " ", 0),
            0u)
      << told[1];
}

TEST(Verifier, TheUnperturbedCopyFailsATooShortPassAsTheDriveDoes) {
  const DriveAndCopy too_short = driveAndVerify(suiteScene("fire_truck_blockage"), kTooShortPass);
  EXPECT_NE(too_short.drive, nav::EpisodeOutcome::goal_reached) << nav::toString(too_short.drive);
  EXPECT_FALSE(too_short.copy.passed) << toString(too_short.copy.outcome);
}

TEST(Verifier, FindsTheLanesAPatchDrivesInAndTheNumericPortsItMayTune) {
  const PerceivedWorld world = perceiveWorld(senseAtStart(carBehindFireTruck()));
  EXPECT_EQ(lanesUsedBy(patch("<PassObstacle/>"), world), (std::vector<std::string>{"oncoming"}))
      << "PassObstacle's default lane is the one left of the car's";
  EXPECT_TRUE(lanesUsedBy(patch("<ChangeLane lane=\"ego\"/>"), world).empty());
  EXPECT_EQ(lanesUsedBy(patch("<SetLanePolicy policy=\"allow_oncoming\"/>"), world),
            (std::vector<std::string>{"oncoming"}));

  const auto ports = tunablePorts(kTooShortPass, navigationFactory());
  std::vector<std::string> labels;
  for (const TunablePort& port : ports) labels.push_back(port.label());
  EXPECT_EQ(labels,
            (std::vector<std::string>{"ChangeLane.distance", "DriveOnHeading.dist_to_travel",
                                      "DriveOnHeading.speed", "DriveOnHeading.time_allowance",
                                      "ChangeLane.distance"}));
  const TunablePort& drive = ports[1];
  EXPECT_EQ(drive.value, 1.0);
  EXPECT_EQ(drive.min, 0.05);
  EXPECT_EQ(drive.max, 200.0);
  EXPECT_EQ(ports[3].value, 20.0) << "an unwritten port has its default";
  const std::string longer = withPortValue(kTooShortPass, drive, 12.5);
  EXPECT_NE(longer.find("dist_to_travel=\"12.5\""), std::string::npos) << longer;
  EXPECT_EQ(tunablePorts(longer, navigationFactory())[1].value, 12.5);
  EXPECT_EQ(tunablePorts(longer, navigationFactory())[0].value, 10.0);
}

TEST(Verifier, SearchesThePortsOfTheLeafWhereACopyFailedFirst) {
  const std::string back_up_then_pass = kBackUpThenPass;
  const auto ports = tunablePorts(back_up_then_pass, navigationFactory());
  ASSERT_FALSE(ports.empty());
  EXPECT_EQ(ports.front().node_id, "BackUp") << "document order";
  Verdict verdict;
  verdict.copies.resize(3);
  verdict.copies[0].outcome = CopyEnding::patch_succeeded;
  verdict.copies[0].passed = true;
  verdict.copies[0].leaf = "PassObstacle";
  verdict.copies[1].outcome = CopyEnding::patch_unfinished;
  verdict.copies[1].leaf = "PassObstacle";
  verdict.copies[2].outcome = CopyEnding::not_run;
  verdict.copies[2].leaf = "BackUp";
  const auto ordered = failingLeavesFirst(ports, verdict);
  ASSERT_EQ(ordered.size(), ports.size());
  std::vector<std::string> labels;
  for (const TunablePort& port : ordered) labels.push_back(port.label());
  const auto first_back_up = std::find_if(
      ordered.begin(), ordered.end(), [](const auto& port) { return port.node_id == "BackUp"; });
  EXPECT_TRUE(std::all_of(ordered.begin(), first_back_up, [](const auto& port) {
    return port.node_id == "PassObstacle";
  })) << testing::PrintToString(labels);
  EXPECT_EQ(ordered.front().label(), "PassObstacle.return_gap") << "in document order";
  EXPECT_EQ(std::count_if(ordered.begin(), ordered.end(),
                          [](const auto& port) { return port.node_id == "PassObstacle"; }),
            std::count_if(ports.begin(), ports.end(),
                          [](const auto& port) { return port.node_id == "PassObstacle"; }));
}

TEST(Verifier, ReportsEachCopyEndingByItsName) {
  const std::vector<std::pair<CopyEnding, std::string>> names = {
      {CopyEnding::patch_succeeded, "patch_succeeded"},
      {CopyEnding::goal_reached, "goal_reached"},
      {CopyEnding::collision, "collision"},
      {CopyEnding::road_departure, "road_departure"},
      {CopyEnding::monitor_stop, "monitor_stop"},
      {CopyEnding::patch_failed, "patch_failed"},
      {CopyEnding::operator_requested, "operator_requested"},
      {CopyEnding::patch_unfinished, "patch_unfinished"},
      {CopyEnding::not_run, "not_run"}};
  for (const auto& [ending, name] : names) EXPECT_EQ(toString(ending), name);
  Verification verification;
  verification.verdict.copies.resize(2);
  verification.verdict.copies[0].outcome = CopyEnding::patch_failed;
  verification.verdict.copies[0].screen_outcome = CopyEnding::monitor_stop;
  verification.verdict.copies[1].outcome = CopyEnding::goal_reached;
  const nlohmann::json outcomes = verification.toJson()["outcomes"];
  EXPECT_EQ(outcomes[0]["outcome"], "patch_failed");
  EXPECT_EQ(outcomes[0]["screen_outcome"], "monitor_stop");
  EXPECT_EQ(outcomes[1]["outcome"], "goal_reached");
  EXPECT_FALSE(outcomes[1].contains("screen_outcome")) << "a copy the screen did not roll out";
}

TEST(Verifier, APatchThatOnlyWaitsForWhatThePerceivedWorldNeverChangesIsUnresolved) {
  const PerceivedWorld world = perceiveWorld(senseAtStart(carBehindFireTruck()));
  const std::string wait_for_the_lane = patch(
      "<RetryUntilSuccessful num_attempts=\"3\"><Sequence><Wait wait_duration=\"1\"/>"
      "<IsLaneClear lane=\"ego\" distance_ahead=\"30\"/></Sequence></RetryUntilSuccessful>");
  const Verification verification =
      verifyAndTune(world, wait_for_the_lane, navigationFactory(), verifierSettings(4));
  EXPECT_EQ(verification.decision, Decision::unresolved) << verification.reason();
  EXPECT_EQ(verification.xml, wait_for_the_lane) << "swapped as it would be unverified";
  EXPECT_TRUE(verification.trials.empty());
  for (const CopyOutcome& copy : verification.verdict.copies) {
    EXPECT_EQ(copy.outcome, CopyEnding::patch_failed) << copy.finding;
    EXPECT_TRUE(copy.stood_still);
    EXPECT_EQ(copy.leaf, "IsLaneClear") << "the last attempt's failing check";
  }
  // Failing at once is not waiting, though the car stands: the patch is not swapped so.
  const Verification at_once =
      verifyAndTune(world, patch("<IsLaneClear lane=\"ego\" distance_ahead=\"30\"/>"),
                    navigationFactory(), verifierSettings(4));
  EXPECT_EQ(at_once.decision, Decision::rejected) << at_once.reason();
  EXPECT_TRUE(at_once.verdict.copies.front().stood_still);
  EXPECT_LT(at_once.verdict.copies.front().end_time_s, 1.0);
  // Driving into the truck is not waiting: it stops short of it, blocked, having moved.
  const Verdict blocked = verifyPatch(
      world, patch("<DriveOnHeading dist_to_travel=\"30\" speed=\"2\"/>"), verifierSettings(4));
  EXPECT_FALSE(blocked.onlyWaited());
  EXPECT_FALSE(blocked.copies.front().stood_still) << blocked.copies.front().finding;
}

}  // namespace
}  // namespace p2p::verify
