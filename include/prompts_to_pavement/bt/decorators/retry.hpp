#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Ticks the child again after each FAILURE, up to `num_attempts` attempts (-1: forever;
/// then one attempt per tick, so a tick always ends). SUCCESS at the first success, FAILURE
/// when the attempts run out.
class RetryUntilSuccessful : public DecoratorNode {
 public:
  using DecoratorNode::DecoratorNode;
  static PortsList providedPorts();

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  int attempt_count_ = 0;
  bool all_skipped_ = true;
};

}  // namespace p2p::bt
