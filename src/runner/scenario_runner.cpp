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
#include "prompts_to_pavement/bt/patch_slot.hpp"
#include "prompts_to_pavement/nav/grounded_context.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/package/package_root.hpp"
#include "prompts_to_pavement/runner/endpoint.hpp"
#include "prompts_to_pavement/runner/top_down_view.hpp"
#include "prompts_to_pavement/verify/perceived_world.hpp"
#include "prompts_to_pavement/verify/verifier.hpp"

namespace p2p::runner {
namespace fs = std::filesystem;
namespace {

constexpr const char* kSlotTreeId = "AgentPatch";
constexpr const char* kBaselineTree = "trees/navigate_to_pose_w_replanning_and_recovery.xml";

using package::underRoot;

/// The failure report the agents see: the fields of msg/BtFailure.
nlohmann::json failureContext(nav::Episode& episode, const nav::RootFailure& failure) {
  const auto separator = failure.reason.find(": ");
  const std::string reason =
      separator == std::string::npos ? failure.reason : failure.reason.substr(separator + 2);
  nlohmann::json blackboard = nlohmann::json::object();
  for (const auto& [key, text] : episode.tree().rootBlackboard()->snapshot())
    blackboard[key] = text;
  // What the car senses: the HD map of the road, the returns of its latest LiDAR scan and
  // the tracks of all its scans.
  const nav::RoadPerception& perception = episode.services().perception();
  return {{"tree_id", episode.tree().mainTreeId()},
          {"failed_node_path",
           separator == std::string::npos ? "" : failure.reason.substr(0, separator)},
          {"reason", reason},
          {"goal", poseJson(episode.scenario().goal)},
          {"pose", poseJson(failure.pose)},
          {"stamp_s", failure.time_s},
          {"blackboard", blackboard},
          {"grounded", nav::groundedContext(perception, failure.pose, reason)}};
}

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

/// Unusable input: a car that starts inside an obstacle or not wholly on the road.
std::optional<std::string> startProblem(const sim::Simulation& simulation) {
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

std::string formatMs(double ms) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(1) << ms << " ms";
  return out.str();
}

/// The report lines of one agent call, for the timeline.
std::string describeCall(const agents::AgentCall& call) {
  std::ostringstream out;
  out << call.agent;
  if (call.agent == "generator") {
    out << " [sub-goal " << call.subgoal_index + 1;
    if (call.attempt > 0) out << ", re-ask " << call.attempt;
    out << ']';
  }
  out << ": " << formatMs(call.latency_ms) << ", " << call.prompt_tokens << " + "
      << call.completion_tokens << " tokens" << (call.tokens_estimated ? " (estimated)" : "");
  if (!call.error.empty()) out << ", error: " << call.error;
  return out.str();
}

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
  const bool as_expected = summary.outcome && *summary.outcome == summary.expected;
  // A scene the baseline handles alone must not cost a pipeline run.
  const bool agents_needless = summary.mode == "agentic" && summary.pipeline_runs > 0 &&
                               summary.scenario.expect.baseline == world::ExpectedOutcome::success;
  const bool ended_as_expected = as_expected && !agents_needless;
  summary.passed = ended_as_expected && summary.screen_disagreements == 0;
  std::ostringstream why;
  why << summary.outcome_label;
  if (as_expected) {
    why << " as expected";
  } else {
    why << ", expected " << world::toString(summary.expected);
  }
  if (agents_needless) {
    why << ", but the agents ran " << summary.pipeline_runs
        << " time(s) where the baseline alone is expected to succeed";
  }
  if (summary.screen_disagreements > 0) {
    why << ", but " << summary.screen_disagreements
        << " verification(s) decided otherwise without the screen";
  }
  if (result.collision_count > 0) {
    why << ": " << result.collision_count << " collision(s), the first with "
        << summary.collisions.front().second << " at t=" << std::fixed << std::setprecision(1)
        << summary.collisions.front().first << " s";
  } else if (!ended_as_expected && !summary.failures.empty()) {
    const FailureRecord& last = summary.failures.back();
    why << ": last " << toString(last.source) << " FAILURE at " << formatPoint(last.pose) << ": "
        << last.reason;
  } else if (!ended_as_expected) {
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
  // An operator call ends the route where the car stopped.
  record.route_completion = routeCompletion(summary.scenario, episode.trajectory,
                                            episode.outcome == nav::EpisodeOutcome::goal_reached);
  record.distance_to_goal_m = episode.distance_to_goal_m;
  const LaneOccupancy occupancy = laneOccupancy(summary.scenario, episode.trajectory);
  record.oncoming_lane_s = occupancy.oncoming_lane_s;
  record.shoulder_s = occupancy.shoulder_s;
  record.pipeline_runs = summary.pipeline_runs;
  record.swaps = summary.swaps;
  record.operator_calls = episode.operator_message.empty() ? 0 : 1;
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
  record.run_dir = summary.run_dir;
  return record;
}

verify::VerifierSettings verifierSettings(const agents::VerificationConfig& config,
                                          const std::string& tree_path, double tick_rate_hz,
                                          const nav::InProcessSettings& services) {
  verify::VerifierSettings settings;
  settings.enabled = config.verify;
  settings.copies.copies = config.copies;
  settings.copies.seed = config.seed;
  settings.copies.unseen_traffic = config.unseen_traffic;
  settings.copies.sensor_range_m = services.simulation.lidar.max_range_m;
  settings.rollout.tree_path = tree_path;
  settings.rollout.tick_rate_hz = tick_rate_hz;
  settings.rollout.horizon_s = config.horizon_s;
  settings.rollout.services = verify::rolloutServices(services, config.rollout_batch_size);
  // A screen no cheaper than the full rollout would only double the work.
  if (config.screen_batch_size < settings.rollout.services.mppi.batch_size) {
    settings.screen_batch_size = config.screen_batch_size;
  }
  settings.audit_screen = config.audit_screen;
  settings.threads = config.threads;
  settings.max_search_candidates = config.max_search_candidates;
  return settings;
}

world::Result<RunSummary> runScenario(const std::string& scenario_path,
                                      const RunnerSettings& settings, std::ostream& log) {
  const auto wall_start = std::chrono::steady_clock::now();
  auto scenario = world::loadScenario(scenario_path);
  if (!scenario) return world::Error{scenario.error()};

  auto loaded = nav::loadEpisodeSettings(underRoot(settings.package_root, "config"));
  if (!loaded) return world::Error{loaded.error()};
  nav::EpisodeSettings episode_settings = loaded.value();
  episode_settings.tree_path = underRoot(settings.package_root, kBaselineTree);
  auto created = nav::Episode::create(scenario.value(), episode_settings);
  if (!created) return world::Error{created.error()};
  nav::Episode& episode = *created.value();
  if (const auto problem = startProblem(episode.services().simulation())) {
    return world::Error{scenario->source + ": " + *problem};
  }

  std::unique_ptr<agents::Pipeline> pipeline;
  std::unique_ptr<Endpoint> endpoint;
  verify::VerifierSettings verifier;
  verifier.enabled = false;
  if (settings.use_agents) {
    auto config =
        agents::loadAgentsConfig(underRoot(settings.package_root, settings.agents_config));
    if (!config) return world::Error{config.error().describe()};
    if (settings.verify) config->verification.verify = *settings.verify;
    auto started = Endpoint::ensure(config.value(), log);
    if (!started) return world::Error{started.error()};
    endpoint = std::move(started.value());
    auto prompts =
        agents::PromptLibrary::load(underRoot(settings.package_root, config->pipeline.prompts_dir));
    if (!prompts) return world::Error{prompts.error().describe()};
    std::ifstream catalog_file(underRoot(settings.package_root, config->pipeline.catalog));
    if (!catalog_file) return world::Error{"cannot read the catalog " + config->pipeline.catalog};
    const std::string catalog((std::istreambuf_iterator<char>(catalog_file)), {});
    auto made = agents::Pipeline::create(
        config.value(), std::move(prompts.value()), catalog,
        agents::makeBtValidator(episode.factory(), nav::patchValidatorOptions()));
    if (!made) return world::Error{made.error().describe()};
    pipeline = std::make_unique<agents::Pipeline>(std::move(made.value()));
    verifier = verifierSettings(config->verification, episode_settings.tree_path,
                                episode_settings.tick_rate_hz, episode_settings.services);
    if (settings.audit_screen) verifier.audit_screen = true;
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

  Timeline timeline(log);
  log << "scenario " << scenario->name << " (" << scenario->source << "), "
      << (settings.use_agents ? "agents on, endpoint " + endpoint->baseUrl() +
                                    (verifier.enabled ? ", patches verified before the swap"
                                                      : ", patches swapped unverified")
                              : "baseline only")
      << '\n';
  std::ostringstream goal;
  goal << std::fixed << std::setprecision(1) << "goal sent: (" << scenario->goal.x << ", "
       << scenario->goal.y << ", yaw " << scenario->goal.yaw << ")";
  timeline.add(0.0, goal.str());

  // A patch belongs to its incident: once its part has succeeded, the slot's default goes
  // back where the tree stands still (the next root FAILURE, the end), so no later start
  // of the tree runs it again.
  bt::PatchSlot slot(episode.tree(), kSlotTreeId);
  const auto retireDonePatch = [&] {
    const std::optional<double> done_at = slot.done();
    if (!done_at) return;
    const bt::Result<bool> restored = slot.restoreDefault();
    timeline.add(*done_at, restored ? std::string(kSlotTreeId) +
                                          " done: its part succeeded; the slot is back to its "
                                          "default"
                                    : "the default of " + std::string(kSlotTreeId) +
                                          " does not load again: " + restored.errorText());
  };

  nlohmann::json reports = nlohmann::json::array();
  std::vector<TopDownEvent> events;
  // The monitor's interventions join the timeline at the next event, so it stays in order:
  // those up to `until_s` now, the rest with a later event.
  std::size_t interventions_shown = 0;
  const auto showInterventions = [&](double until_s) {
    const auto& interventions = episode.services().interventions();
    for (; interventions_shown < interventions.size() &&
           interventions[interventions_shown].time_s <= until_s;
         ++interventions_shown) {
      const control::Intervention& intervention = interventions[interventions_shown];
      timeline.add(intervention.time_s, std::string("collision monitor ") +
                                            control::toString(intervention.kind) + ": " +
                                            intervention.reason);
    }
  };
  // What happened up to now, in time order: the interventions before the patch was done,
  // its end, then the later ones.
  const auto catchUp = [&] {
    if (const std::optional<double> done_at = slot.done()) showInterventions(*done_at);
    retireDonePatch();
    showInterventions(std::numeric_limits<double>::infinity());
  };
  const auto on_failure = [&](nav::Episode& running,
                              const nav::RootFailure& failure) -> nav::FailureResponse {
    const auto failed_at = std::chrono::steady_clock::now();
    const FailureSource source = failureSource(failure.reason, slot.patched());
    catchUp();
    summary.failures.push_back({failure.time_s, failure.pose, source, failure.reason});
    const std::string tag = "F" + std::to_string(summary.failures.size());
    events.push_back({failure.time_s, failure.pose, tag + " " + toString(source) + " FAILURE"});
    timeline.add(failure.time_s, std::string(toString(source)) + " FAILURE: " + failure.reason);
    if (!pipeline) return nav::FailureResponse::end_episode;
    if (summary.pipeline_runs >= settings.max_patch_attempts) {
      const std::string message = "no patch after " + std::to_string(summary.pipeline_runs) +
                                  " attempts; stopped and waiting for an operator";
      running.services().requestOperator(message);
      timeline.add(failure.time_s, "RequestOperator: " + message);
      return nav::FailureResponse::end_episode;
    }
    agents::PipelineInput input;
    input.frame_bgr = running.services().simulation().renderCamera();
    input.failure_context = failureContext(running, failure);
    std::string patch_xml;
    // Each pass: one pipeline run, then the verification of its patch; a rejected patch's
    // findings go to the next run while patch attempts remain.
    while (patch_xml.empty()) {
      ++summary.pipeline_runs;
      const std::string frame =
          "descriptor_frame_" + std::to_string(summary.pipeline_runs) + ".png";
      cv::imwrite((run_dir / frame).string(), input.frame_bgr);
      summary.frames.push_back(frame);
      const agents::PipelineResult result = pipeline->run(input);
      nlohmann::json report = result.report.toJson();
      summary.agent_calls.insert(summary.agent_calls.end(), result.report.calls.begin(),
                                 result.report.calls.end());
      summary.pipeline_ms.push_back(result.report.total_ms);
      for (const auto& call : result.report.calls) timeline.add(failure.time_s, describeCall(call));
      if (result.outcome != agents::PipelineOutcome::kPatched) {
        reports.push_back(report);
        const std::string message =
            std::string("agents: ") + agents::toString(result.outcome) + ": " + result.reason;
        running.services().requestOperator(message);
        timeline.add(failure.time_s, "RequestOperator: " + message);
        return nav::FailureResponse::end_episode;
      }
      timeline.add(failure.time_s, "validator: patch accepted (" +
                                       std::to_string(result.report.validator_messages.size()) +
                                       " problems fixed by re-asks), pipeline " +
                                       formatMs(result.report.total_ms));
      if (!verifier.enabled) {
        reports.push_back(report);
        patch_xml = result.xml;
        break;
      }
      // What the car perceives now; the scenario gives only the costmap's cell size.
      const verify::PerceivedWorld world = verify::perceiveWorld(
          verify::senseScene(running.services().perception(), running.services(),
                             running.scenario().grid_resolution_m));
      verify::VerifierSettings verifying = verifier;
      verifying.progress = [&](const std::string& line) { timeline.add(failure.time_s, line); };
      const verify::Verification verification =
          verify::verifyAndTune(world, result.xml, running.factory(), verifying);
      report["verification"] = verification.toJson();
      reports.push_back(report);
      ++summary.verifications[verify::toString(verification.decision)];
      summary.screen_disagreements += verification.screenDisagrees() ? 1 : 0;
      timeline.add(failure.time_s, verification.summary());
      if (verification.decision != verify::Decision::rejected) {
        patch_xml = verification.xml;
        break;
      }
      if (summary.pipeline_runs >= settings.max_patch_attempts) {
        const std::string message =
            "no patch passes verification after " + std::to_string(summary.pipeline_runs) +
            " attempts; stopped and waiting for an operator: " + verification.reason();
        running.services().requestOperator(message);
        timeline.add(failure.time_s, "RequestOperator: " + message);
        return nav::FailureResponse::end_episode;
      }
      input.failure_context["verification_findings"] = verification.verdict.findings();
      timeline.add(failure.time_s, "re-asking the agents with the verification's findings");
    }
    const auto swapped = slot.load(patch_xml, nav::patchValidatorOptions());
    if (!swapped) {
      timeline.add(failure.time_s, "swap rejected: " + swapped.errorText());
      return nav::FailureResponse::end_episode;
    }
    ++summary.swaps;
    writeText(run_dir / ("patched_tree_" + std::to_string(summary.swaps) + ".xml"),
              running.tree().toXml());
    summary.swap_time_s = running.services().now();
    events.back().label += " -> swap";
    summary.failure_to_swap_ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - failed_at)
            .count());
    timeline.add(*summary.swap_time_s, "swap: AgentPatch loaded, resuming toward the goal");
    return nav::FailureResponse::resume;
  };

  summary.episode = episode.run(on_failure);
  catchUp();
  const auto& simulation = episode.services().simulation();
  for (const auto& event : simulation.collisionEvents()) {
    summary.collisions.emplace_back(
        event.time_s,
        event.contact.kind == world::Collision::Kind::road_edge
            ? "road_edge"
            : world::toString(simulation.obstacles()[event.contact.obstacle_index].type));
  }
  judgeRun(summary);
  const auto& result = summary.episode;
  std::ostringstream ending;
  ending << nav::toString(result.outcome) << ", " << std::fixed << std::setprecision(2)
         << result.distance_to_goal_m << " m from the goal, " << result.collision_count
         << " collisions";
  if (!result.operator_message.empty()) ending << ", operator: " << result.operator_message;
  timeline.add(result.end_time_s, ending.str());
  summary.timeline = timeline.events();

  writeText(run_dir / "final_tree.xml", episode.tree().toXml());
  writeText(run_dir / "report.json", reports.dump(2));
  writeText(run_dir / "timeline.txt", timeline.text());
  writeText(run_dir / "trajectory.csv", trajectoryCsv(result.trajectory));
  TopDownMarks marks;
  marks.trajectory = result.trajectory;
  marks.events = events;
  const auto first_swap = std::find_if(events.begin(), events.end(), [](const TopDownEvent& e) {
    return e.label.find("swap") != std::string::npos;
  });
  if (first_swap != events.end()) marks.swap_time_s = first_swap->time_s;
  cv::imwrite((run_dir / "top_down.png").string(), renderTopDown(summary.scenario, marks));

  summary.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  return summary;
}

}  // namespace p2p::runner
