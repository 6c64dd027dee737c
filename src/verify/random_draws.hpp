#pragma once

#include <random>

namespace p2p::verify::detail {

/// The draws of a perturbed copy. An empty range or a zero spread gives its one value without
/// drawing: the distributions need low < high and a positive spread.
inline double uniform(std::mt19937_64& rng, double low, double high) {
  return high > low ? std::uniform_real_distribution<double>(low, high)(rng) : low;
}
inline double normal(std::mt19937_64& rng, double std_dev) {
  return std_dev > 0.0 ? std::normal_distribution<double>(0.0, std_dev)(rng) : 0.0;
}

}  // namespace p2p::verify::detail
