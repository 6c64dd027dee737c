#include "prompts_to_pavement/bt/decorators/retry.hpp"

namespace p2p::bt {

PortsList RetryUntilSuccessful::providedPorts() {
  return {InputPort<int>("num_attempts", "Attempts before failing; -1 retries forever")
              .range(-1, 10000)};
}

NodeStatus RetryUntilSuccessful::tick() {
  const int max_attempts = getInput<int>("num_attempts").valueOr(1);
  if (status() == NodeStatus::IDLE) all_skipped_ = true;
  setStatus(NodeStatus::RUNNING);
  while (max_attempts == -1 || attempt_count_ < max_attempts) {
    const NodeStatus child_status = child_->executeTick();
    all_skipped_ = all_skipped_ && child_status == NodeStatus::SKIPPED;
    switch (child_status) {
      case NodeStatus::SUCCESS:
        attempt_count_ = 0;
        resetChild();
        return NodeStatus::SUCCESS;
      case NodeStatus::FAILURE:
        ++attempt_count_;
        resetChild();
        // Unlimited retries yield after each attempt so that one tick always ends.
        if (max_attempts == -1) return NodeStatus::RUNNING;
        break;
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SKIPPED:
      case NodeStatus::IDLE:
        resetChild();
        return NodeStatus::SKIPPED;
    }
  }
  attempt_count_ = 0;
  return all_skipped_ ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
}

void RetryUntilSuccessful::halt() {
  attempt_count_ = 0;
  DecoratorNode::halt();
}

}  // namespace p2p::bt
