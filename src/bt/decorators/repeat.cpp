#include "prompts_to_pavement/bt/decorators/repeat.hpp"

namespace p2p::bt {

PortsList Repeat::providedPorts() {
  return {InputPort<int>("num_cycles", "Successful cycles before succeeding; -1 repeats forever")
              .range(-1, 10000)};
}

NodeStatus Repeat::tick() {
  const int cycles = getInput<int>("num_cycles").valueOr(1);
  if (status() == NodeStatus::IDLE) all_skipped_ = true;
  setStatus(NodeStatus::RUNNING);
  while (cycles == -1 || cycle_count_ < cycles) {
    const NodeStatus child_status = child_->executeTick();
    all_skipped_ = all_skipped_ && child_status == NodeStatus::SKIPPED;
    switch (child_status) {
      case NodeStatus::SUCCESS:
        ++cycle_count_;
        resetChild();
        // Endless repetition yields after each cycle so that one tick always ends.
        if (cycles == -1) return NodeStatus::RUNNING;
        break;
      case NodeStatus::FAILURE:
        cycle_count_ = 0;
        resetChild();
        return NodeStatus::FAILURE;
      case NodeStatus::RUNNING:
        return NodeStatus::RUNNING;
      case NodeStatus::SKIPPED:
      case NodeStatus::IDLE:
        resetChild();
        return NodeStatus::SKIPPED;
    }
  }
  cycle_count_ = 0;
  return all_skipped_ ? NodeStatus::SKIPPED : NodeStatus::SUCCESS;
}

void Repeat::halt() {
  cycle_count_ = 0;
  DecoratorNode::halt();
}

}  // namespace p2p::bt
