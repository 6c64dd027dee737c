// Simulation speed: fire_truck_blockage stepped for 60 s of sim time at the default 50 Hz,
// LiDAR (360 beams) at 10 Hz and the 640x360 camera at 5 Hz; the car is driven by a
// one-line speed law (no planner or controller).

#include <benchmark/benchmark.h>

#include <algorithm>
#include <stdexcept>
#include <string>

#include "prompts_to_pavement/sim/simulation.hpp"

namespace {

using p2p::sim::Simulation;

constexpr double kSimDurationS = 60.0;
constexpr double kCameraRateHz = 5.0;

p2p::world::Scenario loadFireTruck() {
  auto result = p2p::world::loadScenario(std::string(P2P_SOURCE_DIR) +
                                         "/config/scenarios/fire_truck_blockage.yaml");
  if (!result.ok()) throw std::runtime_error(result.error());
  return std::move(result).value();
}

void BM_SimFireTruckBlockage60s(benchmark::State& state) {
  const p2p::world::Scenario scenario = loadFireTruck();
  const p2p::world::VehicleParams vehicle;
  Simulation sim(scenario, vehicle);
  const int steps = static_cast<int>(kSimDurationS / sim.config().dt_s);
  const int steps_per_frame = static_cast<int>(1.0 / (kCameraRateHz * sim.config().dt_s));
  std::size_t frame_bytes = 0;
  for (auto _ : state) {
    sim.reset();
    for (int i = 0; i < steps; ++i) {
      // Close up to 2 m behind the truck's rear (x = 55) and wait there.
      const double front_x = sim.vehicle().pose.x + vehicle.footprint().frontOffset();
      sim.setCommand({std::clamp(0.5 * (55.0 - 2.0 - front_x), 0.0, 8.0), 0.0});
      sim.step();
      if (i % steps_per_frame == 0) {
        const cv::Mat frame = sim.renderCamera();
        frame_bytes += frame.total();
        benchmark::DoNotOptimize(frame.data);
      }
    }
    benchmark::DoNotOptimize(sim.latestScan());
  }
  state.counters["realtime_factor"] = benchmark::Counter(
      kSimDurationS * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["collisions"] = sim.collisionCount();
  state.counters["scans"] = static_cast<double>(sim.scanCount());
}
BENCHMARK(BM_SimFireTruckBlockage60s)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
