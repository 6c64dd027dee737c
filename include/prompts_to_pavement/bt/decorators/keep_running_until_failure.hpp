#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Returns RUNNING while the child succeeds (restarting it), FAILURE when it fails.
class KeepRunningUntilFailure : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace p2p::bt
