#include <ros/ros.h>

#include "prompts_to_pavement/ros/controller_server.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "controller_server");
  p2p::ros::ControllerServer server(ros::NodeHandle(), ros::NodeHandle("~"));
  ros::spin();
  return 0;
}
