#include <exception>

#include <ros/ros.h>

#include "prompts_to_pavement/ros/offline_agents.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "offline_agents");
  try {
    p2p::ros_nodes::OfflineAgentsNode node(ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& error) {
    ROS_FATAL("%s", error.what());
    return 1;
  }
  return 0;
}
