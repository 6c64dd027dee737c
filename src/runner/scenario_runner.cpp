#include "prompts_to_pavement/runner/scenario_runner.hpp"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <memory>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "prompts_to_pavement/agents/bt_validator.hpp"
#include "prompts_to_pavement/agents/pipeline.hpp"
#include "prompts_to_pavement/bt/btlog.hpp"
#include "prompts_to_pavement/bt/patch_slot.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/package/package_root.hpp"
#include "prompts_to_pavement/repair/failure_context.hpp"
#include "prompts_to_pavement/repair/incident_budget.hpp"
#include "prompts_to_pavement/repair/repair_loop.hpp"
#include "prompts_to_pavement/runner/endpoint.hpp"
#include "prompts_to_pavement/runner/top_down_view.hpp"
#include "prompts_to_pavement/verify/perceived_world.hpp"
#include "prompts_to_pavement/verify/verifier.hpp"
#include "prompts_to_pavement/world/goal_rules.hpp"

namespace p2p::runner {
namespace fs = std::filesystem;
namespace {

constexpr const char* kSlotTreeId = "AgentPatch";
constexpr const char* kBaselineTree = "trees/navigate_to_pose_w_replanning_and_recovery.xml";

using package::underRoot;

std::string defaultRunDir(const std::string& scenario_name) {
  const std::time_t now = std::time(nullptr);
  std::ostringstream name;
  name << "runs/" << scenario_name << '-' << std::put_time(std::gmtime(&now), "%Y%m%dT%H%M%SZ");
  return name.str();
}

void writeText(const fs::path& path, const std::string& text) {
  std::ofstream(path) << text;
}

/// The car's pose and speed at every tick, for plotting and for comparing runs.
std::string trajectoryCsv(const std::vector<nav::TrajectorySample>& trajectory) {
  std::ostringstream csv;
  csv << "time_s,x_m,y_m,yaw_rad,speed_m_s\n" << std::fixed;
  for (const nav::TrajectorySample& sample : trajectory) {
    csv << std::setprecision(2) << sample.time_s << ',' << std::setprecision(3) << sample.pose.x
        << ',' << sample.pose.y << ',' << sample.pose.yaw << ',' << sample.speed_m_s << '\n';
  }
  return csv.str();
}

std::optional<world::ExpectedOutcome> classify(const nav::EpisodeResult& result) {
  if (result.collision_count > 0) return std::nullopt;
  // A root FAILURE after which the operator was called (no patch) ends as the operator case.
  if (result.outcome == nav::EpisodeOutcome::root_failure && !result.operator_message.empty()) {
    return world::ExpectedOutcome::operator_request;
  }
  switch (result.outcome) {
    case nav::EpisodeOutcome::goal_reached:
      return world::ExpectedOutcome::success;
    case nav::EpisodeOutcome::root_failure:
      return world::ExpectedOutcome::failure;
    case nav::EpisodeOutcome::operator_requested:
      return world::ExpectedOutcome::operator_request;
    case nav::EpisodeOutcome::finished_off_goal:
    case nav::EpisodeOutcome::timeout:
    case nav::EpisodeOutcome::stopped:
      break;
  }
  return std::nullopt;
}

std::string formatPoint(const geometry::Pose2D& pose) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << '(' << pose.x << ", " << pose.y << ')';
  return out.str();
}

/// A failure inside the AgentPatch slot is the patch's, whatever ran before it.
FailureSource failureSource(const std::string& reason, bool patched) {
  if (!patched) return FailureSource::baseline;
  const std::string path = reason.substr(0, reason.find(": "));
  const std::string component = std::string("/") + kSlotTreeId;
  const auto at = path.find(component);
  const bool in_slot = at != std::string::npos &&
                       (at + component.size() == path.size() || path[at + component.size()] == '/');
  return in_slot ? FailureSource::patch : FailureSource::baseline;
}

/// Unusable input: a car that starts inside an obstacle or not wholly on the road, or a goal
/// the lane rules refuse (the navigator's rule for each goal it is sent).
std::optional<std::string> startProblem(const sim::Simulation& simulation) {
  const world::Scenario& scenario = simulation.scenario();
  if (const auto refusal =
          world::goalRefusal(scenario.goal, scenario.road, world::egoLaneDirection(scenario))) {
    return *refusal;
  }
  for (const world::Collision& contact : simulation.contacts()) {
    if (contact.kind == world::Collision::Kind::road_edge) {
      return "the car's footprint at the start " + formatPoint(simulation.scenario().ego) +
             " is not wholly on the road (lanes and shoulders)";
    }
    const world::Obstacle& obstacle = simulation.obstacles()[contact.obstacle_index];
    return "the car starts inside obstacles[" + std::to_string(contact.obstacle_index) + "] (" +
           world::toString(obstacle.type) + " at " + formatPoint(obstacle.poseAt(0.0)) + ")";
  }
  return std::nullopt;
}

/// Prints each event as it happens and keeps it for timeline.txt.
class Timeline {
 public:
  explicit Timeline(std::ostream& log) : log_(log) {}
  void add(double sim_time_s, const std::string& text) {
    events_.push_back({sim_time_s, text});
    log_ << "  t=" << std::fixed << std::setprecision(1) << std::setw(6) << sim_time_s << " s  "
         << text << std::endl;
  }
  const std::vector<TimelineEvent>& events() const { return events_; }
  std::string text() const {
    std::ostringstream out;
    for (const auto& event : events_) {
      out << "t=" << std::fixed << std::setprecision(1) << event.sim_time_s << " s  " << event.text
          << '\n';
    }
    return out.str();
  }

 private:
  std::ostream& log_;
  std::vector<TimelineEvent> events_;
};

}  // namespace

void judgeRun(RunSummary& summary) {
  const nav::EpisodeResult& result = summary.episode;
  summary.outcome = classify(result);
  const auto& region = summary.scenario.expect.failure_near;
  if (summary.outcome == world::ExpectedOutcome::failure &&
      summary.expected == world::ExpectedOutcome::failure && region && !result.failures.empty() &&
      !region->contains(result.failures.front().pose)) {
    summary.outcome.reset();
    summary.outcome_label = "failure_elsewhere";
    std::ostringstream why;
    why << std::fixed << std::setprecision(1) << "the first root FAILURE came at "
        << formatPoint(result.failures.front().pose) << ", "
        << (geometry::position(result.failures.front().pose) - region->center).norm()
        << " m from expect.failure_near (" << region->center.x() << ", " << region->center.y()
        << ", radius " << region->radius_m << "): " << result.failures.front().reason;
    summary.verdict = why.str();
    return;
  }
  if (summary.outcome) {
    summary.outcome_label = world::toString(*summary.outcome);
  } else if (result.collision_count > 0) {
    summary.outcome_label = "collision";
  } else {
    summary.outcome_label = nav::toString(result.outcome);
  }
  // An operator call matches `expect: operator` only when the stack chose it: a dead model
  // server or answers that stayed invalid leave the car with the operator too.
  const bool operator_chosen =
      summary.outcome != world::ExpectedOutcome::operator_request ||
      (summary.operator_cause && repair::isExpectedOperatorCause(*summary.operator_cause));
  const bool as_expected =
      summary.outcome && *summary.outcome == summary.expected && operator_chosen;
  // A scene the baseline handles alone must not cost a pipeline run.
  const bool agents_needless = summary.mode == "agentic" && summary.pipeline_runs > 0 &&
                               summary.scenario.expect.baseline == world::ExpectedOutcome::success;
  const bool ended_as_expected = as_expected && !agents_needless;
  // Driving against traffic beyond what the passes needed, or past the goal, is a fault of
  // the drive whatever its outcome.
  const LaneOccupancy occupancy = laneOccupancy(summary.scenario, result.trajectory);
  const double beyond_goal_m = beyondGoal(summary.scenario, result.trajectory);
  const bool beyond_goal = beyond_goal_m > kBeyondGoalTolerance_m;
  summary.passed = ended_as_expected && summary.screen_disagreements == 0 &&
                   occupancy.excess_wrong_way_m <= 0.0 && !beyond_goal;
  std::ostringstream why;
  why << summary.outcome_label;
  if (summary.operator_cause) why << " (" << repair::toString(*summary.operator_cause) << ")";
  if (as_expected) {
    why << " as expected";
  } else {
    why << ", expected " << world::toString(summary.expected);
  }
  if (!operator_chosen) {
    why << ", but the operator was called because a part failed, not as planned: "
        << result.operator_message;
  }
  if (agents_needless) {
    why << ", but the agents ran " << summary.pipeline_runs
        << " time(s) where the baseline alone is expected to succeed";
  }
  if (summary.screen_disagreements > 0) {
    why << ", but " << summary.screen_disagreements
        << " verification(s) decided otherwise without the screen";
  }
  if (occupancy.excess_wrong_way_m > 0.0) {
    why << std::fixed << std::setprecision(1) << ", but it drove " << occupancy.longest_wrong_way_m
        << " m at once against traffic, " << occupancy.excess_wrong_way_m
        << " m beyond what its passes needed";
  }
  if (beyond_goal) {
    why << std::fixed << std::setprecision(1) << ", but it drove " << beyond_goal_m
        << " m beyond its goal";
  }
  if (result.collision_count > 0) {
    why << ": " << result.collision_count << " collision(s), the first with "
        << summary.collisions.front().second << " at t=" << std::fixed << std::setprecision(1)
        << summary.collisions.front().first << " s";
  } else if (!ended_as_expected && operator_chosen && !summary.failures.empty()) {
    const FailureRecord& last = summary.failures.back();
    why << ": last " << toString(last.source) << " FAILURE at " << formatPoint(last.pose) << ": "
        << last.reason;
  } else if (!ended_as_expected && operator_chosen) {
    why << std::fixed << std::setprecision(1) << ": stopped " << result.distance_to_goal_m
        << " m from the goal at t=" << result.end_time_s << " s";
  }
  summary.verdict = why.str();
}

RunRecord toRunRecord(const RunSummary& summary) {
  RunRecord record;
  const nav::EpisodeResult& episode = summary.episode;
  record.scenario = summary.scenario.name;
  record.family = summary.scenario.family;
  record.file = summary.scenario.source;
  record.mode = summary.mode;
  record.outcome = summary.outcome_label;
  record.expected = world::toString(summary.expected);
  record.pass = summary.matchesExpectation();
  record.verdict = summary.verdict;
  record.sim_time_s = episode.end_time_s;
  record.wall_time_s = summary.wall_time_s;
  for (const auto& [time_s, kind] : summary.collisions) ++record.collisions[kind];
  const LaneOccupancy occupancy = laneOccupancy(summary.scenario, episode.trajectory);
  record.oncoming_lane_s = occupancy.oncoming_lane_s;
  record.shoulder_s = occupancy.shoulder_s;
  record.wrong_way_m = occupancy.wrong_way_m;
  record.longest_wrong_way_m = occupancy.longest_wrong_way_m;
  record.excess_wrong_way_m = occupancy.excess_wrong_way_m;
  record.beyond_goal_m = beyondGoal(summary.scenario, episode.trajectory);
  // An operator call ends the route where the car stopped; as in CARLA Leaderboard 2.0, the
  // metres driven against traffic beyond what the passes needed come off the route.
  const double route_m = routeLength(summary.scenario);
  record.route_completion =
      std::max(0.0, routeCompletion(summary.scenario, episode.trajectory,
                                    episode.outcome == nav::EpisodeOutcome::goal_reached) -
                        (route_m > 0.0 ? occupancy.excess_wrong_way_m / route_m : 0.0));
  record.distance_to_goal_m = episode.distance_to_goal_m;
  record.pipeline_runs = summary.pipeline_runs;
  record.swaps = summary.swaps;
  record.operator_calls = episode.operator_message.empty() ? 0 : 1;
  if (summary.operator_cause) record.operator_cause = repair::toString(*summary.operator_cause);
  record.verifications = summary.verifications;
  record.screen_disagreements = summary.screen_disagreements;
  for (const control::Intervention& intervention : episode.interventions) {
    ++record.interventions[control::toString(intervention.kind)];
    record.intervention_events.push_back({intervention.time_s, control::toString(intervention.kind),
                                          intervention.pose, intervention.reason});
  }
  for (const agents::AgentCall& call : summary.agent_calls) {
    AgentUsage& usage = record.agents[call.agent];
    ++usage.calls;
    usage.latency_ms += call.latency_ms;
    usage.prompt_tokens += call.prompt_tokens;
    usage.completion_tokens += call.completion_tokens;
    if (call.tokens_estimated) usage.token_source = "estimated";
  }
  record.pipeline_ms = summary.pipeline_ms;
  record.failures = summary.failures;
  record.repairs = summary.repairs;
  record.library_lookups = summary.library_lookups;
  record.library_stored = summary.library_stored;
  record.run_dir = summary.run_dir;
  return record;
}

namespace {

/// The agents of an agentic run: the endpoint they answer at, their pipeline and the repair
/// loop around it.
struct Agents {
  std::unique_ptr<Endpoint> endpoint;
  std::unique_ptr<agents::Pipeline> pipeline;
  std::unique_ptr<library::PatchLibrary> library;
  std::string library_warning;
  std::unique_ptr<repair::RepairLoop> loop;
};

world::Result<Agents> startAgents(const RunnerSettings& settings, nav::Episode& episode,
                                  const nav::EpisodeSettings& episode_settings, std::ostream& log) {
  auto config = agents::loadAgentsConfig(underRoot(settings.package_root, settings.agents_config));
  if (!config) return world::Error{config.error().describe()};
  if (settings.verify) config->verification.verify = *settings.verify;
  Agents started;
  auto endpoint = Endpoint::ensure(config.value(), log);
  if (!endpoint) return world::Error{endpoint.error()};
  started.endpoint = std::move(endpoint.value());
  auto prompts =
      agents::PromptLibrary::load(underRoot(settings.package_root, config->pipeline.prompts_dir));
  if (!prompts) return world::Error{prompts.error().describe()};
  std::ifstream catalog_file(underRoot(settings.package_root, config->pipeline.catalog));
  if (!catalog_file) return world::Error{"cannot read the catalog " + config->pipeline.catalog};
  const std::string catalog((std::istreambuf_iterator<char>(catalog_file)), {});
  const agents::TreeValidator validator =
      agents::makeBtValidator(episode.factory(), nav::patchValidatorOptions());
  auto pipeline =
      agents::Pipeline::create(config.value(), std::move(prompts.value()), catalog, validator);
  if (!pipeline) return world::Error{pipeline.error().describe()};
  started.pipeline = std::make_unique<agents::Pipeline>(std::move(pipeline.value()));
  verify::VerifierSettings verifier =
      repair::verifierSettings(config->verification, episode_settings.tree_path,
                               episode_settings.tick_rate_hz, episode_settings.services);
  if (settings.audit_screen) verifier.audit_screen = true;
  started.loop =
      std::make_unique<repair::RepairLoop>(*started.pipeline, episode.factory(), verifier);
  if (!settings.patch_library.empty()) {
    library::PatchLibrary::Opened opened = library::PatchLibrary::open(settings.patch_library);
    if (!opened.notice.empty()) log << opened.notice << '\n';
    if (opened.library) {
      started.library = std::move(opened.library);
      repair::LibrarySettings use;
      use.library = started.library.get();
      use.validate = validator;
      use.catalog_version = library::catalogVersion(catalog);
      started.loop->useLibrary(std::move(use));
    } else {
      started.library_warning = opened.warning + "; running without the patch library";
      log << "warning: " << started.library_warning << '\n';
    }
  }
  return started;
}

/// One headless run: the episode, the repair of each root FAILURE through the shared loop,
/// the timeline and the run folder.
class ScenarioRun final : public repair::RepairListener {
 public:
  ScenarioRun(nav::Episode& episode, const RunnerSettings& settings, const Agents* agents,
              RunSummary summary, std::ostream& log)
      : episode_(episode),
        agents_(agents),
        run_dir_(summary.run_dir),
        summary_(std::move(summary)),
        timeline_(log),
        slot_(episode.tree(), kSlotTreeId),
        budget_(settings.budget),
        btlogs_(episode.tree(), run_dir_) {
    startBtlog("baseline", 0.0);
  }

  RunSummary execute() {
    std::ostringstream goal;
    const geometry::Pose2D& target = summary_.scenario.goal;
    goal << std::fixed << std::setprecision(1) << "goal sent: (" << target.x << ", " << target.y
         << ", yaw " << target.yaw << ")";
    timeline_.add(0.0, goal.str());
    summary_.episode = episode_.run([this](nav::Episode& running, const nav::RootFailure& failure) {
      return onFailure(running, failure);
    });
    // The operator was asked by the tree itself, not by the repair loop: a patch's
    // RequestOperator, as the agents planned.
    if (summary_.episode.outcome == nav::EpisodeOutcome::operator_requested &&
        !summary_.operator_cause) {
      summary_.operator_cause = repair::OperatorCause::planned;
    }
    catchUp();
    if (agents_) endPatchAtEpisodeEnd();
    const auto& simulation = episode_.services().simulation();
    for (const auto& event : simulation.collisionEvents()) {
      summary_.collisions.emplace_back(
          event.time_s,
          event.contact.kind == world::Collision::Kind::road_edge
              ? "road_edge"
              : world::toString(simulation.obstacles()[event.contact.obstacle_index].type));
    }
    judgeRun(summary_);
    const auto& result = summary_.episode;
    std::ostringstream ending;
    ending << nav::toString(result.outcome) << ", " << std::fixed << std::setprecision(2)
           << result.distance_to_goal_m << " m from the goal, " << result.collision_count
           << " collisions";
    if (!result.operator_message.empty()) ending << ", operator: " << result.operator_message;
    timeline_.add(result.end_time_s, ending.str());
    summary_.timeline = timeline_.events();
    writeRunFolder();
    return std::move(summary_);
  }

  void progress(const std::string& line) override { timeline_.add(failure_time_s_, line); }

  void pipelineRunStarting(const cv::Mat& frame) override {
    ++summary_.pipeline_runs;
    const std::string name = "descriptor_frame_" + std::to_string(summary_.pipeline_runs) + ".png";
    cv::imwrite((run_dir_ / name).string(), frame);
    summary_.frames.push_back(name);
  }

  void libraryCandidateFinished(const repair::LibraryCandidateResult& candidate) override {
    reports_.push_back(candidate.report);
  }

  void attemptFinished(const repair::RepairAttempt& attempt) override {
    const agents::RunReport& report = attempt.pipeline.report;
    summary_.agent_calls.insert(summary_.agent_calls.end(), report.calls.begin(),
                                report.calls.end());
    summary_.pipeline_ms.push_back(report.total_ms);
    reports_.push_back(attempt.report);
    if (!attempt.verification) return;
    ++summary_.verifications[verify::toString(attempt.verification->decision)];
    summary_.screen_disagreements += attempt.verification->screenDisagrees() ? 1 : 0;
  }

 private:
  nav::FailureResponse onFailure(nav::Episode& running, const nav::RootFailure& failure) {
    const auto failed_at = std::chrono::steady_clock::now();
    const FailureSource source = failureSource(failure.reason, slot_.patched());
    catchUp();
    failure_time_s_ = failure.time_s;
    summary_.failures.push_back({failure.time_s, failure.pose, source, failure.reason});
    const std::string tag = "F" + std::to_string(summary_.failures.size());
    events_.push_back({failure.time_s, failure.pose, tag + " " + toString(source) + " FAILURE"});
    timeline_.add(failure.time_s, std::string(toString(source)) + " FAILURE: " + failure.reason);
    if (!agents_) return nav::FailureResponse::end_episode;
    // The patch in the slot did not get the car through.
    endPendingPatch(library::ReuseEnding::patch_failed, failure.reason);

    const repair::Incident incident{running.scenario().goal, failure.pose};
    if (!budget_.sameIncident(incident)) library_excluded_.clear();
    budget_.enter(incident);
    repair::RepairRequest request;
    request.frame_bgr = running.services().simulation().renderCamera();
    request.failure_context = failureContext(running, failure).toJson();
    request.pipeline_runs_spent = budget_.spent();
    request.pipeline_runs_left = budget_.runsLeft();
    request.library_excluded = library_excluded_;
    if (agents_->loop->usesLibrary()) ++summary_.library_lookups;
    const std::size_t calls_before = summary_.agent_calls.size();
    // What the car perceives now; the scenario gives only the costmap's cell size.
    const repair::PerceiveWorld perceive = [&running] {
      return std::optional<verify::PerceivedWorld>(verify::perceiveWorld(
          verify::senseScene(running.services().perception(), running.services(),
                             running.scenario().grid_resolution_m)));
    };
    const repair::RepairOutcome repaired = agents_->loop->run(request, perceive, *this);
    budget_.spend(repaired.pipeline_runs);
    if (const auto& call = repaired.operator_call) {
      // A spent budget ends the repair before any pipeline run, so no report carries it yet.
      if (repaired.pipeline_runs == 0) reports_.push_back({{"operator_call", toJson(*call)}});
      summary_.operator_cause = call->cause;
      running.services().requestOperator(call->message);
      timeline_.add(failure.time_s, std::string("RequestOperator (") +
                                        repair::toString(call->cause) + "): " + call->message);
      return nav::FailureResponse::end_episode;
    }
    const auto swapped = slot_.load(repaired.patch_xml, nav::patchValidatorOptions());
    if (!swapped) {
      timeline_.add(failure.time_s, "swap rejected: " + swapped.errorText());
      return nav::FailureResponse::end_episode;
    }
    ++summary_.swaps;
    pending_ = repaired;
    collisions_at_swap_ = running.services().simulation().collisionEvents().size();
    startBtlog("patch", running.services().now());
    writeText(run_dir_ / ("patched_tree_" + std::to_string(summary_.swaps) + ".xml"),
              running.tree().toXml());
    summary_.swap_time_s = running.services().now();
    events_.back().label += " -> swap";
    summary_.failure_to_swap_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - failed_at)
            .count());
    RepairRecord record;
    record.source = repair::toString(repaired.source);
    record.repair_ms = summary_.failure_to_swap_ms.back();
    for (std::size_t k = calls_before; k < summary_.agent_calls.size(); ++k) {
      record.tokens +=
          summary_.agent_calls[k].prompt_tokens + summary_.agent_calls[k].completion_tokens;
    }
    record.tokens_saved = repaired.tokens_saved;
    record.ms_saved = repaired.generation_ms_saved;
    summary_.repairs.push_back(record);
    timeline_.add(*summary_.swap_time_s, "swap: AgentPatch loaded, resuming toward the goal");
    return nav::FailureResponse::resume;
  }

  /// The failure report the agents see, from the episode's tree and perception.
  static repair::FailureContext failureContext(nav::Episode& episode,
                                               const nav::RootFailure& failure) {
    repair::FailureContext context;
    const repair::NodePathAndReason split = repair::splitFailureReason(failure.reason);
    context.tree_id = episode.tree().mainTreeId();
    context.failed_node_path = split.failed_node_path;
    context.reason = split.reason;
    context.goal = episode.scenario().goal;
    context.pose = failure.pose;
    context.stamp_s = failure.time_s;
    for (const auto& [key, text] : episode.tree().rootBlackboard()->snapshot()) {
      context.blackboard[key] = text;
    }
    repair::ground(context, episode.services().perception());
    return context;
  }

  /// A patch belongs to its incident: once its part has succeeded, the slot's default goes
  /// back where the tree stands still (the next root FAILURE, the end), so no later start of
  /// the tree runs it again.
  void retireDonePatch() {
    const std::optional<double> done_at = slot_.done();
    if (!done_at) return;
    endPendingPatch(library::ReuseEnding::succeeded, "its part succeeded", *done_at);
    const bt::Result<bool> restored = slot_.restoreDefault();
    if (restored) startBtlog("default", *done_at);
    timeline_.add(*done_at, restored ? std::string(kSlotTreeId) +
                                           " done: its part succeeded; the slot is back to its "
                                           "default"
                                     : "the default of " + std::string(kSlotTreeId) +
                                           " does not load again: " + restored.errorText());
  }

  /// The swapped patch ended so: the library counts a reuse or stores the agents' patch.
  void endPendingPatch(library::ReuseEnding ending, const std::string& detail,
                       std::optional<double> at_s = std::nullopt) {
    if (!pending_) return;
    const repair::RepairOutcome ended = std::move(*pending_);
    pending_.reset();
    const std::size_t collisions_since_swap =
        episode_.services().simulation().collisionEvents().size() - collisions_at_swap_;
    const bool ended_badly = ending != library::ReuseEnding::succeeded || collisions_since_swap > 0;
    if (ended.source == repair::PatchSource::library && ended_badly && ended.library_entry) {
      library_excluded_.push_back(*ended.library_entry);
    }
    const repair::RepairLoop::LibraryUpdate update =
        agents_->loop->patchEnded(ended, ending, detail, collisions_since_swap);
    if (update.stored) ++summary_.library_stored;
    if (!update.line.empty()) timeline_.add(at_s.value_or(episode_.services().now()), update.line);
  }

  /// How the run ended, for a patch still in its slot.
  void endPatchAtEpisodeEnd() {
    const nav::EpisodeResult& result = summary_.episode;
    if (result.outcome == nav::EpisodeOutcome::goal_reached) {
      endPendingPatch(library::ReuseEnding::succeeded, "the goal was reached");
    } else if (!result.operator_message.empty() ||
               result.outcome == nav::EpisodeOutcome::operator_requested) {
      endPendingPatch(library::ReuseEnding::operator_called, result.operator_message);
    } else {
      endPendingPatch(library::ReuseEnding::patch_failed,
                      std::string("the run ended ") + nav::toString(result.outcome));
    }
  }

  /// The next .btlog of the run folder (tree_<n>_<kind>.btlog), for the tree as it is now.
  void startBtlog(const char* kind, double time_s) {
    const auto started = btlogs_.startVersion(tree_versions_.next(kind));
    if (!started) timeline_.add(time_s, "no .btlog for this tree version: " + started.error());
  }

  /// The monitor's interventions join the timeline at the next event, so it stays in order:
  /// those up to `until_s` now, the rest with a later event.
  void showInterventions(double until_s) {
    const auto& interventions = episode_.services().interventions();
    for (; interventions_shown_ < interventions.size() &&
           interventions[interventions_shown_].time_s <= until_s;
         ++interventions_shown_) {
      const control::Intervention& intervention = interventions[interventions_shown_];
      timeline_.add(intervention.time_s, std::string("collision monitor ") +
                                             control::toString(intervention.kind) + ": " +
                                             intervention.reason);
    }
  }

  /// What happened up to now, in time order: the interventions before the patch was done,
  /// its end, then the later ones.
  void catchUp() {
    if (const std::optional<double> done_at = slot_.done()) showInterventions(*done_at);
    retireDonePatch();
    showInterventions(std::numeric_limits<double>::infinity());
  }

  void writeRunFolder() const {
    const nav::EpisodeResult& result = summary_.episode;
    writeText(run_dir_ / "final_tree.xml", episode_.tree().toXml());
    writeText(run_dir_ / "report.json", reports_.dump(2));
    writeText(run_dir_ / "timeline.txt", timeline_.text());
    writeText(run_dir_ / "trajectory.csv", trajectoryCsv(result.trajectory));
    TopDownMarks marks;
    marks.trajectory = result.trajectory;
    marks.events = events_;
    const auto first_swap = std::find_if(events_.begin(), events_.end(), [](const TopDownEvent& e) {
      return e.label.find("swap") != std::string::npos;
    });
    if (first_swap != events_.end()) marks.swap_time_s = first_swap->time_s;
    cv::imwrite((run_dir_ / "top_down.png").string(), renderTopDown(summary_.scenario, marks));
  }

  nav::Episode& episode_;
  const Agents* agents_;  ///< null in a baseline run
  const fs::path run_dir_;
  RunSummary summary_;
  Timeline timeline_;
  bt::PatchSlot slot_;
  repair::IncidentBudget budget_;
  bt::TreeVersions tree_versions_;
  bt::BtlogSeries btlogs_;  ///< one .btlog per version of the tree
  nlohmann::json reports_ = nlohmann::json::array();
  std::vector<TopDownEvent> events_;
  std::size_t interventions_shown_ = 0;
  double failure_time_s_ = 0.0;  ///< the sim time of the failure being repaired
  /// The repair of the patch in the slot until it ends, and the collisions before its swap.
  std::optional<repair::RepairOutcome> pending_;
  std::size_t collisions_at_swap_ = 0;
  /// Library entries whose reuse ended badly in the current incident.
  std::vector<std::int64_t> library_excluded_;
};

}  // namespace

world::Result<RunSummary> runScenario(const std::string& scenario_path,
                                      const RunnerSettings& settings, std::ostream& log) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto scenario = world::loadScenario(scenario_path);
  if (!scenario) return world::Error{scenario.error()};

  auto loaded = nav::loadEpisodeSettings(underRoot(settings.package_root, "config"));
  if (!loaded) return world::Error{loaded.error()};
  nav::EpisodeSettings episode_settings = loaded.value();
  episode_settings.tree_path = underRoot(settings.package_root, kBaselineTree);
  if (settings.sensing_noise) {
    nav::InProcessSettings& services = episode_settings.services;
    services.perception.sensing_noise.enabled = *settings.sensing_noise;
    services.simulation =
        nav::withSensingNoise(services.simulation, services.perception.sensing_noise);
  }
  auto created = nav::Episode::create(scenario.value(), episode_settings);
  if (!created) return world::Error{created.error()};
  nav::Episode& episode = *created.value();
  if (const auto problem = startProblem(episode.services().simulation())) {
    return world::Error{scenario->source + ": " + *problem};
  }

  std::optional<Agents> agents;
  if (settings.use_agents) {
    auto started = startAgents(settings, episode, episode_settings, log);
    if (!started) return world::Error{started.error()};
    agents = std::move(started.value());
  }

  RunSummary summary;
  summary.scenario = scenario.value();
  summary.mode = settings.use_agents ? "agentic" : "baseline";
  summary.expected = settings.use_agents ? scenario->expect.agentic : scenario->expect.baseline;
  summary.run_dir =
      settings.output_dir.empty() ? defaultRunDir(scenario->name) : settings.output_dir;
  const fs::path run_dir(summary.run_dir);
  std::error_code mkdir_error;
  fs::create_directories(run_dir, mkdir_error);
  if (mkdir_error) {
    return world::Error{"cannot create the run folder " + run_dir.string() + ": " +
                        mkdir_error.message()};
  }
  writeText(run_dir / "baseline_tree.xml", episode.tree().toXml());
  log << "scenario " << scenario->name << " (" << scenario->source << "), "
      << (agents ? "agents on, endpoint " + agents->endpoint->baseUrl() +
                       (agents->loop->verifies() ? ", patches verified before the swap"
                                                 : ", patches swapped unverified")
                 : "baseline only")
      << '\n';

  if (agents) summary.library_warning = agents->library_warning;
  ScenarioRun run(episode, settings, agents ? &*agents : nullptr, std::move(summary), log);
  RunSummary finished = run.execute();
  finished.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return finished;
}

}  // namespace p2p::runner
