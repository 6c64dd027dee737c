#include "prompts_to_pavement/nav/navigation_settings.hpp"

#include "prompts_to_pavement/world/yaml_reader.hpp"

namespace p2p::nav {
namespace {

using world::yaml_reader::MapReader;

NavigationSettings readNavigation(const YAML::Node& document) {
  const MapReader top(document, "", 1, {"tick_rate", "goal_tolerance", "control_rate", "planner"});
  NavigationSettings settings;
  settings.tick_rate_hz = top.positiveNumber("tick_rate");
  settings.goal_tolerance_m = top.positiveNumber("goal_tolerance");
  settings.control_rate_hz = top.positiveNumber("control_rate");
  const MapReader planner(top.required("planner"), "planner", top.lineOf("planner"),
                          {"time_budget_ms", "turning_radius"});
  settings.planner.time_budget_ms = planner.positiveNumber("time_budget_ms");
  settings.planner.turning_radius_m = planner.positiveNumber("turning_radius");
  return settings;
}

}  // namespace

world::Result<NavigationSettings> loadNavigationSettings(const std::string& path) {
  const auto text = world::yaml_reader::readFile(path);
  if (!text) return world::Error{path + ": cannot open the navigation settings file"};
  return world::yaml_reader::readDocument<NavigationSettings>(*text, path, readNavigation);
}

}  // namespace p2p::nav
