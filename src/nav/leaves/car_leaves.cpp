// Stop, SetSpeedLimit, RequestOperator: commands to the car as a whole.
#include <cmath>

#include "leaf_support.hpp"

namespace p2p::nav::leaves {
namespace {

using bt::InputPort;
using bt::NodeStatus;

/// Below this speed the car counts as stopped.
constexpr double kStoppedSpeed_m_s = 0.05;

/// Cancels any motion and brakes; RUNNING until the car stands still.
class Stop : public bt::StatefulActionNode {
 public:
  Stop(const std::string& name, const bt::NodeConfig& config, ServicesPtr services)
      : StatefulActionNode(name, config), services_(std::move(services)) {}

  NodeStatus onStart() override {
    services_->stop();
    return onRunning();
  }
  NodeStatus onRunning() override {
    return std::abs(services_->velocity().speed_m_s) < kStoppedSpeed_m_s ? NodeStatus::SUCCESS
                                                                         : NodeStatus::RUNNING;
  }
  // Braking is already commanded and stopping is always safe: nothing to cancel.
  void onHalted() override {}

 private:
  ServicesPtr services_;
};

class SetSpeedLimit : public bt::SyncActionNode {
 public:
  SetSpeedLimit(const std::string& name, const bt::NodeConfig& config, ServicesPtr services)
      : SyncActionNode(name, config), services_(std::move(services)) {}

  static bt::PortsList providedPorts() {
    return {InputPort<double>("speed", "Speed cap in m/s; 0 removes the cap.").range(0.0, 12.0)};
  }

 protected:
  NodeStatus tick() override {
    auto speed = getInput<double>("speed");
    if (!speed) return fail(*this, speed.error());
    services_->setSpeedLimit(*speed);
    return NodeStatus::SUCCESS;
  }

 private:
  ServicesPtr services_;
};

/// Stops the car and raises the operator request, then holds: RUNNING until a parent halts
/// it (the operator takes over, or a new tree is swapped in).
class RequestOperator : public bt::StatefulActionNode {
 public:
  RequestOperator(const std::string& name, const bt::NodeConfig& config, ServicesPtr services)
      : StatefulActionNode(name, config), services_(std::move(services)) {}

  static bt::PortsList providedPorts() {
    return {InputPort<std::string>("message", "Operator assistance requested.",
                                   "What the operator is asked to do or look at.")};
  }

  NodeStatus onStart() override {
    services_->requestOperator(getInput<std::string>("message").valueOr(""));
    return NodeStatus::RUNNING;
  }
  NodeStatus onRunning() override { return NodeStatus::RUNNING; }
  // The request stays raised: only the operator clears it.
  void onHalted() override {}

 private:
  ServicesPtr services_;
};

}  // namespace

void registerCarLeaves(bt::BehaviorTreeFactory& factory, const ServicesPtr& services) {
  factory.registerNodeType<Stop>(
      "Stop", "Cancels any motion and brakes; succeeds once the car stands still.", services);
  factory.registerNodeType<SetSpeedLimit>(
      "SetSpeedLimit", "Caps the speed of every later motion at speed (0 removes the cap).",
      services);
  factory.registerNodeType<RequestOperator>(
      "RequestOperator",
      "Stops the car and asks a human operator for help with message; stays RUNNING while "
      "waiting.",
      services);
}

}  // namespace p2p::nav::leaves
