#pragma once

// How the person walks: round the table on the shortest path, with a trapezoidal speed profile.
#include <Eigen/Core>

#include <vector>

namespace workcell::human {

/// Table footprint (centred at the origin), its top, and the walking clearance kept around it [m].
inline constexpr double kTableHalfX = 0.8;
inline constexpr double kTableHalfY = 0.4;
inline constexpr double kTableTop = 0.75;
inline constexpr double kClearance = 0.35;
/// The rectangle the person's root never enters.
inline constexpr double kWalkHalfX = kTableHalfX + kClearance;
inline constexpr double kWalkHalfY = kTableHalfY + kClearance;
/// Walking acceleration [m/s^2].
inline constexpr double kWalkAccel = 2.0;

/// True when p is strictly inside the walking rectangle (less eps).
bool insideWalkArea(const Eigen::Vector2d& p, double eps = 1e-6);
/// The closest point of the walking boundary to a point inside it.
Eigen::Vector2d projectToBoundary(const Eigen::Vector2d& p);
/// The closest point of the table footprint, which the person faces after walking.
Eigen::Vector2d nearestTablePoint(const Eigen::Vector2d& p);
/// Waypoints of the shortest walk from a to b round the walking rectangle (b last).
std::vector<Eigen::Vector2d> planPath(Eigen::Vector2d a, Eigen::Vector2d b);
/// Distance covered t seconds into a walk of length len at top speed v.
double walkDistance(double len, double v, double t);
/// Time of a walk of length len at top speed v.
double walkDuration(double len, double v);

}  // namespace workcell::human
