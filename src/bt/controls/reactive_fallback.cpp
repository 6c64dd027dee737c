#include "prompts_to_pavement/bt/controls/reactive_fallback.hpp"

namespace p2p::bt {

NodeStatus ReactiveFallback::tick() {
  bool all_skipped = true;
  setStatus(NodeStatus::RUNNING);
  const std::size_t count = children_.size();
  for (std::size_t index = 0; index < count; ++index) {
    const NodeStatus child_status = children_[index]->executeTick();
    all_skipped = all_skipped && child_status == NodeStatus::SKIPPED;
    switch (child_status) {
      case NodeStatus::RUNNING:
        for (std::size_t other = 0; other < count; ++other) {
          if (other != index) haltChild(other);
        }
        return NodeStatus::RUNNING;
      case NodeStatus::SUCCESS:
        resetChildren();
        return NodeStatus::SUCCESS;
      case NodeStatus::SKIPPED:
        haltChild(index);
        break;
      case NodeStatus::FAILURE:
      case NodeStatus::IDLE:
        break;
    }
  }
  resetChildren();
  return all_skipped ? NodeStatus::SKIPPED : NodeStatus::FAILURE;
}

}  // namespace p2p::bt
