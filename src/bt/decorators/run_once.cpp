#include "prompts_to_pavement/bt/decorators/run_once.hpp"

namespace p2p::bt {

PortsList RunOnce::providedPorts() {
  return {InputPort<bool>("then_skip", true,
                          "After the first completion return SKIPPED (true) or repeat the "
                          "first result (false)")};
}

NodeStatus RunOnce::tick() {
  if (completed_) {
    return getInput<bool>("then_skip").valueOr(true) ? NodeStatus::SKIPPED : completed_status_;
  }
  setStatus(NodeStatus::RUNNING);
  const NodeStatus child_status = child_->executeTick();
  if (isCompleted(child_status)) {
    completed_ = true;
    completed_status_ = child_status;
    resetChild();
  }
  return child_status;
}

}  // namespace p2p::bt
