#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Nav2 RateController: ticks the child at most `hz` times per second (tree clock). The
/// first tick and every tick while the child is RUNNING reach the child; in between, the
/// node stays RUNNING without ticking it.
class RateController : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();

 protected:
  NodeStatus tick() override;

 private:
  bool first_time_ = true;
  Duration period_start_{0};
};

}  // namespace p2p::bt
