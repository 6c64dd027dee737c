#include "prompts_to_pavement/nav/episode.hpp"

#include <stdexcept>

#include "prompts_to_pavement/bt/logger.hpp"
#include "prompts_to_pavement/bt/node.hpp"

#include "prompts_to_pavement/nav/port_types.hpp"
#include "prompts_to_pavement/nav/register_nodes.hpp"
#include "prompts_to_pavement/nav/services_clock.hpp"

namespace p2p::nav {

const char* toString(EpisodeOutcome outcome) {
  switch (outcome) {
    case EpisodeOutcome::goal_reached:
      return "goal_reached";
    case EpisodeOutcome::finished_off_goal:
      return "finished_off_goal";
    case EpisodeOutcome::root_failure:
      return "root_failure";
    case EpisodeOutcome::operator_requested:
      return "operator_requested";
    case EpisodeOutcome::timeout:
      return "timeout";
    case EpisodeOutcome::stopped:
      return "stopped";
  }
  return "unknown";
}

world::Result<EpisodeSettings> loadEpisodeSettings(const std::string& config_dir) {
  auto services = loadInProcessSettings(config_dir);
  if (!services) return world::Error{services.error()};
  auto navigation = loadNavigationSettings(config_dir + "/navigation.yaml");
  if (!navigation) return world::Error{navigation.error()};
  EpisodeSettings settings;
  settings.tick_rate_hz = navigation->tick_rate_hz;
  settings.goal_tolerance_m = navigation->goal_tolerance_m;
  settings.services = services.value();
  return settings;
}

/// Remembers the last leaf that returned FAILURE: parents fail after their children, so at
/// a root FAILURE it is the leaf at the bottom of the failing chain. It names the culprit
/// when that leaf (a condition, AlwaysFailure, a script) gives no reason of its own.
class Episode::FailedLeafTracker : public bt::TransitionLogger {
 public:
  void onTransition(bt::Duration, const bt::TreeNode& node, bt::NodeStatus,
                    bt::NodeStatus current) override {
    if (current != bt::NodeStatus::FAILURE) return;
    if (node.type() == bt::NodeType::Action || node.type() == bt::NodeType::Condition) {
      last_failed_leaf_ = node.path();
    }
  }
  const std::string& lastFailedLeaf() const { return last_failed_leaf_; }

 private:
  std::string last_failed_leaf_;
};

struct Episode::State {
  EpisodeSettings settings;
  world::Scenario scenario;
  std::shared_ptr<InProcessServices> services;
  bt::BehaviorTreeFactory factory;  // must outlive the tree
  bt::Tree tree;
  std::shared_ptr<FailedLeafTracker> failed_leaves = std::make_shared<FailedLeafTracker>();
};

Episode::Episode(std::unique_ptr<State> state) : state_(std::move(state)) {}
Episode::~Episode() = default;

world::Result<std::unique_ptr<Episode>> Episode::create(world::Scenario scenario,
                                                        const EpisodeSettings& settings) {
  auto state = std::make_unique<State>();
  state->settings = settings;
  state->scenario = scenario;
  try {
    state->services = std::make_shared<InProcessServices>(std::move(scenario), settings.services);
  } catch (const std::invalid_argument& error) {
    return world::Error{error.what()};
  }
  state->services->setGoal(state->scenario.goal);
  state->factory.setClock(std::make_shared<ServicesClock>(*state->services));
  registerNodes(state->factory, state->services);

  auto blackboard = bt::Blackboard::create();
  blackboard->set<Pose2D>("goal", state->scenario.goal);
  auto tree = state->factory.createTreeFromFile(settings.tree_path, blackboard);
  if (!tree) {
    return world::Error{settings.tree_path + ": the tree does not load:\n" + tree.errorText()};
  }
  state->tree = std::move(tree).value();
  state->tree.addLogger(state->failed_leaves);
  return std::unique_ptr<Episode>(new Episode(std::move(state)));
}

EpisodeResult Episode::run(const FailureHandler& on_failure, const TickObserver& after_tick) {
  State& s = *state_;
  const double limit_s =
      s.settings.time_limit_s > 0.0 ? s.settings.time_limit_s : s.scenario.time_limit_s;
  const double tick_period_s = 1.0 / s.settings.tick_rate_hz;
  EpisodeResult result;
  // The record and the outcome are judged on the car's true pose; the tree and the services
  // work with the stack's estimate of it.
  const auto true_pose = [&] { return s.services->simulation().vehicle().pose; };
  auto finish = [&](EpisodeOutcome outcome) {
    result.outcome = outcome;
    result.end_time_s = s.services->now();
    result.distance_to_goal_m = geometry::planarDistance(true_pose(), s.scenario.goal);
    result.collision_count = s.services->simulation().collisionCount();
    result.interventions = s.services->interventions();
    if (const auto request = s.services->operatorRequest()) {
      result.operator_message = request->message;
    }
    return result;
  };

  while (true) {
    const bt::NodeStatus status = s.tree.tickOnce();
    result.trajectory.push_back({s.services->now(), true_pose(), s.services->velocity().speed_m_s});
    if (s.services->operatorRequest()) return finish(EpisodeOutcome::operator_requested);
    if (status == bt::NodeStatus::SUCCESS) {
      const bool at_goal =
          geometry::planarDistance(true_pose(), s.scenario.goal) <= s.settings.goal_tolerance_m;
      return finish(at_goal ? EpisodeOutcome::goal_reached : EpisodeOutcome::finished_off_goal);
    }
    if (status == bt::NodeStatus::FAILURE) {
      s.services->stop();
      RootFailure failure{s.services->now(), s.services->pose(), ""};
      if (auto reason = s.tree.rootBlackboard()->get<std::string>(kLastFailureKey)) {
        failure.reason = *reason;
      }
      if (failure.reason.empty()) {
        const std::string& leaf = s.failed_leaves->lastFailedLeaf();
        failure.reason = leaf.empty() ? s.tree.mainTreeId() + ": returned FAILURE"
                                      : leaf + ": returned FAILURE (the node gives no reason)";
      }
      // A later failure must not repeat this reason when its leaf gives none.
      s.tree.rootBlackboard()->set<std::string>(kLastFailureKey, "");
      result.failures.push_back(failure);
      if (!on_failure || on_failure(*this, failure) != FailureResponse::resume) {
        return finish(EpisodeOutcome::root_failure);
      }
    }
    if (after_tick && !after_tick(*this, status)) return finish(EpisodeOutcome::stopped);
    if (s.services->now() >= limit_s) return finish(EpisodeOutcome::timeout);
    s.services->step(tick_period_s);
  }
}

bt::Tree& Episode::tree() {
  return state_->tree;
}
bt::BehaviorTreeFactory& Episode::factory() {
  return state_->factory;
}
InProcessServices& Episode::services() {
  return *state_->services;
}
const std::shared_ptr<InProcessServices>& Episode::servicesPtr() const {
  return state_->services;
}
const world::Scenario& Episode::scenario() const {
  return state_->scenario;
}
const EpisodeSettings& Episode::settings() const {
  return state_->settings;
}

}  // namespace p2p::nav
