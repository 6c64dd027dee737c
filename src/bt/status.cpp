#include "prompts_to_pavement/bt/status.hpp"

#include "prompts_to_pavement/bt/result.hpp"

namespace p2p::bt {

std::string_view toString(NodeStatus status) {
  switch (status) {
    case NodeStatus::IDLE:
      return "IDLE";
    case NodeStatus::RUNNING:
      return "RUNNING";
    case NodeStatus::SUCCESS:
      return "SUCCESS";
    case NodeStatus::FAILURE:
      return "FAILURE";
    case NodeStatus::SKIPPED:
      return "SKIPPED";
  }
  return "UNKNOWN";
}

std::string_view toString(NodeType type) {
  switch (type) {
    case NodeType::Action:
      return "Action";
    case NodeType::Condition:
      return "Condition";
    case NodeType::Control:
      return "Control";
    case NodeType::Decorator:
      return "Decorator";
    case NodeType::SubTree:
      return "SubTree";
  }
  return "Unknown";
}

std::string Problem::toString() const {
  std::string text;
  if (line > 0) text += "line " + std::to_string(line);
  if (!node_path.empty()) text += (text.empty() ? "" : ", ") + node_path;
  if (!text.empty()) text += ": ";
  return text + message;
}

std::string toString(const std::vector<Problem>& problems) {
  std::string text;
  for (const Problem& problem : problems) text += problem.toString() + "\n";
  return text;
}

}  // namespace p2p::bt
