#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Ticks every child from the first on each tick until one does not fail. A RUNNING child
/// halts the others; a SUCCESS halts everything and succeeds; FAILURE when all fail.
class ReactiveFallback : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace p2p::bt
