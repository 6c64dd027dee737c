#include "prompts_to_pavement/bt/controls/sequence.hpp"

namespace p2p::bt {

NodeStatus Sequence::tick() {
  if (status() == NodeStatus::IDLE) all_skipped_ = true;
  setStatus(NodeStatus::RUNNING);
  const std::size_t count = children_.size();
  while (current_child_ < count) {
    const NodeStatus child_status = children_[current_child_]->executeTick();
    switch (child_status) {
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::FAILURE:
        resetChildren();
        current_child_ = 0;
        return NodeStatus::FAILURE;
      case NodeStatus::SUCCESS:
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
  return all_skipped_ ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

void Sequence::halt() {
  current_child_ = 0;
  ControlNode::halt();
}

}  // namespace p2p::bt
