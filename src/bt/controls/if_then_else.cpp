#include "prompts_to_pavement/bt/controls/if_then_else.hpp"

namespace p2p::bt {

NodeStatus IfThenElse::tick() {
  setStatus(NodeStatus::RUNNING);
  if (branch_ == 0) {
    const NodeStatus condition = children_[0]->executeTick();
    if (condition == NodeStatus::RUNNING) return NodeStatus::RUNNING;
    if (condition == NodeStatus::SUCCESS) {
      branch_ = 1;
    } else if (condition == NodeStatus::FAILURE && children_.size() == 3) {
      branch_ = 2;
    } else {
      resetChildren();
      return condition == NodeStatus::SKIPPED ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
    }
  }
  const NodeStatus result = children_[branch_]->executeTick();
  if (result == NodeStatus::RUNNING) return NodeStatus::RUNNING;
  resetChildren();
  branch_ = 0;
  return result;
}

void IfThenElse::halt() {
  branch_ = 0;
  ControlNode::halt();
}

}  // namespace p2p::bt
