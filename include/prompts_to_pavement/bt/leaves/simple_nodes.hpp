#pragma once

#include <functional>

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// A synchronous action whose tick is a function (see registerSimpleAction).
class SimpleActionNode : public SyncActionNode {
 public:
  SimpleActionNode(const std::string& name, const NodeConfig& config,
                   std::function<NodeStatus(TreeNode&)> tick_function)
      : SyncActionNode(name, config), tick_function_(std::move(tick_function)) {}

 protected:
  NodeStatus tick() override { return tick_function_(*this); }

 private:
  std::function<NodeStatus(TreeNode&)> tick_function_;
};

/// A condition whose tick is a function (see registerSimpleCondition).
class SimpleConditionNode : public ConditionNode {
 public:
  SimpleConditionNode(const std::string& name, const NodeConfig& config,
                      std::function<NodeStatus(TreeNode&)> tick_function)
      : ConditionNode(name, config), tick_function_(std::move(tick_function)) {}

 protected:
  NodeStatus tick() override { return tick_function_(*this); }

 private:
  std::function<NodeStatus(TreeNode&)> tick_function_;
};

}  // namespace p2p::bt
