#include "prompts_to_pavement/nav/catalog.hpp"

#include "prompts_to_pavement/bt/catalog.hpp"
#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"

namespace p2p::nav {

std::string catalogXml() {
  bt::BehaviorTreeFactory factory;
  // Registration only records node models; no node is built, so no services are needed.
  registerNodes(factory, nullptr);
  bt::CatalogOptions options;
  options.include_builtin_nodes = true;
  return bt::exportNodeModels(factory, options);
}

}  // namespace p2p::nav
