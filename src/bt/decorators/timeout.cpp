#include "prompts_to_pavement/bt/decorators/timeout.hpp"

#include <chrono>

namespace p2p::bt {

PortsList Timeout::providedPorts() {
  return {InputPort<unsigned>("msec", "Milliseconds the child may run before it is halted")};
}

NodeStatus Timeout::tick() {
  const Duration now = clock().now();
  if (!started_) {
    started_ = true;
    deadline_ = now + std::chrono::milliseconds(getInput<unsigned>("msec").valueOr(0));
    setStatus(NodeStatus::RUNNING);
  } else if (now >= deadline_ && child_->status() == NodeStatus::RUNNING) {
    resetChild();
    started_ = false;
    return NodeStatus::FAILURE;
  }
  const NodeStatus child_status = child_->executeTick();
  if (isCompleted(child_status)) {
    started_ = false;
    resetChild();
  }
  return child_status;
}

void Timeout::halt() {
  started_ = false;
  DecoratorNode::halt();
}

}  // namespace p2p::bt
