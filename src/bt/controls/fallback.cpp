#include "prompts_to_pavement/bt/controls/fallback.hpp"

namespace p2p::bt {

NodeStatus Fallback::tick() {
  if (status() == NodeStatus::IDLE) all_skipped_ = true;
  setStatus(NodeStatus::RUNNING);
  const std::size_t count = children_.size();
  while (current_child_ < count) {
    const NodeStatus child_status = children_[current_child_]->executeTick();
    switch (child_status) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SUCCESS:
        resetChildren();
        current_child_ = 0;
        return NodeStatus::SUCCESS;
      case NodeStatus::FAILURE:
        all_skipped_ = false;
        ++current_child_;
        break;
      case NodeStatus::SKIPPED:
      case NodeStatus::IDLE:
        ++current_child_;
        break;
    }
  }
  resetChildren();
  current_child_ = 0;
  return all_skipped_ ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
}

void Fallback::halt() {
  current_child_ = 0;
  ControlNode::halt();
}

}  // namespace p2p::bt
