#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Ticks the child again after each SUCCESS until it succeeded `num_cycles` times (-1:
/// forever; then one cycle per tick). FAILURE as soon as the child fails.
class Repeat : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  int cycle_count_ = 0;
  bool all_skipped_ = true;
};

}  // namespace p2p::bt
