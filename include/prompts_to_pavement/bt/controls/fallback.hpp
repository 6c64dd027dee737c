#pragma once

#include "prompts_to_pavement/bt/controls/in_order_control.hpp"

namespace p2p::bt {

/// Ticks children in order until one succeeds (SUCCESS). A RUNNING child is resumed on
/// the next tick; FAILURE when every child failed. Sequence with the outcomes exchanged.
class Fallback : public InOrderControl<NodeStatus::SUCCESS> {
 public:
  using InOrderControl::InOrderControl;
};

}  // namespace p2p::bt
