#pragma once

#include <Eigen/Dense>
#include <limits>
#include <vector>

#include <mujoco/mujoco.h>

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

/// A capsule: the points within radius of the segment a-b (a sphere when a == b), standing for one geom.
struct Capsule {
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double radius = 0;
  int geom = -1;  ///< the geom it bounds, or -1
};

/// The capsule that holds a geom where d has it: a capsule or cylinder is its own axis and radius, a
/// sphere its centre, a box the segment along its longest axis with the radius of its cross-section's
/// corner, anything else its bounding sphere.
Capsule boundingCapsule(const mjModel* m, const mjData* d, int geom);

/// The shortest distance between the segments p0-p1 and q0-q1.
double segmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                       const Eigen::Vector3d& q1);

/// The closest pair of two sets of capsules: the gap between their surfaces (0 when they overlap) and
/// the index of each; infinity and -1 when either set is empty.
struct ClosestPair {
  double distance = std::numeric_limits<double>::infinity();
  int first = -1;
  int second = -1;
};
ClosestPair closestPair(const std::vector<Capsule>& a, const std::vector<Capsule>& b);

/// The distance from point p to the segment a-b.
double pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// The smallest distance from any of the human's points to the robot's chain of links (segments between
/// consecutive points, base to tool); infinity when either is empty.
double separation(const std::vector<Eigen::Vector3d>& human, const std::vector<Eigen::Vector3d>& chain);

}  // namespace workcell::sim
