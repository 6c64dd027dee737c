#include "prompts_to_pavement/bt/node.hpp"
#include "prompts_to_pavement/bt/subtree.hpp"
#include "prompts_to_pavement/bt/tree.hpp"

namespace p2p::bt {
namespace {

void render(const TreeNode& node, int depth, bool show_status, std::string& out) {
  out.append(static_cast<std::size_t>(depth) * 2, ' ');
  out += node.name();
  std::string id = node.registrationId();
  if (const auto* subtree = dynamic_cast<const SubTreeNode*>(&node)) {
    id = "SubTree " + subtree->subtreeId();
  }
  if (!id.empty() && id != node.name()) out += " (" + id + ")";
  if (show_status) out += " [" + std::string(toString(node.status())) + "]";
  out += '\n';
  for (std::size_t index = 0; index < node.childCount(); ++index) {
    if (const TreeNode* child = node.childAt(index)) render(*child, depth + 1, show_status, out);
  }
}

}  // namespace

std::string Tree::toText(bool show_status) const {
  std::string out = mainTreeId() + "\n";
  if (const TreeNode* root = rootNode()) render(*root, 1, show_status, out);
  return out;
}

}  // namespace p2p::bt
