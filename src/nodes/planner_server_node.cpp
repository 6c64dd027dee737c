#include <ros/ros.h>

#include "prompts_to_pavement/ros/planner_server.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "planner_server");
  p2p::ros::PlannerServer server(ros::NodeHandle(), ros::NodeHandle("~"));
  ros::spin();
  return 0;
}
