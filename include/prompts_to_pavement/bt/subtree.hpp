#pragma once

#include <string>

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// The instance of a <SubTree ID="..."/>: ticks the root of the referenced tree, which
/// runs on its own (scoped) blackboard.
class SubTreeNode : public DecoratorNode {
 public:
  SubTreeNode(const std::string& name, const NodeConfig& config, std::string tree_id)
      : DecoratorNode(name, config), tree_id_(std::move(tree_id)) {}
  NodeType type() const override { return NodeType::SubTree; }
  const std::string& subtreeId() const { return tree_id_; }

 protected:
  NodeStatus tick() override;

 private:
  std::string tree_id_;
};

}  // namespace p2p::bt
