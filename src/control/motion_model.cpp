#include "prompts_to_pavement/control/motion_model.hpp"

#include <cmath>

namespace p2p::control {

double BicycleMotionModel::maxYawRate(double speed_m_s) const {
  return std::abs(speed_m_s) * std::tan(vehicle_.max_steering_rad) / vehicle_.wheelbase_m;
}

void BicycleMotionModel::applyLimits(ControlSamples& controls, double current_speed_m_s,
                                     double dt_s) const {
  const int batch = static_cast<int>(controls.v.rows());
  const int steps = static_cast<int>(controls.v.cols());
  const float v_min = static_cast<float>(vehicle_.min_speed_m_s);
  const float v_max = static_cast<float>(vehicle_.max_speed_m_s);
  const float accel_step = static_cast<float>(vehicle_.max_accel_m_s2 * dt_s);
  const float decel_step = static_cast<float>(vehicle_.max_decel_m_s2 * dt_s);
  const float turn_per_speed =
      static_cast<float>(std::tan(vehicle_.max_steering_rad) / vehicle_.wheelbase_m);
  // Speed changes are bounded by the acceleration limit in the direction of travel and by
  // the braking limit against it; the model treats both as a bound on |v| changes.
  const float bound_step = std::max(accel_step, decel_step);
  for (int t = 0; t < steps; ++t) {
    float* v = controls.v.col(t).data();
    float* w = controls.w.col(t).data();
    const float* v_previous = t > 0 ? controls.v.col(t - 1).data() : nullptr;
    const float v_start = static_cast<float>(current_speed_m_s);
    for (int i = 0; i < batch; ++i) {
      const float previous = v_previous ? v_previous[i] : v_start;
      float speed = std::min(std::max(v[i], previous - bound_step), previous + bound_step);
      speed = std::min(std::max(speed, v_min), v_max);
      v[i] = speed;
      const float max_w = std::abs(speed) * turn_per_speed;
      w[i] = std::min(std::max(w[i], -max_w), max_w);
    }
  }
}

void BicycleMotionModel::rollout(const ControlSamples& controls, const geometry::Pose2D& start,
                                 double dt_s, Trajectories& out) const {
  const int batch = static_cast<int>(controls.v.rows());
  const int steps = static_cast<int>(controls.v.cols());
  const float dt = static_cast<float>(dt_s);
  // Headings first (a running sum over the steps), then their cos/sin in one vectorised
  // pass, then positions.
  Eigen::ArrayXf yaw = Eigen::ArrayXf::Constant(batch, static_cast<float>(start.yaw));
  for (int t = 0; t < steps; ++t) {
    const auto turn = controls.w.col(t) * dt;
    out.cos_yaw.col(t) = yaw + 0.5f * turn;  // mid-step heading, its cos/sin taken below
    yaw += turn;
    out.yaw.col(t) = yaw;
  }
  out.sin_yaw = out.cos_yaw.sin();
  out.cos_yaw = out.cos_yaw.cos();
  Eigen::ArrayXf x = Eigen::ArrayXf::Constant(batch, static_cast<float>(start.x));
  Eigen::ArrayXf y = Eigen::ArrayXf::Constant(batch, static_cast<float>(start.y));
  for (int t = 0; t < steps; ++t) {
    const auto distance = controls.v.col(t) * dt;
    x += distance * out.cos_yaw.col(t);
    y += distance * out.sin_yaw.col(t);
    out.x.col(t) = x;
    out.y.col(t) = y;
  }
}

}  // namespace p2p::control
