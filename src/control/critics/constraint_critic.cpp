#include "prompts_to_pavement/control/critics/constraint_critic.hpp"

namespace p2p::control {

void ConstraintCritic::initialize(const MppiSettings& settings) {
  settings_ = settings.constraint;
  max_curvature_rate_ =
      static_cast<float>(settings.vehicle.max_steering_rate_rad_s / settings.vehicle.wheelbase_m);
}

void ConstraintCritic::score(CriticData& data) {
  const ControlSamples& controls = data.controls;
  const int steps = static_cast<int>(controls.v.cols());
  const float limit = static_cast<float>(data.speed_limit_m_s);
  const float speed_per_step = static_cast<float>(settings_.speed_weight) / steps;
  data.costs += speed_per_step * (controls.v - limit).max(0.0f).rowwise().sum();

  // Curvature from (v, omega) with the speed floored at 1 m/s, where curvature stops
  // telling the steering angle anything useful.
  const float inverse_dt = static_cast<float>(1.0 / data.model_dt_s);
  const float rate_per_step = static_cast<float>(settings_.curvature_rate_weight) / steps;
  Eigen::ArrayXf previous = controls.w.col(0) / controls.v.col(0).abs().max(1.0f);
  for (int t = 1; t < steps; ++t) {
    const Eigen::ArrayXf curvature = controls.w.col(t) / controls.v.col(t).abs().max(1.0f);
    data.costs +=
        rate_per_step * ((curvature - previous).abs() * inverse_dt - max_curvature_rate_).max(0.0f);
    previous = curvature;
  }
}

}  // namespace p2p::control
