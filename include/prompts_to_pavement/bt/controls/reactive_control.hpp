#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// The body of ReactiveSequence (kEndsOn = FAILURE) and ReactiveFallback (kEndsOn =
/// SUCCESS): every tick starts again at the first child. A RUNNING child halts all the
/// others and makes the node RUNNING; a child returning `kEndsOn` resets all children and
/// ends the node with it; otherwise the node returns the opposite outcome (SKIPPED when
/// every child was skipped).
template <NodeStatus kEndsOn>
class ReactiveControl : public ControlNode {
  static_assert(isCompleted(kEndsOn), "ReactiveControl ends on SUCCESS or FAILURE");

 public:
  using ControlNode::ControlNode;

 protected:
  NodeStatus tick() override;
};

extern template class ReactiveControl<NodeStatus::SUCCESS>;
extern template class ReactiveControl<NodeStatus::FAILURE>;

}  // namespace p2p::bt
