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
  double lane_width_m = 3.5;
};

/// Descriptor answer (the agents' Descriptor contract) from what the vision found.
nlohmann::json describeScene(const SceneGeometry& scene, const RuleSettings& settings = {});

/// Planner answer from a Descriptor answer and an optional operator instruction.
nlohmann::json planFromScene(const nlohmann::json& descriptor_answer,
                             const std::string& operator_instruction,
                             const RuleSettings& settings = {});

/// Generator answer ({"xml": ...}) for one plain-English sub-goal, using only the node IDs
/// and ports of `catalog`. A sub-goal no rule understands becomes a RequestOperator (or
/// Stop) node when the catalog has one: stopping is the safe reading.
nlohmann::json generateSubtree(const std::string& subgoal,
                               const std::vector<agents::CatalogNode>& catalog);

}  // namespace p2p::offline
