// In-process drives: a patch rolled out in one copy of the perceived world, and the
// baseline's drive to the first failure, where the car perceives the world that is copied.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include "prompts_to_pavement/bt/logger.hpp"
#include "prompts_to_pavement/bt/node.hpp"
#include "prompts_to_pavement/nav/episode.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/verify/verifier.hpp"
#include "text_format.hpp"
#include "unseen_traffic.hpp"

namespace p2p::verify {
namespace {

using detail::fixed1;
using detail::place;
using geometry::Vec2;

constexpr const char* kSlotTreeId = "AgentPatch";

/// The planner's wall-clock safety net in a rollout: far above any bounded search.
constexpr double kRolloutPlanWallNet_ms = 60000.0;

double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

/// Gap between two boxes; 0 when they touch or overlap.
double boxDistance(const geometry::OrientedBox& a, const geometry::OrientedBox& b) {
  if (geometry::overlaps(a, b)) return 0.0;
  const auto ca = a.corners();
  const auto cb = b.corners();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < 4; ++i) {
    for (std::size_t j = 0; j < 4; ++j) {
      best = std::min(best, segmentDistance(ca[i], cb[j], cb[(j + 1) % 4]));
      best = std::min(best, segmentDistance(cb[i], ca[j], ca[(j + 1) % 4]));
    }
  }
  return best;
}

bool insideSlot(const bt::TreeNode& node) {
  for (const bt::TreeNode* up = node.parent(); up != nullptr; up = up->parent()) {
    if (up->type() == bt::NodeType::SubTree && up->name() == kSlotTreeId) return true;
  }
  return false;
}

/// Watches the AgentPatch slot's SubTree node: when the patch's part ended, and how; and the
/// patch's leaf that last started running or failed.
class PatchWatcher : public bt::TransitionLogger {
 public:
  void onTransition(bt::Duration timestamp, const bt::TreeNode& node, bt::NodeStatus,
                    bt::NodeStatus current) override {
    if (finished_) return;
    const bool leaf = node.type() == bt::NodeType::Action || node.type() == bt::NodeType::Condition;
    if (leaf && (current == bt::NodeStatus::RUNNING || current == bt::NodeStatus::FAILURE) &&
        insideSlot(node)) {
      leaf_ = node.registrationId();
    }
    if (node.type() != bt::NodeType::SubTree) return;
    if (current != bt::NodeStatus::SUCCESS && current != bt::NodeStatus::FAILURE) return;
    const std::string path = node.path();
    const std::string suffix = std::string("/") + kSlotTreeId;
    const bool is_slot = path == kSlotTreeId ||
                         (path.size() > suffix.size() &&
                          path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0);
    if (!is_slot) return;
    finished_ = true;
    succeeded_ = current == bt::NodeStatus::SUCCESS;
    time_s_ = std::chrono::duration<double>(timestamp).count();
  }
  bool finished() const { return finished_; }
  bool succeeded() const { return succeeded_; }
  double time_s() const { return time_s_; }
  const std::string& leaf() const { return leaf_; }

 private:
  std::string leaf_;
  bool finished_ = false;
  bool succeeded_ = false;
  double time_s_ = 0.0;
};

}  // namespace

nav::InProcessSettings rolloutServices(nav::InProcessSettings full, int batch_size) {
  if (batch_size > 0) full.mppi.batch_size = batch_size;
  // The copies share the cores, so a query's wall time says how many run at once, not how
  // hard it is: the iteration budget alone bounds the search, and a verdict does not depend
  // on the machine's load.
  full.planner.time_budget_ms = kRolloutPlanWallNet_ms;
  return full;
}

CopyOutcome rollout(const PerceivedWorld& world, const WorldCopy& copy,
                    const std::string& patch_xml, const RolloutSettings& settings,
                    const std::function<bool()>& cancelled) {
  CopyOutcome outcome;
  outcome.index = copy.index;
  outcome.seed = copy.seed;
  outcome.reaction_delay_s = copy.reaction_delay_s;
  const double start_s = copy.reaction_delay_s;
  const double limit_s = start_s + settings.horizon_s;
  nav::EpisodeSettings episode_settings;
  episode_settings.tree_path = settings.tree_path;
  episode_settings.tick_rate_hz = settings.tick_rate_hz;
  episode_settings.time_limit_s = limit_s;
  episode_settings.services = settings.services;
  episode_settings.services.own_direction = world.own_direction;
  episode_settings.services.simulation.seed = copy.seed;
  auto created = nav::Episode::create(toScenario(world, copy.objects, limit_s), episode_settings);
  if (!created) {
    outcome.outcome = CopyEnding::patch_failed;
    outcome.finding = "the rollout does not start: " + created.error();
    return outcome;
  }
  nav::Episode& episode = *created.value();
  const auto swapped =
      episode.tree().replaceSubtree(kSlotTreeId, patch_xml, nav::patchValidatorOptions());
  if (!swapped) {
    outcome.outcome = CopyEnding::patch_failed;
    outcome.finding = "the patch does not load: " + swapped.errorText();
    return outcome;
  }
  auto watcher = std::make_shared<PatchWatcher>();
  episode.tree().addLogger(watcher);
  sim::Simulation& simulation = episode.services().simulation();
  detail::UnseenTraffic unseen_traffic(world.road, copy, simulation, limit_s);

  // The car reacts late: it stands still while the world moves on.
  episode.services().stop();
  episode.services().step(copy.reaction_delay_s);

  double min_clearance = std::numeric_limits<double>::infinity();
  bool monitor_stop = false;
  const auto observe = [&](nav::Episode& running, bt::NodeStatus) {
    if (cancelled && cancelled()) return false;
    const geometry::OrientedBox car = simulation.vehicleFootprint();
    for (const geometry::OrientedBox& box : simulation.obstacleFootprints()) {
      min_clearance = std::min(min_clearance, boxDistance(car, box));
    }
    unseen_traffic.react();
    if (simulation.collisionCount() > 0) return false;
    for (const control::Intervention& intervention : running.services().interventions()) {
      if (intervention.kind == control::InterventionKind::stop) monitor_stop = true;
    }
    if (monitor_stop) return false;
    return !(watcher->succeeded() && simulation.time() >= watcher->time_s() + settings.settle_s);
  };
  const nav::EpisodeResult result = episode.run({}, observe);
  outcome.leaf = watcher->leaf();
  outcome.min_clearance_m = std::isfinite(min_clearance) ? min_clearance : 100.0;
  outcome.end_time_s = result.end_time_s - start_s;
  const auto when = [&](double time_s, const Vec2& where) {
    return "at t = " + fixed1(time_s - start_s) + " s after the swap at " + place(where);
  };

  if (!simulation.collisionEvents().empty()) {
    const auto& event = simulation.collisionEvents().front();
    const Vec2 where = geometry::position(result.trajectory.back().pose);
    if (event.contact.kind == world::Collision::Kind::road_edge) {
      outcome.outcome = CopyEnding::road_departure;
      outcome.finding = "leaves the road " + when(event.time_s, where);
    } else {
      const PerceivedObject& hit = copy.objects[event.contact.obstacle_index];
      outcome.outcome = CopyEnding::collision;
      std::string what = world::toString(hit.type);
      for (const UnseenVehicle& unseen : copy.unseen) {
        if (unseen.object_index == event.contact.obstacle_index) {
          what += ", unseen traffic in lane " + unseen.lane;
        }
      }
      outcome.finding =
          "collides with " + hit.label + " (" + what + ") " + when(event.time_s, where);
    }
    return outcome;
  }
  if (monitor_stop) {
    for (const control::Intervention& intervention : result.interventions) {
      if (intervention.kind != control::InterventionKind::stop) continue;
      outcome.outcome = CopyEnding::monitor_stop;
      outcome.finding = "the collision monitor stops the car " +
                        when(intervention.time_s, geometry::position(intervention.pose)) + ": " +
                        intervention.reason;
      return outcome;
    }
  }
  const Vec2 end =
      geometry::position(result.trajectory.empty() ? world.ego : result.trajectory.back().pose);
  outcome.stood_still = std::all_of(result.trajectory.begin(), result.trajectory.end(),
                                    [&](const nav::TrajectorySample& sample) {
                                      return geometry::planarDistance(sample.pose, world.ego) < 0.5;
                                    });
  switch (result.outcome) {
    case nav::EpisodeOutcome::goal_reached:
      outcome.passed = true;
      outcome.outcome = CopyEnding::goal_reached;
      return outcome;
    case nav::EpisodeOutcome::operator_requested:
      outcome.outcome = CopyEnding::operator_requested;
      outcome.finding =
          "calls the operator " + when(result.end_time_s, end) + ": " + result.operator_message;
      return outcome;
    case nav::EpisodeOutcome::root_failure:
      outcome.outcome = CopyEnding::patch_failed;
      outcome.finding =
          std::string(watcher->succeeded() ? "the navigation after the patch" : "the patch") +
          " fails " + when(result.end_time_s, end) + ": " +
          (result.failures.empty() ? "" : result.failures.back().reason);
      return outcome;
    default:
      break;
  }
  if (watcher->succeeded()) {
    outcome.passed = true;
    outcome.outcome = CopyEnding::patch_succeeded;
    return outcome;
  }
  outcome.outcome = CopyEnding::patch_unfinished;
  outcome.finding = "the patch has not finished " + fixed1(settings.horizon_s) +
                    " s after the swap; the car is at " + place(end);
  return outcome;
}

std::optional<PerceivedWorld> perceivedWorldAtFailure(const world::Scenario& scenario,
                                                      const std::string& tree_path,
                                                      const nav::InProcessSettings& services) {
  nav::EpisodeSettings settings;
  settings.tree_path = tree_path;
  settings.services = services;
  auto episode = nav::Episode::create(scenario, settings);
  if (!episode) return std::nullopt;
  std::optional<PerceivedWorld> world;
  episode.value()->run([&](nav::Episode& running, const nav::RootFailure&) {
    world = perceiveWorld(senseScene(running.services().perception(), running.services(),
                                     scenario.grid_resolution_m));
    return nav::FailureResponse::end_episode;
  });
  return world;
}

}  // namespace p2p::verify
