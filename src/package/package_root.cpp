#include "prompts_to_pavement/package/package_root.hpp"

#include <filesystem>

namespace p2p::package {

namespace fs = std::filesystem;

std::string builtInRoot() {
  return P2P_PACKAGE_ROOT;
}

std::string underRoot(const std::string& root, const std::string& path) {
  return fs::path(path).is_absolute() ? path : (fs::path(root) / path).string();
}

std::string fromWorkingFolder(const std::string& path) {
  return fs::absolute(path).string();
}

}  // namespace p2p::package
