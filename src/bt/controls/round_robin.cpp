#include "prompts_to_pavement/bt/controls/round_robin.hpp"

namespace p2p::bt {

NodeStatus RoundRobin::tick() {
  const std::size_t count = children_.size();
  setStatus(NodeStatus::RUNNING);
  while (failed_count_ < count) {
    const NodeStatus child_status = children_[current_child_]->executeTick();
    if (child_status == NodeStatus::RUNNING) return NodeStatus::RUNNING;
    if (++current_child_ == count) current_child_ = 0;
    if (child_status == NodeStatus::SUCCESS) {
      failed_count_ = 0;
      resetChildren();
      return NodeStatus::SUCCESS;
    }
    ++failed_count_;
  }
  halt();
  return NodeStatus::FAILURE;
}

// Nav2 resets the rotation only when halted while RUNNING; a completed RoundRobin that is
// merely reset keeps its position, so repeated recoveries cycle through the children.
void RoundRobin::halt() {
  ControlNode::halt();
  current_child_ = 0;
  failed_count_ = 0;
}

}  // namespace p2p::bt
