#pragma once

#include <tinyxml2.h>

#include "prompts_to_pavement/bt/factory.hpp"

namespace p2p::bt::detail {

/// Appends the <TreeNodesModel> entry of `manifest` to `models`: its type as the tag, ID,
/// description, and each port with type, default, range, enum values and description.
void appendNodeModel(tinyxml2::XMLDocument& xml, tinyxml2::XMLElement& models,
                     const NodeManifest& manifest);

}  // namespace p2p::bt::detail
