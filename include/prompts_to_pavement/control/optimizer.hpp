#pragma once

#include <memory>
#include <random>
#include <utility>
#include <vector>

#include "prompts_to_pavement/control/critic_function.hpp"
#include "prompts_to_pavement/control/motion_model.hpp"
#include "prompts_to_pavement/control/mppi_settings.hpp"
#include "prompts_to_pavement/control/samples.hpp"

namespace p2p::control {

/// What one optimisation needs besides the critics' own settings.
struct OptimizerInput {
  geometry::Pose2D pose;
  double speed_m_s = 0.0;
  const planning::Costmap* costmap = nullptr;
  const PathTracker* path = nullptr;
  double target_station_m = 0.0;
  double speed_limit_m_s = 0.0;
  /// Road users to keep clear of over the horizon; null means none.
  const std::vector<MovingObstacle>* moving_obstacles = nullptr;
};

/// Standard normals, batch x (columns per step * steps) per channel, drawn from one seed, and
/// the generator's state after them.
struct NoisePool {
  Eigen::ArrayXXf v;
  Eigen::ArrayXXf w;
  std::mt19937 rng_after;
};

/// The MPPI core: warm-started mean control sequence, batch sampling, rollout, critics,
/// softmax averaging. Gaussian noise comes from a pool drawn from the seed (once per process
/// for each seed and size while an optimizer uses it: every controller of a verification's
/// rollouts draws the same); each iteration every time step reads a randomly chosen, randomly
/// rotated pool column instead of making 2 x batch x steps normal draws. Sample 0 is always
/// the noise-free mean.
class Optimizer {
 public:
  /// Fails when a critic name in `settings.critics` is unknown or a critic's settings are
  /// bad ("MPPI settings: <critic>.<key>: <what was expected>").
  static world::Result<std::unique_ptr<Optimizer>> create(const MppiSettings& settings);

  const MppiSettings& settings() const { return settings_; }

  /// Runs settings.iteration_count iterations and returns the new mean sequence.
  const ControlSequence& optimize(const OptimizerInput& input);
  /// Drops the first `steps` entries of the mean sequence (time has passed) and repeats the
  /// last one: the warm start of the next optimisation.
  void shiftControlSequence(int steps);
  /// Back to standing still.
  void reset();

  const ControlSequence& controlSequence() const { return sequence_; }
  /// The mean sequence after the car's limits, as it was rolled out: its first entry is the
  /// command to send.
  const ControlSamples& optimalControls() const { return optimal_controls_; }
  /// The mean sequence rolled out from the last input pose.
  const Trajectories& optimalTrajectory() const { return optimal_; }
  const Trajectories& sampledTrajectories() const { return trajectories_; }
  const Eigen::ArrayXf& sampleCosts() const { return costs_; }

 private:
  explicit Optimizer(const MppiSettings& settings);
  void iterate(const OptimizerInput& input);
  /// Draws the noisy samples around the mean sequence and sets costs_ to their control cost.
  void sampleControls();

  MppiSettings settings_;
  BicycleMotionModel model_;
  std::vector<std::unique_ptr<CriticFunction>> critics_;
  std::shared_ptr<const NoisePool> noise_pool_;
  std::mt19937 rng_;
  // The (column, rotation) of the pool that each time step's noise comes from.
  std::vector<std::pair<int, int>> picks_v_;
  std::vector<std::pair<int, int>> picks_w_;
  Eigen::ArrayXf noise_;  // one time step of the batch
  Eigen::ArrayXf previous_noise_;
  ControlSamples samples_;
  Trajectories trajectories_;
  Eigen::ArrayXf costs_;
  Eigen::ArrayXf weights_;
  ControlSequence sequence_;
  ControlSamples optimal_controls_;
  Trajectories optimal_;
};

}  // namespace p2p::control
