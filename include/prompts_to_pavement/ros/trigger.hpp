#pragma once

#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include <geometry_msgs/PoseStamped.h>
#include <nav_msgs/Odometry.h>
#include <ros/ros.h>
#include <sensor_msgs/Image.h>
#include <sensor_msgs/LaserScan.h>
#include <std_msgs/Int32.h>
#include <std_msgs/String.h>
#include <tf2_ros/buffer.h>
#include <tf2_ros/transform_listener.h>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "prompts_to_pavement/BtFailure.h"
#include "prompts_to_pavement/agents/pipeline.hpp"
#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/nav/road_perception.hpp"
#include "prompts_to_pavement/repair/repair_loop.hpp"
#include "prompts_to_pavement/ros/lockstep.hpp"
#include "prompts_to_pavement/ros/trigger_policy.hpp"

namespace p2p::ros_nodes {

struct TriggerSettings {
  std::string package_root;   ///< ~package_root: where config/, prompts/, trees/ are
  std::string agents_config;  ///< ~agents_config (default <package_root>/config/agents.yaml)
  std::string base_url;       ///< ~base_url: overrides the endpoint's when not empty
  /// ~base_url_param: without ~base_url, the parameter that holds the endpoint's URL (the
  /// offline_agents node sets its own); waited for up to `base_url_wait_s` wall seconds.
  std::string base_url_param;
  double base_url_wait_s = 60.0;  ///< ~base_url_wait
  std::string model;              ///< ~model: overrides the endpoint's when not empty
  /// ~verify ("true" or "false"; empty: the agents config's verification.verify).
  std::optional<bool> verify;
  std::string navigator = "bt_navigator";  ///< ~navigator: serves load_subtree, publishes failures
  /// ~patch_library: the library of verified patches (docs/patch_library.md); empty: none.
  std::string patch_library;
  /// ~tree: the navigator's tree, which verification rolls out with each candidate patch in
  /// its slot (default <package_root>/trees/navigate_to_pose_w_replanning_and_recovery.xml)
  std::string tree_path;
  double tick_rate_hz = 0.0;  ///< the navigator's, of <package_root>/config/navigation.yaml
  TriggerLimits limits;
  /// ~max_attempts: pipeline runs per incident; ~incident_radius: how far from an incident's
  /// first failure a failure still belongs to it.
  repair::BudgetSettings budget;

  static TriggerSettings fromParams(const ros::NodeHandle& private_nh);
};

/// Runs the agent pipeline (Descriptor -> Planner -> Generator) and hands its validated
/// subtree to the navigator's `load_subtree`. The endpoint is `~base_url`, else the URL in
/// the parameter `~base_url_param` (waited for at start), else the agents config's. Runs on
/// /bt/failure (with the failure as context; only the navigator's are accepted, and none whose
/// reason is a lost action server) and on /agents/replan instructions (std_msgs/String, bounded in
/// length), always with the newest /camera/image_raw frame, in a worker thread, one pipeline at a
/// time. IncidentGate decides which arrivals run: per-incident budgets (reset by the navigator's
/// GOAL REACHED on /bt/status and by each goal on /bt/goal), one coalesced follow-up, a
/// rate limit. A spent budget, or a failure-triggered run without a patch, publishes
/// /bt/request_operator. Every run's report goes to /agents/report (JSON); each agent
/// call's latency and tokens are logged. The failure context carries the grounded context
/// (nav::groundedContext) from the road of `~scenario` (its map only) and the newest /scan.
/// The repair itself is repair::RepairLoop, as in the headless runner. With
/// `verification.verify` on, each validated patch is verified first: rolled out with the
/// navigator's tree in perturbed copies of what the trigger perceives (the map's road, the car's
/// pose from tf and speed from /odom, the goal of /bt/goal, the tracks and returns of /scan),
/// swapped only when every copy passes or a setting of its numeric ports does, else the agents are
/// asked once more with the findings, then the operator; the report carries the `verification`
/// section. With /lockstep the sim's clock waits for each pipeline run and its swap, as the
/// headless runner's world does: the agents' latency costs no sim time (a run longer than the sim's
/// ~lockstep_timeout, a slow remote model, is left to run on with a warning).
class Trigger {
 public:
  Trigger(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~Trigger();

 private:
  /// One pipeline run's input; `from_failure` decides what happens when no patch comes back.
  struct Request {
    nlohmann::json failure_context;
    std::string instruction;
    bool from_failure = false;
  };

  void onFailure(const ros::MessageEvent<const prompts_to_pavement::BtFailure>& event);
  void onReplan(const std_msgs::String& instruction);
  void onImage(const sensor_msgs::Image& image);
  void onScan(const sensor_msgs::LaserScan::ConstPtr& scan);
  void onStatus(const ros::MessageEvent<const std_msgs::String>& event);
  void onGoal(const ros::MessageEvent<const geometry_msgs::PoseStamped>& event);
  void onOdom(const nav_msgs::Odometry& odom);
  void onCollisions(const std_msgs::Int32& count);
  /// What the car perceives now, for verification; nullopt (with a warning) while tf has no
  /// pose of the car.
  std::optional<verify::PerceivedWorld> perceivedWorld();
  /// True when the navigator published the message; logs (throttled) the refusal otherwise.
  bool fromNavigator(const std::string& publisher, const char* topic) const;
  /// Acts on the gate's decision for `request` (caller holds mutex_).
  void admit(Admission admission, Request request);
  /// Runs `request`, then each follow-up the gate hands out, in the worker thread.
  void work(Request request);
  /// Runs the repair loop for `request`; returns the pipeline runs it used.
  int run(const Request& request);
  /// Hands `xml` to the navigator's load_subtree; true when it was swapped in.
  bool load(const std::string& xml, const Request& request);
  /// The swapped patch ended so: the library counts its reuse or stores it (caller holds
  /// mutex_).
  void endPendingPatch(library::ReuseEnding ending, const std::string& detail);
  void requestOperator(const std::string& message);

  ros::NodeHandle nh_;
  TriggerSettings settings_;
  bt::BehaviorTreeFactory factory_;  ///< node models for the validator; outlives pipeline_
  std::unique_ptr<agents::Pipeline> pipeline_;
  std::unique_ptr<library::PatchLibrary> library_;  ///< null without ~patch_library
  std::unique_ptr<repair::RepairLoop> repair_;      ///< the pipeline, verification and re-asks

  std::string navigator_name_;  ///< the navigator's resolved node name, e.g. /bt_navigator
  ros::Subscriber failure_sub_, replan_sub_, image_sub_, scan_sub_, status_sub_, goal_sub_,
      odom_sub_, collisions_sub_;
  ros::Publisher report_pub_, operator_pub_;
  ros::ServiceClient load_client_;

  tf2_ros::Buffer tf_buffer_;
  tf2_ros::TransformListener tf_listener_;

  std::mutex mutex_;
  cv::Mat latest_frame_;
  std::unique_ptr<nav::RoadPerception> perception_;  ///< the map's road and the newest /scan
  double grid_resolution_m_ = 0.2;                   ///< the map's costmap cell size
  std::optional<geometry::Pose2D> goal_;             ///< the navigator's latest; mutex_
  double speed_m_s_ = 0.0;                           ///< from /odom; mutex_
  double scan_stamp_s_ = 0.0;                        ///< the newest /scan's; mutex_
  std::optional<nlohmann::json> last_failure_;
  IncidentGate gate_;                 ///< guarded by mutex_
  std::optional<Request> follow_up_;  ///< the gate's follow-up; guarded by mutex_
  /// The repair of the patch in the navigator's slot until it ends; guarded by mutex_.
  std::optional<repair::RepairOutcome> pending_;
  /// The simulator's collision count (sim/collisions; none without a simulator), now and at
  /// the swap of pending_; guarded by mutex_.
  int collisions_ = 0;
  int collisions_at_swap_ = 0;
  std::thread worker_;
  StepReporter step_reporter_;  ///< used by the worker thread and its ClockHold
};

}  // namespace p2p::ros_nodes
