#include "leaf_support.hpp"

namespace p2p::nav::leaves {

bt::NodeStatus fail(bt::TreeNode& node, const std::string& reason) {
  node.blackboard()->set<std::string>(kLastFailureKey, node.path() + ": " + reason);
  return bt::NodeStatus::FAILURE;
}

bt::NodeStatus statusOf(bt::TreeNode& node, const MotionState& state) {
  switch (state.status) {
    case MotionStatus::running:
      return bt::NodeStatus::RUNNING;
    case MotionStatus::succeeded:
      return bt::NodeStatus::SUCCESS;
    default:
      return fail(node, std::string(toString(state.status)) +
                            (state.message.empty() ? "" : " (" + state.message + ")"));
  }
}

bt::NodeStatus MotionAction::onStart() {
  auto started = startMotion();
  if (!started) return fail(*this, started.error());
  motion_ = *started;
  return onRunning();
}

bt::NodeStatus MotionAction::onRunning() {
  return statusOf(*this, services_->motionState(motion_));
}

void MotionAction::onHalted() {
  services_->cancelMotion(motion_);
  motion_ = kNoMotion;
}

}  // namespace p2p::nav::leaves
