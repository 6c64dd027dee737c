// GoalReached, GoalUpdated, IsStuck: conditions on the car's progress toward its goal.
#include <cmath>
#include <optional>

#include "leaf_support.hpp"

namespace p2p::nav::leaves {
namespace {

using bt::InputPort;
using bt::NodeStatus;

class GoalReached : public bt::ConditionNode {
 public:
  GoalReached(const std::string& name, const bt::NodeConfig& config, ServicesPtr services)
      : ConditionNode(name, config), services_(std::move(services)) {}

  static bt::PortsList providedPorts() {
    return {
        InputPort<Pose2D>("goal", "{goal}", "The goal pose \"x;y;yaw\"."),
        InputPort<double>("goal_tolerance", 1.0, "Distance to the goal that counts as reached, m.")
            .range(0.05, 20.0)};
  }

 protected:
  NodeStatus tick() override {
    auto goal = getInput<Pose2D>("goal");
    auto tolerance = getInput<double>("goal_tolerance");
    if (!goal) return fail(*this, goal.error());
    if (!tolerance) return fail(*this, tolerance.error());
    const Pose2D pose = services_->pose();
    return std::hypot(goal->x - pose.x, goal->y - pose.y) <= *tolerance ? NodeStatus::SUCCESS
                                                                        : NodeStatus::FAILURE;
  }

 private:
  ServicesPtr services_;
};

/// SUCCESS when {goal} differs from the value it had at this node's previous tick (the
/// first tick only remembers it), as Nav2's GoalUpdated.
class GoalUpdated : public bt::ConditionNode {
 public:
  GoalUpdated(const std::string& name, const bt::NodeConfig& config)
      : ConditionNode(name, config) {}

  static bt::PortsList providedPorts() {
    return {InputPort<Pose2D>("goal", "{goal}", "The goal pose to watch.")};
  }

 protected:
  NodeStatus tick() override {
    auto goal = getInput<Pose2D>("goal");
    if (!goal) return NodeStatus::FAILURE;
    const bool changed = last_.has_value() &&
                         (goal->x != last_->x || goal->y != last_->y || goal->yaw != last_->yaw);
    last_ = *goal;
    return changed ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }

 private:
  std::optional<Pose2D> last_;
};

/// SUCCESS when the car has been slower than min_speed for at least `duration` seconds of
/// consecutive ticks. A gap of more than a second between ticks restarts the watch, so a
/// condition that was not looked at does not report stale history.
class IsStuck : public bt::ConditionNode {
 public:
  IsStuck(const std::string& name, const bt::NodeConfig& config, ServicesPtr services)
      : ConditionNode(name, config), services_(std::move(services)) {}

  static bt::PortsList providedPorts() {
    return {InputPort<double>("min_speed", 0.1, "Below this speed (m/s) the car is not moving.")
                .range(0.0, 5.0),
            InputPort<double>("duration", 3.0, "Seconds without moving that count as stuck.")
                .range(0.1, 120.0)};
  }

 protected:
  NodeStatus tick() override {
    auto min_speed = getInput<double>("min_speed");
    auto duration = getInput<double>("duration");
    if (!min_speed) return fail(*this, min_speed.error());
    if (!duration) return fail(*this, duration.error());
    const double now = services_->now();
    if (!last_tick_s_ || now - *last_tick_s_ > kMaxTickGap_s) slow_since_s_.reset();
    last_tick_s_ = now;
    if (std::abs(services_->velocity().speed_m_s) >= *min_speed) {
      slow_since_s_.reset();
      return NodeStatus::FAILURE;
    }
    if (!slow_since_s_) slow_since_s_ = now;
    return now - *slow_since_s_ >= *duration ? NodeStatus::SUCCESS : NodeStatus::FAILURE;
  }

 private:
  static constexpr double kMaxTickGap_s = 1.0;

  ServicesPtr services_;
  std::optional<double> last_tick_s_;
  std::optional<double> slow_since_s_;
};

}  // namespace

void registerGoalConditions(bt::BehaviorTreeFactory& factory, const ServicesPtr& services) {
  factory.registerNodeType<GoalReached>(
      "GoalReached", "Succeeds when the car is within goal_tolerance of goal.", services);
  factory.registerNodeType<GoalUpdated>(
      "GoalUpdated", "Succeeds when goal changed since this node's previous tick.");
  factory.registerNodeType<IsStuck>(
      "IsStuck", "Succeeds when the car has been slower than min_speed for duration seconds.",
      services);
}

}  // namespace p2p::nav::leaves
