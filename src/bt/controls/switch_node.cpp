#include "prompts_to_pavement/bt/controls/switch_node.hpp"

#include "prompts_to_pavement/bt/script.hpp"

namespace p2p::bt {
namespace {

// Case values match as text, as numbers ("1" == "1.0") or through enum names.
bool caseMatches(const std::string& variable, const std::string& value, const ScriptEnums* enums) {
  if (variable == value) return true;
  auto asNumber = [enums](const std::string& text) -> std::optional<double> {
    if (auto number = detail::parseDouble(text)) return *number;
    if (enums != nullptr) {
      if (auto enum_value = enums->find(text)) return static_cast<double>(*enum_value);
    }
    return std::nullopt;
  };
  const auto left = asNumber(variable);
  const auto right = asNumber(value);
  return left && right && *left == *right;
}

}  // namespace

SwitchNode::SwitchNode(const std::string& name, const NodeConfig& config, std::size_t case_count)
    : ControlNode(name, config), case_count_(case_count) {
  for (std::size_t index = 1; index <= case_count; ++index) {
    case_ports_.push_back("case_" + std::to_string(index));
  }
}

PortsList SwitchNode::providedPorts(std::size_t case_count) {
  PortsList ports = {InputPort<std::string>("variable", "The value compared with the cases")};
  for (std::size_t index = 1; index <= case_count; ++index) {
    ports.push_back(InputPort<std::string>("case_" + std::to_string(index),
                                           "Value that selects child " + std::to_string(index)));
  }
  return ports;
}

NodeStatus SwitchNode::tick() {
  std::size_t match = case_count_;
  if (auto variable = getInput<std::string>("variable")) {
    for (std::size_t index = 0; index < case_count_; ++index) {
      auto value = getInput<std::string>(case_ports_[index]);
      if (value && caseMatches(*variable, *value, config().enums)) {
        match = index;
        break;
      }
    }
  }
  if (running_child_ != -1 && running_child_ != static_cast<int>(match)) {
    haltChild(static_cast<std::size_t>(running_child_));
  }
  setStatus(NodeStatus::RUNNING);
  const NodeStatus result = children_[match]->executeTick();
  if (result == NodeStatus::SKIPPED) {
    running_child_ = -1;
  } else if (result == NodeStatus::RUNNING) {
    running_child_ = static_cast<int>(match);
  } else {
    resetChildren();
    running_child_ = -1;
  }
  return result;
}

void SwitchNode::halt() {
  running_child_ = -1;
  ControlNode::halt();
}

}  // namespace p2p::bt
