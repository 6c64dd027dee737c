#include "prompts_to_pavement/control/mppi_settings.hpp"

#include <initializer_list>
#include <optional>
#include <set>

#include <yaml-cpp/yaml.h>

namespace p2p::control {
namespace {

struct SettingsError {
  int line = 0;
  std::string field;
  std::string message;
};

int lineOf(const YAML::Node& node) {
  return node.Mark().line >= 0 ? node.Mark().line + 1 : 0;
}

// Reads one YAML map strictly: only the listed keys, each with its type and range.
class MapReader {
 public:
  MapReader(const YAML::Node& node, std::string field, std::initializer_list<const char*> keys)
      : node_(node), field_(std::move(field)) {
    if (!node_.IsMap()) fail(node_, field_.empty() ? "(top level)" : field_, "expected a map");
    const std::set<std::string> allowed(keys.begin(), keys.end());
    for (const auto& entry : node_) {
      const std::string key = entry.first.as<std::string>();
      if (allowed.count(key) == 0) fail(entry.first, fieldOf(key), "unknown key");
    }
  }

  void number(const char* key, double& value, double low, double high,
              const char* expectation) const {
    const YAML::Node child = node_[key];
    if (!child) return;
    double parsed = 0.0;
    if (!child.IsScalar() || !YAML::convert<double>::decode(child, parsed) || parsed < low ||
        parsed > high) {
      fail(child, fieldOf(key), expectation);
    }
    value = parsed;
  }

  void positive(const char* key, double& value) const {
    number(key, value, 1e-12, 1e12, "expected a positive number");
  }
  void nonNegative(const char* key, double& value) const {
    number(key, value, 0.0, 1e12, "expected a non-negative number");
  }
  void positiveInteger(const char* key, int& value) const {
    const YAML::Node child = node_[key];
    if (!child) return;
    int parsed = 0;
    if (!child.IsScalar() || !YAML::convert<int>::decode(child, parsed) || parsed <= 0) {
      fail(child, fieldOf(key), "expected a positive integer");
    }
    value = parsed;
  }
  void names(const char* key, std::vector<std::string>& value) const {
    const YAML::Node child = node_[key];
    if (!child) return;
    if (!child.IsSequence()) fail(child, fieldOf(key), "expected a list of critic names");
    value.clear();
    for (const YAML::Node& item : child) {
      if (!item.IsScalar()) fail(item, fieldOf(key), "expected a critic name");
      value.push_back(item.as<std::string>());
    }
  }
  std::optional<MapReader> section(const char* key, std::initializer_list<const char*> keys) const {
    const YAML::Node child = node_[key];
    if (!child) return std::nullopt;
    return MapReader(child, fieldOf(key), keys);
  }

 private:
  std::string fieldOf(const std::string& key) const {
    return field_.empty() ? key : field_ + "." + key;
  }
  [[noreturn]] static void fail(const YAML::Node& node, const std::string& field,
                                const std::string& message) {
    throw SettingsError{lineOf(node), field, message};
  }

  YAML::Node node_;
  std::string field_;
};

MppiSettings parse(const YAML::Node& root) {
  MppiSettings s;
  const MapReader top(
      root, "", {"batch_size", "time_steps", "model_dt",    "iteration_count",   "temperature",
                 "gamma",      "v_std",      "w_std",       "noise_correlation", "reference_speed",
                 "seed",       "critics",    "path_follow", "path_align",        "goal",
                 "goal_angle", "obstacle",   "constraint",  "prefer_forward",    "checks"});
  top.positiveInteger("batch_size", s.batch_size);
  top.positiveInteger("time_steps", s.time_steps);
  top.positive("model_dt", s.model_dt);
  top.positiveInteger("iteration_count", s.iteration_count);
  top.positive("temperature", s.temperature);
  top.nonNegative("gamma", s.gamma);
  top.positive("v_std", s.v_std);
  top.positive("w_std", s.w_std);
  top.number("noise_correlation", s.noise_correlation, 0.0, 0.99, "expected a number in [0, 0.99]");
  top.positive("reference_speed", s.reference_speed_m_s);
  int seed = static_cast<int>(s.seed);
  top.positiveInteger("seed", seed);
  s.seed = static_cast<unsigned int>(seed);
  top.names("critics", s.critics);
  if (auto r = top.section("path_follow", {"weight", "lookahead_time", "min_lookahead"})) {
    r->nonNegative("weight", s.path_follow.weight);
    r->positive("lookahead_time", s.path_follow.lookahead_time_s);
    r->nonNegative("min_lookahead", s.path_follow.min_lookahead_m);
  }
  if (auto r = top.section("path_align", {"weight", "step_stride"})) {
    r->nonNegative("weight", s.path_align.weight);
    r->positiveInteger("step_stride", s.path_align.step_stride);
  }
  if (auto r = top.section("goal", {"weight", "overshoot_weight", "activation_distance"})) {
    r->nonNegative("weight", s.goal.weight);
    r->nonNegative("overshoot_weight", s.goal.overshoot_weight);
    r->positive("activation_distance", s.goal.activation_distance_m);
  }
  if (auto r = top.section("goal_angle", {"weight", "activation_distance"})) {
    r->nonNegative("weight", s.goal_angle.weight);
    r->positive("activation_distance", s.goal_angle.activation_distance_m);
  }
  if (auto r = top.section("obstacle", {"weight", "collision_cost", "repulsion_distance",
                                        "near_goal_distance", "step_stride"})) {
    r->nonNegative("weight", s.obstacle.weight);
    r->nonNegative("collision_cost", s.obstacle.collision_cost);
    r->nonNegative("repulsion_distance", s.obstacle.repulsion_distance_m);
    r->nonNegative("near_goal_distance", s.obstacle.near_goal_distance_m);
    r->positiveInteger("step_stride", s.obstacle.step_stride);
  }
  if (auto r = top.section("constraint",
                           {"speed_weight", "lateral_accel_weight", "max_lateral_accel"})) {
    r->nonNegative("speed_weight", s.constraint.speed_weight);
    r->nonNegative("lateral_accel_weight", s.constraint.lateral_accel_weight);
    r->positive("max_lateral_accel", s.constraint.max_lateral_accel_m_s2);
  }
  if (auto r = top.section("prefer_forward", {"weight"})) {
    r->nonNegative("weight", s.prefer_forward.weight);
  }
  if (auto r = top.section("checks", {"goal_xy_tolerance", "goal_yaw_tolerance", "stopped_speed",
                                      "stop_clearance", "blocked_time", "blockage_standoff",
                                      "blockage_lookahead", "progress_radius", "progress_time"})) {
    ControllerCheckSettings& c = s.checks;
    r->positive("goal_xy_tolerance", c.goal_xy_tolerance_m);
    r->positive("goal_yaw_tolerance", c.goal_yaw_tolerance_rad);
    r->positive("stopped_speed", c.stopped_speed_m_s);
    r->number("stop_clearance", c.stop_clearance_m, 1.0, 100.0,
              "expected a number of metres >= 1 (the car keeps at least 1 m to a blockage)");
    r->nonNegative("blocked_time", c.blocked_time_s);
    r->positive("blockage_standoff", c.blockage_standoff_m);
    r->positive("blockage_lookahead", c.blockage_lookahead_m);
    r->positive("progress_radius", c.progress_radius_m);
    r->positive("progress_time", c.progress_time_s);
  }
  return s;
}

}  // namespace

world::Result<MppiSettings> loadMppiSettings(const std::string& path) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    return world::Error{path + ": cannot open the MPPI settings file"};
  } catch (const YAML::Exception& error) {
    return world::Error{path + ":" + std::to_string(error.mark.line + 1) +
                        ": not valid YAML: " + error.msg};
  }
  try {
    return parse(root);
  } catch (const SettingsError& error) {
    return world::Error{path + ":" + std::to_string(error.line) + ": " + error.field + ": " +
                        error.message};
  }
}

}  // namespace p2p::control
