#pragma once

#include <string>
#include <vector>

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// SwitchN (N = 2..6): compares the `variable` input with `case_1`..`case_N` (as strings,
/// as numbers, or as enum names) and ticks the matching child, or the last (default) child
/// when none matches. A running child is halted when another case starts to match.
class SwitchNode : public ControlNode {
 public:
  SwitchNode(const std::string& name, const NodeConfig& config, std::size_t case_count);
  static PortsList providedPorts(std::size_t case_count);

 protected:
  NodeStatus tick() override;
  void halt() override;

 private:
  std::size_t case_count_;
  std::vector<std::string> case_ports_;
  int running_child_ = -1;
};

}  // namespace p2p::bt
