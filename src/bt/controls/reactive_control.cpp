#include "prompts_to_pavement/bt/controls/reactive_control.hpp"

namespace p2p::bt {

template <NodeStatus kEndsOn>
NodeStatus ReactiveControl<kEndsOn>::tick() {
  bool all_skipped = true;
  setStatus(NodeStatus::RUNNING);
  const std::size_t count = children_.size();
  for (std::size_t index = 0; index < count; ++index) {
    const NodeStatus child_status = children_[index]->executeTick();
    all_skipped = all_skipped && child_status == NodeStatus::SKIPPED;
    if (child_status == NodeStatus::RUNNING) {
      for (std::size_t other = 0; other < count; ++other) {
        if (other != index) haltChild(other);
      }
      return NodeStatus::RUNNING;
    }
    if (child_status == kEndsOn) {
      resetChildren();
      return kEndsOn;
    }
    if (child_status == NodeStatus::SKIPPED) haltChild(index);
  }
  resetChildren();
  return all_skipped ? NodeStatus::SKIPPED : oppositeOutcome(kEndsOn);
}

template class ReactiveControl<NodeStatus::SUCCESS>;
template class ReactiveControl<NodeStatus::FAILURE>;

}  // namespace p2p::bt
