#include "prompts_to_pavement/ros/node_support.hpp"

#include <stdexcept>

#include "prompts_to_pavement/ros/convert.hpp"

namespace p2p::ros_nodes {

std::string requiredParam(const ros::NodeHandle& nh, const std::string& name) {
  std::string value;
  if (!nh.getParam(name, value) || value.empty()) {
    throw std::runtime_error("parameter " + nh.resolveName(name) + " is required");
  }
  return value;
}

world::Scenario loadScenarioParam(const ros::NodeHandle& private_nh) {
  auto scenario = world::loadScenario(requiredParam(private_nh, "scenario"));
  if (!scenario) throw std::runtime_error(scenario.error());
  return std::move(scenario).value();
}

world::VehicleParams loadVehicleParam(const ros::NodeHandle& private_nh) {
  auto vehicle = world::loadVehicleParams(requiredParam(private_nh, "vehicle"));
  if (!vehicle) throw std::runtime_error(vehicle.error());
  return vehicle.value();
}

nav::PerceptionSettings loadPerceptionParam(const ros::NodeHandle& private_nh) {
  auto perception = nav::loadPerceptionSettings(requiredParam(private_nh, "perception"));
  if (!perception) throw std::runtime_error(perception.error());
  return perception.value();
}

nav::NavigationSettings loadNavigationFile(const std::string& path) {
  auto navigation = nav::loadNavigationSettings(path);
  if (!navigation) throw std::runtime_error(navigation.error());
  return navigation.value();
}

nav::NavigationSettings loadNavigationParam(const ros::NodeHandle& private_nh) {
  return loadNavigationFile(requiredParam(private_nh, "navigation"));
}

std::optional<geometry::Pose2D> lookupPose(const tf2_ros::Buffer& buffer, const std::string& frame,
                                           const ros::Time& stamp, const ros::Duration& timeout) {
  try {
    return fromTransform(buffer.lookupTransform(kMapFrame, frame, stamp, timeout).transform);
  } catch (const tf2::TransformException& error) {
    ROS_WARN_THROTTLE(2.0, "no transform map -> %s: %s", frame.c_str(), error.what());
    return std::nullopt;
  }
}

}  // namespace p2p::ros_nodes
