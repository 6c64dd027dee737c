#pragma once

#include <string>

#include <nlohmann/json.hpp>

#include "prompts_to_pavement/geometry/pose2d.hpp"
#include "prompts_to_pavement/nav/road_perception.hpp"

namespace p2p::repair {

/// The failure report the agents see: the fields of msg/BtFailure and the grounded context,
/// built the same way by the headless runner and the ROS trigger.
struct FailureContext {
  std::string tree_id;
  /// Where the tree failed, e.g. "/NavigateWithReplanning/FollowPath"; empty when unknown.
  std::string failed_node_path;
  std::string reason;
  geometry::Pose2D goal;
  geometry::Pose2D pose;
  double stamp_s = 0.0;
  /// The root blackboard's entries as text.
  nlohmann::json blackboard = nlohmann::json::object();
  /// What the car senses at `pose` (nav::groundedContext); null when nothing was sensed.
  nlohmann::json grounded;

  nlohmann::json toJson() const;
};

/// The reason of a root FAILURE, "<failed node path>: <reason>", split at its first ": ";
/// a reason without a path keeps its whole text and an empty path.
struct NodePathAndReason {
  std::string failed_node_path;
  std::string reason;
};
NodePathAndReason splitFailureReason(const std::string& root_failure_reason);

/// Fills `context.grounded` with what `perception` holds about the road, its returns and
/// its tracks around the car's pose at the failure.
void ground(FailureContext& context, const nav::RoadPerception& perception);

/// The context of an operator instruction that follows no failure.
nlohmann::json instructionOnlyContext();

nlohmann::json poseJson(const geometry::Pose2D& pose);

}  // namespace p2p::repair
