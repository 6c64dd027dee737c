// Every YAML file the package ships loads through its strict loader, so a misspelt key in
// any of them fails here; a new file fails until it is given its loader below.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "prompts_to_pavement/agents/config.hpp"
#include "prompts_to_pavement/control/collision_monitor.hpp"
#include "prompts_to_pavement/control/mppi_settings.hpp"
#include "prompts_to_pavement/nav/episode.hpp"
#include "prompts_to_pavement/nav/navigation_settings.hpp"
#include "prompts_to_pavement/nav/road_perception.hpp"
#include "prompts_to_pavement/world/scenario.hpp"
#include "prompts_to_pavement/world/vehicle.hpp"

namespace p2p {
namespace {

namespace fs = std::filesystem;

const fs::path kConfigDir = fs::path(P2P_SOURCE_DIR) / "config";

/// Loads a file; returns its loader's error, or "" when it loads.
using Loader = std::function<std::string(const std::string& path)>;

template <typename Load>
Loader worldLoader(Load load) {
  return [load](const std::string& path) -> std::string {
    const auto loaded = load(path);
    return loaded ? "" : loaded.error();
  };
}

/// The loader of each file directly in config/, by name.
const std::map<std::string, Loader>& configLoaders() {
  static const std::map<std::string, Loader> loaders = {
      {"agents.yaml",
       [](const std::string& path) -> std::string {
         const auto config = agents::loadAgentsConfig(path);
         return config ? "" : config.error().describe();
       }},
      {"collision_monitor.yaml", worldLoader(control::loadCollisionMonitorSettings)},
      {"mppi.yaml", worldLoader(control::loadMppiSettings)},
      {"navigation.yaml", worldLoader(nav::loadNavigationSettings)},
      {"perception.yaml", worldLoader(nav::loadPerceptionSettings)},
      {"vehicle.yaml", worldLoader(world::loadVehicleParams)},
  };
  return loaders;
}

TEST(ShippedYaml, EveryFileLoadsThroughItsStrictLoader) {
  const fs::path scenarios = kConfigDir / "scenarios";
  int scenario_count = 0;
  int config_count = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kConfigDir)) {
    if (!entry.is_regular_file() || entry.path().extension() != ".yaml") continue;
    const fs::path& path = entry.path();
    const fs::path relative = path.lexically_relative(kConfigDir);
    if (*relative.begin() == "scenarios") {
      const auto scenario = world::loadScenario(path.string());
      EXPECT_TRUE(scenario) << scenario.error();
      ++scenario_count;
      continue;
    }
    const auto loader = configLoaders().find(relative.string());
    if (loader == configLoaders().end()) {
      ADD_FAILURE() << "config/" << relative.string()
                    << ": no loader known to this test; add the file's loader to "
                       "configLoaders()";
      continue;
    }
    EXPECT_EQ(loader->second(path.string()), "") << "config/" << relative.string();
    ++config_count;
  }
  EXPECT_GT(scenario_count, 0);
  EXPECT_EQ(config_count, static_cast<int>(configLoaders().size()))
      << "a file configLoaders() names is gone";
}

TEST(ShippedYaml, TheStacksSettingsLoadTogether) {
  const auto episode = nav::loadEpisodeSettings(kConfigDir.string());
  ASSERT_TRUE(episode) << episode.error();
  // The values both stacks ran with before they shared the file.
  EXPECT_EQ(episode->tick_rate_hz, 10.0);
  EXPECT_EQ(episode->goal_tolerance_m, 1.0);
  EXPECT_EQ(episode->services.control_rate_hz, 20.0);
  EXPECT_EQ(episode->services.planner.time_budget_ms, 2000.0);
  EXPECT_EQ(episode->services.planner.turning_radius_m, 6.0);
}

}  // namespace
}  // namespace p2p
