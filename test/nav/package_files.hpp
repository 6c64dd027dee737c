#pragma once

#include <fstream>
#include <sstream>
#include <string>

namespace p2p::nav::testing {

/// The text of a file of the package, `relative_path` from its root ("" when unreadable).
inline std::string readPackageFile(const std::string& relative_path) {
  std::ifstream in(std::string(P2P_SOURCE_DIR) + "/" + relative_path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace p2p::nav::testing
