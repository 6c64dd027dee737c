#include "prompts_to_pavement/bt/controls/while_do_else.hpp"

namespace p2p::bt {

NodeStatus WhileDoElse::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus condition = children_[0]->executeTick();
  if (condition == NodeStatus::RUNNING) return NodeStatus::RUNNING;
  NodeStatus result = NodeStatus::FAILURE;
  if (condition == NodeStatus::SUCCESS) {
    if (children_.size() == 3) haltChild(2);
    result = children_[1]->executeTick();
  } else if (condition == NodeStatus::FAILURE && children_.size() == 3) {
    haltChild(1);
    result = children_[2]->executeTick();
  } else if (condition == NodeStatus::SKIPPED) {
    result = NodeStatus::SKIPPED;
  }
  if (result == NodeStatus::RUNNING) return NodeStatus::RUNNING;
  resetChildren();
  return result;
}

}  // namespace p2p::bt
