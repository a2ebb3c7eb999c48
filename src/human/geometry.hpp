#pragma once

// Shared geometry of the human proxy (private to workcell::human): body sizes and small rotations.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace workcell::human::detail {

// body geometry in the root frame (x forward, y left, z up, origin at the pelvis)
inline constexpr double kHandRadius = 0.04;
inline constexpr double kShoulderY = 0.2;
inline constexpr double kShoulderZ = 0.42;
inline const Eigen::Vector3d kHandRest(0.3, -0.2, 0.05);

/// Smooth 0..1 profile with zero velocity and acceleration at both ends.
inline double minJerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
}

/// An angle wrapped to [-pi, pi].
inline double wrapAngle(double a) { return std::remainder(a, 2.0 * M_PI); }

/// v turned by yaw about the vertical.
inline Eigen::Vector3d rotZ(double yaw, const Eigen::Vector3d& v) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {c * v.x() - s * v.y(), s * v.x() + c * v.y(), v.z()};
}

}  // namespace workcell::human::detail
