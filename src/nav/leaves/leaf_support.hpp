#pragma once

#include <memory>
#include <string>

#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/nav/port_types.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/nav/services.hpp"

namespace p2p::nav::leaves {

using ServicesPtr = std::shared_ptr<Services>;

/// The controller's cruise speed (reference_speed of config/mppi.yaml): how fast a manoeuvre
/// drives when IsLaneClear is not told how long it takes, and the fastest a pass overtakes.
inline constexpr double kCruiseSpeed_m_s = 8.0;

/// Records why `node` fails under kLastFailureKey and returns FAILURE.
bt::NodeStatus fail(bt::TreeNode& node, const std::string& reason);

/// Maps a finished or running motion to the leaf status: RUNNING, SUCCESS on succeeded,
/// FAILURE (with the reason recorded) otherwise.
bt::NodeStatus statusOf(bt::TreeNode& node, const MotionState& state);

/// Base of the leaves that run one motion of Services: the motion starts in onStart, is
/// polled each tick, and is cancelled when the leaf is halted.
class MotionAction : public bt::StatefulActionNode {
 public:
  MotionAction(const std::string& name, const bt::NodeConfig& config, ServicesPtr services)
      : StatefulActionNode(name, config), services_(std::move(services)) {}

  bt::NodeStatus onStart() override;
  bt::NodeStatus onRunning() override;
  void onHalted() override;

 protected:
  /// Reads the ports and starts the motion; an error text makes the leaf fail.
  virtual bt::Expected<MotionId> startMotion() = 0;

  Services& services() { return *services_; }
  const Services& services() const { return *services_; }
  MotionId motion() const { return motion_; }
  void setMotion(MotionId id) { motion_ = id; }

 private:
  ServicesPtr services_;
  MotionId motion_ = kNoMotion;
};

void registerPlanningLeaves(bt::BehaviorTreeFactory& factory, const ServicesPtr& services);
void registerFollowPath(bt::BehaviorTreeFactory& factory, const ServicesPtr& services);
void registerDriveLeaves(bt::BehaviorTreeFactory& factory, const ServicesPtr& services);
void registerCarLeaves(bt::BehaviorTreeFactory& factory, const ServicesPtr& services);
void registerGoalConditions(bt::BehaviorTreeFactory& factory, const ServicesPtr& services);
void registerPerceptionConditions(bt::BehaviorTreeFactory& factory, const ServicesPtr& services);
void registerLaneLeaves(bt::BehaviorTreeFactory& factory, const ServicesPtr& services);
void registerPassObstacle(bt::BehaviorTreeFactory& factory, const ServicesPtr& services);

}  // namespace p2p::nav::leaves
