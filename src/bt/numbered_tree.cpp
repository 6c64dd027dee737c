#include "prompts_to_pavement/bt/numbered_tree.hpp"

#include <functional>
#include <limits>
#include <map>

#include <tinyxml2.h>

#include "node_access.hpp"
#include "node_model_xml.hpp"
#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/bt/script.hpp"
#include "prompts_to_pavement/bt/subtree.hpp"
#include "prompts_to_pavement/bt/tree.hpp"

namespace p2p::bt {
namespace {

/// The tag BT.CPP writes: the registration ID, "SubTree", or the role of a hand-built node.
std::string elementTag(const TreeNode& node) {
  if (node.type() == NodeType::SubTree) return "SubTree";
  if (!node.registrationId().empty()) return node.registrationId();
  return std::string(toString(node.type()));
}

class XmlWriter {
 public:
  XmlWriter(const std::unordered_map<const TreeNode*, std::uint16_t>& uids) : uids_(uids) {
    root_ = xml_.NewElement("root");
    root_->SetAttribute("BTCPP_format", "4");
    xml_.InsertEndChild(root_);
  }

  void addInstance(const NumberedTree::Instance& instance, const TreeNode& instance_root) {
    tinyxml2::XMLElement* tree = xml_.NewElement("BehaviorTree");
    tree->SetAttribute("ID", instance.tree_id.c_str());
    tree->SetAttribute("_fullpath", instance.full_path.c_str());
    root_->InsertEndChild(tree);
    addNode(instance_root, *tree);
  }

  std::string finish() {
    tinyxml2::XMLElement* models = xml_.NewElement("TreeNodesModel");
    root_->InsertEndChild(models);
    for (const auto& [id, manifest] : manifests_) detail::appendNodeModel(xml_, *models, *manifest);
    tinyxml2::XMLPrinter printer;
    xml_.Print(&printer);
    return printer.CStr();
  }

 private:
  void addNode(const TreeNode& node, tinyxml2::XMLElement& parent) {
    tinyxml2::XMLElement* element = xml_.NewElement(elementTag(node).c_str());
    if (node.type() == NodeType::SubTree) {
      element->SetAttribute("ID", static_cast<const SubTreeNode&>(node).subtreeId().c_str());
      element->SetAttribute("_fullpath", node.path().c_str());
    }
    element->SetAttribute("name", node.name().c_str());
    element->SetAttribute("_uid", uids_.at(&node));
    for (const PortBinding& port : node.config().ports) {
      element->SetAttribute(port.name.c_str(), port.text.c_str());
    }
    if (const detail::NodeConditions* conditions = detail::NodeAccess::conditions(node)) {
      for (std::size_t index = 0; index < conditions->pre.size(); ++index) {
        if (!conditions->pre[index]) continue;
        element->SetAttribute(detail::kPreConditionNames[index],
                              conditions->pre[index]->source().c_str());
      }
      for (std::size_t index = 0; index < conditions->post.size(); ++index) {
        if (!conditions->post[index]) continue;
        element->SetAttribute(detail::kPostConditionNames[index],
                              conditions->post[index]->source().c_str());
      }
    }
    if (const NodeManifest* manifest = node.config().manifest) manifests_[manifest->id] = manifest;
    parent.InsertEndChild(element);
    // A SubTree's nodes are written in the <BehaviorTree> of its own instance.
    if (node.type() == NodeType::SubTree) return;
    for (std::size_t index = 0; index < node.childCount(); ++index) {
      if (const TreeNode* child = node.childAt(index)) addNode(*child, *element);
    }
  }

  const std::unordered_map<const TreeNode*, std::uint16_t>& uids_;
  tinyxml2::XMLDocument xml_;
  tinyxml2::XMLElement* root_ = nullptr;
  std::map<std::string, const NodeManifest*> manifests_;  ///< sorted by ID, as BT.CPP writes
};

}  // namespace

Expected<NumberedTree> NumberedTree::number(const Tree& tree) {
  NumberedTree numbered;
  if (tree.nodeCount() > std::numeric_limits<std::uint16_t>::max()) {
    return Expected<NumberedTree>::failure(
        "the tree has " + std::to_string(tree.nodeCount()) + " nodes; uids count at most " +
        std::to_string(std::numeric_limits<std::uint16_t>::max()));
  }
  const TreeNode* root = tree.rootNode();
  if (root == nullptr) return Expected<NumberedTree>::failure("the tree is empty");
  std::vector<const TreeNode*> instance_roots;
  const auto startInstance = [&](std::string tree_id, std::string full_path,
                                 const TreeNode& first) {
    numbered.instances_.push_back(
        {std::move(tree_id), std::move(full_path), first.blackboard(), {}});
    instance_roots.push_back(&first);
    return numbered.instances_.size() - 1;
  };
  // Depth-first, as BT.CPP creates (and so numbers) the nodes.
  const std::function<void(const TreeNode&, std::size_t)> visit = [&](const TreeNode& node,
                                                                      std::size_t instance) {
    const auto uid = static_cast<std::uint16_t>(++numbered.node_count_);
    numbered.uids_[&node] = uid;
    numbered.instances_[instance].uids.push_back(uid);
    for (std::size_t index = 0; index < node.childCount(); ++index) {
      const TreeNode* child = node.childAt(index);
      if (child == nullptr) continue;
      std::size_t child_instance = instance;
      if (node.type() == NodeType::SubTree) {
        child_instance =
            startInstance(static_cast<const SubTreeNode&>(node).subtreeId(), node.path(), *child);
      }
      visit(*child, child_instance);
    }
  };
  visit(*root, startInstance(tree.mainTreeId(), "", *root));
  XmlWriter writer(numbered.uids_);
  for (std::size_t index = 0; index < numbered.instances_.size(); ++index) {
    writer.addInstance(numbered.instances_[index], *instance_roots[index]);
  }
  numbered.xml_ = writer.finish();
  return numbered;
}

std::uint16_t NumberedTree::uid(const TreeNode& node) const {
  const auto found = uids_.find(&node);
  return found == uids_.end() ? 0 : found->second;
}

const std::string& NumberedTree::blackboardName(const Instance& instance) {
  return instance.full_path.empty() ? instance.tree_id : instance.full_path;
}

}  // namespace p2p::bt
