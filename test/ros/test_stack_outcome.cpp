// Observes the full stack from outside, as a user would, and checks how a scenario ends.
// Parameters (private) pick the expectations, so one executable serves every .test file:
//   ~scenario             scenario file (goal and time limit)
//   ~time_limit           sim seconds, instead of the scenario's
//   ~expect               goal_reached | operator
//   ~expect_bt_failure    true: at least one /bt/failure; false: never one; unset: either
//   ~expect_swaps         exact number of hot swaps (/bt/tree messages whose AgentPatch is
//                         not the default <AlwaysSuccess/>); unset: 1 to ~max_swaps
//   ~max_swaps            upper bound on hot swaps when ~expect_swaps is unset
//   ~max_pipeline_runs    upper bound on /agents/report messages (-1: no bound)
//   ~min_pipeline_runs    lower bound on /agents/report messages
//   ~expect_verification  "decision;decision": every /agents/report carries a `verification`
//                         section whose decision is one of these, and at most 2 s of sim
//                         time pass from a failure to its report (the trigger holds the
//                         clock in lockstep while the agents and the verification work, tens
//                         of seconds of wall time); empty: unchecked
//   ~replan_instruction   published on /agents/replan once the car drives faster than
//                         ~replan_at_speed m/s; with ~expect stopped_on_shoulder the car
//                         must then stop after a swap with its right side over the edge of
//                         the lane it started in (the test scenarios run along +x)
//   ~replan_repeats       how many times the instruction is published then, back to back
//   ~vehicle              vehicle file (the car's width), for stopped_on_shoulder
//   ~fake_failures        BtFailure messages this node publishes on /bt/failure when the
//                         car first drives faster than ~replan_at_speed (only the
//                         navigator's count as failures here)
//   ~oversize_instruction_chars  an instruction of this many characters, published then
//   ~kill_nodes           "name;name": shut down (as `rosnode kill` does) at that moment too
//   ~reset_sim            true: call /sim/reset at that moment too; the scenario must still
//                         end as expected
//   ~min_moving_speed     m/s: some /moving_obstacles message must hold an obstacle at
//                         least this fast (the tracked traffic reaches the controller
//                         and the collision monitor); 0: unchecked
//   ~move_base_goal       true: the test sends the scenario's goal itself, through the
//                         move_base action (launch with auto_goal false), once the clock runs
//   ~expect_move_base     the state that goal must end in (SUCCEEDED, PREEMPTED, ABORTED),
//                         with a text that starts with ~expect_move_base_text
//   ~min_speed_at_patch_end  the car's speed (m/s) when a patch leaves the AgentPatch slot
//                         must be at least this: the patch ended with the car still moving
//   ~library_import       a p2p_patches export (JSON lines) imported into the library
//                         ~library (the trigger's ~patch_library) before the goal is sent
//                         (launch with auto_goal false and set ~move_base_goal), as a
//                         library an earlier drive left
//   ~expect_source        every /agents/report says this "source" (library | agents)
//   ~expect_reuse_ending  once the drive has ended, the library's one entry records one reuse
//                         that ended so (succeeded, collision, patch_failed, operator_called)
// In every test /clock must never go back.
//   ~refused_goals        "x,y,yaw;...": once the scenario ends as expected, each is sent
//                         through the move_base action and must be aborted with a reason
//                         while the car keeps its state
//   ~extra_goals          "x,y;x,y,frame": then each map position (heading +x) is sent in
//                         turn through the move_base action, in the map frame or expressed
//                         in `frame` (base_link only: as the car stands then), and must
//                         succeed there with feedback, without a pipeline run, with the
//                         default AgentPatch in /bt/tree
// Whatever the expectation, once it is met /plan must be empty (nothing drawn that is not
// driven), and a reached goal leaves the default AgentPatch in the slot.
#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <fstream>
#include <functional>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <actionlib/client/simple_action_client.h>
#include <gtest/gtest.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nav_msgs/Odometry.h>
#include <nav_msgs/Path.h>
#include <ros/master.h>
#include <ros/network.h>
#include <ros/ros.h>
#include <rosgraph_msgs/Clock.h>
#include <std_msgs/Int32.h>
#include <std_msgs/String.h>
#include <std_srvs/Empty.h>
#include <visualization_msgs/MarkerArray.h>
#include <xmlrpcpp/XmlRpcClient.h>
#include <nlohmann/json.hpp>

#include "param_list.hpp"
#include "prompts_to_pavement/BtFailure.h"
#include "prompts_to_pavement/MovingObstacles.h"
#include "prompts_to_pavement/library/patch_library.hpp"
#include "prompts_to_pavement/world/scenario.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace {

constexpr char kNavigator[] = "/bt_navigator";
constexpr char kDefaultPatch[] = "<AlwaysSuccess/>";

/// The body of the AgentPatch tree in a /bt/tree document, without whitespace.
std::string agentPatchOf(const std::string& xml) {
  const auto open = xml.find("<BehaviorTree ID=\"AgentPatch\"");
  if (open == std::string::npos) return "";
  const auto begin = xml.find('>', open) + 1;
  std::string body = xml.substr(begin, xml.find("</BehaviorTree>", begin) - begin);
  body.erase(std::remove_if(body.begin(), body.end(),
                            [](unsigned char c) { return std::isspace(c) != 0; }),
             body.end());
  return body;
}

/// Asks the node `name` to shut down through its XML-RPC API, as `rosnode kill` does.
/// Returns why it could not, or an empty text.
std::string killNode(const std::string& name) {
  XmlRpc::XmlRpcValue args, result, payload;
  args[0] = ros::this_node::getName();
  args[1] = name;
  if (!ros::master::execute("lookupNode", args, result, payload, true)) {
    return "the master does not know " + name;
  }
  std::string host;
  std::uint32_t port = 0;
  if (!ros::network::splitURI(static_cast<std::string>(payload), host, port)) {
    return "bad URI for " + name;
  }
  XmlRpc::XmlRpcClient client(host.c_str(), static_cast<int>(port), "/");
  XmlRpc::XmlRpcValue request, response;
  request[0] = ros::this_node::getName();
  request[1] = std::string("killed by the test");
  if (!client.execute("shutdown", request, response)) return name + " did not answer shutdown";
  return "";
}

using p2p::ros_nodes::test::splitList;

/// One goal of a test: a position (and a heading, or a frame) as the user sends it.
struct TestGoal {
  double x = 0.0;
  double y = 0.0;
  double yaw = 0.0;
  std::string frame = "map";
};

/// "x,y[,yaw or frame];..." as goals; `third` says what the optional third field is.
std::vector<TestGoal> parseGoals(const std::string& text, bool third_is_yaw) {
  std::vector<TestGoal> goals;
  for (const std::string& item : splitList(text)) {
    std::vector<std::string> fields;
    std::istringstream stream(item);
    std::string field;
    while (std::getline(stream, field, ',')) fields.push_back(field);
    if (fields.size() < 2) continue;
    TestGoal goal;
    goal.x = std::stod(fields[0]);
    goal.y = std::stod(fields[1]);
    if (fields.size() > 2 && third_is_yaw) goal.yaw = std::stod(fields[2]);
    if (fields.size() > 2 && !third_is_yaw) goal.frame = fields[2];
    goals.push_back(goal);
  }
  return goals;
}

move_base_msgs::MoveBaseGoal moveBaseGoal(const TestGoal& goal) {
  move_base_msgs::MoveBaseGoal request;
  request.target_pose.header.frame_id = goal.frame;
  request.target_pose.header.stamp = ros::Time::now();
  request.target_pose.pose.position.x = goal.x;
  request.target_pose.pose.position.y = goal.y;
  request.target_pose.pose.orientation.z = std::sin(0.5 * goal.yaw);
  request.target_pose.pose.orientation.w = std::cos(0.5 * goal.yaw);
  return request;
}

struct Observed {
  std::mutex mutex;
  std::optional<nav_msgs::Odometry> odom;
  int collisions = 0;
  int bt_failures = 0;
  int swaps = 0;
  std::string patch = kDefaultPatch;  // the AgentPatch of the latest /bt/tree
  int reports = 0;
  std::vector<std::string> verification_decisions;  // of each report ("" without the section)
  std::vector<std::string> sources;                 // of each report ("" without one)
  double last_failure_clock_s = 0.0;                // /clock when the latest failure came
  double longest_pipeline_clock_s = 0.0;  // most sim time from a failure to the report after it
  std::string status;                     // the first line of the latest /bt/status
  std::string marker_text;                // of the latest /bt/status_marker (the rviz panel)
  int tree_messages = 0;                  // /bt/tree messages: one per version of the tree
  std::optional<std::string> operator_request;
  std::size_t plan_poses = 0;                // of the latest /plan
  double fastest_moving_m_s = 0.0;           // over every /moving_obstacles message
  std::optional<double> speed_at_patch_end;  // when the slot last went back to its default
  double last_clock_s = 0.0;
  std::optional<std::pair<double, double>> clock_went_back;  // the first such step: from, to
};

class StackOutcome : public ::testing::Test {
 protected:
  void SetUp() override {
    ros::NodeHandle nh;
    subs_.push_back(nh.subscribe<nav_msgs::Odometry>("odom", 10, [this](const auto& msg) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.odom = *msg;
    }));
    subs_.push_back(nh.subscribe<std_msgs::Int32>("sim/collisions", 10, [this](const auto& msg) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.collisions = msg->data;
    }));
    using FailureEvent = ros::MessageEvent<const prompts_to_pavement::BtFailure>;
    const boost::function<void(const FailureEvent&)> on_failure = [this](const auto& event) {
      if (event.getPublisherName() != kNavigator) return;
      std::lock_guard<std::mutex> lock(seen_.mutex);
      ++seen_.bt_failures;
      seen_.last_failure_clock_s = seen_.last_clock_s;
    };
    subs_.push_back(nh.subscribe<prompts_to_pavement::BtFailure, const FailureEvent&>(
        "bt/failure", 200, on_failure));
    subs_.push_back(nh.subscribe<std_msgs::String>("bt/tree", 10, [this](const auto& msg) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      const std::string patch = agentPatchOf(msg->data);
      if (patch == kDefaultPatch && seen_.patch != kDefaultPatch && seen_.odom) {
        seen_.speed_at_patch_end = seen_.odom->twist.twist.linear.x;
      }
      seen_.patch = patch;
      ++seen_.tree_messages;
      if (seen_.patch != kDefaultPatch) ++seen_.swaps;
    }));
    subs_.push_back(nh.subscribe<std_msgs::String>("agents/report", 10, [this](const auto& msg) {
      const auto report = nlohmann::json::parse(msg->data, nullptr, /*allow_exceptions=*/false);
      std::lock_guard<std::mutex> lock(seen_.mutex);
      ++seen_.reports;
      seen_.verification_decisions.push_back(
          report.is_object() && report.contains("verification")
              ? report["verification"].value("decision", std::string("(no decision)"))
              : std::string());
      seen_.sources.push_back(report.is_object() ? report.value("source", std::string())
                                                 : std::string());
      if (seen_.bt_failures > 0) {
        seen_.longest_pipeline_clock_s = std::max(seen_.longest_pipeline_clock_s,
                                                  seen_.last_clock_s - seen_.last_failure_clock_s);
      }
    }));
    subs_.push_back(nh.subscribe<std_msgs::String>("bt/status", 10, [this](const auto& msg) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.status = msg->data.substr(0, msg->data.find('\n'));
    }));
    subs_.push_back(nh.subscribe<visualization_msgs::MarkerArray>(
        "bt/status_marker", 10, [this](const auto& msg) {
          std::lock_guard<std::mutex> lock(seen_.mutex);
          if (!msg->markers.empty()) seen_.marker_text = msg->markers.front().text;
        }));
    subs_.push_back(nh.subscribe<std_msgs::String>("operator_request", 10, [this](const auto& msg) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.operator_request = msg->data;
    }));
    // One subscription's callbacks run one at a time, in order.
    subs_.push_back(nh.subscribe<rosgraph_msgs::Clock>("/clock", 100, [this](const auto& msg) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      const double now_s = msg->clock.toSec();
      if (now_s < seen_.last_clock_s && !seen_.clock_went_back) {
        seen_.clock_went_back = std::make_pair(seen_.last_clock_s, now_s);
      }
      seen_.last_clock_s = now_s;
    }));
    subs_.push_back(nh.subscribe<nav_msgs::Path>("plan", 10, [this](const auto& msg) {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      seen_.plan_poses = msg->poses.size();
    }));
    subs_.push_back(nh.subscribe<prompts_to_pavement::MovingObstacles>(
        "moving_obstacles", 10, [this](const auto& msg) {
          std::lock_guard<std::mutex> lock(seen_.mutex);
          for (const auto& obstacle : msg->obstacles) {
            seen_.fastest_moving_m_s =
                std::max(seen_.fastest_moving_m_s, std::hypot(obstacle.vx, obstacle.vy));
          }
        }));
    replan_pub_ = nh.advertise<std_msgs::String>("agents/replan", 200);
    failure_pub_ = nh.advertise<prompts_to_pavement::BtFailure>("bt/failure", 200);
    spinner_.start();
  }

  // The callbacks write seen_: none may run once the fixture's members are destroyed.
  void TearDown() override {
    spinner_.stop();
    subs_.clear();
  }

  /// Waits until `done` (called with seen_.mutex held) holds or `sim_s` of sim time pass.
  void waitUntil(const std::function<bool()>& done, double sim_s) {
    const ros::Time deadline = ros::Time::now() + ros::Duration(sim_s);
    while (ros::ok() && ros::Time::now() < deadline) {
      {
        std::lock_guard<std::mutex> lock(seen_.mutex);
        if (done()) return;
      }
      ros::WallDuration(0.05).sleep();
    }
  }

  ros::AsyncSpinner spinner_{2};
  std::vector<ros::Subscriber> subs_;
  ros::Publisher replan_pub_, failure_pub_;
  Observed seen_;
};

/// What a .test file expects, from the test node's private parameters (listed above).
struct Expectations {
  std::string expect;
  bool check_bt_failure = false;
  bool expect_bt_failure = false;
  std::vector<std::string> kill_nodes;
  bool exact_swaps = false;
  int expect_swaps = 0;
  int max_swaps = 1;
  int replan_repeats = 1;
  int max_runs = -1;
  int min_runs = 0;
  std::string instruction;
  double replan_at_speed = 3.0;
  int fake_failures = 0;
  int oversize_chars = 0;
  bool reset_sim = false;
  double min_moving_speed = 0.0;
  std::vector<std::string> expect_verification;
  std::vector<TestGoal> refused_goals;
  std::vector<TestGoal> extra_goals;
  bool move_base_goal = false;
  std::string expect_move_base;
  std::string expect_move_base_text;
  double min_speed_at_patch_end = -1.0;
  std::string library_import;
  std::string library;
  std::string expect_source;
  std::string expect_reuse_ending;
  double limit_s = 0.0;
  /// Where a pulled-over car's centre must end: right of the start lane's edge by more than
  /// half the car's width (stopped_on_shoulder only).
  double shoulder_line_y = -1e9;

  /// Adds a gtest failure for a parameter it cannot use.
  static Expectations read(const ros::NodeHandle& private_nh,
                           const p2p::world::Scenario& scenario) {
    Expectations want;
    want.expect = private_nh.param<std::string>("expect", "goal_reached");
    want.check_bt_failure = private_nh.hasParam("expect_bt_failure");
    want.expect_bt_failure = private_nh.param("expect_bt_failure", false);
    want.kill_nodes = splitList(private_nh.param<std::string>("kill_nodes", ""));
    want.exact_swaps = private_nh.hasParam("expect_swaps");
    want.expect_swaps = private_nh.param("expect_swaps", 0);
    want.max_swaps = private_nh.param("max_swaps", 1);
    want.replan_repeats = private_nh.param("replan_repeats", 1);
    want.max_runs = private_nh.param("max_pipeline_runs", -1);
    want.min_runs = private_nh.param("min_pipeline_runs", 0);
    want.instruction = private_nh.param<std::string>("replan_instruction", "");
    want.replan_at_speed = private_nh.param("replan_at_speed", 3.0);
    want.fake_failures = private_nh.param("fake_failures", 0);
    want.oversize_chars = private_nh.param("oversize_instruction_chars", 0);
    want.reset_sim = private_nh.param("reset_sim", false);
    want.min_moving_speed = private_nh.param("min_moving_speed", 0.0);
    want.expect_verification = splitList(private_nh.param<std::string>("expect_verification", ""));
    want.refused_goals =
        parseGoals(private_nh.param<std::string>("refused_goals", ""), /*third_is_yaw=*/true);
    want.extra_goals =
        parseGoals(private_nh.param<std::string>("extra_goals", ""), /*third_is_yaw=*/false);
    want.move_base_goal = private_nh.param("move_base_goal", false);
    want.expect_move_base = private_nh.param<std::string>("expect_move_base", "");
    want.expect_move_base_text = private_nh.param<std::string>("expect_move_base_text", "");
    want.min_speed_at_patch_end = private_nh.param("min_speed_at_patch_end", -1.0);
    want.library_import = private_nh.param<std::string>("library_import", "");
    want.library = private_nh.param<std::string>("library", "");
    want.expect_source = private_nh.param<std::string>("expect_source", "");
    want.expect_reuse_ending = private_nh.param<std::string>("expect_reuse_ending", "");
    if (!want.expect_reuse_ending.empty() && want.library.empty()) {
      ADD_FAILURE() << "~expect_reuse_ending needs ~library";
    }
    if (!want.library_import.empty() && (want.library.empty() || !want.move_base_goal)) {
      ADD_FAILURE() << "~library_import needs ~library and ~move_base_goal (the import must come "
                       "before the drive)";
    }
    want.limit_s = private_nh.param("time_limit", scenario.time_limit_s);
    if (want.expect == "stopped_on_shoulder") {
      std::string vehicle_path;
      if (!private_nh.getParam("vehicle", vehicle_path)) {
        ADD_FAILURE() << "~vehicle is required with expect stopped_on_shoulder";
        return want;
      }
      const auto vehicle = p2p::world::loadVehicleParams(vehicle_path);
      const auto lane = scenario.road.laneAt({scenario.ego.x, scenario.ego.y});
      if (!vehicle.ok() || !lane) {
        ADD_FAILURE() << "no vehicle or no start lane: "
                      << (vehicle.ok() ? "the car starts in no lane" : vehicle.error());
        return want;
      }
      want.shoulder_line_y = lane->lane->rightEdge() + 0.5 * vehicle->width_m;
    }
    return want;
  }
};

using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;

/// How the drive ended: whether it met the expectation, and what happened on the way.
struct DriveEnding {
  bool finished = false;
  bool was_reset = false;
  std::vector<std::string> kill_errors;
  double start_s = 0.0;
};

class StackOutcomeRun : public StackOutcome {
 protected:
  /// Drives until the expectation is met, the run ends otherwise or the time limit passes,
  /// acting at the moment the car first drives faster than ~replan_at_speed.
  DriveEnding drive(const Expectations& want, const p2p::world::Scenario& scenario,
                    MoveBaseClient& move_base) {
    DriveEnding ending;
    while (ros::ok() && ros::Time::now().isZero()) ros::WallDuration(0.05).sleep();
    if (want.move_base_goal) {
      if (!move_base.waitForServer(ros::Duration(30.0))) {
        ADD_FAILURE() << "no move_base action server within 30 s";
        return ending;
      }
      move_base.sendGoal(moveBaseGoal({scenario.goal.x, scenario.goal.y, scenario.goal.yaw}));
    }
    ending.start_s = ros::Time::now().toSec();
    bool instructed = false;
    bool reset_now = false;
    while (ros::ok() && ros::Time::now().toSec() - ending.start_s < want.limit_s) {
      {
        std::lock_guard<std::mutex> lock(seen_.mutex);
        if (!instructed && seen_.odom && seen_.odom->twist.twist.linear.x > want.replan_at_speed) {
          std_msgs::String msg;
          msg.data = want.instruction;
          for (int i = 0; !want.instruction.empty() && i < want.replan_repeats; ++i) {
            replan_pub_.publish(msg);
          }
          if (want.oversize_chars > 0) {
            msg.data = std::string(static_cast<std::size_t>(want.oversize_chars), 'x');
            replan_pub_.publish(msg);
          }
          prompts_to_pavement::BtFailure fake;
          fake.header.stamp = ros::Time::now();
          fake.failed_node_path = "NavigateToPose/FollowPath";
          fake.reason = "blocked: an obstacle on the path";
          fake.goal.x = scenario.goal.x;
          fake.goal.y = scenario.goal.y;
          fake.pose.x = seen_.odom->pose.pose.position.x;
          fake.pose.y = seen_.odom->pose.pose.position.y;
          for (int i = 0; i < want.fake_failures; ++i) failure_pub_.publish(fake);
          for (const std::string& node : want.kill_nodes) {
            ending.kill_errors.push_back(killNode(node));
          }
          instructed = true;
          reset_now = want.reset_sim;
        }
        const bool stopped = seen_.odom && std::abs(seen_.odom->twist.twist.linear.x) < 0.05;
        if (want.expect == "goal_reached" && seen_.status.rfind("GOAL REACHED", 0) == 0) {
          ending.finished = true;
        }
        if (want.expect == "operator" && seen_.operator_request && stopped) ending.finished = true;
        if (want.expect == "stopped_on_shoulder" && instructed && seen_.swaps >= 1 && stopped &&
            seen_.status.rfind("STOPPED", 0) == 0 && seen_.odom &&
            seen_.odom->pose.pose.position.y < want.shoulder_line_y) {
          ending.finished = true;
        }
      }
      if (ending.finished) break;
      if (reset_now) {
        // Outside the lock: the clock's callback shares the spinner with ours.
        reset_now = false;
        std_srvs::Empty reset;
        ending.was_reset = ros::service::call("sim/reset", reset);
      }
      {
        // An operator request or a reached goal ends every other expectation early (and
        // fails it below).
        std::lock_guard<std::mutex> lock(seen_.mutex);
        if (want.expect != "operator" && seen_.operator_request) break;
        if (want.expect != "goal_reached" && seen_.status.rfind("GOAL REACHED", 0) == 0) break;
      }
      ros::WallDuration(0.05).sleep();
    }
    // Let late messages (a swap, a collision) arrive before judging.
    ros::WallDuration(1.0).sleep();
    if (ending.finished) {
      // The navigator publishes these before its status says so, on other connections; they
      // may arrive a little later on a loaded machine.
      waitUntil([&] { return seen_.plan_poses == 0; }, 5.0);
      if (want.expect == "goal_reached")
        waitUntil([&] { return seen_.patch == kDefaultPatch; }, 5.0);
    }
    if (ending.finished && want.expect == "stopped_on_shoulder") {
      // A clean stop stays one: no failure, no operator, no motion a while later.
      ros::Duration(5.0).sleep();
      std::lock_guard<std::mutex> lock(seen_.mutex);
      EXPECT_EQ(seen_.status.rfind("STOPPED (operator instruction done: ", 0), 0u) << seen_.status;
      EXPECT_LT(std::abs(seen_.odom->twist.twist.linear.x), 0.05);
      EXPECT_LT(seen_.odom->pose.pose.position.y, want.shoulder_line_y);
    }
    if (want.reset_sim) {
      EXPECT_TRUE(ending.was_reset) << "/sim/reset was not called or failed";
    }
    if (want.move_base_goal && ending.finished) {
      // The navigator ends the action goal in its next tick after the status it publishes.
      if (!move_base.waitForResult(ros::Duration(5.0))) {
        ADD_FAILURE() << "the move_base goal never ended";
        return ending;
      }
      EXPECT_EQ(move_base.getState().toString(), want.expect_move_base)
          << move_base.getState().getText();
      EXPECT_EQ(move_base.getState().getText().rfind(want.expect_move_base_text, 0), 0u)
          << move_base.getState().getText();
    }
    {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      EXPECT_FALSE(seen_.clock_went_back.has_value())
          << "/clock went back from " << seen_.clock_went_back->first << " s to "
          << seen_.clock_went_back->second << " s";
    }

    return ending;
  }

  /// How the run ended: the expectation met, no collision, swaps, pipeline runs, the
  /// verification's decisions, the operator. Keeps the counts later goals must not change.
  /// The library's one entry records one reuse that ended as expected. The trigger records it
  /// when it hears the goal reached, after the move_base result: it is waited for.
  void checkReuseEnding(const Expectations& want) {
    p2p::library::PatchLibrary::Opened opened = p2p::library::PatchLibrary::open(want.library);
    ASSERT_TRUE(opened.library) << opened.warning;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    std::vector<p2p::library::Entry> entries;
    while (std::chrono::steady_clock::now() < deadline) {
      const auto listed = opened.library->list();
      ASSERT_TRUE(listed.ok()) << listed.error();
      entries = listed.value();
      if (entries.size() == 1 && entries[0].reuses > 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    ASSERT_EQ(entries.size(), 1u);
    const auto entry = opened.library->get(entries[0].id);
    ASSERT_TRUE(entry.ok()) << entry.error();
    EXPECT_EQ(entry.value().reuses, 1);
    ASSERT_EQ(entry.value().history.size(), 1u);
    EXPECT_EQ(entry.value().history[0].ending, want.expect_reuse_ending)
        << entry.value().history[0].detail;
  }

  void checkEnding(const Expectations& want, const p2p::world::Scenario& scenario,
                   const DriveEnding& ending) {
    {
      std::lock_guard<std::mutex> lock(seen_.mutex);
      ASSERT_TRUE(seen_.odom.has_value());
      const auto& position = seen_.odom->pose.pose.position;
      ROS_INFO("ended after %.1f s of sim time with the car at (%.2f, %.2f); last status: %s",
               ros::Time::now().toSec() - ending.start_s, position.x, position.y,
               seen_.status.c_str());
      EXPECT_TRUE(ending.finished)
          << "did not end as '" << want.expect << "' within " << want.limit_s
          << " s of sim time; last status: " << seen_.status << "; car at (" << position.x << ", "
          << position.y << ")";
      EXPECT_EQ(seen_.collisions, 0);
      EXPECT_GE(seen_.fastest_moving_m_s, want.min_moving_speed) << "fastest on /moving_obstacles";
      if (want.expect == "goal_reached") {
        EXPECT_LE(std::hypot(position.x - scenario.goal.x, position.y - scenario.goal.y), 1.0);
      }
      if (want.check_bt_failure && want.expect_bt_failure) {
        EXPECT_GE(seen_.bt_failures, 1);
      } else if (want.check_bt_failure) {
        EXPECT_EQ(seen_.bt_failures, 0);
      }
      EXPECT_EQ(ending.kill_errors.size(), want.kill_nodes.size()) << "the car never drove";
      for (const std::string& error : ending.kill_errors) EXPECT_EQ(error, "");
      if (want.exact_swaps) {
        EXPECT_EQ(seen_.swaps, want.expect_swaps);
      } else {
        EXPECT_GE(seen_.swaps, 1);
        EXPECT_LE(seen_.swaps, want.max_swaps);
      }
      // The status and the rviz panel name the tree's version as its .btlog does: one
      // version per /bt/tree message, the baseline first.
      const std::string kind = seen_.tree_messages == 1       ? "baseline"
                               : seen_.patch == kDefaultPatch ? "default"
                                                              : "patch";
      const std::string version = "[tree_" + std::to_string(seen_.tree_messages) + "_" + kind + "]";
      EXPECT_NE(seen_.status.find(version), std::string::npos) << seen_.status;
      EXPECT_NE(seen_.marker_text.find(version), std::string::npos) << seen_.marker_text;
      EXPECT_GE(seen_.reports, want.min_runs);
      if (want.max_runs >= 0) {
        EXPECT_LE(seen_.reports, want.max_runs);
      }
      if (!want.expect_verification.empty()) {
        EXPECT_GE(seen_.verification_decisions.size(), 1u) << "no /agents/report";
        for (const std::string& decision : seen_.verification_decisions) {
          EXPECT_NE(
              std::find(want.expect_verification.begin(), want.expect_verification.end(), decision),
              want.expect_verification.end())
              << "verification decision '" << decision << "'";
        }
        // The trigger starts holding the clock a few steps after the failure, by wall time.
        EXPECT_LE(seen_.longest_pipeline_clock_s, 2.0)
            << "sim time ran on while the agents and the verification worked";
      }
      if (!want.expect_source.empty()) {
        EXPECT_GE(seen_.sources.size(), 1u) << "no /agents/report";
        for (const std::string& source : seen_.sources) {
          EXPECT_EQ(source, want.expect_source);
        }
      }
      EXPECT_EQ(seen_.operator_request.has_value(), want.expect == "operator");
      if (ending.finished) {
        EXPECT_EQ(seen_.plan_poses, 0u) << "a plan is still drawn once driving ended";
      }
      if (ending.finished && want.expect == "goal_reached") {
        EXPECT_EQ(seen_.patch, kDefaultPatch) << "a patch stayed in the slot after its goal";
      }
      if (want.min_speed_at_patch_end >= 0.0) {
        ASSERT_TRUE(seen_.speed_at_patch_end.has_value()) << "no patch left the slot";
        EXPECT_GE(*seen_.speed_at_patch_end, want.min_speed_at_patch_end);
      }
      reports_before_ = seen_.reports;
      swaps_before_ = seen_.swaps;
      failures_before_ = seen_.bt_failures;
    }
  }

  /// Once the run ended as expected: refused goals keep the car's state, later goals on an
  /// empty road are reached with no agents and the default patch.
  void checkLaterGoals(const Expectations& want, MoveBaseClient& move_base) {
    ASSERT_TRUE(move_base.waitForServer(ros::Duration(30.0)));
    // Goals the lane rules make unreachable: refused with the reason, the car keeps its state.
    for (const TestGoal& refused : want.refused_goals) {
      std::string status_before;
      {
        std::lock_guard<std::mutex> lock(seen_.mutex);
        status_before = seen_.status.substr(0, seen_.status.find(' '));
      }
      move_base.sendGoal(moveBaseGoal(refused));
      ASSERT_TRUE(move_base.waitForResult(ros::Duration(30.0)));
      EXPECT_EQ(move_base.getState(), actionlib::SimpleClientGoalState::ABORTED)
          << "(" << refused.x << ", " << refused.y << ", yaw " << refused.yaw << ")";
      const std::string reason = move_base.getState().getText();
      EXPECT_TRUE(reason.find("lane rules") != std::string::npos ||
                  reason.find("faces backwards") != std::string::npos)
          << reason;
      std::lock_guard<std::mutex> lock(seen_.mutex);
      EXPECT_EQ(seen_.status.rfind(status_before, 0), 0u) << seen_.status;
    }

    // Later goals on an empty road: no patch left in the slot, no agents.
    for (const TestGoal& extra : want.extra_goals) {
      // The map target (x, y, heading along +x), sent as given or expressed in base_link as
      // the car stands, so that the navigator must transform it through tf.
      const double x = extra.x;
      const double y = extra.y;
      TestGoal sent = extra;
      if (extra.frame == "base_link") {
        std::lock_guard<std::mutex> lock(seen_.mutex);
        const auto& car = seen_.odom->pose.pose;
        const double yaw = 2.0 * std::atan2(car.orientation.z, car.orientation.w);
        const double dx = x - car.position.x;
        const double dy = y - car.position.y;
        sent.x = dx * std::cos(yaw) + dy * std::sin(yaw);
        sent.y = -dx * std::sin(yaw) + dy * std::cos(yaw);
        sent.yaw = -yaw;
      } else {
        ASSERT_EQ(extra.frame, "map") << "only map and base_link goals are checked here";
      }
      std::atomic<int> feedbacks{0};
      move_base.sendGoal(moveBaseGoal(sent), {}, {}, [&feedbacks](const auto&) { ++feedbacks; });
      ASSERT_TRUE(move_base.waitForResult(ros::Duration(want.limit_s)))
          << "no move_base result for (" << x << ", " << y << ") within " << want.limit_s << " s";
      EXPECT_EQ(move_base.getState(), actionlib::SimpleClientGoalState::SUCCEEDED)
          << move_base.getState().getText();
      EXPECT_GT(feedbacks, 0);
      std::lock_guard<std::mutex> goal_lock(seen_.mutex);
      EXPECT_EQ(seen_.patch, kDefaultPatch);
      const auto& at = seen_.odom->pose.pose.position;
      EXPECT_LE(std::hypot(at.x - x, at.y - y), 1.0) << "car at (" << at.x << ", " << at.y << ")";
    }
    std::lock_guard<std::mutex> end_lock(seen_.mutex);
    EXPECT_EQ(seen_.reports, reports_before_);
    EXPECT_EQ(seen_.swaps, swaps_before_);
    EXPECT_EQ(seen_.bt_failures, failures_before_);
    EXPECT_EQ(seen_.collisions, 0);
    EXPECT_FALSE(seen_.operator_request.has_value());
  }

  /// The counts at the run's end, which later goals must leave as they are.
  int reports_before_ = 0;
  int swaps_before_ = 0;
  int failures_before_ = 0;
};

TEST_F(StackOutcomeRun, EndsAsTheScenarioExpects) {
  ros::NodeHandle private_nh("~");
  std::string scenario_path;
  ASSERT_TRUE(private_nh.getParam("scenario", scenario_path));
  const auto scenario = p2p::world::loadScenario(scenario_path);
  ASSERT_TRUE(scenario.ok()) << scenario.error();
  const Expectations want = Expectations::read(private_nh, scenario.value());
  ASSERT_FALSE(HasFailure());
  if (!want.library_import.empty()) {
    std::ifstream lines(want.library_import);
    ASSERT_TRUE(lines) << "cannot read " << want.library_import;
    p2p::library::PatchLibrary::Opened opened = p2p::library::PatchLibrary::open(want.library);
    ASSERT_TRUE(opened.library) << opened.warning;
    const auto imported = opened.library->importJsonLines(lines);
    ASSERT_TRUE(imported.ok()) << want.library_import << ": " << imported.error();
    ASSERT_GE(imported.value(), 1);
  }
  MoveBaseClient move_base("move_base", true);
  const DriveEnding ending = drive(want, scenario.value(), move_base);
  if (HasFatalFailure()) return;
  checkEnding(want, scenario.value(), ending);
  if (HasFatalFailure()) return;
  if (!want.expect_reuse_ending.empty()) checkReuseEnding(want);
  if ((want.extra_goals.empty() && want.refused_goals.empty()) || !ending.finished) return;
  checkLaterGoals(want, move_base);
}

}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ros::init(argc, argv, "test_stack_outcome");
  return RUN_ALL_TESTS();
}
