#pragma once

#include "prompts_to_pavement/bt/controls/reactive_control.hpp"

namespace p2p::bt {

/// Ticks every child from the first on each tick until one does not fail. A RUNNING child
/// halts the others; a SUCCESS halts everything and succeeds; FAILURE when all fail.
class ReactiveFallback : public ReactiveControl<NodeStatus::SUCCESS> {
 public:
  using ReactiveControl::ReactiveControl;
};

}  // namespace p2p::bt
