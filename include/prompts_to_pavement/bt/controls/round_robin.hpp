#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Nav2 RoundRobin: ticks one child per attempt, starting where it stopped last time
/// (wrapping around). SUCCESS at the first child that succeeds (the next attempt starts at
/// the following child); FAILURE when every child failed in turn.
class RoundRobin : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t current_child_ = 0;
  std::size_t failed_count_ = 0;
};

}  // namespace p2p::bt
