#pragma once

#include <memory>

#include <ros/ros.h>

namespace p2p::offline {
class OfflineServer;
}

namespace p2p::ros_nodes {

/// The offline reference backend of the agents as a node: an OpenAI-compatible
/// chat-completions server on 127.0.0.1:`~port` (default: `offline.port` of `~agents_config`;
/// 0 binds a free port, so that several stacks run side by side on one machine). The URL it
/// serves (http://127.0.0.1:<port>/v1) is logged and set as the private parameter
/// `~base_url` (deleted again on shutdown), where the trigger reads it. It is rule-based
/// (classical vision and rules), not a neural model; it sees only what a model would see,
/// the requests.
class OfflineAgentsNode {
 public:
  explicit OfflineAgentsNode(ros::NodeHandle private_nh);
  ~OfflineAgentsNode();

 private:
  ros::NodeHandle private_nh_;
  std::unique_ptr<offline::OfflineServer> server_;
};

}  // namespace p2p::ros_nodes
