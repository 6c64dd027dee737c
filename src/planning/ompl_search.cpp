#include "ompl_search.hpp"

#include <cmath>
#include <mutex>

#include <ompl/base/spaces/ReedsSheppStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

namespace p2p::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// OMPL seeds every RNG it creates (samplers, nearest-neighbour structures, the path
// simplifier) from one process-wide seed sequence. Restarting that sequence at every query
// and creating all of the query's RNGs before another query may draw from it makes a
// query's answer depend on the query alone, not on the queries before it in the process or
// in other threads (the verifier's parallel rollouts). Only that set-up holds the lock: the
// searches themselves run in parallel.
std::mutex& omplMutex() {
  static std::mutex mutex;
  return mutex;
}

void initialiseOmpl(unsigned int seed) {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_NONE); });
  ompl::RNG::setSeed(seed);
}

/// RRTConnect whose state sampler can be created before the search: RRTConnect creates it at
/// the start of solve(), which runs outside the lock.
class PreparedRrtConnect : public og::RRTConnect {
 public:
  using og::RRTConnect::RRTConnect;
  void allocateSampler() {
    if (!sampler_) sampler_ = si_->allocStateSampler();
  }
};

geometry::Pose2D toPose(const ob::State* state) {
  const auto* se2 = state->as<ob::SE2StateSpace::StateType>();
  return {se2->getX(), se2->getY(), se2->getYaw()};
}

}  // namespace

OmplSearch planWithOmpl(const geometry::Pose2D& start, const geometry::Pose2D& goal,
                        const Costmap& costmap, const PlannerSettings& settings, double budget_s) {
  if (budget_s <= 0.0) return {std::nullopt, true};
  std::unique_lock<std::mutex> lock(omplMutex());
  initialiseOmpl(settings.seed);
  auto space = std::make_shared<ob::ReedsSheppStateSpace>(settings.turning_radius_m);
  const GridGeometry& grid = costmap.geometry();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, grid.origin_x);
  bounds.setHigh(0, grid.origin_x + grid.width * grid.resolution);
  bounds.setLow(1, grid.origin_y);
  bounds.setHigh(1, grid.origin_y + grid.height * grid.resolution);
  space->setBounds(bounds);

  og::SimpleSetup setup(space);
  setup.setStateValidityChecker(
      [&costmap](const ob::State* state) { return costmap.isFootprintFree(toPose(state)); });
  setup.getSpaceInformation()->setStateValidityCheckingResolution(settings.ompl_check_resolution_m /
                                                                  space->getMaximumExtent());
  auto planner = std::make_shared<PreparedRrtConnect>(setup.getSpaceInformation());
  planner->setRange(settings.ompl_range_m);
  setup.setPlanner(planner);

  ob::ScopedState<ob::SE2StateSpace> from(space), to(space);
  from->setXY(start.x, start.y);
  from->setYaw(start.yaw);
  to->setXY(goal.x, goal.y);
  to->setYaw(goal.yaw);
  // SO(2) states are valid in [-pi, pi) only: a heading of pi or just above it (a car driving
  // toward -x, as in the map's backward lanes, or a file's 3.1416) would make the goal
  // invalid, and RRTConnect would wait for a valid one until its budget ran out.
  space->enforceBounds(from.get());
  space->enforceBounds(to.get());
  setup.setStartAndGoalStates(from, to);
  // The RNGs in the order solve() would create them: the trees' in setup, then the sampler.
  setup.setup();
  planner->allocateSampler();
  lock.unlock();

  // Iterations, not seconds, end the search, so that a query fails or succeeds alike on an
  // idle and a loaded machine; the wall budget only guards against a pathological query.
  std::size_t iterations = 0;
  const ob::PlannerTerminationCondition out_of_iterations(
      [&iterations, &settings] { return ++iterations > settings.ompl_max_iterations; });
  const ob::PlannerStatus status = setup.solve(ob::plannerOrTerminationCondition(
      out_of_iterations, ob::timedPlannerTerminationCondition(budget_s)));
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    return {std::nullopt, iterations <= settings.ompl_max_iterations};
  }

  og::PathGeometric& solution = setup.getSolutionPath();
  setup.getPathSimplifier()->simplifyMax(solution);
  const double length = solution.length();
  solution.interpolate(std::max(2, static_cast<int>(std::ceil(length / settings.path_spacing_m))));
  Path path;
  for (const ob::State* state : solution.getStates()) path.poses.push_back(toPose(state));
  return {std::move(path), false};
}

}  // namespace p2p::planning
