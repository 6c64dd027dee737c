#pragma once

#include <string>
#include <utility>
#include <vector>

#include "prompts_to_pavement/agents/error.hpp"

namespace p2p::agents {

/// One port of a catalog node as `<TreeNodesModel>` declares it.
struct CatalogPort {
  std::string direction;  ///< "in" | "out" | "inout"
  std::string name;
  std::string type;
  std::string default_value;
  bool has_default = false;
  /// Further attributes of the port element (ranges, allowed values), in document order.
  std::vector<std::pair<std::string, std::string>> constraints;
  std::string description;

  /// The value of a constraint attribute, or "" when the port has none by that name.
  std::string constraint(const std::string& key) const;
};

struct CatalogNode {
  std::string id;
  std::string kind;  ///< Action | Condition | Control | Decorator | SubTree
  std::vector<CatalogPort> ports;
  std::string description;

  const CatalogPort* port(const std::string& name) const;
};

/// Reads a `<TreeNodesModel>` (inside `<root>` or alone), e.g. trees/catalog.xml.
Result<std::vector<CatalogNode>> parseCatalogXml(const std::string& xml);

/// The compact text the Generator prompt shows: one line per node, one indented line per port:
///   SetLanePolicy (Action): Sets which lanes the planner may use.
///     in policy: string = keep_lane [values=keep_lane|allow_oncoming] - lane policy
std::string renderCatalogText(const std::vector<CatalogNode>& nodes);

/// Inverse of renderCatalogText; lines of other text around the catalog are ignored.
std::vector<CatalogNode> parseCatalogText(const std::string& text);

}  // namespace p2p::agents
