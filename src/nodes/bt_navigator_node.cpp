#include <ros/ros.h>

#include "prompts_to_pavement/ros/bt_navigator.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "bt_navigator");
  p2p::ros::BtNavigator navigator(ros::NodeHandle(), ros::NodeHandle("~"));
  navigator.spin();
  return 0;
}
