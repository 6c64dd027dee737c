// SetLanePolicy, ChangeLane, PullOver: where on the road the car may and does drive.
#include "leaf_support.hpp"

namespace p2p::nav::leaves {
namespace {

using bt::Expected;
using bt::InputPort;
using bt::NodeStatus;

class SetLanePolicy : public bt::SyncActionNode {
 public:
  SetLanePolicy(const std::string& name, const bt::NodeConfig& config, ServicesPtr services)
      : SyncActionNode(name, config), services_(std::move(services)) {}

  static bt::PortsList providedPorts() {
    return {InputPort<LanePolicy>("policy",
                                  "keep_lane: only lanes of our direction; allow_oncoming: also "
                                  "oncoming lanes; allow_shoulder: also the shoulder.")};
  }

 protected:
  NodeStatus tick() override {
    auto policy = getInput<LanePolicy>("policy");
    if (!policy) return fail(*this, policy.error());
    services_->setLanePolicy(*policy);
    return NodeStatus::SUCCESS;
  }

 private:
  ServicesPtr services_;
};

/// Plans to a pose further along the road and follows the path there.
class DriveToLanePose : public MotionAction {
 public:
  using MotionAction::MotionAction;

 protected:
  /// The lane name lanePoseAhead takes, and how far ahead along the road.
  virtual Expected<std::pair<std::string, double>> target() = 0;

  Expected<MotionId> startMotion() override {
    auto wanted = target();
    if (!wanted) return Expected<MotionId>::failure(wanted.error());
    const auto& [lane, ahead_m] = *wanted;
    const auto pose = services().lanePoseAhead(lane, ahead_m);
    if (!pose) {
      return Expected<MotionId>::failure("no pose in lane '" + lane + "' " +
                                         bt::convertToString(ahead_m) +
                                         " m ahead: unknown lane or beyond the road's end");
    }
    const PlanResult plan = services().plan(*pose, "");
    if (!plan.ok()) {
      return Expected<MotionId>::failure(
          "cannot plan to " + bt::convertToString(*pose) + " in lane '" + lane + "' under " +
          std::string(planning::toString(services().lanePolicy())) + ": " + plan.message);
    }
    return services().follow(plan.path, "FollowPath");
  }
};

class ChangeLane : public DriveToLanePose {
 public:
  using DriveToLanePose::DriveToLanePose;

  static bt::PortsList providedPorts() {
    return {InputPort<std::string>("lane", "left",
                                   "Target lane: a lane id of the road map (e.g. oncoming), or "
                                   "left / right of the current lane."),
            InputPort<double>("distance", 25.0, "Road length over which to complete the change, m.")
                .range(8.0, 100.0)};
  }

 protected:
  Expected<std::pair<std::string, double>> target() override {
    auto lane = getInput<std::string>("lane");
    auto distance = getInput<double>("distance");
    if (!lane) return Expected<std::pair<std::string, double>>::failure(lane.error());
    if (!distance) return Expected<std::pair<std::string, double>>::failure(distance.error());
    return std::make_pair(*lane, *distance);
  }
};

/// Switches to allow_shoulder and stops on the shoulder; the policy stays allow_shoulder,
/// since the car now stands outside its lane.
class PullOver : public DriveToLanePose {
 public:
  using DriveToLanePose::DriveToLanePose;

  static bt::PortsList providedPorts() {
    return {InputPort<double>("distance", 20.0, "Road length to the stopping point, m.")
                .range(8.0, 100.0)};
  }

 protected:
  Expected<std::pair<std::string, double>> target() override {
    auto distance = getInput<double>("distance");
    if (!distance) return Expected<std::pair<std::string, double>>::failure(distance.error());
    services().setLanePolicy(LanePolicy::allow_shoulder);
    return std::make_pair(std::string("shoulder"), *distance);
  }
};

}  // namespace

void registerLaneLeaves(bt::BehaviorTreeFactory& factory, const ServicesPtr& services) {
  factory.registerNodeType<SetLanePolicy>(
      "SetLanePolicy", "Sets which lanes the planner and the controller may use.", services);
  factory.registerNodeType<ChangeLane>(
      "ChangeLane",
      "Moves the car into lane within distance; the lane policy must allow that lane.", services);
  factory.registerNodeType<PullOver>(
      "PullOver", "Allows the shoulder and stops on it distance ahead.", services);
}

}  // namespace p2p::nav::leaves
