#include <ros/ros.h>

#include "prompts_to_pavement/ros/trigger.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "trigger");
  p2p::ros::Trigger trigger(ros::NodeHandle(), ros::NodeHandle("~"));
  ros::spin();
  return 0;
}
