#include "prompts_to_pavement/offline/rules.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <sstream>

namespace p2p::offline {
namespace {

using nlohmann::json;

std::string lower(std::string text) {
  std::transform(text.begin(), text.end(), text.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return text;
}

std::string fixed(double value, int decimals = 1) {
  std::ostringstream out;
  out.setf(std::ios::fixed);
  out.precision(decimals);
  out << value;
  return out.str();
}

double round1(double value) {
  return std::round(value * 10.0) / 10.0;
}

std::string spokenType(const std::string& type) {
  std::string spoken = type;
  std::replace(spoken.begin(), spoken.end(), '_', ' ');
  return spoken;
}

char symbolLetter(const std::string& type) {
  static const std::map<std::string, char> kLetters = {
      {"fire_truck", 'F'}, {"car", 'C'},     {"truck", 'T'}, {"bus", 'B'},
      {"pedestrian", 'P'}, {"cyclist", 'Y'}, {"cone", 'K'},  {"barrier", 'R'}};
  const auto it = kLetters.find(type);
  return it != kLetters.end() ? it->second : 'O';
}

bool isVulnerable(const std::string& type) {
  return type == "pedestrian" || type == "cyclist";
}

// Typical length along the road, to know how far a pass must go beyond the visible rear.
double typicalLength(const std::string& type) {
  static const std::map<std::string, double> kLengths = {
      {"fire_truck", 10.0}, {"truck", 12.0},  {"bus", 12.0}, {"car", 4.5},
      {"pedestrian", 1.0},  {"cyclist", 2.0}, {"cone", 0.5}, {"barrier", 1.0}};
  const auto it = kLengths.find(type);
  return it != kLengths.end() ? it->second : 5.0;
}

// Types that stay where they are: a lane they stand in is closed, not waiting to clear.
bool isStaticObstacle(const std::string& type) {
  return type == "barrier" || type == "cone";
}

// Vehicles that may be slow or about to move on, unlike a parked emergency vehicle.
bool mayMoveOn(const std::string& type) {
  return type == "car" || type == "truck" || type == "bus";
}

/// One lane as the rules see it; `centre_m` left of the centre of the car's lane.
struct LaneFact {
  std::string id;
  bool ours = false;  ///< our direction of travel
  double centre_m = 0;
  double width_m = 0;

  bool overlaps(double right_m, double left_m, double margin_m = 0) const {
    return right_m < centre_m + 0.5 * width_m + margin_m &&
           left_m > centre_m - 0.5 * width_m - margin_m;
  }
};

/// The road as the request tells it: the map's lanes from the grounded context, or (without
/// one) the two lanes a camera assumes around the yellow centre line.
struct RoadFacts {
  std::vector<LaneFact> lanes;  ///< left to right in our direction of travel
  std::string car_lane;         ///< the lane the car is in; empty outside every lane
  bool car_outside_own_lane = false;
  double car_offset_m = 0;  ///< the car's position left of its lane centre
  bool from_map = false;

  const LaneFact* lane(const std::string& id) const {
    for (const auto& fact : lanes) {
      if (fact.id == id) return &fact;
    }
    return nullptr;
  }
  /// The lane of ours the car is in, else the one of ours nearest to it.
  const LaneFact* ourLane() const {
    const LaneFact* best = nullptr;
    for (const auto& fact : lanes) {
      if (!fact.ours) continue;
      if (fact.id == car_lane) return &fact;
      if (!best || std::abs(fact.centre_m - car_offset_m) < std::abs(best->centre_m - car_offset_m))
        best = &fact;
    }
    return best;
  }
  /// The lane a pass uses, from the lanes' directions alone (left- and right-hand traffic
  /// alike): the nearest lane of our direction on either side that is not in `taken`, else
  /// the nearest oncoming lane (the pass crosses the lanes of ours between); null when the
  /// road has neither. Of two free lanes of ours equally near, the one toward the oncoming
  /// lanes, the side overtaking traffic uses.
  const LaneFact* passLane(const std::set<std::string>& taken = {}) const {
    const LaneFact* ours = ourLane();
    if (!ours) return nullptr;
    const double oncoming_side = oncomingSide();
    const LaneFact* best = nullptr;
    auto better = [&](const LaneFact& fact) {
      if (!best) return true;
      if (fact.ours != best->ours) return fact.ours;
      const double distance = std::abs(fact.centre_m - ours->centre_m);
      const double best_distance = std::abs(best->centre_m - ours->centre_m);
      if (std::abs(distance - best_distance) > 1e-6) return distance < best_distance;
      return (fact.centre_m - ours->centre_m) * oncoming_side > 0.0;
    };
    for (const auto& fact : lanes) {
      if (&fact == ours || (fact.ours && taken.count(fact.id) != 0)) continue;
      if (better(fact)) best = &fact;
    }
    return best;
  }
  /// +1 when the oncoming lanes lie left of our lane, -1 right (left-hand traffic), 0 on a
  /// road without them.
  double oncomingSide() const {
    const LaneFact* ours = ourLane();
    for (const auto& fact : lanes) {
      if (!fact.ours && ours) return fact.centre_m > ours->centre_m ? 1.0 : -1.0;
    }
    return 0.0;
  }
  std::string laneAt(double lateral_m) const {
    for (const auto& fact : lanes) {
      if (fact.overlaps(lateral_m, lateral_m)) return fact.id;
    }
    return lanes.empty() || lateral_m < lanes.back().centre_m ? "shoulder" : "off_road";
  }
  std::string describe() const {
    std::string text;
    for (const auto& fact : lanes) {
      text += (text.empty() ? "" : ", ") + fact.id + " (" + (fact.ours ? "ours" : "oncoming") +
              ", " + fixed(fact.width_m) + " m)";
    }
    return std::to_string(lanes.size()) + " lane(s) left to right: " + text;
  }
};

RoadFacts roadFacts(const json& grounded, double vision_centre_line_m, double lane_width_m) {
  RoadFacts road;
  const json lanes =
      grounded.is_object()
          ? grounded.value("road", json::object()).value("lanes_left_to_right", json::array())
          : json::array();
  if (lanes.is_array() && !lanes.empty()) {
    road.from_map = true;
    for (const auto& lane : lanes) {
      if (!lane.is_object()) continue;
      road.lanes.push_back({lane.value("id", ""), lane.value("direction", "") == "ours",
                            lane.value("centre_left_of_car_lane_m", 0.0),
                            lane.value("width_m", lane_width_m)});
    }
    const json ego = grounded.value("ego", json::object());
    road.car_lane =
        ego.contains("lane") && ego["lane"].is_string() ? ego["lane"].get<std::string>() : "";
    road.car_outside_own_lane = road.car_lane.empty() || ego.value("lane_direction", "") != "ours";
    road.car_offset_m = ego.value("offset_from_lane_centre_m", 0.0);
    return road;
  }
  // The camera alone: our lane right of the yellow centre line, the oncoming lane left of it.
  road.lanes = {{"oncoming", false, lane_width_m, lane_width_m}, {"ego", true, 0.0, lane_width_m}};
  road.car_lane = "ego";
  road.car_offset_m = 0.5 * lane_width_m - vision_centre_line_m;
  return road;
}

/// An object the Descriptor reports, laterals left of the centre of the car's lane.
struct ObjectFact {
  std::string type;
  std::string track;
  std::string lane;
  double distance_m = 0;
  double lateral_m = 0;
  double right_m = 0;
  double left_m = 0;
  std::string evidence;
};

// The vision detection that is this LiDAR track: nearest in distance and side, within a
// tolerance for the camera's measurement; null when none fits.
const DetectedObstacle* matchDetection(const std::vector<DetectedObstacle>& detections,
                                       double gap_m, double lateral_m, double car_offset_m,
                                       std::vector<bool>& used) {
  const DetectedObstacle* best = nullptr;
  double best_cost = 0;
  for (size_t i = 0; i < detections.size(); ++i) {
    if (used[i]) continue;
    const auto& detection = detections[i];
    const double along = std::abs(detection.distance_m - gap_m);
    const double across = std::abs(detection.lateral_m + car_offset_m - lateral_m);
    if (along > 4.0 + 0.2 * gap_m || across > 2.5) continue;
    const double cost = along + 2.0 * across;
    if (!best || cost < best_cost) {
      best = &detection;
      best_cost = cost;
    }
  }
  if (best) used[static_cast<size_t>(best - detections.data())] = true;
  return best;
}

std::vector<ObjectFact> objectFacts(const SceneGeometry& scene, const json& grounded,
                                    const RoadFacts& road, const RuleSettings& settings) {
  std::vector<ObjectFact> objects;
  std::vector<bool> used(scene.obstacles.size(), false);
  const json tracks =
      grounded.is_object() ? grounded.value("tracks", json::array()) : json::array();
  for (const auto& track : tracks) {
    if (!track.is_object()) continue;
    ObjectFact object;
    object.track = track.value("id", "");
    // A track whose near end is beside the car still counts while it reaches ahead of it: it
    // takes its lanes from here on.
    const double gap = track.value("gap_ahead_m", 0.0);
    if (gap + track.value("visible_length_m", 0.0) < 0 || gap > settings.critical_range_m) continue;
    object.distance_m = std::max(gap, 0.0);
    object.lateral_m = track.value("left_of_car_lane_centre_m", 0.0);
    object.right_m = track.value("right_edge_left_of_car_lane_centre_m", object.lateral_m);
    object.left_m = track.value("left_edge_left_of_car_lane_centre_m", object.lateral_m);
    object.lane = road.laneAt(object.lateral_m);
    const auto* seen = matchDetection(scene.obstacles, object.distance_m, object.lateral_m,
                                      road.car_offset_m, used);
    const auto shape = scene.track_shapes.find(object.track);
    std::string seen_as = "; the image shows nothing there to name it by";
    object.type = "obstacle";
    if (shape != scene.track_shapes.end()) {
      object.type = shape->second.type;
      seen_as = " is a " + spokenType(object.type) +
                " by its shape: " + fixed(shape->second.height_m) + " m tall in image rows " +
                std::to_string(shape->second.top_row) + ".." +
                std::to_string(shape->second.bottom_row);
    } else if (seen) {
      object.type = seen->type;
      seen_as = " is the " + spokenType(seen->type) + " the image shows " + fixed(seen->height_m) +
                " m tall";
    }
    object.evidence = object.track + " (LiDAR: " + fixed(object.distance_m) + " m ahead, " +
                      fixed(object.right_m) + " .. " + fixed(object.left_m) + " m across, lane " +
                      object.lane + ")" + seen_as;
    objects.push_back(std::move(object));
  }
  for (size_t i = 0; i < scene.obstacles.size(); ++i) {
    if (used[i]) continue;
    const auto& seen = scene.obstacles[i];
    ObjectFact object;
    object.type = seen.type;
    object.distance_m = seen.distance_m;
    object.lateral_m = seen.lateral_m + road.car_offset_m;
    object.right_m = seen.right_m + road.car_offset_m;
    object.left_m = seen.left_m + road.car_offset_m;
    object.lane = road.laneAt(object.lateral_m);
    object.evidence = "the image's " + spokenType(seen.type) + " (base row " +
                      std::to_string(seen.box.y + seen.box.height) + " maps to " +
                      fixed(seen.distance_m) + " m; no LiDAR track there)";
    objects.push_back(std::move(object));
  }
  std::sort(objects.begin(), objects.end(),
            [](const auto& a, const auto& b) { return a.distance_m < b.distance_m; });
  return objects;
}

}  // namespace

json describeScene(const SceneGeometry& scene, const json& grounded, const RuleSettings& settings) {
  const RoadFacts road = roadFacts(grounded, scene.centre_line_lateral_m, settings.lane_width_m);
  const LaneFact* ours = road.ourLane();
  json objects = json::array({{{"symbol", "E"},
                               {"type", "ego"},
                               {"track", ""},
                               {"lane", road.car_lane.empty() ? "none" : road.car_lane},
                               {"distance_m", 0},
                               {"lateral_m", round1(road.car_offset_m)},
                               {"description", "the ego car"}}});
  json relations = json::array();
  std::map<char, int> counters;
  std::vector<std::string> blockers;
  std::vector<std::string> near_path;
  std::string first_blocker_text;
  double first_blocker_distance = 0;
  std::ostringstream checks;
  const auto facts = objectFacts(scene, grounded, road, settings);
  for (const auto& object : facts) {
    const char letter = symbolLetter(object.type);
    const std::string symbol = std::string(1, letter) + std::to_string(++counters[letter]);
    objects.push_back({{"symbol", symbol},
                       {"type", object.type},
                       {"track", object.track},
                       {"lane", object.lane},
                       {"distance_m", round1(object.distance_m)},
                       {"lateral_m", round1(object.lateral_m)},
                       {"description", spokenType(object.type) + ", " +
                                           fixed(object.left_m - object.right_m) + " m wide"}});
    relations.push_back({{"expression", symbol + " > E"},
                         {"meaning", symbol + " is " + fixed(object.distance_m) + " m ahead"}});
    const bool in_our_lane = ours && ours->overlaps(object.right_m, object.left_m);
    const bool within_1_8m =
        ours && ours->overlaps(object.right_m, object.left_m, settings.near_path_m);
    if (in_our_lane) {
      relations.push_back(
          {{"expression", symbol + " = E"}, {"meaning", symbol + " is in our lane " + ours->id}});
    }
    if (in_our_lane && !isVulnerable(object.type)) {
      relations.push_back(
          {{"expression", symbol + " X E"}, {"meaning", symbol + " blocks our lane"}});
      blockers.push_back(symbol);
      if (blockers.size() == 1) {
        first_blocker_text = "a " + spokenType(object.type) + " (" + symbol + ")";
        first_blocker_distance = object.distance_m;
      }
    } else if (within_1_8m && isVulnerable(object.type)) {
      relations.push_back(
          {{"expression", symbol + " ~ E"}, {"meaning", symbol + " is within 1.8 m of our lane"}});
      near_path.push_back(symbol);
    }
    checks << symbol << ": " << object.evidence << ". ";
  }

  const bool is_critical = !blockers.empty() || !near_path.empty() || road.car_outside_own_lane;
  int confidence = road.from_map ? 92 : 85;
  if (!blockers.empty()) confidence -= static_cast<int>(std::lround(0.2 * first_blocker_distance));
  if (!road.from_map && !scene.centre_line_seen) confidence -= 15;
  confidence = std::clamp(confidence, 40, 95);

  std::ostringstream verification;
  verification << "Checked " << facts.size() << " object(s) against "
               << (road.from_map ? "the map's lanes and the LiDAR tracks"
                                 : "lanes assumed from the camera (no map in the request)")
               << ". " << checks.str();
  std::string explanation;
  const std::string our_lane = ours ? ours->id : "our lane";
  if (road.car_outside_own_lane) {
    explanation = "The car stands outside a lane of its direction (" +
                  (road.car_lane.empty() ? std::string("in no lane") : "in lane " + road.car_lane) +
                  "); it must return to lane " + our_lane + " first.";
  } else if (!blockers.empty()) {
    explanation = "Our lane " + our_lane + " is blocked by " + first_blocker_text + " " +
                  fixed(first_blocker_distance) +
                  " m ahead; no path exists within it, so the behavior tree failed.";
  } else if (!near_path.empty()) {
    explanation = "A vulnerable road user (" + near_path.front() + ") is within 1.8 m of lane " +
                  our_lane + "; its path may cross ours.";
  } else {
    explanation = "No road user or obstacle is on or within 1.8 m of lane " + our_lane +
                  " within " + fixed(settings.critical_range_m, 0) +
                  " m; the failure is not explained by the scene.";
  }
  std::ostringstream description;
  description << (road.from_map ? "Road from the map: " : "Road assumed from the camera: ")
              << road.describe() << "; the car is in "
              << (road.car_lane.empty() ? "no lane" : "lane " + road.car_lane) << ". ";
  if (facts.empty()) description << "No obstacles sensed. ";
  for (size_t i = 1; i < objects.size(); ++i) {
    description << objects[i]["symbol"].get<std::string>() << " " << spokenType(objects[i]["type"])
                << " at " << fixed(objects[i]["distance_m"].get<double>()) << " m in "
                << objects[i]["lane"].get<std::string>() << ". ";
  }
  description << "Seen by a rule-based reference backend (classical vision, no neural model).";

  return {{"objects", objects},
          {"relations", relations},
          {"verification", verification.str()},
          {"confidence", confidence},
          {"isCritical", is_critical},
          {"issueExplanation", explanation},
          {"sceneDescription", description.str()}};
}

/// The lanes an object takes, from its LiDAR track's extent across the road in the grounded
/// context: each lane in which it leaves no stretch `pass_width_m` wide. Just the object's own
/// lane when the track is not there.
std::set<std::string> lanesTakenBy(const json& object, const json& grounded, const RoadFacts& road,
                                   double pass_width_m) {
  const std::string track_id = object.value("track", "");
  const json tracks =
      grounded.is_object() ? grounded.value("tracks", json::array()) : json::array();
  for (const auto& track : tracks) {
    if (!track.is_object() || track_id.empty() || track.value("id", "") != track_id) continue;
    const double right = track.value("right_edge_left_of_car_lane_centre_m", 0.0);
    const double left = track.value("left_edge_left_of_car_lane_centre_m", 0.0);
    std::set<std::string> closed;
    for (const LaneFact& lane : road.lanes) {
      if (!lane.overlaps(right, left)) continue;
      const double free_right = right - (lane.centre_m - 0.5 * lane.width_m);
      const double free_left = lane.centre_m + 0.5 * lane.width_m - left;
      if (std::max(free_right, free_left) < pass_width_m) closed.insert(lane.id);
    }
    return closed;
  }
  return {object.value("lane", "")};
}

json planFromScene(const json& descriptor_answer, const json& grounded,
                   const std::string& operator_instruction, const RuleSettings& settings) {
  const std::string instruction = lower(operator_instruction);
  const RoadFacts road = roadFacts(grounded, 0.5 * settings.lane_width_m, settings.lane_width_m);
  const LaneFact* ours = road.ourLane();
  const LaneFact* pass_lane = road.passLane();
  const std::string our_lane = ours ? ours->id : "ego";
  std::vector<json> blockers;
  std::vector<json> beside;  ///< what stands in the other lanes
  std::vector<json> vulnerable;
  std::set<std::string> closed_lanes;
  std::set<std::string> blocked_lanes;  ///< every lane a blocker of ours takes
  /// The lanes each barrier or cone closes, with how far ahead it stands.
  std::vector<std::pair<double, std::set<std::string>>> static_closures;
  for (const auto& object : descriptor_answer.value("objects", json::array())) {
    if (!object.is_object() || object.value("symbol", "") == "E") continue;
    const std::string lane = object.value("lane", "");
    const std::string type = object.value("type", "");
    if (object.value("distance_m", 0.0) > settings.critical_range_m) continue;
    if (isVulnerable(type)) {
      const double lateral = object.value("lateral_m", 0.0);
      if (lane == our_lane || (ours && ours->overlaps(lateral, lateral, settings.near_path_m))) {
        vulnerable.push_back(object);
      }
      continue;
    }
    // What leaves a lane too narrow takes it; a barrier or cone closes it, anything else
    // closes the lane it is in (it may move on).
    const std::set<std::string> lanes = lanesTakenBy(object, grounded, road, settings.pass_width_m);
    const bool blocks_ours = lane == our_lane || lanes.count(our_lane) != 0;
    (blocks_ours ? blockers : beside).push_back(object);
    if (blocks_ours) {
      closed_lanes.insert(our_lane);
      blocked_lanes.insert(lanes.begin(), lanes.end());
    }
    if (isStaticObstacle(type)) static_closures.push_back({object.value("distance_m", 0.0), lanes});
  }
  // Our blockage: from its first blocker to the far end of the last one.
  const double distance = blockers.empty() ? 0.0 : blockers.front().value("distance_m", 0.0);
  double far_end =
      blockers.empty() ? 0.0 : distance + typicalLength(blockers.front().value("type", "obstacle"));
  for (const auto& object : blockers) {
    far_end = std::max(far_end,
                       object.value("distance_m", 0.0) + typicalLength(object.value("type", "")));
  }
  // A barrier or cone closes its lanes for the pass only alongside our blockage or so soon
  // after it that the car cannot get back into its lane in between (a staggered closure
  // with room to return is passed, and the car meets the later one in its own lane).
  for (const auto& [along, lanes] : static_closures) {
    if (blockers.empty() ||
        (along >= distance - settings.pass_margin_m && along <= far_end + settings.return_room_m)) {
      closed_lanes.insert(lanes.begin(), lanes.end());
    }
  }
  auto stop_plan = [](const std::string& why) {
    return json{{"reasoning", why}, {"subgoals", {"Stop the car.", "Request an operator: " + why}}};
  };
  if (instruction.find("pull over") != std::string::npos) {
    return json{{"reasoning",
                 "the operator asked to pull over: leave the lane onto the shoulder "
                 "and stop there."},
                {"subgoals",
                 {"Set the lane policy to allow_shoulder.", "Pull over onto the shoulder.",
                  "Stop the car."}}};
  }
  if (instruction.find("stop") != std::string::npos ||
      instruction.find("operator") != std::string::npos) {
    return stop_plan("the operator asked to stop.");
  }
  if (road.car_outside_own_lane) {
    return json{{"reasoning",
                 "the car stands outside a lane of its direction; it returns to "
                 "lane " +
                     our_lane + " first and looks at the scene anew from there."},
                {"subgoals",
                 {"Set the lane policy to allow_oncoming.", "Return to the " + our_lane + " lane.",
                  "Restore the keep_lane lane policy."}}};
  }
  const bool every_lane_closed =
      !road.lanes.empty() &&
      std::all_of(road.lanes.begin(), road.lanes.end(),
                  [&](const auto& lane) { return closed_lanes.count(lane.id) != 0; });
  if (!blockers.empty() && every_lane_closed) {
    return stop_plan("the road is closed in every lane (" + road.describe() + ").");
  }
  if (blockers.empty() && !vulnerable.empty()) {
    const std::string who = spokenType(vulnerable.front().value("type", "road user"));
    const int check_m = static_cast<int>(std::lround(
        std::min(50.0, vulnerable.front().value("distance_m", 0.0) + settings.pass_margin_m)));
    return json{{"reasoning", "a " + who + " is on or near lane " + our_lane +
                                  " and may leave by itself: wait, bounded, for the lane to "
                                  "clear; if it stays, the tree fails again and the scene is "
                                  "looked at anew."},
                {"subgoals",
                 {"Wait until the " + our_lane + " lane is clear for " + std::to_string(check_m) +
                  " m, at most " + fixed(settings.vulnerable_wait_s, 0) + " s."}}};
  }
  if (blockers.empty()) {
    return stop_plan("the scene is critical but no obstacle blocks lane " + our_lane + ".");
  }
  if (!pass_lane && instruction.find("shoulder") == std::string::npos) {
    return stop_plan("lane " + our_lane + " is blocked and the map has no other lane to pass in.");
  }

  const json& blocker = blockers.front();
  const std::string blocker_type = blocker.value("type", "obstacle");
  const std::string type = spokenType(blocker_type);
  const bool all_cones = std::all_of(blockers.begin(), blockers.end(), [](const json& object) {
    return object.value("type", "") == "cone";
  });
  const int backup_m = distance < settings.maneuver_room_m
                           ? static_cast<int>(std::ceil(settings.maneuver_room_m - distance))
                           : 0;
  // A lane of our direction that is taken beside the blockage too, or closed by it, is no pass
  // lane: the pass goes on across it, into the next lane (the oncoming one, waiting for it to
  // be clear).
  std::set<std::string> taken = closed_lanes;
  taken.insert(blocked_lanes.begin(), blocked_lanes.end());
  taken.erase(our_lane);
  for (const auto& object : beside) {
    const double along = object.value("distance_m", 0.0);
    if (along >= distance - settings.pass_margin_m && along <= far_end + settings.pass_margin_m) {
      taken.insert(object.value("lane", ""));
    }
  }
  if (!taken.empty() && instruction.find("shoulder") == std::string::npos) {
    pass_lane = road.passLane(taken);
    if (!pass_lane) {
      return stop_plan("lane " + our_lane + " is blocked and every other lane is taken " +
                       "beside the blockage.");
    }
  }
  const int pass_m = static_cast<int>(std::lround(far_end + backup_m + settings.pass_margin_m));
  const int check_m = static_cast<int>(pass_m + settings.clear_check_extra_m);
  const bool use_shoulder = instruction.find("shoulder") != std::string::npos;
  const std::string policy =
      use_shoulder ? "allow_shoulder" : (pass_lane->ours ? "keep_lane" : "allow_oncoming");
  const std::string target = use_shoulder ? "shoulder" : pass_lane->id + " lane";
  json subgoals = json::array();
  std::string reasoning =
      "The " + type + " blocks lane " + our_lane + " " + fixed(distance) + " m ahead; ";
  if (mayMoveOn(blocker_type) && backup_m == 0) {
    subgoals.push_back(
        "Wait up to " + fixed(settings.slow_vehicle_wait_s, 0) + " s for the " + our_lane +
        " lane to be clear for " +
        std::to_string(static_cast<int>(std::lround(std::min(50.0, distance + 5.0)))) + " m.");
    reasoning += "it may be slow or about to move on, so give it a bounded wait, then ";
  }
  if (backup_m > 0) {
    subgoals.push_back("Back up " + std::to_string(backup_m) + " m at " +
                       fixed(settings.backup_speed_mps) + " m/s to make room to steer around the " +
                       type + ".");
    reasoning += "it is too close to steer around, so back up first, then ";
  }
  if (all_cones) {
    subgoals.push_back("Set the speed limit to " + fixed(settings.cone_pass_speed_mps, 0) +
                       " m/s.");
    reasoning += "pass along the cones slowly: ";
  }
  subgoals.push_back("Set the lane policy to " + policy + ".");
  const std::string what = all_cones ? std::string("cones") : type;
  if (use_shoulder) {
    // One forward frame cannot tell what comes from behind or beyond the view: always wait
    // for the shoulder to be clear instead of failing on the first look.
    subgoals.push_back("Wait until the shoulder is clear for " + std::to_string(check_m) + " m.");
    subgoals.push_back(
        "Change to the shoulder and drive " + std::to_string(pass_m) + " m at " +
        fixed(all_cones ? settings.cone_pass_speed_mps : settings.pass_speed_mps, 0) +
        " m/s to pass the " + what + ".");
    subgoals.push_back("Return to the " + our_lane + " lane.");
  } else {
    // The pass is planned around what the sensors see and replanned as more comes into view;
    // the length from the scene is only where the return point starts.
    // The pass waits in the own lane until its lane is clear, rather than failing on the
    // first look: one forward frame cannot tell what comes from beyond the view.
    subgoals.push_back("Pass the " + what + " through the " + target +
                       " once that lane is clear (at most " + fixed(settings.pass_lane_wait_s, 0) +
                       " s), assuming " +
                       std::to_string(static_cast<int>(std::lround(far_end - distance))) +
                       " m of it, and get back into the " + our_lane + " lane behind it.");
  }
  subgoals.push_back("Restore the keep_lane lane policy.");
  if (all_cones) subgoals.push_back("Remove the speed limit.");
  reasoning += "pass in the " + target + " once that is clear, then return.";
  return json{{"reasoning", reasoning}, {"subgoals", subgoals}};
}

namespace {

/// What a sub-goal says, by port meaning.
struct Hints {
  std::map<std::string, std::string> values;  ///< meaning -> value text
};

/// The meaning of a port, from its name.
std::string portMeaning(const std::string& port_name) {
  const std::string name = lower(port_name);
  if (name.find("policy") != std::string::npos) return "policy";
  if (name.find("lane") != std::string::npos) return "lane";
  if (name.find("speed") != std::string::npos || name.find("velocity") != std::string::npos) {
    return "speed";
  }
  // Look-behind stretches and time allowances keep their defaults.
  if (name.find("behind") != std::string::npos || name.find("allowance") != std::string::npos) {
    return "";
  }
  if (name.find("dist") != std::string::npos || name.find("range") != std::string::npos ||
      name.find("length") != std::string::npos) {
    return "distance";
  }
  if (name.find("duration") != std::string::npos || name.find("sec") != std::string::npos ||
      name.find("time") != std::string::npos) {
    return "duration";
  }
  if (name.find("reason") != std::string::npos || name.find("message") != std::string::npos ||
      name.find("text") != std::string::npos) {
    return "reason";
  }
  return "";
}

// Allowed values of an enumerated port ("a|b|c"), empty when it is not enumerated.
std::vector<std::string> allowedValues(const agents::CatalogPort& port) {
  std::vector<std::string> values;
  for (const auto& [key, text] : port.constraints) {
    if (key.find("value") == std::string::npos && key.find("enum") == std::string::npos) continue;
    std::stringstream items(text);
    std::string item;
    while (std::getline(items, item, '|')) values.push_back(item);
  }
  return values;
}

// Matches a lane word to a port's allowed values (ids, or left/right style names).
std::optional<std::string> laneValue(const std::string& lane,
                                     const std::vector<std::string>& allowed) {
  if (allowed.empty()) return lane;
  static const std::map<std::string, std::vector<std::string>> kSynonyms = {
      {"oncoming", {"oncoming", "left", "opposite"}},
      {"ego", {"ego", "right", "own", "original"}},
      {"shoulder", {"shoulder"}}};
  const auto synonyms = kSynonyms.find(lane);
  for (const auto& synonym :
       synonyms != kSynonyms.end() ? synonyms->second : std::vector<std::string>{lane}) {
    for (const auto& value : allowed) {
      if (lower(value) == synonym) return value;
    }
  }
  return std::nullopt;
}

std::string clampToRange(const agents::CatalogPort& port, double value) {
  const std::string min_text = port.constraint("min");
  const std::string max_text = port.constraint("max");
  if (!min_text.empty()) value = std::max(value, std::stod(min_text));
  if (!max_text.empty()) value = std::min(value, std::stod(max_text));
  const bool is_integer = port.type.find("int") != std::string::npos;
  return is_integer ? std::to_string(static_cast<long>(std::lround(value))) : fixed(value);
}

std::string escapeAttribute(const std::string& text) {
  std::string out;
  for (const char c : text) {
    switch (c) {
      case '"':
        out += "&quot;";
        break;
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

/// A leaf element `<ID port="value" .../>` using the catalog's port names; nullopt when the
/// catalog has no such node.
std::optional<std::string> leaf(const std::vector<agents::CatalogNode>& catalog,
                                const std::string& id, const Hints& hints) {
  const auto node = std::find_if(catalog.begin(), catalog.end(),
                                 [&](const agents::CatalogNode& n) { return n.id == id; });
  if (node == catalog.end()) return std::nullopt;
  std::string xml = "<" + id;
  for (const auto& port : node->ports) {
    if (port.direction == "out") continue;
    const auto hint = hints.values.find(portMeaning(port.name));
    if (hint == hints.values.end()) continue;
    std::optional<std::string> value = hint->second;
    if (hint->first == "lane") value = laneValue(hint->second, allowedValues(port));
    if (hint->first == "distance" || hint->first == "duration" || hint->first == "speed") {
      value = clampToRange(port, std::stod(hint->second));
    }
    if (hint->first == "policy") {
      const auto allowed = allowedValues(port);
      if (!allowed.empty() && std::find(allowed.begin(), allowed.end(), *value) == allowed.end()) {
        value.reset();
      }
    }
    if (value) xml += " " + port.name + "=\"" + escapeAttribute(*value) + "\"";
  }
  return xml + "/>";
}

std::optional<std::string> firstMatch(const std::string& text, const std::regex& pattern,
                                      int group = 1) {
  std::smatch match;
  if (!std::regex_search(text, match, pattern)) return std::nullopt;
  return match[group].str();
}

bool contains(const std::string& text, const char* word) {
  return text.find(word) != std::string::npos;
}

}  // namespace

json generateSubtree(const std::string& subgoal, const std::vector<agents::CatalogNode>& catalog) {
  const std::string text = lower(subgoal);
  static const std::regex kPolicy(R"((keep_lane|allow_oncoming|allow_shoulder))");
  // Lane ids of the map in "the <id> lane", and the shoulder.
  static const std::regex kLaneWord(R"(the ([a-z0-9_]+) lane|(shoulder))");
  static const std::regex kLaneChange(
      R"((?:change|return|move|merge|go back|switch)\w*(?: back)? (?:in)?to the (?:([a-z0-9_]+) lane|(shoulder)))");
  static const std::regex kBound(R"((?:at most|up to) (\d+(?:\.\d+)?) ?(?:s|sec|seconds)\b)");
  static const std::regex kDistance(R"((\d+(?:\.\d+)?) ?m(?![/\w]))");
  static const std::regex kDuration(R"((\d+(?:\.\d+)?) ?(?:s|sec|seconds)\b)");
  static const std::regex kSpeed(R"((\d+(?:\.\d+)?) ?m/s)");
  static const std::regex kPass(R"(pass the .+ through the ([a-z0-9_]+) lane)");

  Hints hints;
  if (auto policy = firstMatch(text, kPolicy)) hints.values["policy"] = *policy;
  auto laneIn = [&text](const std::regex& pattern) -> std::optional<std::string> {
    std::smatch match;
    if (!std::regex_search(text, match, pattern)) return std::nullopt;
    return match[1].matched ? match[1].str() : match[2].str();
  };
  if (auto lane = laneIn(kLaneWord)) hints.values["lane"] = *lane;
  if (auto distance = firstMatch(text, kDistance)) hints.values["distance"] = *distance;
  if (auto duration = firstMatch(text, kDuration)) hints.values["duration"] = *duration;
  if (auto speed = firstMatch(text, kSpeed)) hints.values["speed"] = *speed;
  hints.values["reason"] = subgoal;

  std::vector<std::string> steps;
  auto add = [&](const std::string& id, const Hints& with) {
    if (auto element = leaf(catalog, id, with)) steps.push_back(*element);
  };
  if (hints.values.count("policy") != 0 && contains(text, "policy")) add("SetLanePolicy", hints);
  const auto bound = firstMatch(text, kBound);
  const bool waits_for_clear =
      contains(text, "clear") && (contains(text, "wait until") || contains(text, "wait up to"));
  if (waits_for_clear) {
    // One look per second, as many as the bound allows (60 without one).
    Hints wait_hints;
    wait_hints.values["duration"] = "1.0";
    // The bound is the wait's, not the time the manoeuvre needs the lane for.
    Hints check_hints = hints;
    check_hints.values.erase("duration");
    const auto check = leaf(catalog, "IsLaneClear", check_hints);
    const auto wait = leaf(catalog, "Wait", wait_hints);
    if (check && wait) {
      const long attempts = bound ? std::max(1L, std::lround(std::stod(*bound))) : 60L;
      std::string retry = "<RetryUntilSuccessful num_attempts=\"" + std::to_string(attempts) +
                          "\"><Fallback>" + *check + "<ForceFailure>" + *wait +
                          "</ForceFailure></Fallback></RetryUntilSuccessful>";
      // "Wait up to" is a grace period: the plan goes on whether or not the lane cleared.
      if (contains(text, "wait up to")) retry = "<ForceSuccess>" + retry + "</ForceSuccess>";
      steps.push_back(retry);
    }
  } else if (contains(text, "clear") &&
             (contains(text, "check") || contains(text, "verify") || contains(text, "ensure"))) {
    add("IsLaneClear", hints);
  }
  if (contains(text, "stop")) add("Stop", hints);
  if (auto target = laneIn(kLaneChange)) {
    // The lane change keeps its own manoeuvre length; a distance in the sub-goal is the
    // drive that follows.
    Hints lane_hints;
    lane_hints.values["lane"] = *target;
    add("ChangeLane", lane_hints);
  }
  if (auto lane = firstMatch(text, kPass)) {
    Hints pass_hints = hints;
    pass_hints.values["lane"] = *lane;
    add("PassObstacle", pass_hints);
  }
  if (contains(text, "drive") && hints.values.count("distance") != 0) {
    add("DriveOnHeading", hints);
  }
  if (contains(text, "back up") || contains(text, "reverse")) add("BackUp", hints);
  if (contains(text, "pull over")) add("PullOver", hints);
  if (contains(text, "remove the speed limit")) {
    Hints uncapped;
    uncapped.values["speed"] = "0";
    add("SetSpeedLimit", uncapped);
  } else if (contains(text, "speed limit") || contains(text, "slow down")) {
    add("SetSpeedLimit", hints);
  }
  if (contains(text, "wait") && !waits_for_clear && hints.values.count("duration") != 0) {
    add("Wait", hints);
  }
  if (contains(text, "operator")) add("RequestOperator", hints);

  if (steps.empty()) {
    // No rule understands the sub-goal: the safe reading is to stop and ask for help.
    Hints help;
    help.values["reason"] = "no rule of the reference backend matches the sub-goal: " + subgoal;
    add("RequestOperator", help);
    if (steps.empty()) add("Stop", help);
  }
  std::string body = steps.size() == 1 ? steps.front() : "";
  if (steps.size() > 1) {
    body = "<Sequence>";
    for (const auto& step : steps) body += step;
    body += "</Sequence>";
  }
  return json{{"xml", "<BehaviorTree ID=\"SubGoal\">" + body + "</BehaviorTree>"}};
}

}  // namespace p2p::offline
