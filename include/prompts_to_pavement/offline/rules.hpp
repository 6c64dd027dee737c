#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/agents/catalog_text.hpp"
#include "prompts_to_pavement/offline/scene_vision.hpp"

namespace p2p::offline {

/// Tunables of the rule-based answers.
struct RuleSettings {
  double critical_range_m = 80.0;  ///< obstacles farther away do not make a scene critical
  double near_path_m = 1.83;       ///< 6 ft: vulnerable road users this close to the lane count
  double pass_margin_m = 10.0;     ///< clearance beyond an obstacle before returning
  double clear_check_extra_m = 30.0;
  double pass_speed_mps = 4.0;
  /// Free road a car needs ahead to steer around an obstacle from standstill; a closer
  /// blocker makes the plan back up first.
  double maneuver_room_m = 10.0;
  double backup_speed_mps = 1.5;
  double lane_width_m = 3.5;          ///< assumed only when the request carries no map
  double vulnerable_wait_s = 30.0;    ///< bound on waiting for a pedestrian or cyclist to leave
  double slow_vehicle_wait_s = 10.0;  ///< bound on waiting for a vehicle ahead to move on
  double cone_pass_speed_mps = 2.0;
  double pass_lane_wait_s = 60.0;  ///< bound on waiting for the pass lane to clear
  /// Free width a car needs to drive through a lane: a barrier or cone that leaves less of a
  /// lane closes it.
  double pass_width_m = 2.5;
  /// Road a pass needs beyond our lane's blockage to get back into our lane before a lane it
  /// left closes: a lane change on two arcs of the planner's 6 m turning radius (9 m), the
  /// car's length and clearance. A barrier or cone in another lane further on is a blockage
  /// of its own, which the car meets back in its lane, and closes nothing for this pass.
  double return_room_m = 15.0;
};

/// Descriptor answer (the agents' Descriptor contract). With the request's grounded context
/// (`grounded` of the failure report; null when absent) the objects are its LiDAR tracks,
/// with the map's lanes, named by the vision detection at the same place; detections without
/// a track are added with the camera's estimate. Without it the lanes are the two a camera
/// assumes around the yellow centre line.
nlohmann::json describeScene(const SceneGeometry& scene, const nlohmann::json& grounded,
                             const RuleSettings& settings = {});

/// Planner answer from a Descriptor answer, the grounded context (null when absent) and an
/// optional operator instruction. Rules, in order: the operator's pull over / stop; a car
/// outside a lane of its direction returns first; a road closed in every lane calls the
/// operator (a barrier or cone closes each lane its LiDAR track leaves narrower than
/// pass_width_m, anything else the lane it is in); a pedestrian or cyclist who may leave gets a
/// bounded wait; otherwise the blocker is passed in the nearest lane of our direction on
/// either side that is not closed or taken beside it, else in the nearest oncoming lane: the
/// lanes' directions in the map decide, never left or right (a vehicle that may move on gets a
/// bounded wait first, cones are passed slowly).
nlohmann::json planFromScene(const nlohmann::json& descriptor_answer,
                             const nlohmann::json& grounded,
                             const std::string& operator_instruction,
                             const RuleSettings& settings = {});

/// Generator answer ({"xml": ...}) for one plain-English sub-goal, using only the node IDs
/// and ports of `catalog`. A sub-goal no rule understands becomes a RequestOperator (or
/// Stop) node when the catalog has one: stopping is the safe reading.
nlohmann::json generateSubtree(const std::string& subgoal,
                               const std::vector<agents::CatalogNode>& catalog);

}  // namespace p2p::offline
