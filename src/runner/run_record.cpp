#include "prompts_to_pavement/runner/run_record.hpp"

#include "prompts_to_pavement/repair/failure_context.hpp"

#include <algorithm>

namespace p2p::runner {

const char* toString(FailureSource source) {
  return source == FailureSource::patch ? "patch" : "baseline";
}

int RunRecord::collisionCount() const {
  int count = 0;
  for (const auto& [kind, n] : collisions) count += n;
  return count;
}

int RunRecord::interventionCount() const {
  int count = 0;
  for (const auto& [kind, n] : interventions) count += n;
  return count;
}

namespace {

geometry::Pose2D poseFromJson(const nlohmann::json& json) {
  return {json.at("x").get<double>(), json.at("y").get<double>(), json.at("yaw").get<double>()};
}

}  // namespace

nlohmann::json toJson(const RunRecord& record) {
  nlohmann::json agents = nlohmann::json::object();
  for (const auto& [name, usage] : record.agents) {
    agents[name] = {{"calls", usage.calls},
                    {"latency_ms", usage.latency_ms},
                    {"prompt_tokens", usage.prompt_tokens},
                    {"completion_tokens", usage.completion_tokens},
                    {"tokens", usage.token_source}};
  }
  nlohmann::json failures = nlohmann::json::array();
  for (const FailureRecord& failure : record.failures) {
    failures.push_back({{"t", failure.time_s},
                        {"pose", repair::poseJson(failure.pose)},
                        {"source", toString(failure.source)},
                        {"reason", failure.reason}});
  }
  nlohmann::json intervention_events = nlohmann::json::array();
  for (const InterventionRecord& event : record.intervention_events) {
    intervention_events.push_back({{"t", event.time_s},
                                   {"kind", event.kind},
                                   {"pose", repair::poseJson(event.pose)},
                                   {"reason", event.reason}});
  }
  return {{"scenario", record.scenario},
          {"family", record.family},
          {"file", record.file},
          {"mode", record.mode},
          {"outcome", record.outcome},
          {"expected", record.expected},
          {"pass", record.pass},
          {"verdict", record.verdict},
          {"sim_time_s", record.sim_time_s},
          {"wall_time_s", record.wall_time_s},
          {"collisions", record.collisions},
          {"route_completion", record.route_completion},
          {"distance_to_goal_m", record.distance_to_goal_m},
          {"oncoming_lane_s", record.oncoming_lane_s},
          {"shoulder_s", record.shoulder_s},
          {"pipeline_runs", record.pipeline_runs},
          {"swaps", record.swaps},
          {"operator_calls", record.operator_calls},
          {"operator_cause", record.operator_cause},
          {"verifications", record.verifications},
          {"screen_disagreements", record.screen_disagreements},
          {"interventions", record.interventions},
          {"intervention_events", intervention_events},
          {"agents", agents},
          {"pipeline_ms", record.pipeline_ms},
          {"failures", failures},
          {"run_dir", record.run_dir}};
}

RunRecord runRecordFromJson(const nlohmann::json& json) {
  RunRecord record;
  record.scenario = json.at("scenario").get<std::string>();
  record.family = json.at("family").get<std::string>();
  record.file = json.at("file").get<std::string>();
  record.mode = json.at("mode").get<std::string>();
  record.outcome = json.at("outcome").get<std::string>();
  record.expected = json.at("expected").get<std::string>();
  record.pass = json.at("pass").get<bool>();
  record.verdict = json.at("verdict").get<std::string>();
  record.sim_time_s = json.at("sim_time_s").get<double>();
  record.wall_time_s = json.at("wall_time_s").get<double>();
  record.collisions = json.at("collisions").get<std::map<std::string, int>>();
  record.route_completion = json.at("route_completion").get<double>();
  record.distance_to_goal_m = json.at("distance_to_goal_m").get<double>();
  record.oncoming_lane_s = json.at("oncoming_lane_s").get<double>();
  record.shoulder_s = json.at("shoulder_s").get<double>();
  record.pipeline_runs = json.at("pipeline_runs").get<int>();
  record.swaps = json.at("swaps").get<int>();
  record.operator_calls = json.at("operator_calls").get<int>();
  record.operator_cause = json.value("operator_cause", std::string());
  // Records written before patches were verified have none.
  record.verifications =
      json.value("verifications", nlohmann::json::object()).get<std::map<std::string, int>>();
  record.screen_disagreements = json.value("screen_disagreements", 0);
  record.interventions = json.at("interventions").get<std::map<std::string, int>>();
  for (const auto& event : json.at("intervention_events")) {
    record.intervention_events.push_back(
        {event.at("t").get<double>(), event.at("kind").get<std::string>(),
         poseFromJson(event.at("pose")), event.at("reason").get<std::string>()});
  }
  for (const auto& [name, usage] : json.at("agents").items()) {
    AgentUsage& out = record.agents[name];
    out.calls = usage.at("calls").get<int>();
    out.latency_ms = usage.at("latency_ms").get<double>();
    out.prompt_tokens = usage.at("prompt_tokens").get<int>();
    out.completion_tokens = usage.at("completion_tokens").get<int>();
    out.token_source = usage.at("tokens").get<std::string>();
  }
  record.pipeline_ms = json.at("pipeline_ms").get<std::vector<double>>();
  for (const auto& failure : json.at("failures")) {
    record.failures.push_back({failure.at("t").get<double>(), poseFromJson(failure.at("pose")),
                               failure.at("source").get<std::string>() == "patch"
                                   ? FailureSource::patch
                                   : FailureSource::baseline,
                               failure.at("reason").get<std::string>()});
  }
  record.run_dir = json.at("run_dir").get<std::string>();
  return record;
}

double routeCompletion(const world::Scenario& scenario,
                       const std::vector<nav::TrajectorySample>& trajectory, bool goal_reached) {
  if (goal_reached) return 1.0;
  const world::Road& road = scenario.road;
  const double start = road.locate(geometry::position(scenario.ego)).station_m;
  const double route = road.locate(geometry::position(scenario.goal)).station_m - start;
  if (std::abs(route) < 1e-6) return 0.0;
  double best = 0.0;
  for (const auto& sample : trajectory) {
    const double progress =
        (road.locate(geometry::position(sample.pose)).station_m - start) / route;
    best = std::max(best, progress);
  }
  return std::clamp(best, 0.0, 1.0);
}

LaneOccupancy laneOccupancy(const world::Scenario& scenario,
                            const std::vector<nav::TrajectorySample>& trajectory) {
  const world::LaneDirection own = world::egoLaneDirection(scenario);
  LaneOccupancy occupancy;
  for (std::size_t i = 0; i + 1 < trajectory.size(); ++i) {
    const double dt = trajectory[i + 1].time_s - trajectory[i].time_s;
    const geometry::Vec2 point = geometry::position(trajectory[i].pose);
    if (const auto lane = scenario.road.laneAt(point)) {
      if (lane->direction != own) occupancy.oncoming_lane_s += dt;
    } else if (scenario.road.surfaceAt(point) == world::Surface::shoulder) {
      occupancy.shoulder_s += dt;
    }
  }
  return occupancy;
}

}  // namespace p2p::runner
