# MPPI controller settings (control::MppiSettings; loader: control::loadMppiSettings).
# Units: metres, seconds, radians. The car's limits come from config/vehicle.yaml.
batch_size: 1500        # sampled control sequences per iteration
time_steps: 56          # horizon = time_steps * model_dt = 2.8 s
model_dt: 0.05
iteration_count: 1
temperature: 1.0        # softmax temperature over the sample costs
gamma: 0.015            # control-cost weight of information-theoretic MPPI
v_std: 0.6              # noise std of the speed command, m/s
w_std: 0.1              # noise std of the yaw-rate command, rad/s (white: a 3.5 m lane
                        # leaves the car only +-0.35 m in the conservative costmap)
noise_correlation: 0.0
reference_speed: 8.0    # cruise speed, m/s
seed: 7
# Critics in scoring order (control/critic_registry.cpp); each reads its own block below.
critics: [constraint, obstacle, dynamic_obstacle, goal, goal_angle, path_align, path_follow,
          prefer_forward]
path_follow: {weight: 6.0, lookahead_time: 2.8, min_lookahead: 3.0,
              goal_handover_distance: 15.0}  # = goal.activation_distance
path_align: {weight: 4.0, step_stride: 2}
goal: {weight: 6.0, overshoot_weight: 30.0, activation_distance: 15.0}
goal_angle: {weight: 4.0, activation_distance: 3.0}
obstacle: {weight: 20.0, collision_cost: 10000.0, repulsion_distance: 0.6, near_goal_distance: 8.0,
           step_stride: 3}
# Moving road users (Controller::setMovingObstacles), predicted at constant speed and turn
# rate (along the road's bends).
dynamic_obstacle: {weight: 60.0, collision_cost: 10000.0, repulsion_distance: 1.5, step_stride: 3}
constraint: {speed_weight: 10.0, lateral_accel_weight: 5.0, max_lateral_accel: 3.0}
prefer_forward: {weight: 10.0}
checks:
  goal_xy_tolerance: 0.5
  goal_yaw_tolerance: 0.3
  stopped_speed: 0.1
  stop_clearance: 1.2     # kept free ahead of the footprint when stopping for a blockage
  blocked_time: 1.0       # standing before a blockage this long reports `blocked`
  blockage_standoff: 1.5  # standing this close to that stopping point counts
  blockage_lookahead: 25.0
  progress_radius: 0.5
  progress_time: 8.0
