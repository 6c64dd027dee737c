#pragma once

#include <string>

namespace p2p::nav {

/// The `<TreeNodesModel>` document of every node a tree may use: the engine's controls,
/// decorators and leaves plus the navigation leaves. `trees/catalog.xml` is this text,
/// written by `p2p_catalog`.
std::string catalogXml();

}  // namespace p2p::nav
