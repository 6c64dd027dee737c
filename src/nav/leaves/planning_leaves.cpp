// ComputePathToPose, IsPathValid, ClearEntireCostmap: the leaves that talk to the planner
// and its costmap.
#include <cstdint>

#include "leaf_support.hpp"

namespace p2p::nav::leaves {
namespace {

using bt::InputPort;
using bt::NodeStatus;
using bt::OutputPort;

/// Plans from the car to `goal` under the current lane policy in one tick (the planner
/// answers within its time budget): SUCCESS with {path} written, or FAILURE with the typed
/// error in `error_code_id`.
class ComputePathToPose : public bt::SyncActionNode {
 public:
  ComputePathToPose(const std::string& name, const bt::NodeConfig& config, ServicesPtr services)
      : SyncActionNode(name, config), services_(std::move(services)) {}

  static bt::PortsList providedPorts() {
    return {InputPort<Pose2D>("goal", "Destination pose \"x;y;yaw\" (m, m, rad)."),
            OutputPort<Path>("path", "{path}", "The planned path."),
            InputPort<std::string>("planner_id", "", "Planner to use; empty for the default."),
            OutputPort<int>("error_code_id",
                            "0 ok, 1 start in collision, 2 goal in collision, 3 goal off the "
                            "drivable area, 4 no path within budget, 5 unknown planner."),
            OutputPort<std::string>("error_msg", "Why planning failed.")};
  }

 protected:
  NodeStatus tick() override {
    auto goal = getInput<Pose2D>("goal");
    if (!goal) return fail(*this, goal.error());
    const PlanResult result =
        services_->plan(*goal, getInput<std::string>("planner_id").valueOr(""));
    setOutput<int>("error_code_id", static_cast<int>(result.error));
    setOutput<std::string>("error_msg", result.message);
    if (!result.ok()) {
      return fail(*this, std::string(toString(result.error)) + ": " + result.message);
    }
    auto written = setOutput<Path>("path", result.path);
    if (!written) return fail(*this, written.error());
    return NodeStatus::SUCCESS;
  }

 private:
  ServicesPtr services_;
};

class IsPathValid : public bt::ConditionNode {
 public:
  IsPathValid(const std::string& name, const bt::NodeConfig& config, ServicesPtr services)
      : ConditionNode(name, config), services_(std::move(services)) {}

  static bt::PortsList providedPorts() {
    return {InputPort<Path>("path", "{path}", "The path to check.")};
  }

 protected:
  NodeStatus tick() override {
    auto path = getInput<Path>("path");
    if (!path) return fail(*this, path.error());
    if (path->empty()) return fail(*this, "the path is empty");
    return services_->isPathValid(*path) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }

 private:
  ServicesPtr services_;
};

class ClearEntireCostmap : public bt::SyncActionNode {
 public:
  ClearEntireCostmap(const std::string& name, const bt::NodeConfig& config, ServicesPtr services)
      : SyncActionNode(name, config), services_(std::move(services)) {}

  static bt::PortsList providedPorts() {
    return {InputPort<std::string>(
        "service_name", "",
        "Which costmap: a name containing global_costmap (the planner's) or local_costmap (the "
        "controller's), as in Nav2 trees; empty clears both.")};
  }

 protected:
  NodeStatus tick() override {
    // Nav2's service names say which costmap: ".../clear_entirely_global_costmap" etc.
    const std::string service = getInput<std::string>("service_name").valueOr("");
    if (service.find("global_costmap") != std::string::npos) {
      services_->clearGlobalCostmap();
    } else if (service.find("local_costmap") != std::string::npos) {
      services_->clearLocalCostmap();
    } else {
      services_->clearCostmap();
    }
    return NodeStatus::SUCCESS;
  }

 private:
  ServicesPtr services_;
};

}  // namespace

void registerPlanningLeaves(bt::BehaviorTreeFactory& factory, const ServicesPtr& services) {
  factory.registerNodeType<ComputePathToPose>(
      "ComputePathToPose",
      "Plans a path from the car to goal under the current lane policy; fails when no "
      "drivable path exists.",
      services);
  factory.registerNodeType<IsPathValid>(
      "IsPathValid", "Succeeds when the car's footprint along path is free in the costmap.",
      services);
  factory.registerNodeType<ClearEntireCostmap>(
      "ClearEntireCostmap",
      "Forgets the obstacles the sensors marked in the costmaps (service_name picks one); fresh "
      "scans mark them again.",
      services);
}

}  // namespace p2p::nav::leaves
