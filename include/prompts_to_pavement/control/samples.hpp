#pragma once

#include <Eigen/Core>

namespace p2p::control {

/// Sampled control sequences, structure of arrays: row = sample, column = time step
/// (column-major, so one time step of the whole batch is contiguous).
struct ControlSamples {
  Eigen::ArrayXXf v;  ///< speed command, m/s
  Eigen::ArrayXXf w;  ///< yaw-rate command, rad/s

  void resize(int batch, int steps) {
    v.resize(batch, steps);
    w.resize(batch, steps);
  }
};

/// Rolled-out states, same layout: column t is the state after t + 1 steps. cos_yaw and
/// sin_yaw belong to each step's mid-step heading, which the rollout integrates with and
/// the critics orient the footprint by.
struct Trajectories {
  Eigen::ArrayXXf x;
  Eigen::ArrayXXf y;
  Eigen::ArrayXXf yaw;
  Eigen::ArrayXXf cos_yaw;
  Eigen::ArrayXXf sin_yaw;

  void resize(int batch, int steps) {
    for (Eigen::ArrayXXf* array : {&x, &y, &yaw, &cos_yaw, &sin_yaw}) array->resize(batch, steps);
  }
};

/// The optimiser's mean control sequence (one entry per time step).
struct ControlSequence {
  Eigen::ArrayXf v;
  Eigen::ArrayXf w;
};

}  // namespace p2p::control
