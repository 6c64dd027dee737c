#pragma once

#include <vector>

namespace p2p::planning {

/// Exact Euclidean distance transform (Felzenszwalb & Huttenlocher, 2012) of a row-major grid:
/// returns, for every cell, the distance in cells to the nearest cell with `is_source` set,
/// or `unreachable` when there is none.
std::vector<float> distanceTransform(const std::vector<bool>& is_source, int width, int height,
                                     float unreachable);

}  // namespace p2p::planning
