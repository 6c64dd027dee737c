#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <geometry_msgs/TwistStamped.h>
#include <ros/ros.h>
#include <std_srvs/Empty.h>
#include <tf2_ros/static_transform_broadcaster.h>

#include "prompts_to_pavement/SpawnObstacle.h"
#include "prompts_to_pavement/StepReport.h"
#include "prompts_to_pavement/sim/simulation.hpp"
#include "prompts_to_pavement/sim/step_gate.hpp"

namespace p2p::ros_nodes {

/// Parameters of the `sim` node (private namespace) besides the required ~scenario and
/// ~vehicle file paths.
struct SimNodeSettings {
  double real_time_factor = 1.0;   ///< ~real_time_factor: sim seconds per wall second
  double command_timeout_s = 0.5;  ///< ~command_timeout: sim seconds; then the car brakes
  double camera_rate_hz = 5.0;     ///< ~camera_rate (sim time)
  double marker_rate_hz = 10.0;    ///< ~marker_rate: /obstacles and /footprint (sim time)
  bool lockstep = false;           ///< /lockstep (global: the participants read it too)
  /// ~lockstep_timeout: wall seconds a step waits for a participant that has not reported
  /// meanwhile before it goes on without it (with a warning) until it reports again. A node
  /// that works longer holds the clock by reporting meanwhile (ClockHold).
  double lockstep_timeout_s = 10.0;
  /// ~lockstep_wait_for: nodes ("/a /b") the first step waits for until each has reported,
  /// up to ~lockstep_start_timeout wall seconds, so that a run starts alike however long the
  /// nodes take to come up.
  std::vector<std::string> lockstep_wait_for;
  double lockstep_start_timeout_s = 60.0;

  /// Reads the private parameters; throws std::runtime_error naming an invalid one.
  static SimNodeSettings fromParams(const ros::NodeHandle& private_nh);
};

/// The scenario world as a ROS node: steps sim::Simulation at `real_time_factor` times wall
/// speed and publishes its time on /clock, so every other node runs on sim time. With
/// /lockstep, `real_time_factor` is the top speed and each step also waits (sim::StepGate)
/// for the nodes that report on ~step_report (srv/StepReport): a node that is due has done
/// its cycle and the command it sent has arrived, so outcomes do not depend on how fast the
/// machine is. In: /cmd_vel (geometry_msgs/TwistStamped, held until `command_timeout_s` of
/// sim time passes without a new one). Out:
/// /odom, tf map->odom->base_link (+ static base_link->laser, base_link->camera), /scan,
/// /camera/image_raw + /camera/camera_info, latched /map, /obstacles, /footprint, latched
/// /sim/collisions. Services ~spawn_obstacle and ~reset (the world back to its start; the
/// clock goes on).
class SimNode {
 public:
  SimNode(ros::NodeHandle nh, ros::NodeHandle private_nh);

  /// Steps and publishes until shutdown; callbacks run between steps (one thread).
  void spin();

 private:
  void onCommand(const geometry_msgs::TwistStamped& command);
  bool onStepReport(prompts_to_pavement::StepReport::Request& request,
                    prompts_to_pavement::StepReport::Response& response);
  /// Lockstep: handles callbacks until no participant holds the step from the current time,
  /// releasing those that keep it longer than their timeout. The first step also waits
  /// until the state's links are up (stateLinksConnected()): the state of a held clock is
  /// sent once, and a node that connects later would wait for it on a clock that stands.
  void awaitParticipants();
  /// Whether every subscriber the master knows for /tf, /odom and /scan, and every publisher
  /// of /cmd_vel, is connected to this node: ROS 1 drops a message sent before the link is up,
  /// and in lockstep a lost first scan or command holds a step until the timeout.
  bool stateLinksConnected() const;
  bool onSpawnObstacle(prompts_to_pavement::SpawnObstacle::Request& request,
                       prompts_to_pavement::SpawnObstacle::Response& response);
  bool onReset(std_srvs::Empty::Request& request, std_srvs::Empty::Response& response);

  void stepOnce();
  void publishClock();
  void publishState();
  void publishScan();
  void publishCamera();
  void publishMarkers();
  void publishCollisions();
  void publishStaticFrames();
  void publishMap();
  ros::Time stamp() const;

  ros::NodeHandle nh_;
  ros::NodeHandle private_nh_;
  SimNodeSettings settings_;
  std::unique_ptr<sim::Simulation> sim_;

  ros::Subscriber command_sub_;
  ros::Publisher clock_pub_, odom_pub_, scan_pub_, image_pub_, info_pub_, map_pub_, obstacles_pub_,
      footprint_pub_, collisions_pub_;
  ros::ServiceServer spawn_srv_, reset_srv_, step_report_srv_;
  sim::StepGate gate_;
  /// When each participant last reported, wall time: the step timeout runs from there.
  std::map<std::string, ros::WallTime> last_report_wall_;
  bool first_step_ = true;
  ros::Publisher tf_pub_;  ///< /tf; its own publisher, so that its connections can be counted
  tf2_ros::StaticTransformBroadcaster static_tf_;

  double last_command_s_ = -1.0e9;
  std::uint64_t published_scans_ = 0;
  double next_camera_s_ = 0.0;
  double next_marker_s_ = 0.0;
  int published_collisions_ = -1;
  /// The published clock is the world's time plus this: ROS takes time zero as "no clock
  /// yet", and each reset adds the time run so far, so the clock never goes backwards.
  double clock_offset_s_ = 1.0;
};

}  // namespace p2p::ros_nodes
