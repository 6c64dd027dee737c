// Reads a .btlog (BehaviorTree.CPP's FileLogger2 format, as the runner and bt_navigator
// write them) and prints its summary, or the status changes of one node.
//
// Usage: p2p_btlog FILE.btlog [--node UID|PATH|NAME]
// Exits 0, 1 when the file is not a readable .btlog or the node is not found, 2 on usage.
#include <iostream>
#include <optional>
#include <string>

#include "prompts_to_pavement/bt/btlog.hpp"

int main(int argc, char** argv) {
  std::string path;
  std::optional<std::string> node;
  for (int index = 1; index < argc; ++index) {
    const std::string argument = argv[index];
    if (argument == "--node" && index + 1 < argc) {
      node = argv[++index];
    } else if (!argument.empty() && argument.front() != '-' && path.empty()) {
      path = argument;
    } else {
      path.clear();
      break;
    }
  }
  if (path.empty()) {
    std::cerr << "usage: p2p_btlog FILE.btlog [--node UID|PATH|NAME]\n";
    return 2;
  }
  const auto log = p2p::bt::readBtlog(path);
  if (!log) {
    std::cerr << log.error() << '\n';
    return 1;
  }
  if (!node) {
    std::cout << path << '\n' << p2p::bt::btlogSummary(log.value());
    return 0;
  }
  const auto history = p2p::bt::btlogNodeHistory(log.value(), *node);
  if (!history) {
    std::cerr << history.error() << '\n';
    return 1;
  }
  std::cout << history.value();
  return 0;
}
