// IsObstacleAhead, IsLaneClear: what the sensors see around the car.
#include <algorithm>

#include "leaf_support.hpp"

namespace p2p::nav::leaves {
namespace {

using bt::InputPort;
using bt::NodeStatus;

class IsObstacleAhead : public bt::ConditionNode {
 public:
  IsObstacleAhead(const std::string& name, const bt::NodeConfig& config, ServicesPtr services)
      : ConditionNode(name, config), services_(std::move(services)) {}

  static bt::PortsList providedPorts() {
    return {InputPort<double>("distance", 10.0, "How far ahead of the front bumper to look, m.")
                .range(0.5, 50.0)};
  }

 protected:
  NodeStatus tick() override {
    auto distance = getInput<double>("distance");
    if (!distance) return fail(*this, distance.error());
    return services_->isObstacleAhead(*distance) ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }

 private:
  ServicesPtr services_;
};

class IsLaneClear : public bt::ConditionNode {
 public:
  IsLaneClear(const std::string& name, const bt::NodeConfig& config, ServicesPtr services)
      : ConditionNode(name, config), services_(std::move(services)) {}

  static bt::PortsList providedPorts() {
    return {InputPort<std::string>("lane", "left",
                                   "A lane id of the road map (e.g. oncoming), or left / right "
                                   "of the current lane."),
            InputPort<double>("distance_ahead", 40.0, "Stretch to check ahead of the car, m.")
                .range(0.0, 100.0),
            InputPort<double>("distance_behind", 10.0, "Stretch to check behind the car, m.")
                .range(0.0, 50.0),
            InputPort<double>("time_needed", 0.0,
                              "Seconds the manoeuvre needs the stretch; a tracked object that "
                              "would enter it sooner makes the lane not clear. 0: "
                              "distance_ahead at the cruise speed (8 m/s, or the speed limit "
                              "when lower).")
                .range(0.0, 60.0)};
  }

 protected:
  NodeStatus tick() override {
    auto lane = getInput<std::string>("lane");
    auto ahead = getInput<double>("distance_ahead");
    auto behind = getInput<double>("distance_behind");
    auto time_needed = getInput<double>("time_needed");
    if (!lane) return fail(*this, lane.error());
    if (!ahead) return fail(*this, ahead.error());
    if (!behind) return fail(*this, behind.error());
    if (!time_needed) return fail(*this, time_needed.error());
    const auto lane_id = services_->resolveLane(*lane);
    if (!lane_id) return fail(*this, "there is no lane '" + *lane + "' beside the car");
    const double seconds = *time_needed > 0.0 ? *time_needed : *ahead / cruiseSpeed();
    const auto clearance = services_->isLaneClear(*lane_id, *ahead, *behind, seconds);
    if (!clearance) return fail(*this, "lane '" + *lane_id + "' is not on the road map");
    if (!clearance->clear) return fail(*this, clearance->reason);
    return NodeStatus::SUCCESS;
  }

  double cruiseSpeed() const {
    const auto limit = services_->speedLimit();
    return limit ? std::min(*limit, kCruiseSpeed_m_s) : kCruiseSpeed_m_s;
  }

 private:
  ServicesPtr services_;
};

}  // namespace

void registerPerceptionConditions(bt::BehaviorTreeFactory& factory, const ServicesPtr& services) {
  factory.registerNodeType<IsObstacleAhead>(
      "IsObstacleAhead",
      "Succeeds when the sensors see an obstacle within distance ahead in the car's path.",
      services);
  factory.registerNodeType<IsLaneClear>(
      "IsLaneClear",
      "Succeeds when the sensors see nothing in lane from distance_behind to distance_ahead "
      "and no tracked object will enter that stretch within time_needed. As the first child of "
      "a ReactiveSequence it guards a motion: its FAILURE halts the motion and stops the car "
      "(PassObstacle watches its pass lane itself).",
      services);
}

}  // namespace p2p::nav::leaves
