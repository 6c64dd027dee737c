#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Two or three children: the first (condition) is ticked on every tick; while it succeeds
/// the second runs, otherwise the third (FAILURE with two children). Switching branch halts
/// the one that was running.
class WhileDoElse : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace p2p::bt
