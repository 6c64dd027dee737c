#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>

#include <actionlib/server/simple_action_server.h>
#include <geometry_msgs/PoseStamped.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include "prompts_to_pavement/CollisionMonitorIntervention.h"
#include "prompts_to_pavement/LoadSubtree.h"
#include "prompts_to_pavement/bt/btlog.hpp"
#include "prompts_to_pavement/bt/factory.hpp"
#include "prompts_to_pavement/bt/patch_slot.hpp"
#include "prompts_to_pavement/bt/tree.hpp"
#include "prompts_to_pavement/monitor/groot_server.hpp"
#include "prompts_to_pavement/nav/navigation_settings.hpp"
#include "prompts_to_pavement/result.hpp"
#include "prompts_to_pavement/ros/ros_services.hpp"
#include "prompts_to_pavement/world/scenario.hpp"

namespace p2p::ros_nodes {

struct BtNavigatorSettings {
  std::string tree_path;          ///< ~tree (required)
  bool auto_goal = false;         ///< ~auto_goal: drive to the scenario goal at start
  double patch_timeout_s = 60.0;  ///< ~patch_timeout: sim seconds to wait for a subtree
  /// ~navigation (config/navigation.yaml): the tick rate and goal tolerance, as in process.
  nav::NavigationSettings navigation;
  /// ~btlog_dir: a folder for one .btlog per tree version (tree_1_baseline.btlog,
  /// tree_2_patch.btlog, ...); empty: none are written.
  std::string btlog_dir;
  bool groot = false;                         ///< ~groot: serve the Groot2 monitor protocol
  monitor::GrootServerSettings groot_server;  ///< ~groot_port, ~groot_publisher_port

  static BtNavigatorSettings fromParams(const ros::NodeHandle& private_nh);
};

/// What the navigator is doing; published on /bt/status.
enum class NavigatorState {
  idle,
  navigating,
  awaiting_patch,
  awaiting_server,  ///< the root failed because an action server is gone
  goal_reached,
  operator_requested,
  stopped  ///< an operator instruction's patch left the car standing: the goal is over
};

const char* toString(NavigatorState state);

/// The behavior-tree executor: loads the baseline tree with the navigation leaves over
/// RosServices and ticks it at `tick_rate_hz` of sim time in the thread that calls spin()
/// (callbacks run on an AsyncSpinner, so leaves may block on actions). Goals come from
/// /move_base_simple/goal, the `move_base` action (move_base_msgs/MoveBaseAction: feedback
/// with the car's pose, succeeded at the goal, aborted with the reason, cancel stops the
/// car) or, with ~auto_goal, the scenario; all take the same path: goals in another frame
/// than map go through tf, and goals the lane rules make unreachable are refused with the
/// reason. Each accepted goal is published latched on /bt/goal and returns every patched
/// slot to its default; so do the goal's end and, for a patch that has done its part, the
/// next root FAILURE (a patch belongs to its incident). An operator instruction's patch
/// that leaves the car standing ends the goal as STOPPED (move_base: preempted). When
/// the root returns FAILURE it stops the car, publishes /bt/failure and waits up to
/// `patch_timeout_s` for ~load_subtree, which validates and swaps a subtree into its slot
/// and resumes toward the same goal; after the timeout it raises RequestOperator. A
/// failure because an action server is gone waits for the server instead and resumes
/// when it is back. /bt/request_operator (std_msgs/String) raises RequestOperator on
/// demand. Publishes /bt/status (its second line counts the collision monitor's
/// interventions from /collision_monitor/intervention, once there is one),
/// /bt/status_marker and the latched XML now running on /bt/tree; /plan is cleared
/// whenever the navigator stops driving and when a patch takes over. Each version of the
/// tree (the baseline, each swap, each return to a slot's default) gets its own .btlog
/// in ~btlog_dir, and with ~groot the Groot2 monitor serves it under a new tree id.
class BtNavigator {
 public:
  BtNavigator(ros::NodeHandle nh, ros::NodeHandle private_nh);
  ~BtNavigator();

  /// Ticks until shutdown.
  void spin();

 private:
  void onGoal(const geometry_msgs::PoseStamped& msg);
  void onRequestOperator(const std_msgs::String& message);
  void onIntervention(const prompts_to_pavement::CollisionMonitorIntervention& intervention);
  bool onLoadSubtree(prompts_to_pavement::LoadSubtree::Request& request,
                     prompts_to_pavement::LoadSubtree::Response& response);

  /// The goal `msg` asks for, in the map frame, or why it is refused.
  p2p::Result<geometry::Pose2D, std::string> goalFrom(const geometry_msgs::PoseStamped& msg) const;
  /// Returns the goal's sequence number.
  std::uint64_t startGoal(const geometry::Pose2D& goal);
  /// Returns the patched slots (`only_done`: those whose patch has done its part) to the
  /// definition they had before their first patch (caller holds tree_mutex_).
  void restoreSlotDefaults(bool only_done);
  /// The operator instruction whose patch in the slot has just succeeded, or nullopt.
  std::optional<std::string> finishedInstruction() const;
  /// Serves the move_base action from the ticking thread, so that the action server's
  /// lock is never taken while tree_mutex_ is held.
  void serveMoveBase();
  void cancelGoal();
  void tick();
  void handleRootFailure();
  void publishFailure(const std::string& failed_node_path, const std::string& reason);
  void publishStatus();
  /// The tree has a new version (`kind`: baseline, patch, default): publishes it on
  /// /bt/tree, starts its .btlog and serves it to Groot2 (caller holds tree_mutex_).
  void treeChanged(const char* kind);
  void setState(NavigatorState state, const std::string& note);

  ros::NodeHandle nh_;
  BtNavigatorSettings settings_;
  world::Scenario scenario_;
  std::shared_ptr<RosServices> services_;
  bt::BehaviorTreeFactory factory_;  ///< must outlive tree_

  std::mutex tree_mutex_;  ///< ticks, swaps and goal changes happen one at a time
  bt::Tree tree_;
  NavigatorState state_ = NavigatorState::idle;
  std::string state_note_;
  std::optional<geometry::Pose2D> goal_;
  std::uint64_t goal_seq_ = 0;
  double patch_deadline_s_ = 0.0;
  int swap_count_ = 0;
  std::map<std::string, std::unique_ptr<bt::PatchSlot>> slots_;  ///< each slot ever patched
  bt::TreeVersions tree_versions_;           ///< the status names the current one, as its .btlog
  std::unique_ptr<bt::BtlogSeries> btlogs_;  ///< with ~btlog_dir
  std::unique_ptr<monitor::GrootServer> groot_;  ///< with ~groot
  /// The operator instruction the patch in the AgentPatch slot was made for.
  std::optional<std::string> instruction_;

  std::mutex monitor_mutex_;  ///< guards monitor_line_ (written by the spinner's threads)
  std::string monitor_line_;

  ros::Subscriber goal_sub_, operator_sub_, intervention_sub_;
  ros::Publisher failure_pub_, status_pub_, marker_pub_, tree_pub_, goal_pub_;
  ros::ServiceServer load_srv_;
  actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction> move_base_;
  std::uint64_t move_base_goal_seq_ = 0;  ///< the goal the active action goal started
  std::unique_ptr<ros::AsyncSpinner> spinner_;
};

}  // namespace p2p::ros_nodes
