#include <ros/ros.h>

#include "prompts_to_pavement/ros/sim_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim");
  p2p::ros::SimNode node(ros::NodeHandle(), ros::NodeHandle("~"));
  node.spin();
  return 0;
}
