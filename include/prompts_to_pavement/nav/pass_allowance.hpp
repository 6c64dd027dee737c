#pragma once

namespace p2p::nav {

/// What a pass may drive in lanes of the other direction, in one stretch: the length along
/// the road of the blockage it passes, the gap it leaves before it returns (PassObstacle's
/// return_gap default) and a margin for pulling out and back in. PassObstacle keeps a pass
/// of a road user that moves within it (it completes the pass or returns behind), and the
/// runner counts what a run drives beyond it as driving against traffic.
inline constexpr double kPassReturnGap_m = 20.0;
inline constexpr double kPassMargin_m = 25.0;

inline double passAllowance(double blockage_length_m, double return_gap_m = kPassReturnGap_m) {
  return blockage_length_m + return_gap_m + kPassMargin_m;
}

}  // namespace p2p::nav
