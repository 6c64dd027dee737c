// BM_VerifyPatch: the main job's verification. The fire-truck scene runs on the baseline tree
// until its root FAILURE, where the car stands behind the truck; what the car perceives there
// is the world of 16 perturbed copies, each rolling out the baseline tree with the offline
// backend's patch (back up, pass in the oncoming lane) in its slot, on every hardware
// thread: each copy first with the screen's MPPI samples, again with the drive's where the
// screen fails it. ms_per_patch is the wall time of one verification; worlds the copies.
#include <benchmark/benchmark.h>

#include <chrono>
#include <optional>
#include <string>
#include <thread>

#include "../fixtures/fire_truck.hpp"
#include "prompts_to_pavement/verify/verifier.hpp"

namespace {

using namespace p2p;
using bench::kBaselineTree;

void BM_VerifyPatch(benchmark::State& state) {
  nav::InProcessSettings full;
  const std::optional<verify::PerceivedWorld> world = bench::fireTruckWorld(full);
  if (!world) {
    state.SkipWithError("the files do not load or the baseline does not fail at the fire truck");
    return;
  }

  verify::VerifierSettings settings;
  settings.copies.copies = static_cast<int>(state.range(0));
  // As the runner sets it: unseen traffic starts beyond what this LiDAR sees.
  settings.copies.sensor_range_m = full.simulation.lidar.max_range_m;
  settings.rollout.tree_path = kBaselineTree;
  settings.rollout.services = verify::rolloutServices(full);
  settings.screen_batch_size = static_cast<int>(state.range(1));
  double wall_ms = 0.0;
  int passed = 0;
  int screen_passed = 0;
  double simulated_s = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const verify::Verdict verdict = verify::verifyPatch(*world, bench::kFireTruckPatch, settings);
    wall_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    passed += verdict.passedCount();
    screen_passed += verdict.screenPassedCount();
    for (const verify::CopyOutcome& copy : verdict.copies) simulated_s += copy.end_time_s;
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["ms_per_patch"] = wall_ms / iterations;
  state.counters["worlds"] = static_cast<double>(settings.copies.copies);
  state.counters["passed"] = passed / iterations;
  state.counters["screen_passed"] = screen_passed / iterations;
  state.counters["sim_s_per_patch"] = simulated_s / iterations;
  state.counters["threads"] = static_cast<double>(std::thread::hardware_concurrency());
}
// Arguments: copies, the screen's MPPI samples per iteration (400: config/agents.yaml's; 0:
// no screen, every copy at the drive's 1500).
BENCHMARK(BM_VerifyPatch)
    ->Args({16, 400})
    ->Args({16, 0})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
