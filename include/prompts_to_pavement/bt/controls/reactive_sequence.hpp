#pragma once

#include "prompts_to_pavement/bt/controls/reactive_control.hpp"

namespace p2p::bt {

/// Ticks every child from the first on each tick. When a child is RUNNING all other
/// children are halted and the node is RUNNING; a FAILURE halts everything and fails.
/// So earlier children (conditions) are re-checked while a later one runs.
class ReactiveSequence : public ReactiveControl<NodeStatus::FAILURE> {
 public:
  using ReactiveControl::ReactiveControl;
};

}  // namespace p2p::bt
