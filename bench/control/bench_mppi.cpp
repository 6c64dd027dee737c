// One MPPI optimisation iteration with the shipped settings (config/mppi.yaml: 2000 samples
// x 56 steps x 0.05 s, all critics) on one core: following a 100 m lane on a two-lane road
// with a truck 30 m ahead in the costmap.
#include <benchmark/benchmark.h>

#include "prompts_to_pavement/control/optimizer.hpp"
#include "prompts_to_pavement/planning/road_costmap.hpp"
#include "prompts_to_pavement/world/road.hpp"

namespace {

using namespace p2p;

void BM_MppiOptimizerIteration(benchmark::State& state) {
  world::Result<control::MppiSettings> settings =
      control::loadMppiSettings(std::string(P2P_SOURCE_DIR) + "/config/mppi.yaml");
  if (!settings) {
    state.SkipWithError(settings.error().c_str());
    return;
  }
  settings->iteration_count = 1;
  const world::Road road(geometry::Polyline({{0.0, 0.0}, {150.0, 0.0}}),
                         {{"ego", -1.75, 3.5, world::LaneDirection::forward},
                          {"oncoming", 1.75, 3.5, world::LaneDirection::backward}},
                         1.0);
  planning::Costmap costmap =
      planning::makeRoadCostmap(road, 0.2, planning::footprintOf(settings->vehicle));
  costmap.markBoxes({{{60.0, -1.75}, 0.0, 10.0, 2.5}});
  planning::Path path;
  for (double x = 20.0; x <= 120.0; x += 0.25) path.poses.push_back({x, -1.75, 0.0});
  control::PathTracker tracker(path);
  const geometry::Pose2D pose{30.0, -1.6, 0.02};
  tracker.updateProgress(pose);

  auto optimizer = control::Optimizer::create(settings.value());
  if (!optimizer) {
    state.SkipWithError(optimizer.error().c_str());
    return;
  }
  control::OptimizerInput input;
  input.pose = pose;
  input.speed_m_s = 8.0;
  input.costmap = &costmap;
  input.path = &tracker;
  input.target_station_m = tracker.length();
  input.speed_limit_m_s = 8.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(optimizer.value()->optimize(input));
    optimizer.value()->shiftControlSequence(1);
  }
  const double sample_steps = static_cast<double>(settings->batch_size) * settings->time_steps;
  state.counters["ms_per_iteration"] = benchmark::Counter(
      1e-3 * state.iterations(), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["ns_per_sample_step"] =
      benchmark::Counter(1e-9 * sample_steps * state.iterations(),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_MppiOptimizerIteration)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
