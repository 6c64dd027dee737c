#pragma once

// Where the headless tools (p2p_agents, p2p_run_scenario, p2p_eval) find the package's own
// files (config/, prompts/, trees/): the package's source folder as the build saw it, or the
// folder a tool's --package-root names. Their defaults resolve there from any working
// folder; a path the user types resolves against the working folder, as a shell's does.

#include <string>

namespace p2p::package {

/// The flag every headless tool takes to use another package root.
inline constexpr char kPackageRootFlag[] = "--package-root";

/// The package's source folder, compiled in.
std::string builtInRoot();

/// `path` when it is absolute, else `path` under `root`: one of the package's files.
std::string underRoot(const std::string& root, const std::string& path);

/// `path` made absolute against the working folder: a file the user named.
std::string fromWorkingFolder(const std::string& path);

}  // namespace p2p::package
