#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Ticks the child until it completes once; afterwards returns SKIPPED (`then_skip`,
/// the default) or the status the child completed with.
class RunOnce : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();

 protected:
  NodeStatus tick() override;

 private:
  bool completed_ = false;
  NodeStatus completed_status_ = NodeStatus::IDLE;
};

}  // namespace p2p::bt
