#include <exception>

#include <ros/ros.h>

#include "prompts_to_pavement/ros/sim.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim");
  try {
    p2p::ros_nodes::SimNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    node.spin();
  } catch (const std::exception& error) {
    ROS_FATAL("%s", error.what());
    return 1;
  }
  return 0;
}
