#pragma once

#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "prompts_to_pavement/bt/blackboard.hpp"
#include "prompts_to_pavement/bt/result.hpp"

namespace p2p::bt {

class Tree;
class TreeNode;

/// A built tree's nodes numbered as BehaviorTree.CPP numbers them for its loggers and for
/// Groot2: uids 1, 2, ... in creation order (depth-first, a SubTree's own nodes right after
/// the SubTree node), with the tree's XML as BT.CPP's WriteTreeToXML(tree, add_metadata,
/// add_builtin_models) writes it: one <BehaviorTree ID _fullpath> per instance, each node
/// with its `_uid`, then the <TreeNodesModel> of every node type the tree uses. A snapshot:
/// number the tree again after each swap.
class NumberedTree {
 public:
  /// One instance of a <BehaviorTree> definition: the main tree or one SubTree.
  struct Instance {
    std::string tree_id;
    /// BT.CPP's `_fullpath`: "" for the main tree, the SubTree node's path otherwise.
    std::string full_path;
    Blackboard::Ptr blackboard;
    /// The uids of its own nodes (not those of the SubTrees inside it), depth-first.
    std::vector<std::uint16_t> uids;
  };

  /// Fails when the tree has more nodes than a 16-bit uid counts.
  static Expected<NumberedTree> number(const Tree& tree);

  /// 0 when `node` was not in the tree when it was numbered.
  std::uint16_t uid(const TreeNode& node) const;
  std::size_t nodeCount() const { return node_count_; }
  /// Main tree first, then the SubTree instances in uid order.
  const std::vector<Instance>& instances() const { return instances_; }
  /// The name Groot2 asks for the instance's blackboard by: its `_fullpath`, or the tree
  /// ID for the main tree (BT.CPP's rule).
  static const std::string& blackboardName(const Instance& instance);
  const std::string& xml() const { return xml_; }

 private:
  NumberedTree() = default;
  std::unordered_map<const TreeNode*, std::uint16_t> uids_;
  std::size_t node_count_ = 0;
  std::vector<Instance> instances_;
  std::string xml_;
};

}  // namespace p2p::bt
