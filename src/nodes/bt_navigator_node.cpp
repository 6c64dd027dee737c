#include <exception>

#include <ros/ros.h>

#include "prompts_to_pavement/ros/bt_navigator.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "bt_navigator");
  try {
    p2p::ros_nodes::BtNavigator navigator(ros::NodeHandle(), ros::NodeHandle("~"));
    navigator.spin();
  } catch (const std::exception& error) {
    ROS_FATAL("%s", error.what());
    return 1;
  }
  return 0;
}
