#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// SUCCESS becomes FAILURE and FAILURE becomes SUCCESS; RUNNING passes through.
class Inverter : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;

 protected:
  NodeStatus tick() override;
};

}  // namespace p2p::bt
