#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Ticks every child from the first on each tick. When a child is RUNNING all other
/// children are halted and the node is RUNNING; a FAILURE halts everything and fails.
/// So earlier children (conditions) are re-checked while a later one runs.
class ReactiveSequence : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace p2p::bt
