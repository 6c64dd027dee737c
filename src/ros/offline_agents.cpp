#include "prompts_to_pavement/ros/offline_agents.hpp"

#include <stdexcept>

// Eigen before httplib: httplib pulls in <resolv.h>, whose `_res` macro breaks Eigen headers
// included after it.
#include <Eigen/Core>

#include "prompts_to_pavement/agents/config.hpp"
#include "prompts_to_pavement/offline/backend.hpp"

namespace p2p::ros_nodes {

namespace {

constexpr char kBaseUrlParam[] = "base_url";

}  // namespace

OfflineAgentsNode::OfflineAgentsNode(ros::NodeHandle private_nh) : private_nh_(private_nh) {
  offline::OfflineSettings settings;
  std::string config_path;
  if (private_nh.getParam("agents_config", config_path)) {
    auto config = agents::loadAgentsConfig(config_path);
    if (!config) throw std::runtime_error(config.error().describe());
    settings.port = config->offline_port;
  }
  private_nh.param("port", settings.port, settings.port);
  if (settings.port < 0 || settings.port > 65535) {
    throw std::runtime_error("offline_agents: ~port must be 0 (a free port) or 1..65535, got " +
                             std::to_string(settings.port));
  }
  settings.log = [](const std::string& line) { ROS_INFO("offline_agents: %s", line.c_str()); };
  server_ = std::make_unique<offline::OfflineServer>(settings);
  const auto port = server_->start();
  if (!port) throw std::runtime_error("offline_agents: " + port.error().describe());
  private_nh_.setParam(kBaseUrlParam, server_->baseUrl());
  ROS_INFO("offline_agents: rule-based reference backend (no neural model) serving %s (%s)",
           server_->baseUrl().c_str(), private_nh_.resolveName(kBaseUrlParam).c_str());
}

OfflineAgentsNode::~OfflineAgentsNode() {
  // A trigger started later must not read the URL of a server that is gone.
  private_nh_.deleteParam(kBaseUrlParam);
  server_->stop();
}

}  // namespace p2p::ros_nodes
