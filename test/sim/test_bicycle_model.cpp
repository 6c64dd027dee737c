#include <gtest/gtest.h>

#include <cmath>

#include "prompts_to_pavement/geometry/angles.hpp"
#include "prompts_to_pavement/sim/bicycle_model.hpp"

namespace p2p::sim {
namespace {

constexpr double kDt = 0.02;

VehicleState runFor(const BicycleModel& model, VehicleState state, const VelocityCommand& command,
                    double duration_s) {
  const int steps = static_cast<int>(std::lround(duration_s / kDt));
  for (int i = 0; i < steps; ++i) state = model.step(state, command, kDt);
  return state;
}

TEST(BicycleModel, DrivesAStraightLineWithTheAccelerationLimit) {
  const BicycleModel model{world::VehicleParams{}};
  const VehicleState end = runFor(model, {}, {5.0, 0.0}, 10.0);
  EXPECT_NEAR(end.speed_m_s, 5.0, 1e-12);
  EXPECT_NEAR(end.pose.y, 0.0, 1e-12);
  EXPECT_NEAR(end.pose.yaw, 0.0, 1e-12);
  // 5/3 s at 3 m/s^2 (4.17 m), then 8.33 s at 5 m/s (41.67 m).
  EXPECT_NEAR(end.pose.x, 45.833, 0.01);
}

TEST(BicycleModel, SteadyStateTurningRadiusIsWheelbaseOverTanSteering) {
  const world::VehicleParams params;
  const BicycleModel model{params};
  const double steering = 0.3;
  const double speed = 4.0;
  const VelocityCommand command{speed, speed * std::tan(steering) / params.wheelbase_m};
  EXPECT_NEAR(model.steeringFor(command, 0.0), steering, 1e-12);

  VehicleState state = runFor(model, {}, command, 5.0);  // speed and steering settled
  ASSERT_NEAR(state.steering_rad, steering, 1e-12);
  const double expected_radius = params.wheelbase_m / std::tan(steering);
  const geometry::Vec2 centre =
      geometry::position(state.pose) +
      expected_radius * geometry::Vec2(-std::sin(state.pose.yaw), std::cos(state.pose.yaw));
  for (int i = 0; i < 40; ++i) {
    state = runFor(model, state, command, 0.5);
    const double radius = (geometry::position(state.pose) - centre).norm();
    EXPECT_NEAR(radius, expected_radius, 0.02 * expected_radius);
  }
}

TEST(BicycleModel, HoldsSpeedSteeringAndRateLimits) {
  const world::VehicleParams params;
  const BicycleModel model{params};
  VehicleState state;
  for (int i = 0; i < 500; ++i) {
    const VehicleState next = model.step(state, {50.0, 30.0}, kDt);
    EXPECT_LE(next.speed_m_s - state.speed_m_s, params.max_accel_m_s2 * kDt + 1e-12);
    EXPECT_LE(std::abs(next.steering_rad - state.steering_rad),
              params.max_steering_rate_rad_s * kDt + 1e-12);
    EXPECT_LE(next.speed_m_s, params.max_speed_m_s);
    EXPECT_LE(std::abs(next.steering_rad), params.max_steering_rad);
    state = next;
  }
  EXPECT_DOUBLE_EQ(state.speed_m_s, params.max_speed_m_s);
  EXPECT_DOUBLE_EQ(state.steering_rad, params.max_steering_rad);

  // Braking from 12 m/s to standstill at 3 m/s^2 takes 4 s.
  const VehicleState braking = runFor(model, state, {0.0, 0.0}, 3.9);
  EXPECT_NEAR(braking.speed_m_s, 0.3, 1e-9);
  const VehicleState reversing = runFor(model, braking, {-10.0, 0.0}, 10.0);
  EXPECT_DOUBLE_EQ(reversing.speed_m_s, params.min_speed_m_s);
}

TEST(BicycleModel, KeepsSteeringWhenTheCommandHasNoSpeed) {
  const BicycleModel model{world::VehicleParams{}};
  EXPECT_DOUBLE_EQ(model.steeringFor({0.0, 1.0}, 0.2), 0.2);
  EXPECT_DOUBLE_EQ(model.steeringFor({1.0, 10.0}, 0.0), 0.6);
  EXPECT_DOUBLE_EQ(model.steeringFor({-1.0, 10.0}, 0.0), -0.6);
}

TEST(BicycleModel, ReversingTurnsTheOtherWay) {
  const BicycleModel model{world::VehicleParams{}};
  VehicleState state;
  state.speed_m_s = -2.0;
  state.steering_rad = 0.3;
  // omega / v keeps the curvature of delta = 0.3; backing up with left steering turns clockwise.
  const VehicleState end = runFor(model, state, {-2.0, -2.0 * std::tan(0.3) / 2.9}, 1.0);
  EXPECT_LT(end.pose.x, 0.0);
  EXPECT_LT(end.pose.yaw, 0.0);
}

}  // namespace
}  // namespace p2p::sim
