#pragma once

#include "prompts_to_pavement/agents/subtree.hpp"
#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/bt/validator.hpp"

namespace p2p::agents {

/// The pipeline's validator over the behavior-tree engine: bt::validate against the nodes
/// registered in `factory` (which must outlive the returned function).
TreeValidator makeBtValidator(const bt::BehaviorTreeFactory& factory,
                              bt::ValidatorOptions options = {});

}  // namespace p2p::agents
