#include "prompts_to_pavement/control/optimizer.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <tuple>
#include <utility>

#include "prompts_to_pavement/control/critic_registry.hpp"

namespace p2p::control {
namespace {

// The noise pool of each channel holds this many batch-sized columns per time step.
constexpr int kNoisePoolColumnsPerStep = 4;

const std::vector<MovingObstacle> kNoMovingObstacles;

/// Drawing a pool takes about 10 ms, and a verification builds a controller per rollout: the
/// optimizers alive at once share their pool, read-only.
std::shared_ptr<const NoisePool> noisePool(unsigned int seed, int batch, int steps) {
  static std::mutex mutex;
  static std::map<std::tuple<unsigned int, int, int>, std::weak_ptr<const NoisePool>> pools;
  std::lock_guard<std::mutex> lock(mutex);
  std::weak_ptr<const NoisePool>& slot = pools[{seed, batch, steps}];
  if (std::shared_ptr<const NoisePool> pool = slot.lock()) return pool;
  auto pool = std::make_shared<NoisePool>();
  pool->rng_after.seed(seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  for (Eigen::ArrayXXf* channel : {&pool->v, &pool->w}) {
    channel->resize(batch, kNoisePoolColumnsPerStep * steps);
    for (float& value : channel->reshaped()) value = normal(pool->rng_after);
  }
  slot = pool;
  return pool;
}

}  // namespace

world::Result<std::unique_ptr<Optimizer>> Optimizer::create(const MppiSettings& settings) {
  std::unique_ptr<Optimizer> optimizer(new Optimizer(settings));
  try {
    for (const std::string& name : settings.critics) {
      optimizer->critics_.push_back(createCritic(name, settings));
    }
  } catch (const world::yaml_reader::FieldError& error) {
    return world::Error{"MPPI settings: " + error.field + ": " + error.message};
  }
  return optimizer;
}

Optimizer::Optimizer(const MppiSettings& settings)
    : settings_(settings),
      model_(settings.vehicle),
      noise_pool_(noisePool(settings.seed, settings.batch_size, settings.time_steps)),
      rng_(noise_pool_->rng_after) {
  const int batch = settings_.batch_size;
  const int steps = settings_.time_steps;
  noise_.resize(batch);
  previous_noise_.resize(batch);
  samples_.resize(batch, steps);
  trajectories_.resize(batch, steps);
  costs_.resize(batch);
  weights_.resize(batch);
  optimal_controls_.resize(1, steps);
  optimal_.resize(1, steps);
  reset();
}

void Optimizer::reset() {
  sequence_.v.setZero(settings_.time_steps);
  sequence_.w.setZero(settings_.time_steps);
}

void Optimizer::shiftControlSequence(int steps) {
  const int n = settings_.time_steps;
  const int shift = std::clamp(steps, 0, n - 1);
  if (shift == 0) return;
  for (Eigen::ArrayXf* channel : {&sequence_.v, &sequence_.w}) {
    channel->head(n - shift) = channel->tail(n - shift).eval();
    channel->tail(shift).setConstant((*channel)[n - 1]);
  }
}

const ControlSequence& Optimizer::optimize(const OptimizerInput& input) {
  for (int i = 0; i < std::max(1, settings_.iteration_count); ++i) iterate(input);
  optimal_controls_.v.row(0) = sequence_.v.transpose();
  optimal_controls_.w.row(0) = sequence_.w.transpose();
  model_.applyLimits(optimal_controls_, input.speed_m_s, settings_.model_dt);
  model_.rollout(optimal_controls_, input.pose, settings_.model_dt, optimal_);
  return sequence_;
}

void Optimizer::sampleControls() {
  // Each time step takes one pool column, rotated by a random number of rows: every entry
  // stays a standard normal draw, and entries of different samples and steps stay
  // independent unless the same column and rotation repeat. The noise is never stored: each
  // column goes straight into the samples and into the control cost of
  // information-theoretic MPPI, gamma * u^T Sigma^-1 epsilon.
  const int batch = settings_.batch_size;
  const int steps = settings_.time_steps;
  std::uniform_int_distribution<int> pick_column(0, static_cast<int>(noise_pool_->v.cols()) - 1);
  std::uniform_int_distribution<int> pick_rotation(0, batch - 1);
  for (std::vector<std::pair<int, int>>* picks : {&picks_v_, &picks_w_}) {
    picks->resize(static_cast<std::size_t>(steps));
    for (auto& [column, rotation] : *picks) {
      column = pick_column(rng_);
      rotation = pick_rotation(rng_);
    }
  }
  const float correlation = static_cast<float>(settings_.noise_correlation);
  const float innovation = std::sqrt(1.0f - correlation * correlation);
  const float gamma = static_cast<float>(settings_.gamma);
  costs_.setZero();
  for (auto [pool, picks, mean, std_dev, controls] :
       {std::tuple{&noise_pool_->v, &picks_v_, &sequence_.v, settings_.v_std, &samples_.v},
        {&noise_pool_->w, &picks_w_, &sequence_.w, settings_.w_std, &samples_.w}}) {
    const float scale = static_cast<float>(std_dev);
    for (int t = 0; t < steps; ++t) {
      const auto [column_index, rotation] = (*picks)[static_cast<std::size_t>(t)];
      const float mean_t = (*mean)[t];
      const float cost_factor = gamma / scale * mean_t;
      // Sample 0 is the noise-free mean; sample i > 0 takes noise[(offset + i) mod batch],
      // read in place: the tail from offset + 1, then the head.
      const auto addSamples = [&, controls = controls](const float* noise, int offset) {
        const int tail = batch - offset - 1;
        const Eigen::Map<const Eigen::ArrayXf> after(noise + offset + 1, tail);
        const Eigen::Map<const Eigen::ArrayXf> before(noise, offset);
        (*controls)(0, t) = 0.0f * scale + mean_t;  // as the others with zero noise
        controls->col(t).segment(1, tail) = after * scale + mean_t;
        controls->col(t).tail(offset) = before * scale + mean_t;
        costs_.segment(1, tail) += after * cost_factor;
        costs_.tail(offset) += before * cost_factor;
      };
      const float* column = pool->col(column_index).data();
      if (correlation == 0.0f) {
        addSamples(column, rotation);
        continue;
      }
      std::copy(column + rotation, column + batch, noise_.data());
      std::copy(column, column + rotation, noise_.data() + (batch - rotation));
      // AR(1) over the steps, with the same marginal std.
      if (t > 0) noise_ = correlation * previous_noise_ + innovation * noise_;
      previous_noise_ = noise_;
      addSamples(noise_.data(), 0);
    }
  }
}

void Optimizer::iterate(const OptimizerInput& input) {
  sampleControls();
  model_.applyLimits(samples_, input.speed_m_s, settings_.model_dt);
  model_.rollout(samples_, input.pose, settings_.model_dt, trajectories_);

  CriticData data{samples_,
                  trajectories_,
                  input.pose,
                  input.speed_m_s,
                  *input.costmap,
                  *input.path,
                  input.target_station_m,
                  input.speed_limit_m_s,
                  settings_.model_dt,
                  input.moving_obstacles ? *input.moving_obstacles : kNoMovingObstacles,
                  costs_};
  for (const std::unique_ptr<CriticFunction>& critic : critics_) critic->score(data);

  const float lowest = costs_.minCoeff();
  weights_ = (-(costs_ - lowest) / static_cast<float>(settings_.temperature)).exp();
  weights_ /= weights_.sum();
  sequence_.v = (samples_.v.matrix().transpose() * weights_.matrix()).array();
  sequence_.w = (samples_.w.matrix().transpose() * weights_.matrix()).array();
}

}  // namespace p2p::control
