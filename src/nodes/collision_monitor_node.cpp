#include <exception>

#include <ros/ros.h>

#include "prompts_to_pavement/ros/collision_monitor.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "collision_monitor");
  try {
    p2p::ros_nodes::CollisionMonitorNode monitor(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& error) {
    ROS_FATAL("%s", error.what());
    return 1;
  }
  return 0;
}
