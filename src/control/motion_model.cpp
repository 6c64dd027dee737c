#include "prompts_to_pavement/control/motion_model.hpp"

#include <cmath>

#include "batch_loop.hpp"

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

namespace {

/// Rollout state of each sample: heading cos/sin, yaw, position.
struct RolloutState {
  float* __restrict cos_yaw;
  float* __restrict sin_yaw;
  float* __restrict yaw;
  float* __restrict x;
  float* __restrict y;
};

/// One step of the batch. The arrays never overlap; __restrict tells the compiler so, which
/// lets it vectorise the loop.
P2P_BATCH_LOOP
void rolloutStep(int batch, float dt, const float* __restrict v, const float* __restrict w,
                 RolloutState state, RolloutState out) {
  const float half_dt = 0.5f * dt;
  for (int i = 0; i < batch; ++i) {
    const float half = w[i] * half_dt;
    const float half_sq = half * half;
    const float half_cos = 1.0f - half_sq * (0.5f - half_sq * (1.0f / 24.0f));
    const float half_sin = half * (1.0f - half_sq * ((1.0f / 6.0f) - half_sq * (1.0f / 120.0f)));
    // Mid-step heading: integrate with it, and the critics orient the footprint by it.
    const float mid_cos = state.cos_yaw[i] * half_cos - state.sin_yaw[i] * half_sin;
    const float mid_sin = state.sin_yaw[i] * half_cos + state.cos_yaw[i] * half_sin;
    state.cos_yaw[i] = mid_cos * half_cos - mid_sin * half_sin;
    state.sin_yaw[i] = mid_sin * half_cos + mid_cos * half_sin;
    state.yaw[i] += w[i] * dt;
    const float distance = v[i] * dt;
    state.x[i] += distance * mid_cos;
    state.y[i] += distance * mid_sin;
    out.cos_yaw[i] = mid_cos;
    out.sin_yaw[i] = mid_sin;
    out.yaw[i] = state.yaw[i];
    out.x[i] = state.x[i];
    out.y[i] = state.y[i];
  }
}

}  // namespace

void BicycleMotionModel::rollout(const ControlSamples& controls, const geometry::Pose2D& start,
                                 double dt_s, Trajectories& out) const {
  const int batch = static_cast<int>(controls.v.rows());
  const int steps = static_cast<int>(controls.v.cols());
  // The heading's cos/sin advance by rotations through half a step's turn, whose cos/sin
  // come from their Taylor series: within the yaw-rate limit a half step turns less than
  // 0.1 rad, where the series' error (h^6/720) is far below float precision. No cos or sin
  // per sample and step, and one pass per step over the batch.
  Eigen::ArrayXXf columns(batch, 5);
  columns.col(0).setConstant(static_cast<float>(std::cos(start.yaw)));
  columns.col(1).setConstant(static_cast<float>(std::sin(start.yaw)));
  columns.col(2).setConstant(static_cast<float>(start.yaw));
  columns.col(3).setConstant(static_cast<float>(start.x));
  columns.col(4).setConstant(static_cast<float>(start.y));
  const RolloutState state{columns.col(0).data(), columns.col(1).data(), columns.col(2).data(),
                           columns.col(3).data(), columns.col(4).data()};
  for (int t = 0; t < steps; ++t) {
    rolloutStep(batch, static_cast<float>(dt_s), controls.v.col(t).data(), controls.w.col(t).data(),
                state,
                {out.cos_yaw.col(t).data(), out.sin_yaw.col(t).data(), out.yaw.col(t).data(),
                 out.x.col(t).data(), out.y.col(t).data()});
  }
}

}  // namespace p2p::control
