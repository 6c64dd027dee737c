// The rostests' list parameters: "a;b" as its items, empty items dropped.
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace p2p::ros_nodes::test {

inline std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> items;
  std::istringstream stream(text);
  std::string item;
  while (std::getline(stream, item, ';')) {
    if (!item.empty()) items.push_back(item);
  }
  return items;
}

}  // namespace p2p::ros_nodes::test
