#include "prompts_to_pavement/control/critics/path_align_critic.hpp"

#include <algorithm>

#include "../batch_loop.hpp"
#include "grid_lookup.hpp"

namespace p2p::control {

void PathAlignCritic::initialize(const CriticParameters& parameters) {
  const auto r = parameters.read({"weight", "step_stride"});
  settings_.weight = r.nonNegativeNumber("weight", settings_.weight);
  settings_.step_stride = r.positiveInteger("step_stride", settings_.step_stride);
}

namespace {

/// Adds `per_step` times each sample's distance from the path, read from `distance`, at every
/// scored step to its cost.
P2P_BATCH_LOOP
void addPathDistances(const GridLookup& distance, const Trajectories& trajectories, int stride,
                      float per_step, int* cells, float* costs) {
  const int batch = static_cast<int>(trajectories.x.rows());
  const int steps = static_cast<int>(trajectories.x.cols());
  for (int t = stride - 1; t < steps; t += stride) {
    const float* x = trajectories.x.col(t).data();
    const float* y = trajectories.y.col(t).data();
    for (int i = 0; i < batch; ++i) cells[i] = distance.cellOf(x[i], y[i]);
    for (int i = 0; i < batch; ++i) costs[i] = costs[i] + per_step * distance.valueAt(cells[i]);
  }
}

}  // namespace

void PathAlignCritic::score(CriticData& data) {
  const PathTracker& path = data.path;
  const GridLookup distance(path.distanceField(), path.fieldGeometry(), path.fieldBand());
  const int steps = static_cast<int>(data.trajectories.x.cols());
  const int stride = std::max(1, settings_.step_stride);
  int scored = 0;
  for (int t = stride - 1; t < steps; t += stride) ++scored;
  const float per_step = static_cast<float>(settings_.weight) / std::max(1, scored);
  cells_.resize(static_cast<int>(data.trajectories.x.rows()));
  addPathDistances(distance, data.trajectories, stride, per_step, cells_.data(), data.costs.data());
}

}  // namespace p2p::control
