#pragma once

#include "prompts_to_pavement/bt/controls/in_order_control.hpp"

namespace p2p::bt {

/// Ticks children in order while they succeed. A RUNNING child makes the Sequence
/// RUNNING and is ticked again next time (earlier children are not re-ticked); a FAILURE
/// halts the rest and restarts from the first child next time. SUCCESS when all succeed.
class Sequence : public InOrderControl<NodeStatus::FAILURE> {
 public:
  using InOrderControl::InOrderControl;
};

}  // namespace p2p::bt
