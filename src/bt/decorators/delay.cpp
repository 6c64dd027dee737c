#include "prompts_to_pavement/bt/decorators/delay.hpp"

#include <chrono>

namespace p2p::bt {

PortsList Delay::providedPorts() {
  return {InputPort<unsigned>("delay_msec", "Milliseconds to wait before ticking the child")};
}

NodeStatus Delay::tick() {
  const Duration now = clock().now();
  if (!started_) {
    started_ = true;
    ready_at_ = now + std::chrono::milliseconds(getInput<unsigned>("delay_msec").valueOr(0));
    setStatus(NodeStatus::RUNNING);
  }
  if (now < ready_at_) return NodeStatus::RUNNING;
  const NodeStatus child_status = child_->executeTick();
  if (isCompleted(child_status)) {
    started_ = false;
    resetChild();
  }
  return child_status;
}

void Delay::halt() {
  started_ = false;
  DecoratorNode::halt();
}

}  // namespace p2p::bt
