#include "prompts_to_pavement/bt/decorators/keep_running_until_failure.hpp"

namespace p2p::bt {

NodeStatus KeepRunningUntilFailure::tick() {
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_->executeTick();
  switch (child_status) {
    case NodeStatus::SUCCESS:
      resetChild();
      return NodeStatus::RUNNING;
    case NodeStatus::FAILURE:
      resetChild();
      return NodeStatus::FAILURE;
    default:
      return child_status;
  }
}

}  // namespace p2p::bt
