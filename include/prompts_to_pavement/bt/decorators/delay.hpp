#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Returns RUNNING for `delay_msec` milliseconds (of the tree clock) after its first tick,
/// then ticks the child and returns what the child returns.
class Delay : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  bool started_ = false;
  Duration ready_at_{0};
};

}  // namespace p2p::bt
