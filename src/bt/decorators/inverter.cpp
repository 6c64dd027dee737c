#include "prompts_to_pavement/bt/decorators/inverter.hpp"

namespace p2p::bt {

NodeStatus Inverter::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_->executeTick();
  if (!isCompleted(child_status)) return child_status;
  resetChild();
  return child_status == NodeStatus::SUCCESS ? NodeStatus::FAILURE : NodeStatus::SUCCESS;
}

}  // namespace p2p::bt
