#pragma once

#include "prompts_to_pavement/bt/node.hpp"

namespace p2p::bt {

/// Returns SUCCESS.
class AlwaysSuccess : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

 protected:
  NodeStatus tick() override { return NodeStatus::SUCCESS; }
};

/// Returns FAILURE.
class AlwaysFailure : public SyncActionNode {
 public:
  using SyncActionNode::SyncActionNode;

 protected:
  NodeStatus tick() override { return NodeStatus::FAILURE; }
};

}  // namespace p2p::bt
