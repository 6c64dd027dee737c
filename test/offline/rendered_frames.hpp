#pragma once

#include <string>

#include <opencv2/core.hpp>

namespace p2p::offline::testing {

/// The front-camera frame of config/scenarios/<scenario>.yaml seen from the ego lane with the
/// camera `distance_m` behind the rear of the first obstacle (at the ego start when the
/// scenario has none), rendered by the simulator at t = 0.
cv::Mat renderScenarioFrame(const std::string& scenario, double distance_m, int width = 640,
                            int height = 360);

/// The same for a scenario file given by path.
cv::Mat renderScenarioFileFrame(const std::string& path, double distance_m, int width = 640,
                                int height = 360);

}  // namespace p2p::offline::testing
