#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Ticks children in order until one succeeds (SUCCESS). A RUNNING child is resumed on
/// the next tick; FAILURE when every child failed.
class Fallback : public ControlNode {
 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t current_child_ = 0;
  bool all_skipped_ = true;
};

}  // namespace p2p::bt
