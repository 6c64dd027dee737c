// BM_VerifyPatch: one verification of the fire-truck pass (SetLanePolicy, PassObstacle,
// SetLanePolicy) as the headless runner runs it at the root FAILURE: the perceived world of
// the car stopped behind the truck, 16 perturbed copies, one rollout of the baseline tree
// with the patch in its slot per copy, on every hardware thread, with the shipped rollout
// configuration. ms_per_patch is the wall time of one verification; worlds the copies.
#include <benchmark/benchmark.h>

#include <chrono>
#include <string>
#include <thread>

#include "prompts_to_pavement/nav/in_process_services.hpp"
#include "prompts_to_pavement/verify/perceived_world.hpp"
#include "prompts_to_pavement/verify/verifier.hpp"

namespace {

using namespace p2p;

const std::string kPass =
    "<root BTCPP_format=\"4\"><BehaviorTree ID=\"AgentPatch\"><Sequence>"
    "<SetLanePolicy policy=\"allow_oncoming\"/><PassObstacle lane=\"oncoming\"/>"
    "<SetLanePolicy policy=\"keep_lane\"/></Sequence></BehaviorTree></root>";

void BM_VerifyPatch(benchmark::State& state) {
  const std::string root = P2P_SOURCE_DIR;
  auto scenario = world::loadScenario(root + "/config/scenarios/fire_truck_blockage.yaml");
  auto full = nav::loadInProcessSettings(root + "/config");
  if (!scenario || !full) {
    state.SkipWithError("the scenario or the configuration does not load");
    return;
  }
  scenario->ego.x = 45.0;
  nav::InProcessServices services(scenario.value(), full.value());
  services.setGoal(scenario->goal);
  services.step(1.0);
  const verify::PerceivedWorld world = verify::perceiveWorld(
      verify::senseScene(services.perception(), services, scenario->grid_resolution_m));

  verify::VerifierSettings settings;
  settings.copies.copies = static_cast<int>(state.range(0));
  // As the runner sets it: unseen traffic starts beyond what this LiDAR sees.
  settings.copies.sensor_range_m = full->simulation.lidar.max_range_m;
  settings.rollout.tree_path = root + "/trees/navigate_to_pose_w_replanning_and_recovery.xml";
  settings.rollout.services =
      verify::rolloutServices(full.value(), static_cast<int>(state.range(1)));
  double wall_ms = 0.0;
  int passed = 0;
  double simulated_s = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const verify::Verdict verdict = verify::verifyPatch(world, kPass, settings);
    wall_ms +=
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    passed += verdict.passedCount();
    for (const verify::CopyOutcome& copy : verdict.copies) simulated_s += copy.end_time_s;
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["ms_per_patch"] = wall_ms / iterations;
  state.counters["worlds"] = static_cast<double>(settings.copies.copies);
  state.counters["passed"] = passed / iterations;
  state.counters["sim_s_per_patch"] = simulated_s / iterations;
  state.counters["threads"] = static_cast<double>(std::thread::hardware_concurrency());
}
// Arguments: copies, MPPI samples per iteration (0: the drive's, the shipped rollout setting;
// 400 the earlier one, for comparison).
BENCHMARK(BM_VerifyPatch)
    ->Args({16, 0})
    ->Args({16, 400})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
