#include "prompts_to_pavement/control/mppi_settings.hpp"

#include "prompts_to_pavement/world/yaml_reader.hpp"

namespace p2p::control {
namespace {

using world::yaml_reader::MapReader;

MppiSettings parse(const YAML::Node& root) {
  MppiSettings s;
  const MapReader top(
      root, "", 1,
      {"batch_size", "time_steps", "model_dt",    "iteration_count",   "temperature",
       "gamma",      "v_std",      "w_std",       "noise_correlation", "reference_speed",
       "seed",       "critics",    "path_follow", "path_align",        "goal",
       "goal_angle", "obstacle",   "constraint",  "prefer_forward",    "checks"});
  s.batch_size = top.positiveInteger("batch_size", s.batch_size);
  s.time_steps = top.positiveInteger("time_steps", s.time_steps);
  s.model_dt = top.positiveNumber("model_dt", s.model_dt);
  s.iteration_count = top.positiveInteger("iteration_count", s.iteration_count);
  s.temperature = top.positiveNumber("temperature", s.temperature);
  s.gamma = top.nonNegativeNumber("gamma", s.gamma);
  s.v_std = top.positiveNumber("v_std", s.v_std);
  s.w_std = top.positiveNumber("w_std", s.w_std);
  s.noise_correlation = top.numberWithin("noise_correlation", s.noise_correlation, 0.0, 0.99,
                                         "expected a number in [0, 0.99]");
  s.reference_speed_m_s = top.positiveNumber("reference_speed", s.reference_speed_m_s);
  s.seed = static_cast<unsigned int>(top.positiveInteger("seed", static_cast<int>(s.seed)));
  s.critics = top.strings("critics", s.critics);
  if (auto r = top.section("path_follow", {"weight", "lookahead_time", "min_lookahead"})) {
    s.path_follow.weight = r->nonNegativeNumber("weight", s.path_follow.weight);
    s.path_follow.lookahead_time_s =
        r->positiveNumber("lookahead_time", s.path_follow.lookahead_time_s);
    s.path_follow.min_lookahead_m =
        r->nonNegativeNumber("min_lookahead", s.path_follow.min_lookahead_m);
  }
  if (auto r = top.section("path_align", {"weight", "step_stride"})) {
    s.path_align.weight = r->nonNegativeNumber("weight", s.path_align.weight);
    s.path_align.step_stride = r->positiveInteger("step_stride", s.path_align.step_stride);
  }
  if (auto r = top.section("goal", {"weight", "overshoot_weight", "activation_distance"})) {
    s.goal.weight = r->nonNegativeNumber("weight", s.goal.weight);
    s.goal.overshoot_weight = r->nonNegativeNumber("overshoot_weight", s.goal.overshoot_weight);
    s.goal.activation_distance_m =
        r->positiveNumber("activation_distance", s.goal.activation_distance_m);
  }
  if (auto r = top.section("goal_angle", {"weight", "activation_distance"})) {
    s.goal_angle.weight = r->nonNegativeNumber("weight", s.goal_angle.weight);
    s.goal_angle.activation_distance_m =
        r->positiveNumber("activation_distance", s.goal_angle.activation_distance_m);
  }
  if (auto r = top.section("obstacle", {"weight", "collision_cost", "repulsion_distance",
                                        "near_goal_distance", "step_stride"})) {
    s.obstacle.weight = r->nonNegativeNumber("weight", s.obstacle.weight);
    s.obstacle.collision_cost = r->nonNegativeNumber("collision_cost", s.obstacle.collision_cost);
    s.obstacle.repulsion_distance_m =
        r->nonNegativeNumber("repulsion_distance", s.obstacle.repulsion_distance_m);
    s.obstacle.near_goal_distance_m =
        r->nonNegativeNumber("near_goal_distance", s.obstacle.near_goal_distance_m);
    s.obstacle.step_stride = r->positiveInteger("step_stride", s.obstacle.step_stride);
  }
  if (auto r = top.section("constraint",
                           {"speed_weight", "lateral_accel_weight", "max_lateral_accel"})) {
    s.constraint.speed_weight = r->nonNegativeNumber("speed_weight", s.constraint.speed_weight);
    s.constraint.lateral_accel_weight =
        r->nonNegativeNumber("lateral_accel_weight", s.constraint.lateral_accel_weight);
    s.constraint.max_lateral_accel_m_s2 =
        r->positiveNumber("max_lateral_accel", s.constraint.max_lateral_accel_m_s2);
  }
  if (auto r = top.section("prefer_forward", {"weight"})) {
    s.prefer_forward.weight = r->nonNegativeNumber("weight", s.prefer_forward.weight);
  }
  if (auto r = top.section("checks", {"goal_xy_tolerance", "goal_yaw_tolerance", "stopped_speed",
                                      "stop_clearance", "blocked_time", "blockage_standoff",
                                      "blockage_lookahead", "progress_radius", "progress_time"})) {
    ControllerCheckSettings& c = s.checks;
    c.goal_xy_tolerance_m = r->positiveNumber("goal_xy_tolerance", c.goal_xy_tolerance_m);
    c.goal_yaw_tolerance_rad = r->positiveNumber("goal_yaw_tolerance", c.goal_yaw_tolerance_rad);
    c.stopped_speed_m_s = r->positiveNumber("stopped_speed", c.stopped_speed_m_s);
    c.stop_clearance_m = r->numberWithin(
        "stop_clearance", c.stop_clearance_m, 1.0, 100.0,
        "expected a number of metres >= 1 (the car keeps at least 1 m to a blockage)");
    c.blocked_time_s = r->nonNegativeNumber("blocked_time", c.blocked_time_s);
    c.blockage_standoff_m = r->positiveNumber("blockage_standoff", c.blockage_standoff_m);
    c.blockage_lookahead_m = r->positiveNumber("blockage_lookahead", c.blockage_lookahead_m);
    c.progress_radius_m = r->positiveNumber("progress_radius", c.progress_radius_m);
    c.progress_time_s = r->positiveNumber("progress_time", c.progress_time_s);
  }
  return s;
}

}  // namespace

world::Result<MppiSettings> loadMppiSettings(const std::string& path) {
  const auto text = world::yaml_reader::readFile(path);
  if (!text) return world::Error{path + ": cannot open the MPPI settings file"};
  return world::yaml_reader::readDocument<MppiSettings>(*text, path, parse);
}

}  // namespace p2p::control
