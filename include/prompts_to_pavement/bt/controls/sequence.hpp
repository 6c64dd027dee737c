#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Ticks children in order while they succeed. A RUNNING child makes the Sequence
/// RUNNING and is ticked again next time (earlier children are not re-ticked); a FAILURE
/// halts the rest and restarts from the first child next time. SUCCESS when all succeed.
class Sequence : public ControlNode {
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
