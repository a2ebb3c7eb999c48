#pragma once

#include <Eigen/Dense>
#include <vector>

namespace workcell::sim {

/// Speed and separation monitoring in the manner of ISO/TS 15066: a robot moves at full speed while the
/// nearest human body part is at or beyond the protective distance, slows linearly, and stops at the
/// minimum distance; it resumes as the person moves away.
struct SeparationMonitor {
  double protective = 1.0;  // metres: full speed at or beyond
  double minimum = 0.3;     // metres: stopped at or within
  /// The speed scale for a separation distance, 0 (stop) .. 1 (full).
  double scale(double distance) const;
};

/// The distance from point p to the segment a-b.
double pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// The smallest distance from any of the human's points to the robot's chain of links (segments between
/// consecutive points, base to tool); infinity when either is empty.
double separation(const std::vector<Eigen::Vector3d>& human, const std::vector<Eigen::Vector3d>& chain);

}  // namespace workcell::sim
