#include "prompts_to_pavement/runner/run_record.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <utility>

#include "prompts_to_pavement/repair/failure_context.hpp"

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
  nlohmann::json repairs = nlohmann::json::array();
  for (const RepairRecord& repair : record.repairs) {
    repairs.push_back({{"source", repair.source},
                       {"repair_ms", repair.repair_ms},
                       {"tokens", repair.tokens},
                       {"tokens_saved", repair.tokens_saved},
                       {"ms_saved", repair.ms_saved}});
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
          {"wrong_way_m", record.wrong_way_m},
          {"longest_wrong_way_m", record.longest_wrong_way_m},
          {"excess_wrong_way_m", record.excess_wrong_way_m},
          {"beyond_goal_m", record.beyond_goal_m},
          {"verifications", record.verifications},
          {"screen_disagreements", record.screen_disagreements},
          {"interventions", record.interventions},
          {"intervention_events", intervention_events},
          {"agents", agents},
          {"pipeline_ms", record.pipeline_ms},
          {"failures", failures},
          {"repairs", repairs},
          {"library_lookups", record.library_lookups},
          {"library_stored", record.library_stored},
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
  record.wrong_way_m = json.value("wrong_way_m", 0.0);
  record.longest_wrong_way_m = json.value("longest_wrong_way_m", 0.0);
  record.excess_wrong_way_m = json.value("excess_wrong_way_m", 0.0);
  record.beyond_goal_m = json.value("beyond_goal_m", 0.0);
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
  // Records written before the patch library have no repairs.
  for (const auto& repair : json.value("repairs", nlohmann::json::array())) {
    record.repairs.push_back({repair.at("source").get<std::string>(),
                              repair.at("repair_ms").get<double>(), repair.at("tokens").get<int>(),
                              repair.at("tokens_saved").get<int>(),
                              repair.at("ms_saved").get<double>()});
  }
  record.library_lookups = json.value("library_lookups", 0);
  record.library_stored = json.value("library_stored", 0);
  record.run_dir = json.at("run_dir").get<std::string>();
  return record;
}

namespace {

double stationOf(const world::Scenario& scenario, const geometry::Pose2D& pose) {
  return scenario.road.locate(geometry::position(pose)).station_m;
}

}  // namespace

double routeLength(const world::Scenario& scenario) {
  return std::abs(stationOf(scenario, scenario.goal) - stationOf(scenario, scenario.ego));
}

double routeCompletion(const world::Scenario& scenario,
                       const std::vector<nav::TrajectorySample>& trajectory, bool goal_reached) {
  if (goal_reached) return 1.0;
  const world::Road& road = scenario.road;
  const double start = stationOf(scenario, scenario.ego);
  const double route = stationOf(scenario, scenario.goal) - start;
  if (std::abs(route) < 1e-6) return 0.0;
  double best = 0.0;
  for (const auto& sample : trajectory) {
    const double progress =
        (road.locate(geometry::position(sample.pose)).station_m - start) / route;
    best = std::max(best, progress);
  }
  return std::clamp(best, 0.0, 1.0);
}

namespace {

/// The stretch of a trajectory between two samples in lanes of the other direction.
struct WrongWayStretch {
  double length_m = 0.0;
  double min_station_m = 0.0;
  double max_station_m = 0.0;
  double start_s = 0.0;
  double end_s = 0.0;
};

/// The along-road length of the blockage that the obstacles outside lanes of the other
/// direction make beside `stretch`, each where it stood at the stretch's start or its middle
/// (a blocker that drives off during the pass may be ahead of the stretch by its middle).
/// Obstacles closer together along the road than a pass's return gap are one blockage, as
/// the cones of a taper are: the car cannot return between them.
double blockageBeside(const world::Scenario& scenario, const WrongWayStretch& stretch,
                      world::LaneDirection own) {
  const world::Road& road = scenario.road;
  const double middle_s = 0.5 * (stretch.start_s + stretch.end_s);
  std::vector<std::pair<double, double>> spans;
  for (const world::Obstacle& obstacle : scenario.obstacles) {
    for (const double time_s : {stretch.start_s, middle_s}) {
      const geometry::Pose2D pose = obstacle.poseAt(time_s);
      const auto lane = road.laneAt(geometry::position(pose));
      if (lane && lane->direction != own) continue;
      const geometry::PolylineProjection at = road.locate(geometry::position(pose));
      const double relative_yaw = pose.yaw - at.heading_rad;
      const double half_along = 0.5 * (std::abs(obstacle.length * std::cos(relative_yaw)) +
                                       std::abs(obstacle.width * std::sin(relative_yaw)));
      if (at.station_m + half_along >= stretch.min_station_m &&
          at.station_m - half_along <= stretch.max_station_m) {
        spans.push_back({at.station_m - half_along, at.station_m + half_along});
        break;
      }
    }
  }
  std::sort(spans.begin(), spans.end());
  double length_m = 0.0;
  for (std::size_t i = 0; i < spans.size();) {
    auto [from_m, to_m] = spans[i];
    for (++i; i < spans.size() && spans[i].first - to_m < nav::kPassReturnGap_m; ++i) {
      to_m = std::max(to_m, spans[i].second);
    }
    length_m += to_m - from_m;
  }
  return length_m;
}

}  // namespace

LaneOccupancy laneOccupancy(const world::Scenario& scenario,
                            const std::vector<nav::TrajectorySample>& trajectory) {
  const world::LaneDirection own = world::egoLaneDirection(scenario);
  LaneOccupancy occupancy;
  std::optional<WrongWayStretch> stretch;
  const auto endStretch = [&] {
    if (!stretch) return;
    occupancy.longest_wrong_way_m = std::max(occupancy.longest_wrong_way_m, stretch->length_m);
    const double allowance_m = nav::passAllowance(blockageBeside(scenario, *stretch, own));
    occupancy.excess_wrong_way_m += std::max(0.0, stretch->length_m - allowance_m);
    stretch.reset();
  };
  for (std::size_t i = 0; i + 1 < trajectory.size(); ++i) {
    const double dt = trajectory[i + 1].time_s - trajectory[i].time_s;
    const geometry::Vec2 point = geometry::position(trajectory[i].pose);
    const auto lane = scenario.road.laneAt(point);
    if (!lane || lane->direction == own) {
      endStretch();
      if (!lane && scenario.road.surfaceAt(point) == world::Surface::shoulder) {
        occupancy.shoulder_s += dt;
      }
      continue;
    }
    occupancy.oncoming_lane_s += dt;
    const double step_m = (geometry::position(trajectory[i + 1].pose) - point).norm();
    occupancy.wrong_way_m += step_m;
    const double station_m = scenario.road.locate(point).station_m;
    if (!stretch) stretch = WrongWayStretch{0.0, station_m, station_m, trajectory[i].time_s, 0.0};
    stretch->length_m += step_m;
    stretch->min_station_m = std::min(stretch->min_station_m, station_m);
    stretch->max_station_m = std::max(stretch->max_station_m, station_m);
    stretch->end_s = trajectory[i + 1].time_s;
  }
  endStretch();
  return occupancy;
}

double beyondGoal(const world::Scenario& scenario,
                  const std::vector<nav::TrajectorySample>& trajectory) {
  const double start = stationOf(scenario, scenario.ego);
  const double goal = stationOf(scenario, scenario.goal);
  const double direction = goal >= start ? 1.0 : -1.0;
  double beyond = 0.0;
  for (const auto& sample : trajectory) {
    const double station = scenario.road.locate(geometry::position(sample.pose)).station_m;
    beyond = std::max(beyond, direction * (station - goal));
  }
  return beyond;
}

}  // namespace p2p::runner
