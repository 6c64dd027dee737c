#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "prompts_to_pavement/nav/navigation_settings.hpp"

namespace p2p::nav {
namespace {

/// The error of loading `text` as a navigation file ("" when it loads).
std::string navigationError(const std::string& text) {
  const std::string path = ::testing::TempDir() + "/navigation.yaml";
  std::ofstream(path) << text;
  const auto settings = loadNavigationSettings(path);
  return settings ? "" : settings.error();
}

const std::string kPath = ::testing::TempDir() + "/navigation.yaml";

TEST(NavigationSettings, ShippedFileHoldsWhatBothStacksRan) {
  const auto settings =
      loadNavigationSettings(std::string(P2P_SOURCE_DIR) + "/config/navigation.yaml");
  ASSERT_TRUE(settings) << settings.error();
  EXPECT_EQ(settings->tick_rate_hz, 10.0);
  EXPECT_EQ(settings->goal_tolerance_m, 1.0);
  EXPECT_EQ(settings->control_rate_hz, 20.0);
  EXPECT_EQ(settings->planner.time_budget_ms, 2000.0);
  EXPECT_EQ(settings->planner.turning_radius_m, 6.0);
  EXPECT_EQ(settings->planner.path_spacing_m, planning::PlannerSettings{}.path_spacing_m)
      << "keys outside the file keep the planner's own defaults";
}

TEST(NavigationSettings, EveryKeyIsRequiredAndUnknownOnesAreErrors) {
  const std::string planner = "planner:\n  time_budget_ms: 2000\n  turning_radius: 6\n";
  EXPECT_EQ(navigationError("tick_rate: 10\ngoal_tolerance: 1\n" + planner),
            kPath + ":1: control_rate: required key is missing");
  EXPECT_EQ(navigationError("tick_rate: 10\ngoal_tolerance: 1\ncontrol_rate: 20\n"),
            kPath + ":1: planner: required key is missing");
  EXPECT_EQ(navigationError("tick_rate: 10\ngoal_tolerance: 1\ncontrol_rate: 20\ntick_rte: 5\n" +
                            planner),
            kPath +
                ":4: tick_rte: unknown key (expected one of: tick_rate, goal_tolerance, "
                "control_rate, planner)");
  EXPECT_EQ(navigationError("tick_rate: 10\ngoal_tolerance: 1\ncontrol_rate: 20\n"
                            "planner:\n  time_budget_ms: 2000\n  turning_radius: 6\n"
                            "  turn_radius: 5\n"),
            kPath +
                ":7: planner.turn_radius: unknown key (expected one of: time_budget_ms, "
                "turning_radius)");
  EXPECT_EQ(navigationError("tick_rate: 0\ngoal_tolerance: 1\ncontrol_rate: 20\n" + planner),
            kPath + ":1: tick_rate: expected a positive number");
  EXPECT_EQ(loadNavigationSettings("/nonexistent/navigation.yaml").error(),
            "/nonexistent/navigation.yaml: cannot open the navigation settings file");
}

}  // namespace
}  // namespace p2p::nav
