#include "prompts_to_pavement/ros/sim.hpp"

#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <ros/callback_queue.h>
#include <ros/master.h>

#include <nav_msgs/Odometry.h>
#include <rosgraph_msgs/Clock.h>
#include <sensor_msgs/CameraInfo.h>
#include <sensor_msgs/Image.h>
#include <std_msgs/Int32.h>
#include <tf2_msgs/TFMessage.h>

#include "prompts_to_pavement/nav/in_process_services.hpp"
#include "prompts_to_pavement/ros/convert.hpp"
#include "prompts_to_pavement/ros/lockstep.hpp"
#include "prompts_to_pavement/ros/node_support.hpp"
#include "prompts_to_pavement/world/occupancy_grid.hpp"

namespace p2p::ros_nodes {

SimNodeSettings SimNodeSettings::fromParams(const ros::NodeHandle& private_nh) {
  SimNodeSettings settings;
  private_nh.param("real_time_factor", settings.real_time_factor, settings.real_time_factor);
  private_nh.param("command_timeout", settings.command_timeout_s, settings.command_timeout_s);
  private_nh.param("camera_rate", settings.camera_rate_hz, settings.camera_rate_hz);
  private_nh.param("marker_rate", settings.marker_rate_hz, settings.marker_rate_hz);
  settings.lockstep = lockstepEnabled();
  private_nh.param("lockstep_timeout", settings.lockstep_timeout_s, settings.lockstep_timeout_s);
  private_nh.param("lockstep_start_timeout", settings.lockstep_start_timeout_s,
                   settings.lockstep_start_timeout_s);
  std::string wait_for;
  private_nh.param<std::string>("lockstep_wait_for", wait_for, "");
  std::istringstream names(wait_for);
  for (std::string name; names >> name;) {
    settings.lockstep_wait_for.push_back(ros::names::resolve(name));
  }
  if (settings.real_time_factor <= 0.0) {
    throw std::runtime_error("~real_time_factor must be > 0, got " +
                             std::to_string(settings.real_time_factor));
  }
  if (settings.lockstep_timeout_s <= 0.0 || settings.lockstep_start_timeout_s <= 0.0) {
    throw std::runtime_error("~lockstep_timeout and ~lockstep_start_timeout must be > 0");
  }
  return settings;
}

SimNode::SimNode(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh),
      private_nh_(private_nh),
      settings_(SimNodeSettings::fromParams(private_nh)),
      gate_(settings_.lockstep_wait_for) {
  // The LiDAR and localisation noise of the perception file, as in the headless runner.
  const nav::SensingNoise noise = loadPerceptionParam(private_nh).sensing_noise;
  sim_ =
      std::make_unique<sim::Simulation>(loadScenarioParam(private_nh), loadVehicleParam(private_nh),
                                        nav::withSensingNoise({}, noise));

  clock_pub_ = nh_.advertise<rosgraph_msgs::Clock>("/clock", 10);
  tf_pub_ = nh_.advertise<tf2_msgs::TFMessage>("/tf", 100);
  odom_pub_ = nh_.advertise<nav_msgs::Odometry>("odom", 10);
  scan_pub_ = nh_.advertise<sensor_msgs::LaserScan>("scan", 5);
  image_pub_ = nh_.advertise<sensor_msgs::Image>("camera/image_raw", 2);
  info_pub_ = nh_.advertise<sensor_msgs::CameraInfo>("camera/camera_info", 2);
  map_pub_ = nh_.advertise<nav_msgs::OccupancyGrid>("map", 1, /*latch=*/true);
  obstacles_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("obstacles", 2);
  footprint_pub_ = nh_.advertise<geometry_msgs::PolygonStamped>("footprint", 2);
  collisions_pub_ = nh_.advertise<std_msgs::Int32>("sim/collisions", 1, /*latch=*/true);
  command_sub_ = nh_.subscribe("cmd_vel", 5, &SimNode::onCommand, this);
  spawn_srv_ = private_nh_.advertiseService("spawn_obstacle", &SimNode::onSpawnObstacle, this);
  reset_srv_ = private_nh_.advertiseService("reset", &SimNode::onReset, this);
  step_report_srv_ = private_nh_.advertiseService("step_report", &SimNode::onStepReport, this);

  ROS_INFO("sim: scenario '%s' (%s), real time factor %.2f", sim_->scenario().name.c_str(),
           sim_->scenario().source.c_str(), settings_.real_time_factor);
  if (settings_.lockstep) {
    std::string names;
    for (const std::string& name : settings_.lockstep_wait_for) names += " " + name;
    ROS_INFO(
        "sim: lockstep: each step waits for the nodes due on %s (up to %.1f s of wall time "
        "each); the first waits for%s",
        private_nh_.resolveName("step_report").c_str(), settings_.lockstep_timeout_s,
        names.empty() ? " no node" : names.c_str());
  } else {
    ROS_INFO("sim: real time: the clock runs on whether or not the nodes keep up");
  }
  publishClock();
  publishStaticFrames();
  publishMap();
  publishCollisions();
}

ros::Time SimNode::stamp() const {
  return ros::Time(sim_->time() + clock_offset_s_);
}

void SimNode::spin() {
  const double dt_s = sim_->config().dt_s;
  const ros::WallDuration step_period(dt_s / settings_.real_time_factor);
  ros::WallTime next_step = ros::WallTime::now();
  while (ros::ok()) {
    ros::spinOnce();
    if (settings_.lockstep) awaitParticipants();
    stepOnce();
    next_step += step_period;
    const ros::WallTime now = ros::WallTime::now();
    if (next_step > now) {
      (next_step - now).sleep();
    } else if ((now - next_step).toSec() > 0.2) {
      // Overloaded: run slower than asked rather than catching up in a burst.
      next_step = now;
    }
  }
}

void SimNode::awaitParticipants() {
  const double timeout_s =
      first_step_ ? settings_.lockstep_start_timeout_s : settings_.lockstep_timeout_s;
  const ros::WallTime since = ros::WallTime::now();
  ros::WallTime clock_sent = since;
  ros::WallTime master_asked = since;
  bool connected = !first_step_ || stateLinksConnected();
  auto waiting = gate_.waitingFor(static_cast<sim::SimNanos>(stamp().toNSec()));
  while ((!waiting.empty() || !connected) && ros::ok()) {
    if (first_step_ && (ros::WallTime::now() - clock_sent).toSec() > 0.1) {
      // Nodes that come up during the start wait see the clock only when it is sent again.
      publishClock();
      clock_sent = ros::WallTime::now();
    }
    const ros::WallTime now = ros::WallTime::now();
    for (const std::string& node : waiting) {
      const auto heard = last_report_wall_.find(node);
      const ros::WallTime silent_since =
          heard == last_report_wall_.end() ? since : std::max(since, heard->second);
      if ((now - silent_since).toSec() <= timeout_s) continue;
      ROS_WARN(
          "sim: lockstep: %s has not reported for %.1f s of wall time at t = %.2f s; "
          "stepping without it until it reports again",
          node.c_str(), timeout_s, sim_->time());
      gate_.release(node);
    }
    if (!connected && (now - since).toSec() > timeout_s) {
      ROS_WARN(
          "sim: lockstep: not every subscriber of /tf, %s and %s and every publisher of %s "
          "connected within %.1f s; starting anyway",
          odom_pub_.getTopic().c_str(), scan_pub_.getTopic().c_str(),
          command_sub_.getTopic().c_str(), timeout_s);
      connected = true;
    }
    ros::getGlobalCallbackQueue()->callAvailable(ros::WallDuration(0.001));
    waiting = gate_.waitingFor(static_cast<sim::SimNanos>(stamp().toNSec()));
    if (!connected && waiting.empty() && (ros::WallTime::now() - master_asked).toSec() > 0.1) {
      connected = stateLinksConnected();
      master_asked = ros::WallTime::now();
    }
  }
  first_step_ = false;
}

bool SimNode::stateLinksConnected() const {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  if (!ros::master::execute("getSystemState", args, result, payload, true)) return false;
  // payload: [publishers, subscribers, services], each a list of [topic, [node, ...]].
  const auto nodesOn = [&payload](int kind, const std::string& topic) -> std::size_t {
    XmlRpc::XmlRpcValue& topics = payload[kind];
    for (int i = 0; i < topics.size(); ++i) {
      if (static_cast<std::string>(topics[i][0]) == topic) {
        return static_cast<std::size_t>(topics[i][1].size());
      }
    }
    return 0;
  };
  constexpr int kPublishers = 0;
  constexpr int kSubscribers = 1;
  return tf_pub_.getNumSubscribers() >= nodesOn(kSubscribers, tf_pub_.getTopic()) &&
         odom_pub_.getNumSubscribers() >= nodesOn(kSubscribers, odom_pub_.getTopic()) &&
         scan_pub_.getNumSubscribers() >= nodesOn(kSubscribers, scan_pub_.getTopic()) &&
         command_sub_.getNumPublishers() >= nodesOn(kPublishers, command_sub_.getTopic());
}

bool SimNode::onStepReport(prompts_to_pavement::StepReport::Request& request,
                           prompts_to_pavement::StepReport::Response&) {
  last_report_wall_[request.node] = ros::WallTime::now();
  gate_.report({request.node, static_cast<sim::SimNanos>(request.next_due.toNSec()),
                static_cast<sim::SimNanos>(request.command_stamp.toNSec())});
  return true;
}

void SimNode::stepOnce() {
  if (sim_->time() - last_command_s_ > settings_.command_timeout_s) {
    sim_->setCommand({});
  }
  sim_->step();
  publishState();
  publishScan();
  if (sim_->time() >= next_camera_s_) {
    publishCamera();
    next_camera_s_ = sim_->time() + 1.0 / settings_.camera_rate_hz;
  }
  if (sim_->time() >= next_marker_s_) {
    publishMarkers();
    next_marker_s_ = sim_->time() + 1.0 / settings_.marker_rate_hz;
  }
  publishCollisions();
  // Last: a node that wakes on the new time finds the state of that time already sent.
  publishClock();
}

void SimNode::onCommand(const geometry_msgs::TwistStamped& command) {
  sim_->setCommand(fromTwist(command.twist));
  last_command_s_ = sim_->time();
  gate_.onCommand(static_cast<sim::SimNanos>(command.header.stamp.toNSec()));
}

bool SimNode::onSpawnObstacle(prompts_to_pavement::SpawnObstacle::Request& request,
                              prompts_to_pavement::SpawnObstacle::Response& response) {
  const auto type = world::parseObstacleType(request.type);
  if (!type) {
    response.ok = false;
    response.error =
        "spawn_obstacle: unknown type '" + request.type +
        "'; expected fire_truck, car, truck, bus, pedestrian, cyclist, cone or barrier";
    return true;
  }
  if (request.length <= 0.0 || request.width <= 0.0 || request.height <= 0.0) {
    response.ok = false;
    response.error = "spawn_obstacle: length, width and height must be positive";
    return true;
  }
  world::Obstacle obstacle;
  obstacle.type = *type;
  obstacle.pose = {request.x, request.y, request.yaw};
  obstacle.length = request.length;
  obstacle.width = request.width;
  obstacle.height = request.height;
  obstacle.speed = request.speed;
  const std::size_t index = sim_->spawnObstacle(obstacle);
  ROS_INFO("sim: spawned %s #%zu at (%.1f, %.1f)", request.type.c_str(), index, request.x,
           request.y);
  response.ok = true;
  publishMarkers();
  return true;
}

bool SimNode::onReset(std_srvs::Empty::Request&, std_srvs::Empty::Response&) {
  // The world starts again at its t = 0, the clock goes on: every node's timers, action
  // deadlines, tf buffers and tree clocks need time that never runs backwards.
  clock_offset_s_ += sim_->time() + sim_->config().dt_s;
  sim_->reset();
  last_command_s_ = -1.0e9;
  published_scans_ = 0;
  next_camera_s_ = 0.0;
  next_marker_s_ = 0.0;
  published_collisions_ = -1;
  ROS_INFO("sim: the world is reset to its t = 0; the clock goes on from %.2f s", stamp().toSec());
  publishClock();
  publishCollisions();
  return true;
}

void SimNode::publishClock() {
  rosgraph_msgs::Clock clock;
  clock.clock = stamp();
  clock_pub_.publish(clock);
}

void SimNode::publishState() {
  // The stack's pose estimate; the footprint marker and the collision log show the truth.
  const sim::VehicleState state = sim_->estimatedVehicle();
  const ros::Time now = stamp();
  tf2_msgs::TFMessage transforms;
  transforms.transforms.push_back(toTransform({}, now, kMapFrame, kOdomFrame));
  transforms.transforms.push_back(toTransform(state.pose, now, kOdomFrame, kBaseFrame));
  tf_pub_.publish(transforms);

  nav_msgs::Odometry odom;
  odom.header.stamp = now;
  odom.header.frame_id = kOdomFrame;
  odom.child_frame_id = kBaseFrame;
  odom.pose.pose = toPoseMsg(state.pose);
  odom.twist.twist.linear.x = state.speed_m_s;
  const double wheelbase = sim_->vehicleParams().wheelbase_m;
  odom.twist.twist.angular.z = state.speed_m_s * std::tan(state.steering_rad) / wheelbase;
  odom_pub_.publish(odom);
}

void SimNode::publishScan() {
  if (sim_->scanCount() == published_scans_ || !sim_->latestScan()) return;
  published_scans_ = sim_->scanCount();
  const auto& scan = *sim_->latestScan();
  scan_pub_.publish(toLaserScanMsg(scan, ros::Time(scan.stamp_s + clock_offset_s_)));
}

void SimNode::publishCamera() {
  if (image_pub_.getNumSubscribers() == 0 && info_pub_.getNumSubscribers() == 0) return;
  const cv::Mat frame = sim_->renderCamera();
  const ros::Time now = stamp();
  sensor_msgs::Image image;
  image.header.stamp = now;
  image.header.frame_id = kCameraFrame;
  image.width = static_cast<std::uint32_t>(frame.cols);
  image.height = static_cast<std::uint32_t>(frame.rows);
  image.encoding = "bgr8";
  image.step = static_cast<std::uint32_t>(frame.cols * 3);
  image.data.resize(static_cast<std::size_t>(image.step) * image.height);
  for (int row = 0; row < frame.rows; ++row) {
    std::memcpy(&image.data[static_cast<std::size_t>(row) * image.step], frame.ptr(row),
                image.step);
  }
  image_pub_.publish(image);

  const auto& k = sim_->config().camera.intrinsics();
  sensor_msgs::CameraInfo info;
  info.header = image.header;
  info.width = image.width;
  info.height = image.height;
  info.distortion_model = "plumb_bob";
  info.D = {0.0, 0.0, 0.0, 0.0, 0.0};
  info.K = {k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0};
  info.R = {1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0};
  info.P = {k.fx, 0.0, k.cx, 0.0, 0.0, k.fy, k.cy, 0.0, 0.0, 0.0, 1.0, 0.0};
  info_pub_.publish(info);
}

void SimNode::publishMarkers() {
  const ros::Time now = stamp();
  obstacles_pub_.publish(toObstacleMarkers(sim_->scenario().obstacles, sim_->time(), now));
  footprint_pub_.publish(toPolygonMsg(sim_->vehicleFootprint(), now));
}

void SimNode::publishCollisions() {
  const int count = sim_->collisionCount();
  if (count == published_collisions_) return;
  if (published_collisions_ >= 0 && count > published_collisions_) {
    const auto& pose = sim_->vehicle().pose;
    for (const auto& contact : sim_->contacts()) {
      if (contact.kind == world::Collision::Kind::road_edge) {
        ROS_ERROR("sim: COLLISION at t = %.2f s: the car left the road at (%.2f, %.2f)",
                  sim_->time(), pose.x, pose.y);
      } else {
        const auto& obstacle = sim_->scenario().obstacles.at(contact.obstacle_index);
        ROS_ERROR("sim: COLLISION at t = %.2f s: the car at (%.2f, %.2f) hit %s #%zu", sim_->time(),
                  pose.x, pose.y, world::toString(obstacle.type), contact.obstacle_index);
      }
    }
  }
  published_collisions_ = count;
  std_msgs::Int32 msg;
  msg.data = count;
  collisions_pub_.publish(msg);
}

void SimNode::publishStaticFrames() {
  const ros::Time now = stamp();
  const auto& config = sim_->config();
  std::vector<geometry_msgs::TransformStamped> frames;
  frames.push_back(
      toTransform({config.lidar.mount_forward_m, 0.0, 0.0}, now, kBaseFrame, kLaserFrame));
  // Optical frame: x right, y down, z forward.
  auto camera =
      toTransform({config.camera.mount().forward_m, 0.0, 0.0}, now, kBaseFrame, kCameraFrame);
  camera.transform.translation.z = config.camera.mount().height_m;
  camera.transform.rotation.x = -0.5;
  camera.transform.rotation.y = 0.5;
  camera.transform.rotation.z = -0.5;
  camera.transform.rotation.w = 0.5;
  frames.push_back(camera);
  static_tf_.sendTransform(frames);
}

void SimNode::publishMap() {
  // The HD map as rviz shows it: our lanes free, oncoming lanes and shoulders shaded.
  world::RoadCellCosts costs;
  costs.backward_lane = 40;
  costs.shoulder = 120;
  costs.off_road = world::cost::kLethal;
  const auto& scenario = sim_->scenario();
  map_pub_.publish(toOccupancyGridMsg(
      world::rasterizeRoad(scenario.road, scenario.grid_resolution_m, costs), stamp()));
}

}  // namespace p2p::ros_nodes
