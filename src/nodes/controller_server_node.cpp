#include <exception>

#include <ros/ros.h>

#include "prompts_to_pavement/ros/controller_server.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "controller_server");
  try {
    p2p::ros_nodes::ControllerServer server(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& error) {
    ROS_FATAL("%s", error.what());
    return 1;
  }
  return 0;
}
