#pragma once

#include <string>

namespace p2p::bt {

class BehaviorTreeFactory;

struct CatalogOptions {
  /// Also list the engine's own controls, decorators and leaves.
  bool include_builtin_nodes = false;
};

/// The registered node models as a BehaviorTree.CPP v4 document:
///   <root BTCPP_format="4"><TreeNodesModel>
///     <Action ID="DriveOnHeading" description="Drives straight along the current heading.">
///       <input_port name="speed" type="double" min="0.1" max="3">Speed in m/s</input_port>
///     </Action> ...
/// with port type, default, range (min/max), enum values ("a|b") and description, sorted by
/// ID. The same model text loads back into <TreeNodesModel> and into Groot2.
std::string exportNodeModels(const BehaviorTreeFactory& factory,
                             const CatalogOptions& options = {});

}  // namespace p2p::bt
