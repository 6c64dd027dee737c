#pragma once

#include <cmath>

namespace p2p::geometry {

inline constexpr double kPi = 3.14159265358979323846;

/// Wraps an angle into (-pi, pi].
inline double normalizeAngle(double angle_rad) {
  double wrapped = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (wrapped <= 0.0) wrapped += 2.0 * kPi;
  return wrapped - kPi;
}

/// The signed smallest rotation from `from_rad` to `to_rad`, in (-pi, pi].
inline double angleDifference(double to_rad, double from_rad) {
  return normalizeAngle(to_rad - from_rad);
}

}  // namespace p2p::geometry
