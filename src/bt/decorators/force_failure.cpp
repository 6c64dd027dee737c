#include "prompts_to_pavement/bt/decorators/force_failure.hpp"

namespace p2p::bt {

NodeStatus ForceFailure::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_->executeTick();
  if (!isCompleted(child_status)) return child_status;
  resetChild();
  return NodeStatus::FAILURE;
}

}  // namespace p2p::bt
