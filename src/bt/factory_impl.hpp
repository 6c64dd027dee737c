#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>

#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/bt/script.hpp"
#include "xml_document.hpp"

namespace p2p::bt {

struct BehaviorTreeFactory::Impl {
  struct Registration {
    NodeManifest manifest;
    NodeBuilder builder;
  };

  const Registration* find(std::string_view id) const {
    const auto found = registrations.find(std::string(id));
    return found == registrations.end() ? nullptr : &found->second;
  }

  std::unordered_map<std::string, Registration> registrations;
  ScriptEnums enums;
  std::shared_ptr<const Clock> clock;
  LoaderLimits limits;
  detail::DefinitionMap trees;
};

namespace detail {
/// Registers the engine's controls, decorators and leaves.
void registerBuiltinNodes(BehaviorTreeFactory& factory);
}  // namespace detail

}  // namespace p2p::bt
