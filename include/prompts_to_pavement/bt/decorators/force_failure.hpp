#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Returns FAILURE whenever the child completes; RUNNING passes through.
class ForceFailure : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace p2p::bt
