#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// RUNNING until `msec` milliseconds of the tree clock have passed since it started, then
/// SUCCESS.
class Sleep : public StatefulActionNode {
 public:
  using StatefulActionNode::StatefulActionNode;
  static PortsList providedPorts();

  NodeStatus onStart() override;
  NodeStatus onRunning() override;
  void onHalted() override {}

 private:
  Duration wake_at_{0};
};

}  // namespace p2p::bt
