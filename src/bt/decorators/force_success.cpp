#include "prompts_to_pavement/bt/decorators/force_success.hpp"

namespace p2p::bt {

NodeStatus ForceSuccess::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_->executeTick();
  if (!isCompleted(child_status)) return child_status;
  resetChild();
  return NodeStatus::SUCCESS;
}

}  // namespace p2p::bt
