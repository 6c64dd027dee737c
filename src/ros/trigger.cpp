#include "prompts_to_pavement/ros/trigger.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "prompts_to_pavement/LoadSubtree.h"
#include "prompts_to_pavement/agents/bt_validator.hpp"
#include "prompts_to_pavement/agents/config.hpp"
#include "prompts_to_pavement/agents/prompts.hpp"
#include "prompts_to_pavement/nav/in_process_services.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/repair/failure_context.hpp"
#include "prompts_to_pavement/ros/convert.hpp"
#include "prompts_to_pavement/ros/node_support.hpp"
#include "prompts_to_pavement/verify/perceived_world.hpp"

namespace p2p::ros_nodes {

namespace {

/// The URL in the parameter `name`, once it is set; throws after `wait_s` wall seconds.
std::string waitForUrlParam(const std::string& name, double wait_s) {
  const ros::WallTime deadline = ros::WallTime::now() + ros::WallDuration(wait_s);
  ROS_INFO("trigger: waiting for the agents' endpoint on the parameter %s", name.c_str());
  std::string url;
  while (!ros::param::get(name, url) || url.empty()) {
    if (!ros::ok()) throw std::runtime_error("trigger: shut down before " + name + " was set");
    if (ros::WallTime::now() > deadline) {
      throw std::runtime_error("trigger: the parameter " + name + " was not set within " +
                               std::to_string(wait_s) +
                               " s (is offline_agents running? set ~base_url otherwise)");
    }
    ros::WallDuration(0.1).sleep();
  }
  return url;
}

std::string underRoot(const std::string& root, const std::string& path) {
  if (path.empty() || path.front() == '/') return path;
  return root + "/" + path;
}

/// The failure report the agents see, from msg/BtFailure and what the trigger perceives.
repair::FailureContext failureContext(const prompts_to_pavement::BtFailure& failure,
                                      const nav::RoadPerception& perception) {
  repair::FailureContext context;
  context.tree_id = failure.tree_id;
  context.failed_node_path = failure.failed_node_path;
  context.reason = failure.reason;
  context.goal = fromPose2DMsg(failure.goal);
  context.pose = fromPose2DMsg(failure.pose);
  context.stamp_s = failure.header.stamp.toSec();
  context.blackboard = nlohmann::json::parse(failure.blackboard_json, nullptr, false);
  if (context.blackboard.is_discarded()) context.blackboard = nlohmann::json::object();
  repair::ground(context, perception);
  return context;
}

/// The trigger's log and /agents/report, for the repair loop's progress.
class TriggerListener final : public repair::RepairListener {
 public:
  explicit TriggerListener(const ros::Publisher& report_pub) : report_pub_(report_pub) {}
  void progress(const std::string& line) override { ROS_INFO("trigger: %s", line.c_str()); }
  void attemptFinished(const repair::RepairAttempt& attempt) override { publish(attempt.report); }
  void libraryCandidateFinished(const repair::LibraryCandidateResult& candidate) override {
    publish(candidate.report);
  }

 private:
  void publish(const nlohmann::json& report) {
    std_msgs::String message;
    message.data = report.dump();
    report_pub_.publish(message);
  }

  const ros::Publisher& report_pub_;
};

}  // namespace

TriggerSettings TriggerSettings::fromParams(const ros::NodeHandle& private_nh) {
  TriggerSettings settings;
  settings.package_root = requiredParam(private_nh, "package_root");
  private_nh.param<std::string>("agents_config", settings.agents_config,
                                settings.package_root + "/config/agents.yaml");
  private_nh.param<std::string>("base_url", settings.base_url, "");
  private_nh.param<std::string>("base_url_param", settings.base_url_param, "");
  private_nh.param("base_url_wait", settings.base_url_wait_s, settings.base_url_wait_s);
  private_nh.param<std::string>("model", settings.model, "");
  bool verify_flag = false;
  std::string verify_text;
  if (private_nh.getParam("verify", verify_flag)) {
    settings.verify = verify_flag;
  } else if (private_nh.getParam("verify", verify_text) && !verify_text.empty()) {
    if (verify_text != "true" && verify_text != "false") {
      throw std::runtime_error(
          "~verify must be true, false or empty (as the agents config says), got '" + verify_text +
          "'");
    }
    settings.verify = verify_text == "true";
  }
  private_nh.param<std::string>("navigator", settings.navigator, settings.navigator);
  private_nh.param<std::string>("patch_library", settings.patch_library, "");
  private_nh.param<std::string>(
      "tree", settings.tree_path,
      settings.package_root + "/trees/navigate_to_pose_w_replanning_and_recovery.xml");
  // The navigator's, as the rollouts' services read them (<package_root>/config).
  settings.tick_rate_hz =
      loadNavigationFile(settings.package_root + "/config/navigation.yaml").tick_rate_hz;
  TriggerLimits& limits = settings.limits;
  repair::BudgetSettings& budget = settings.budget;
  private_nh.param("max_attempts", budget.max_pipeline_runs, budget.max_pipeline_runs);
  int max_chars = static_cast<int>(limits.max_instruction_chars);
  private_nh.param("max_instruction_chars", max_chars, max_chars);
  int max_bytes = static_cast<int>(limits.max_failure_bytes);
  private_nh.param("max_failure_bytes", max_bytes, max_bytes);
  if (max_chars < 1 || max_bytes < 1) {
    throw std::runtime_error("~max_instruction_chars and ~max_failure_bytes must be positive");
  }
  limits.max_instruction_chars = static_cast<std::size_t>(max_chars);
  limits.max_failure_bytes = static_cast<std::size_t>(max_bytes);
  private_nh.param("max_requests_per_window", limits.max_arrivals_per_window,
                   limits.max_arrivals_per_window);
  private_nh.param("request_window", limits.window_s, limits.window_s);
  private_nh.param("incident_radius", budget.incident_radius_m, budget.incident_radius_m);
  return settings;
}

Trigger::Trigger(ros::NodeHandle nh, ros::NodeHandle private_nh)
    : nh_(nh),
      settings_(TriggerSettings::fromParams(private_nh)),
      navigator_name_(ros::names::resolve(settings_.navigator)),
      tf_listener_(tf_buffer_),
      gate_(settings_.limits, settings_.budget),
      step_reporter_(nh) {
  // The road is the map's, as for the servers; obstacles reach the trigger only through /scan.
  const world::Scenario scenario = loadScenarioParam(private_nh);
  grid_resolution_m_ = scenario.grid_resolution_m;
  perception_ = std::make_unique<nav::RoadPerception>(
      scenario.road, world::egoLaneDirection(scenario), loadVehicleParam(private_nh),
      /*shoulder_inset_m=*/0.0,  // unused: the trigger asks for no pose on the shoulder
      loadPerceptionParam(private_nh));
  auto config = agents::loadAgentsConfig(settings_.agents_config);
  if (!config) throw std::runtime_error(config.error().describe());
  if (!settings_.base_url.empty()) {
    config->endpoint.base_url = settings_.base_url;
  } else if (!settings_.base_url_param.empty()) {
    config->endpoint.base_url =
        waitForUrlParam(ros::names::resolve(settings_.base_url_param), settings_.base_url_wait_s);
  }
  if (!settings_.model.empty()) config->endpoint.model = settings_.model;
  if (settings_.verify) config->verification.verify = *settings_.verify;
  auto prompts =
      agents::PromptLibrary::load(underRoot(settings_.package_root, config->pipeline.prompts_dir));
  if (!prompts) throw std::runtime_error(prompts.error().describe());
  const std::string catalog_path = underRoot(settings_.package_root, config->pipeline.catalog);
  std::ifstream catalog_file(catalog_path);
  if (!catalog_file) throw std::runtime_error("cannot read the catalog " + catalog_path);
  const std::string catalog((std::istreambuf_iterator<char>(catalog_file)), {});
  // Registration records node models only; the validator never builds a node.
  nav::registerNodes(factory_, nullptr);
  const agents::TreeValidator validator =
      agents::makeBtValidator(factory_, nav::patchValidatorOptions());
  auto pipeline =
      agents::Pipeline::create(config.value(), std::move(prompts).value(), catalog, validator);
  if (!pipeline) throw std::runtime_error(pipeline.error().describe());
  pipeline_ = std::make_unique<agents::Pipeline>(std::move(pipeline).value());
  verify::VerifierSettings verifier;
  if (config->verification.verify) {
    // The rollouts drive the stack's own car, controller, monitor and perception settings.
    auto services = nav::loadInProcessSettings(settings_.package_root + "/config");
    if (!services) throw std::runtime_error(services.error());
    verifier = repair::verifierSettings(config->verification, settings_.tree_path,
                                        settings_.tick_rate_hz, services.value());
  }
  verifier.enabled = config->verification.verify;
  repair_ = std::make_unique<repair::RepairLoop>(*pipeline_, factory_, verifier);
  if (!settings_.patch_library.empty()) {
    library::PatchLibrary::Opened opened = library::PatchLibrary::open(settings_.patch_library);
    if (!opened.notice.empty()) ROS_INFO("trigger: %s", opened.notice.c_str());
    if (opened.library) {
      library_ = std::move(opened.library);
      repair::LibrarySettings use;
      use.library = library_.get();
      use.validate = validator;
      use.catalog_version = library::catalogVersion(catalog);
      repair_->useLibrary(std::move(use));
    } else {
      ROS_WARN("trigger: %s; running without the patch library", opened.warning.c_str());
    }
  }

  report_pub_ = nh_.advertise<std_msgs::String>("agents/report", 5);
  operator_pub_ = nh_.advertise<std_msgs::String>("bt/request_operator", 1);
  load_client_ =
      nh_.serviceClient<prompts_to_pavement::LoadSubtree>(settings_.navigator + "/load_subtree");
  failure_sub_ = nh_.subscribe("bt/failure", 5, &Trigger::onFailure, this);
  replan_sub_ = nh_.subscribe("agents/replan", 5, &Trigger::onReplan, this);
  image_sub_ = nh_.subscribe("camera/image_raw", 1, &Trigger::onImage, this);
  scan_sub_ = nh_.subscribe("scan", 1, &Trigger::onScan, this);
  status_sub_ = nh_.subscribe("bt/status", 5, &Trigger::onStatus, this);
  goal_sub_ = nh_.subscribe("bt/goal", 5, &Trigger::onGoal, this);
  odom_sub_ = nh_.subscribe("odom", 5, &Trigger::onOdom, this);
  collisions_sub_ = nh_.subscribe("sim/collisions", 5, &Trigger::onCollisions, this);
  ROS_INFO(
      "trigger: agents at %s, model %s, %d pipeline runs per incident, failures only from %s, %s",
      config->endpoint.base_url.c_str(), config->endpoint.model.c_str(),
      settings_.budget.max_pipeline_runs, navigator_name_.c_str(),
      repair_->verifies() ? "patches verified before the swap" : "patches not verified");
}

Trigger::~Trigger() {
  if (worker_.joinable()) worker_.join();
}

void Trigger::onImage(const sensor_msgs::Image& image) {
  if (image.encoding != "bgr8") {
    ROS_WARN_THROTTLE(10.0, "trigger: camera encoding %s is not bgr8; frame ignored",
                      image.encoding.c_str());
    return;
  }
  const cv::Mat view(static_cast<int>(image.height), static_cast<int>(image.width), CV_8UC3,
                     const_cast<std::uint8_t*>(image.data.data()), image.step);
  std::lock_guard<std::mutex> lock(mutex_);
  latest_frame_ = view.clone();
}

void Trigger::onScan(const sensor_msgs::LaserScan::ConstPtr& scan) {
  const auto sensor = lookupPose(tf_buffer_, scan->header.frame_id, ros::Time(0));
  if (!sensor) return;
  std::lock_guard<std::mutex> lock(mutex_);
  perception_->setScanHits({sensor->x, sensor->y}, scanHitPoints(*scan, *sensor),
                           scan->header.stamp.toSec(), scan->range_max);
  scan_stamp_s_ = scan->header.stamp.toSec();
}

void Trigger::onOdom(const nav_msgs::Odometry& odom) {
  std::lock_guard<std::mutex> lock(mutex_);
  speed_m_s_ = odom.twist.twist.linear.x;
}

void Trigger::onCollisions(const std_msgs::Int32& count) {
  std::lock_guard<std::mutex> lock(mutex_);
  collisions_ = count.data;
}

std::optional<verify::PerceivedWorld> Trigger::perceivedWorld() {
  const auto pose = lookupPose(tf_buffer_, "base_link", ros::Time(0));
  if (!pose) return std::nullopt;
  std::lock_guard<std::mutex> lock(mutex_);
  return verify::perceiveWorld(verify::senseScene(
      *perception_, *pose, speed_m_s_, goal_.value_or(*pose), scan_stamp_s_, grid_resolution_m_));
}

bool Trigger::fromNavigator(const std::string& publisher, const char* topic) const {
  if (publisher == navigator_name_) return true;
  ROS_WARN_THROTTLE(5.0, "trigger: %s from %s refused; only %s publishes it", topic,
                    publisher.c_str(), navigator_name_.c_str());
  return false;
}

void Trigger::onFailure(const ros::MessageEvent<const prompts_to_pavement::BtFailure>& event) {
  if (!fromNavigator(event.getPublisherName(), "/bt/failure")) return;
  const prompts_to_pavement::BtFailure& failure = *event.getConstMessage();
  if (const auto refusal =
          failureSizeRefusal(ros::serialization::serializationLength(failure), settings_.limits)) {
    ROS_WARN_THROTTLE(5.0, "trigger: /bt/failure refused: %s", refusal->c_str());
    return;
  }
  ROS_INFO("trigger: tree failure at %s: %s", failure.failed_node_path.c_str(),
           failure.reason.c_str());
  if (isServerUnavailable(failure.reason)) {
    // Agents cannot bring a server back; the navigator resumes once it returns.
    ROS_WARN("trigger: an action server is gone; no agents for an infrastructure failure");
    return;
  }
  const Incident incident{fromPose2DMsg(failure.goal), fromPose2DMsg(failure.pose)};
  std::lock_guard<std::mutex> lock(mutex_);
  // A failure inside the patch's slot is the patch's; one elsewhere comes after its part.
  if (failure.failed_node_path.find(std::string("/") + agents::kAgentPatchTreeId) !=
      std::string::npos) {
    endPendingPatch(library::ReuseEnding::patch_failed, failure.reason);
  } else {
    endPendingPatch(library::ReuseEnding::succeeded, "the car went on past the incident");
  }
  nlohmann::json context = failureContext(failure, *perception_).toJson();
  last_failure_ = context;
  admit(gate_.offerFailure(incident, ros::Time::now().toSec()),
        {std::move(context), "", /*from_failure=*/true});
}

void Trigger::onReplan(const std_msgs::String& instruction) {
  if (const auto refusal = instructionRefusal(instruction.data, settings_.limits)) {
    ROS_WARN_THROTTLE(1.0, "trigger: /agents/replan refused: %s", refusal->c_str());
    return;
  }
  ROS_INFO("trigger: operator instruction '%s'", instruction.data.c_str());
  std::lock_guard<std::mutex> lock(mutex_);
  nlohmann::json context = last_failure_.value_or(repair::instructionOnlyContext());
  admit(gate_.offerInstruction(ros::Time::now().toSec()),
        {std::move(context), instruction.data, /*from_failure=*/false});
}

void Trigger::onStatus(const ros::MessageEvent<const std_msgs::String>& event) {
  if (event.getPublisherName() != navigator_name_) return;
  if (event.getConstMessage()->data.rfind(kGoalReachedStatus, 0) != 0) return;
  std::lock_guard<std::mutex> lock(mutex_);
  endPendingPatch(library::ReuseEnding::succeeded, "the goal was reached");
  gate_.reset();
  last_failure_.reset();
}

void Trigger::onGoal(const ros::MessageEvent<const geometry_msgs::PoseStamped>& event) {
  if (!fromNavigator(event.getPublisherName(), "/bt/goal")) return;
  std::lock_guard<std::mutex> lock(mutex_);
  goal_ = fromPoseMsg(event.getConstMessage()->pose);
  gate_.reset();
  last_failure_.reset();
}

void Trigger::admit(Admission admission, Request request) {
  switch (admission) {
    case Admission::run:
      // The gate was idle, so the previous worker has left its loop and only returns.
      if (worker_.joinable()) worker_.join();
      worker_ = std::thread(&Trigger::work, this, std::move(request));
      return;
    case Admission::follow_up:
      ROS_INFO("trigger: a pipeline is running; this request is its follow-up (latest wins)");
      follow_up_ = std::move(request);
      return;
    case Admission::superseded:
      ROS_INFO("trigger: a pipeline is running and an instruction waits; failure not queued");
      return;
    case Admission::rate_limited:
      ROS_WARN_THROTTLE(5.0,
                        "trigger: more than %d requests within %.0f s; requests refused until "
                        "the window passes",
                        settings_.limits.max_arrivals_per_window, settings_.limits.window_s);
      return;
    case Admission::budget_spent:
      requestOperator(repair::budgetSpent(gate_.incidentRuns()).message);
      return;
    case Admission::budget_spent_again:
      ROS_WARN_THROTTLE(5.0, "trigger: this incident's budget is spent; the operator was asked");
      return;
  }
}

void Trigger::work(Request request) {
  while (true) {
    int pipeline_runs = 0;
    {
      const ClockHold hold(step_reporter_);
      pipeline_runs = run(request);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    if (!gate_.finishRun(pipeline_runs)) return;
    request = std::move(follow_up_).value();
    follow_up_.reset();
  }
}

int Trigger::run(const Request& request) {
  repair::RepairRequest repair_request;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    repair_request.frame_bgr = latest_frame_.clone();
    if (request.from_failure) {
      repair_request.pipeline_runs_spent = gate_.incidentRuns();
      repair_request.pipeline_runs_left = gate_.incidentRunsLeft();
    } else {
      // An operator instruction has its own runs, whatever the incident's budget.
      repair_request.pipeline_runs_left = settings_.budget.max_pipeline_runs;
    }
  }
  if (repair_request.frame_bgr.empty()) {
    ROS_WARN("trigger: no camera frame yet; the Descriptor sees none");
  }
  repair_request.failure_context = request.failure_context;
  repair_request.operator_instruction = request.instruction;
  TriggerListener listener(report_pub_);
  const repair::RepairOutcome outcome = repair_->run(
      repair_request, [this] { return perceivedWorld(); }, listener);
  if (outcome.operator_call) {
    const repair::OperatorCall& call = *outcome.operator_call;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      endPendingPatch(library::ReuseEnding::operator_called, call.message);
    }
    ROS_WARN("trigger: no patch (%s): %s", repair::toString(call.cause), call.message.c_str());
    // An instruction's run that brings no patch is reported, not escalated: the operator
    // who sent it is there. A patch that was refused is escalated either way.
    const bool patch_refused = call.cause == repair::OperatorCause::no_verified_patch ||
                               call.cause == repair::OperatorCause::no_perception;
    if (request.from_failure || patch_refused) requestOperator(call.message);
    return outcome.pipeline_runs;
  }
  if (load(outcome.patch_xml, request)) {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = outcome;
    collisions_at_swap_ = collisions_;
  }
  return outcome.pipeline_runs;
}

void Trigger::endPendingPatch(library::ReuseEnding ending, const std::string& detail) {
  if (!pending_) return;
  const std::size_t collisions_since_swap =
      static_cast<std::size_t>(std::max(0, collisions_ - collisions_at_swap_));
  const repair::RepairLoop::LibraryUpdate update =
      repair_->patchEnded(*pending_, ending, detail, collisions_since_swap);
  pending_.reset();
  if (!update.line.empty()) ROS_INFO("trigger: %s", update.line.c_str());
}

bool Trigger::load(const std::string& xml, const Request& request) {
  prompts_to_pavement::LoadSubtree load;
  load.request.slot = agents::kAgentPatchTreeId;
  load.request.xml = xml;
  load.request.instruction = request.instruction;
  if (!load_client_.waitForExistence(ros::Duration(5.0)) || !load_client_.call(load)) {
    ROS_ERROR("trigger: %s is not reachable", load_client_.getService().c_str());
    return false;
  }
  if (!load.response.ok) {
    std::string errors;
    for (const auto& error : load.response.errors) errors += "\n  " + error;
    ROS_ERROR("trigger: the navigator rejected the subtree:%s", errors.c_str());
    return false;
  }
  ROS_INFO("trigger: subtree swapped in");
  return true;
}

void Trigger::requestOperator(const std::string& message) {
  ROS_WARN("trigger: RequestOperator: %s", message.c_str());
  std_msgs::String msg;
  msg.data = message;
  operator_pub_.publish(msg);
}

}  // namespace p2p::ros_nodes
