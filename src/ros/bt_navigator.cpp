#include "prompts_to_pavement/ros/bt_navigator.hpp"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>
#include <stdexcept>

#include <tinyxml2.h>
#include <visualization_msgs/MarkerArray.h>
#include <nlohmann/json.hpp>

#include "prompts_to_pavement/BtFailure.h"
#include "prompts_to_pavement/bt/node.hpp"
#include "prompts_to_pavement/nav/port_types.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/nav/services_clock.hpp"
#include "prompts_to_pavement/ros/convert.hpp"
#include "prompts_to_pavement/ros/lockstep.hpp"
#include "prompts_to_pavement/ros/node_support.hpp"
#include "prompts_to_pavement/ros/trigger_policy.hpp"

namespace p2p::ros_nodes {

namespace {

/// The slot of the baseline tree that generated subtrees replace.
constexpr char kDefaultSlot[] = "AgentPatch";

/// The node that holds the tree once an operator instruction's patch has succeeded.
constexpr char kInstructionDoneNode[] = "InstructionDone";
/// Below this speed (m/s) the car stands: an instruction's patch that ends so ends the goal.
constexpr double kStandingSpeed_m_s = 0.1;

/// The patch `xml` for `slot` with a hold after it: <Sequence name="OperatorInstruction">
/// the patch's root, then a KeepRunningUntilFailure (named kInstructionDoneNode) that stays
/// RUNNING. So the tree never goes on toward the goal in the tick the instruction is done,
/// and the navigator decides what comes next. nullopt when the document has no single
/// tree to wrap (the swap then reports what is wrong with it).
std::optional<std::string> withInstructionHold(const std::string& xml, const std::string& slot) {
  tinyxml2::XMLDocument document;
  if (document.Parse(xml.c_str()) != tinyxml2::XML_SUCCESS || !document.RootElement()) {
    return std::nullopt;
  }
  tinyxml2::XMLElement* root = document.RootElement();
  tinyxml2::XMLElement* tree = nullptr;
  if (std::string(root->Name()) == "BehaviorTree") {
    tree = root;
  } else {
    const char* main_id = root->Attribute("main_tree_to_execute");
    int trees = 0;
    tinyxml2::XMLElement* only = nullptr;
    for (tinyxml2::XMLElement* candidate = root->FirstChildElement("BehaviorTree"); candidate;
         candidate = candidate->NextSiblingElement("BehaviorTree")) {
      const char* id = candidate->Attribute("ID");
      if (id && (slot == id || (main_id && std::string(main_id) == id))) tree = candidate;
      only = candidate;
      ++trees;
    }
    if (!tree && trees == 1) tree = only;
  }
  if (!tree || !tree->FirstChildElement() ||
      tree->FirstChildElement() != tree->LastChildElement()) {
    return std::nullopt;
  }
  tinyxml2::XMLElement* body = tree->FirstChildElement();
  tinyxml2::XMLElement* sequence = document.NewElement("Sequence");
  sequence->SetAttribute("name", "OperatorInstruction");
  sequence->InsertEndChild(body->DeepClone(&document));
  tinyxml2::XMLElement* hold = document.NewElement("KeepRunningUntilFailure");
  hold->SetAttribute("name", kInstructionDoneNode);
  hold->InsertEndChild(document.NewElement("AlwaysSuccess"));
  sequence->InsertEndChild(hold);
  tree->DeleteChild(body);
  tree->InsertEndChild(sequence);
  tree->SetAttribute("ID", slot.c_str());
  tinyxml2::XMLPrinter printer;
  document.Accept(&printer);
  return std::string(printer.CStr());
}

}  // namespace

const char* toString(NavigatorState state) {
  switch (state) {
    case NavigatorState::idle:
      return "IDLE";
    case NavigatorState::navigating:
      return "NAVIGATING";
    case NavigatorState::awaiting_patch:
      return "FAILED: awaiting patch";
    case NavigatorState::awaiting_server:
      return "FAILED: awaiting server";
    case NavigatorState::goal_reached:
      return kGoalReachedStatus;
    case NavigatorState::operator_requested:
      return "OPERATOR REQUESTED";
    case NavigatorState::stopped:
      return "STOPPED";
  }
  return "UNKNOWN";
}

BtNavigatorSettings BtNavigatorSettings::fromParams(const ros::NodeHandle& private_nh) {
  BtNavigatorSettings settings;
  settings.tree_path = requiredParam(private_nh, "tree");
  private_nh.param("auto_goal", settings.auto_goal, settings.auto_goal);
  private_nh.param("patch_timeout", settings.patch_timeout_s, settings.patch_timeout_s);
  settings.navigation = loadNavigationParam(private_nh);
  private_nh.param("btlog_dir", settings.btlog_dir, settings.btlog_dir);
  private_nh.param("groot", settings.groot, settings.groot);
  private_nh.param("groot_port", settings.groot_server.request_port,
                   settings.groot_server.request_port);
  private_nh.param("groot_publisher_port", settings.groot_server.publisher_port,
                   settings.groot_server.publisher_port);
  return settings;
}

BtNavigator::BtNavigator(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh),
      settings_(BtNavigatorSettings::fromParams(private_nh)),
      scenario_(loadScenarioParam(private_nh)),
      move_base_(nh, "move_base", /*auto_start=*/false) {
  RosServicesSettings services_settings;
  services_settings.lockstep = lockstepEnabled();
  services_settings.perception = loadPerceptionParam(private_nh);
  services_settings.drive_check_period_s = 1.0 / settings_.navigation.tick_rate_hz;
  services_ = std::make_shared<RosServices>(nh_, scenario_, loadVehicleParam(private_nh),
                                            services_settings);
  factory_.setClock(std::make_shared<nav::ServicesClock>(*services_));
  nav::registerNodes(factory_, services_);
  auto tree = factory_.createTreeFromFile(settings_.tree_path, bt::Blackboard::create());
  if (!tree) {
    throw std::runtime_error(settings_.tree_path + ": the tree does not load:\n" +
                             tree.errorText());
  }
  tree_ = std::move(tree).value();

  failure_pub_ = nh_.advertise<prompts_to_pavement::BtFailure>("bt/failure", 5);
  status_pub_ = nh_.advertise<std_msgs::String>("bt/status", 5);
  marker_pub_ = nh_.advertise<visualization_msgs::MarkerArray>("bt/status_marker", 2);
  tree_pub_ = nh_.advertise<std_msgs::String>("bt/tree", 1, /*latch=*/true);
  goal_pub_ = nh_.advertise<geometry_msgs::PoseStamped>("bt/goal", 1, /*latch=*/true);
  goal_sub_ = nh_.subscribe("move_base_simple/goal", 1, &BtNavigator::onGoal, this);
  operator_sub_ = nh_.subscribe("bt/request_operator", 1, &BtNavigator::onRequestOperator, this);
  intervention_sub_ =
      nh_.subscribe("collision_monitor/intervention", 5, &BtNavigator::onIntervention, this);
  load_srv_ = private_nh.advertiseService("load_subtree", &BtNavigator::onLoadSubtree, this);
  // What the launch asks for and cannot have is a configuration error, as a bad tree is.
  if (!settings_.btlog_dir.empty()) {
    std::error_code error;
    std::filesystem::create_directories(settings_.btlog_dir, error);
    if (error) {
      throw std::runtime_error("bt_navigator: cannot create ~btlog_dir " + settings_.btlog_dir +
                               ": " + error.message());
    }
    btlogs_ = std::make_unique<bt::BtlogSeries>(tree_, settings_.btlog_dir);
  }
  if (settings_.groot) {
    auto server = monitor::GrootServer::start(tree_, tree_mutex_, settings_.groot_server);
    if (!server) throw std::runtime_error("bt_navigator: no Groot2 monitor: " + server.error());
    groot_ = std::move(server).value();
    ROS_INFO("bt_navigator: Groot2 monitor on ports %d (requests) and %d (publisher)",
             groot_->requestPort(), groot_->publisherPort());
  }
  treeChanged("baseline");

  spinner_ = std::make_unique<ros::AsyncSpinner>(2);
  spinner_->start();
  move_base_.start();
  ROS_INFO("bt_navigator: tree %s loaded (%zu nodes)", settings_.tree_path.c_str(),
           tree_.nodeCount());
}

BtNavigator::~BtNavigator() {
  spinner_->stop();
  std::lock_guard<std::mutex> lock(tree_mutex_);
  tree_.haltTree();
}

void BtNavigator::spin() {
  if (!services_->waitForServers()) {
    ROS_ERROR(
        "bt_navigator: compute_path_to_pose / follow_path servers are not up; "
        "start planner_server and controller_server");
  }
  while (ros::ok() && ros::Time::now().isZero()) ros::WallDuration(0.05).sleep();
  if (settings_.auto_goal) startGoal(scenario_.goal);
  // With /lockstep the sim holds each tick's sim time until the tick (its plans, the first
  // command of each follow_path goal, its stops) is done.
  LockstepCycle cycle(nh_, settings_.navigation.tick_rate_hz);
  ROS_INFO("bt_navigator: ticking at %.0f Hz of sim time%s", settings_.navigation.tick_rate_hz,
           cycle.lockstep() ? " in lockstep with the sim" : "");
  // The first tick after the sim's next step: in lockstep the sim holds its first step until
  // this report, and only a step sends the car's state (to every node subscribed by now).
  cycle.start(ros::Time::now() + ros::Duration(0, 1));
  while (cycle.wait()) {
    if (cycle.lockstep()) services_->awaitState(ros::Time::now());
    serveMoveBase();
    tick();
    publishStatus();
    cycle.commanded(services_->lastCommandStamp());
    cycle.done();
  }
}

p2p::Result<geometry::Pose2D, std::string> BtNavigator::goalFrom(
    const geometry_msgs::PoseStamped& msg) const {
  const std::string& frame = msg.header.frame_id;
  if (frame.empty() || frame == kMapFrame) {
    return goalFromMsg(msg, scenario_.road, world::egoLaneDirection(scenario_));
  }
  geometry_msgs::TransformStamped map_from_frame;
  try {
    // The latest transform: a goal is where the frame is now (a goal ahead of base_link is
    // ahead of the car as it stands).
    map_from_frame = services_->tfBuffer().lookupTransform(kMapFrame, frame, ros::Time(0));
  } catch (const tf2::TransformException& error) {
    return "goal frame '" + frame + "' has no transform to '" + kMapFrame +
           "' (tf: " + error.what() + ")";
  }
  return goalFromMsg(transformPose(map_from_frame, msg), scenario_.road,
                     world::egoLaneDirection(scenario_));
}

void BtNavigator::onGoal(const geometry_msgs::PoseStamped& msg) {
  const auto goal = goalFrom(msg);
  if (!goal) {
    ROS_ERROR("bt_navigator: goal ignored, the car keeps its current task: %s",
              goal.error().c_str());
    return;
  }
  startGoal(goal.value());
}

std::uint64_t BtNavigator::startGoal(const geometry::Pose2D& goal) {
  std::lock_guard<std::mutex> lock(tree_mutex_);
  tree_.haltTree();
  // A patch was made for the incident of the previous goal.
  restoreSlotDefaults(/*only_done=*/false);
  goal_ = goal;
  tree_.rootBlackboard()->set<geometry::Pose2D>("goal", goal);
  services_->setGoal(goal);
  services_->clearOperatorRequest();
  setState(NavigatorState::navigating, "");
  goal_pub_.publish(toPoseStamped(goal, ros::Time::now()));
  ROS_INFO("bt_navigator: new goal (%.2f, %.2f, %.2f)", goal.x, goal.y, goal.yaw);
  return ++goal_seq_;
}

void BtNavigator::restoreSlotDefaults(bool only_done) {
  bool restored_any = false;
  for (auto& [id, slot] : slots_) {
    if (!slot->patched() || (only_done && !slot->done())) continue;
    const bt::Result<bool> restored = slot->restoreDefault();
    if (!restored) {
      ROS_ERROR("bt_navigator: the default of slot %s does not load again:\n%s", id.c_str(),
                restored.errorText().c_str());
      continue;
    }
    ROS_INFO("bt_navigator: slot %s back to its default", id.c_str());
    if (id == kDefaultSlot) instruction_.reset();
    restored_any = true;
  }
  if (restored_any) treeChanged("default");
}

std::optional<std::string> BtNavigator::finishedInstruction() const {
  if (!instruction_) return std::nullopt;
  bool holding = false;
  tree_.forEachNode([&](const bt::TreeNode& node) {
    holding = holding ||
              (node.name() == kInstructionDoneNode && node.status() == bt::NodeStatus::RUNNING);
  });
  if (!holding) return std::nullopt;
  return instruction_;
}

void BtNavigator::serveMoveBase() {
  move_base_msgs::MoveBaseResult result;
  if (move_base_.isNewGoalAvailable()) {
    // Accepting preempts the action goal before it; the new one takes the topic's path.
    const auto request = move_base_.acceptNewGoal();
    const auto goal = goalFrom(request->target_pose);
    if (!goal) {
      ROS_ERROR("bt_navigator: move_base goal aborted, the car keeps its current task: %s",
                goal.error().c_str());
      move_base_.setAborted(result, goal.error());
      return;
    }
    move_base_goal_seq_ = startGoal(goal.value());
    return;
  }
  if (!move_base_.isActive()) return;
  if (move_base_.isPreemptRequested()) {
    cancelGoal();
    move_base_.setPreempted(result, "cancelled");
    return;
  }
  NavigatorState state;
  std::string note;
  std::uint64_t goal_seq;
  {
    std::lock_guard<std::mutex> lock(tree_mutex_);
    state = state_;
    note = state_note_;
    goal_seq = goal_seq_;
  }
  if (goal_seq != move_base_goal_seq_) {
    move_base_.setAborted(result, "replaced by a goal on /move_base_simple/goal");
    return;
  }
  switch (state) {
    case NavigatorState::goal_reached:
      move_base_.setSucceeded(result, "goal reached");
      return;
    case NavigatorState::stopped:
      move_base_.setPreempted(result, std::string(toString(state)) + ": " + note);
      return;
    case NavigatorState::idle:
    case NavigatorState::operator_requested:
      move_base_.setAborted(result, std::string(toString(state)) + ": " + note);
      return;
    default:
      break;
  }
  move_base_msgs::MoveBaseFeedback feedback;
  feedback.base_position = toPoseStamped(services_->pose(), ros::Time::now());
  move_base_.publishFeedback(feedback);
}

void BtNavigator::cancelGoal() {
  std::lock_guard<std::mutex> lock(tree_mutex_);
  tree_.haltTree();
  services_->stop();
  setState(NavigatorState::idle, "goal cancelled");
}

void BtNavigator::onIntervention(
    const prompts_to_pavement::CollisionMonitorIntervention& intervention) {
  std::ostringstream line;
  line << std::fixed << std::setprecision(1) << "collision monitor: "
       << intervention.stops + intervention.slowdowns + intervention.approaches
       << " intervention(s) (stop " << intervention.stops << ", slowdown " << intervention.slowdowns
       << ", approach " << intervention.approaches
       << "); last at t=" << intervention.header.stamp.toSec() << " s: " << intervention.kind
       << ": " << intervention.reason;
  std::lock_guard<std::mutex> lock(monitor_mutex_);
  monitor_line_ = line.str();
}

void BtNavigator::onRequestOperator(const std_msgs::String& message) {
  std::lock_guard<std::mutex> lock(tree_mutex_);
  tree_.haltTree();
  services_->requestOperator(message.data);
  setState(NavigatorState::operator_requested, message.data);
}

void BtNavigator::tick() {
  std::lock_guard<std::mutex> lock(tree_mutex_);
  const bool waiting =
      state_ == NavigatorState::awaiting_patch || state_ == NavigatorState::awaiting_server;
  if (waiting && services_->now() > patch_deadline_s_) {
    const bool for_server = state_ == NavigatorState::awaiting_server;
    services_->requestOperator(
        std::string(for_server ? "no action server came back" : "no patch arrived") + " within " +
        std::to_string(settings_.patch_timeout_s) + " s of the failure");
    setState(NavigatorState::operator_requested, for_server ? "server timeout" : "patch timeout");
    return;
  }
  if (state_ == NavigatorState::awaiting_server && services_->serversConnected()) {
    setState(NavigatorState::navigating, "action servers are back");
  }
  if (state_ != NavigatorState::navigating) return;
  const bt::NodeStatus status = tree_.tickOnce();
  if (const auto request = services_->operatorRequest()) {
    tree_.haltTree();
    setState(NavigatorState::operator_requested, request->message);
    return;
  }
  if (const auto instruction = finishedInstruction()) {
    // The operator's instruction has been carried out. One that leaves the car standing
    // (pull over and stop) ends the goal; any other hands back to the baseline's job.
    const bool standing = std::abs(services_->velocity().speed_m_s) < kStandingSpeed_m_s;
    if (standing) services_->stop();
    restoreSlotDefaults(/*only_done=*/false);
    if (standing) {
      setState(NavigatorState::stopped, "operator instruction done: " + *instruction);
    } else {
      ROS_INFO("bt_navigator: operator instruction done: %s; resuming toward the goal",
               instruction->c_str());
    }
    return;
  }
  if (status == bt::NodeStatus::SUCCESS) {
    services_->stop();
    restoreSlotDefaults(/*only_done=*/false);
    const double distance = geometry::planarDistance(services_->pose(), *goal_);
    if (distance <= settings_.navigation.goal_tolerance_m) {
      setState(NavigatorState::goal_reached, "");
    } else {
      setState(NavigatorState::idle,
               "the tree succeeded " + std::to_string(distance) + " m from the goal");
    }
    return;
  }
  if (status == bt::NodeStatus::FAILURE) handleRootFailure();
}

void BtNavigator::handleRootFailure() {
  services_->stop();
  // A patch that has done its part must not run again when the tree starts over.
  restoreSlotDefaults(/*only_done=*/true);
  std::string path;
  std::string reason = "the root returned FAILURE";
  if (auto last = tree_.rootBlackboard()->get<std::string>(nav::kLastFailureKey)) {
    const std::string text = *last;
    const auto colon = text.find(": ");
    if (colon != std::string::npos) {
      path = text.substr(0, colon);
      reason = text.substr(colon + 2);
    } else if (!text.empty()) {
      reason = text;
    }
  }
  publishFailure(path, reason);
  tree_.rootBlackboard()->set<std::string>(nav::kLastFailureKey, "");
  patch_deadline_s_ = services_->now() + settings_.patch_timeout_s;
  setState(isServerUnavailable(reason) ? NavigatorState::awaiting_server
                                       : NavigatorState::awaiting_patch,
           path + ": " + reason);
}

void BtNavigator::publishFailure(const std::string& failed_node_path, const std::string& reason) {
  prompts_to_pavement::BtFailure failure;
  failure.header.stamp = ros::Time::now();
  failure.header.frame_id = kMapFrame;
  failure.tree_id = tree_.mainTreeId();
  failure.failed_node_path = failed_node_path;
  failure.reason = reason;
  failure.goal = toPose2DMsg(goal_.value_or(geometry::Pose2D{}));
  failure.pose = toPose2DMsg(services_->pose());
  nlohmann::json blackboard = nlohmann::json::object();
  for (const auto& [key, value] : tree_.rootBlackboard()->snapshot()) blackboard[key] = value;
  failure.blackboard_json = blackboard.dump();
  failure_pub_.publish(failure);
  ROS_WARN("bt_navigator: root FAILURE at %s: %s; waiting up to %.0f s for %s",
           failed_node_path.c_str(), reason.c_str(), settings_.patch_timeout_s,
           isServerUnavailable(reason) ? "the server" : "a patch");
}

bool BtNavigator::onLoadSubtree(prompts_to_pavement::LoadSubtree::Request& request,
                                prompts_to_pavement::LoadSubtree::Response& response) {
  const std::string slot = request.slot.empty() ? kDefaultSlot : request.slot;
  const bool for_instruction = !request.instruction.empty() && slot == kDefaultSlot;
  const std::string xml =
      for_instruction ? withInstructionHold(request.xml, slot).value_or(request.xml) : request.xml;
  std::lock_guard<std::mutex> lock(tree_mutex_);
  std::unique_ptr<bt::PatchSlot>& patch_slot = slots_[slot];
  if (!patch_slot) patch_slot = std::make_unique<bt::PatchSlot>(tree_, slot);
  const bt::Result<void> swapped = patch_slot->load(xml, nav::patchValidatorOptions());
  if (!swapped) {
    // Only slots that hold a patch are watched, so refused requests leave nothing behind.
    if (!patch_slot->patched()) slots_.erase(slot);
    response.ok = false;
    for (const bt::Problem& problem : swapped.problems()) {
      response.errors.push_back(problem.toString());
    }
    ROS_ERROR("bt_navigator: subtree for slot %s rejected:\n%s", slot.c_str(),
              swapped.errorText().c_str());
    return true;
  }
  response.ok = true;
  if (slot == kDefaultSlot) {
    instruction_ = for_instruction ? std::optional<std::string>(request.instruction) : std::nullopt;
  }
  ++swap_count_;
  treeChanged("patch");
  services_->clearPlan();
  if (goal_ && state_ != NavigatorState::goal_reached) {
    services_->clearOperatorRequest();
    setState(NavigatorState::navigating, "subtree " + std::to_string(swap_count_) + " swapped");
  }
  ROS_INFO("bt_navigator: subtree swapped into %s (swap %d%s); resuming toward the goal",
           slot.c_str(), swap_count_, for_instruction ? ", for an operator instruction" : "");
  return true;
}

void BtNavigator::setState(NavigatorState state, const std::string& note) {
  if (state != state_) ROS_INFO("bt_navigator: %s %s", toString(state), note.c_str());
  // What is no longer being driven is not drawn (rviz would show it through the obstacle).
  if (state != NavigatorState::navigating) services_->clearPlan();
  state_ = state;
  state_note_ = note;
}

void BtNavigator::publishStatus() {
  std::string monitor_line;
  {
    std::lock_guard<std::mutex> lock(monitor_mutex_);
    monitor_line = monitor_line_;
  }
  std::string text;
  {
    std::lock_guard<std::mutex> lock(tree_mutex_);
    text = std::string(toString(state_));
    if (!state_note_.empty()) text += " (" + state_note_ + ")";
    text += " [" + tree_versions_.current().name() + "]";
    if (!monitor_line.empty()) text += "\n" + monitor_line;
    text += "\n" + tree_.toText(true);
  }
  std_msgs::String status;
  status.data = text;
  status_pub_.publish(status);

  const geometry::Pose2D car = services_->pose();
  visualization_msgs::Marker marker;
  marker.header.stamp = ros::Time::now();
  marker.header.frame_id = kMapFrame;
  marker.ns = "bt_status";
  marker.type = visualization_msgs::Marker::TEXT_VIEW_FACING;
  marker.action = visualization_msgs::Marker::ADD;
  marker.pose = toPoseMsg({car.x, car.y + 6.0, 0.0});
  marker.pose.position.z = 3.0;
  marker.scale.z = 0.8;
  marker.color.r = marker.color.g = marker.color.b = marker.color.a = 1.0F;
  marker.text = text.substr(0, text.find('\n'));
  visualization_msgs::MarkerArray markers;
  markers.markers.push_back(marker);
  marker_pub_.publish(markers);
}

void BtNavigator::treeChanged(const char* kind) {
  std_msgs::String xml;
  xml.data = tree_.toXml();
  tree_pub_.publish(xml);
  const bt::TreeVersion& version = tree_versions_.next(kind);
  if (btlogs_) {
    const auto started = btlogs_->startVersion(version);
    if (started) {
      ROS_INFO("bt_navigator: logging the %s tree to %s", kind, started->c_str());
    } else {
      ROS_ERROR("bt_navigator: no .btlog for the %s tree: %s", kind, started.error().c_str());
    }
  }
  if (groot_) {
    if (const auto served = groot_->treeChanged(); !served) {
      ROS_ERROR("bt_navigator: Groot2 cannot be shown the %s tree: %s", kind,
                served.error().c_str());
    }
  }
}

}  // namespace p2p::ros_nodes
