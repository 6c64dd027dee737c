#pragma once

#include <array>
#include <memory>
#include <optional>
#include <string>

#include "prompts_to_pavement/bt/node.hpp"
#include "prompts_to_pavement/bt/script.hpp"

namespace p2p::bt::detail {

/// The `_skipIf`-style attributes of one node, compiled.
struct NodeConditions {
  enum Pre { kFailureIf, kSuccessIf, kSkipIf, kWhile, kPreCount };
  enum Post { kOnSuccess, kOnFailure, kPost, kOnHalted, kPostCount };
  std::array<std::optional<Script>, kPreCount> pre;
  std::array<std::optional<Script>, kPostCount> post;
};

/// Attribute names of the conditions, indexed like NodeConditions::Pre / Post.
inline constexpr std::array<const char*, NodeConditions::kPreCount> kPreConditionNames = {
    "_failureIf", "_successIf", "_skipIf", "_while"};
inline constexpr std::array<const char*, NodeConditions::kPostCount> kPostConditionNames = {
    "_onSuccess", "_onFailure", "_post", "_onHalted"};

/// What the tree builder sets on a node after its constructor ran.
class NodeAccess {
 public:
  static void setParent(TreeNode& node, const TreeNode* parent) { node.parent_ = parent; }
  static void setTreeId(TreeNode& node, const std::string* tree_id) { node.tree_id_ = tree_id; }
  static void setLine(TreeNode& node, int line) { node.line_ = line; }
  static void setSink(TreeNode& node, TransitionSink* sink) { node.sink_ = sink; }
  static void setConditions(TreeNode& node, std::unique_ptr<NodeConditions> conditions) {
    node.conditions_ = std::move(conditions);
  }
  static NodeConfig& config(TreeNode& node) { return node.config_; }
  /// Null when the node's XML sets no pre/post condition.
  static const NodeConditions* conditions(const TreeNode& node) { return node.conditions_.get(); }
  /// The second pass of `Tree::haltTree()`: `halt()` whatever the status, then IDLE.
  static void haltAgain(TreeNode& node) {
    node.halt();
    node.setStatus(NodeStatus::IDLE);
  }
};

}  // namespace p2p::bt::detail
