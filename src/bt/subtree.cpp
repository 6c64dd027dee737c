#include "prompts_to_pavement/bt/subtree.hpp"

namespace p2p::bt {

NodeStatus SubTreeNode::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_->executeTick();
  if (isCompleted(child_status)) resetChild();
  return child_status;
}

}  // namespace p2p::bt
