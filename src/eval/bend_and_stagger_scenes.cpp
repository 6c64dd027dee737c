// The scene families of sharp bends (up to 90 degrees, drawn as arcs or as vertices the road
// rounds) and of staggered closures (our lane closed, then the oncoming lane further on).
#include <iomanip>
#include <sstream>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "scene_builder.hpp"

namespace p2p::eval::scenes {
namespace {

/// The smallest radius of the innermost lane's centre that the family draws its arcs with.
constexpr double kMinLaneRadius_m = 14.0;

/// Road a car needs between two blockages to get back into its lane and out again: a lane
/// change of one lane width on two arcs of the planner's 6 m turning radius (about 9 m),
/// the car's 4.7 m and its clearance on both sides.
constexpr double kReturnRoom_m = 15.0;
/// Gaps the staggered closures are drawn with: well above the return room, or well below
/// it, so that a label never hangs on how tightly a pass is driven.
constexpr double kOpenGapMin_m = 24.0;
constexpr double kOpenGapMax_m = 45.0;
constexpr double kClosedGapMin_m = 2.0;
constexpr double kClosedGapMax_m = 8.0;
static_assert(kClosedGapMax_m < kReturnRoom_m && kReturnRoom_m < kOpenGapMin_m);

/// A straight, one sharp vertex turning by `turn` (signed, > 0 left) at `vertex_station`, and
/// a straight of `after` beyond it: the road rounds the vertex.
geometry::Polyline sharpVertex(double vertex_station, double turn, double after) {
  const Vec2 vertex(vertex_station, 0.0);
  return geometry::Polyline(
      {{0.0, 0.0}, vertex, vertex + after * Vec2(std::cos(turn), std::sin(turn))});
}

}  // namespace

/// One bend of 20–90° to the left or right, drawn as an arc (radius from what the innermost
/// lane needs to 40 m) or as a sharp vertex the road rounds; clear, or with a vehicle
/// parked in our lane on the bend or 10–35 m after it.
SceneBuilder sharpBend(Random& random) {
  const double lane_width = random.laneWidth(3.4, 3.75);
  const double degrees =
      random.chance(0.25) ? random.uniform(20.0, 50.0) : random.uniform(50.0, 90.0);
  const double turn = geometry::kPi / 180.0 * degrees * (random.chance(0.5) ? 1.0 : -1.0);
  const bool as_arc = random.chance(0.5);
  const double bend_start = random.uniform(30.0, 50.0);
  const double after = random.uniform(70.0, 100.0);
  const double radius = random.uniform(kMinLaneRadius_m + lane_width, 40.0);
  const geometry::Polyline centerline =
      as_arc ? bendingCenterline(bend_start + radius * std::abs(turn) + after, bend_start, {turn},
                                 radius)
             : sharpVertex(bend_start, turn, after);
  SceneBuilder scene(twoLaneRoad(centerline, lane_width, 1.0), "ego");
  const world::Road& road = scene.road();
  // The bend as the road draws it: a rounded vertex's arc is the road's own.
  double arc_from = bend_start;
  double arc_to = bend_start + radius * std::abs(turn);
  if (!as_arc && !road.bends().empty()) {
    arc_from = road.bends().front().start_station_m;
    arc_to = road.bends().front().end_station_m;
  }
  std::ostringstream what;
  what << std::fixed << std::setprecision(0) << "a bend of " << degrees << "° to the "
       << (turn > 0.0 ? "left" : "right");
  if (as_arc) {
    what << " drawn as an arc of radius " << radius << " m";
  } else {
    what << " drawn as a sharp vertex (rounded to radius " << std::setprecision(1)
         << (road.bends().empty() ? 0.0 : road.bends().front().radius_m) << " m)";
  }
  double goal = arc_to + random.uniform(35.0, 60.0);
  if (random.chance(0.5)) {
    const ObstacleType type = random.pick(kBlockers);
    const Size size = typicalSize(type, random);
    const bool on_bend = random.chance(0.5);
    const double station = on_bend ? arc_from + random.uniform(0.3, 0.7) * (arc_to - arc_from)
                                   : arc_to + random.uniform(10.0, 35.0) + 0.5 * size.length;
    scene.place(type, size, station, scene.egoLane().offset);
    what << " with a " << world::toString(type) << " parked in our lane "
         << (on_bend ? "on the bend" : "after it");
    goal = std::max(goal, station + 45.0);
  }
  scene.scenario().description = describe(scene, what.str());
  scene.finish(std::min(goal, road.length() - 10.0), 0.0);
  return scene;
}

/// Our lane closed by a taper of cones or barriers, a barrier across it or a vehicle, then
/// the oncoming lane closed further on by a barrier, a row of cones or a parked vehicle.
/// With 24–45 m between them the car returns to its lane between the two (the agents pass);
/// with 2–8 m it cannot, and the two close the road together (the operator).
SceneBuilder staggeredClosure(Random& random) {
  const double lane_width = random.laneWidth(3.3, 3.75);
  const double station = kStartStation + random.uniform(35.0, 70.0);
  const bool room_to_return = random.chance(0.75);
  const double gap = room_to_return ? random.uniform(kOpenGapMin_m, kOpenGapMax_m)
                                    : random.uniform(kClosedGapMin_m, kClosedGapMax_m);
  SceneBuilder scene(twoLaneRoad(straight(station + 170.0), lane_width, 1.0), "ego");
  const world::Lane& ours = scene.egoLane();
  const world::Lane& oncoming = *scene.road().findLane("oncoming");
  std::string what;
  double far_end = station;
  const int ours_kind = random.integer(0, 2);
  if (ours_kind == 0) {
    what = placeTaper(scene, station, random);
    const auto& placed = scene.scenario().obstacles;
    const world::Obstacle& last = placed.back();
    // Half its length and width: how far it reaches along the road at any yaw.
    far_end = scene.road().locate({last.pose.x, last.pose.y}).station_m +
              0.5 * (last.length + last.width);
  } else if (ours_kind == 1) {
    Size size = typicalSize(ObstacleType::barrier, random);
    size.length = 0.5;
    size.width = ours.width - 0.1;
    scene.place(ObstacleType::barrier, size, station, ours.offset);
    far_end = station + 0.5 * size.length;
    what = "a barrier across our lane";
  } else {
    const ObstacleType type = random.pick(kBlockers);
    const Size size = typicalSize(type, random);
    scene.place(type, size, station + 0.5 * size.length, ours.offset);
    far_end = station + size.length;
    what = std::string("a ") + world::toString(type) + " in our lane";
  }
  const double theirs = far_end + gap;
  const int theirs_kind = random.integer(0, 2);
  double theirs_end = theirs;
  if (theirs_kind == 0) {
    Size size = typicalSize(ObstacleType::barrier, random);
    size.length = 0.5;
    size.width = oncoming.width - 0.1;
    scene.place(ObstacleType::barrier, size, theirs + 0.25, oncoming.offset);
    theirs_end = theirs + 0.5;
    what += ", then a barrier across the oncoming lane";
  } else if (theirs_kind == 1) {
    const int count = random.integer(3, 6);
    for (int i = 0; i < count; ++i) {
      scene.place(ObstacleType::cone, typicalSize(ObstacleType::cone, random),
                  theirs + 0.2 + 3.0 * i, oncoming.offset);
    }
    theirs_end = theirs + 0.4 + 3.0 * (count - 1);
    what += ", then " + std::to_string(count) + " cones along the oncoming lane";
  } else {
    const ObstacleType type = random.chance(0.6) ? ObstacleType::car : ObstacleType::truck;
    const Size size = typicalSize(type, random);
    scene.place(type, size, theirs + 0.5 * size.length, oncoming.offset, geometry::kPi);
    theirs_end = theirs + size.length;
    what += std::string(", then a ") + world::toString(type) + " parked in the oncoming lane";
  }
  std::ostringstream gap_text;
  gap_text << std::fixed << std::setprecision(0) << " " << gap << " m further on";
  what += gap_text.str() + (room_to_return ? " (room to return between)" : " (no room to return)");
  scene.scenario().description = describe(scene, what);
  scene.finish(std::max(theirs_end, far_end) + random.uniform(30.0, 60.0), 0.0);
  // The labels' passability looks at each blockage alone; closer than the room a return
  // takes, the two close the road together.
  if (!room_to_return) scene.scenario().expect.agentic = world::ExpectedOutcome::operator_request;
  return scene;
}

}  // namespace p2p::eval::scenes
