#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Two or three children: if the first succeeds, runs the second; if it fails, runs the
/// third (or fails when there is none). The condition is not re-checked while a branch runs.
class IfThenElse : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t branch_ = 0;
};

}  // namespace p2p::bt
