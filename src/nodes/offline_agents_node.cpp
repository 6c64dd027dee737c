#include <ros/ros.h>

#include "prompts_to_pavement/ros/offline_agents_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "offline_agents");
  p2p::ros::OfflineAgentsNode node(ros::NodeHandle("~"));
  ros::spin();
  return 0;
}
