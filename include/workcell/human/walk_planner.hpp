#pragma once

// How the person walks: on the floor, round every fixture's footprint on the shortest path, with a
// trapezoidal speed profile.
#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace workcell::human {

/// The walking clearance kept round every fixture [m].
inline constexpr double kClearance = 0.35;
/// Walking acceleration [m/s^2].
inline constexpr double kWalkAccel = 2.0;

/// What a static fixture covers of the floor: a convex polygon and the height of its top.
struct Footprint {
  std::vector<Eigen::Vector2d> corners;  ///< convex, counter-clockwise (as convexHull() orders them)
  double top = 0;                        ///< height of the fixture's highest point [m]
  std::string name;                      ///< the body or geom it comes from, for messages
};

/// The convex hull of points, counter-clockwise from the rightmost (then topmost) point, without
/// repeated or collinear points; fewer than three points when they are all on one line.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

/// The floor the person walks on: fixture footprints, each inflated by a clearance that the person's
/// root never enters. Overlapping footprints need no merging: paths go round the union of the inflated
/// polygons, and a polygon inside another is dropped from the planning.
class FloorMap {
 public:
  /// One inflated polygon: corners counter-clockwise, and per edge i (corner i to i + 1) its outward
  /// normal and offset (n . p <= offset inside).
  struct Region {
    std::vector<Eigen::Vector2d> corners;
    std::vector<Eigen::Vector2d> normals;
    std::vector<double> offsets;
    Eigen::Vector2d lo{0, 0}, hi{0, 0};  ///< bounding box, for quick rejection
  };

  /// A map of the footprints (any order; hulls are taken again), each inflated by clearance [m].
  explicit FloorMap(std::vector<Footprint> footprints = {}, double clearance = kClearance);

  /// The footprints, convex and counter-clockwise.
  const std::vector<Footprint>& footprints() const { return footprints_; }
  /// The inflated footprints, same order as footprints().
  const std::vector<Region>& regions() const { return regions_; }
  /// The clearance each footprint was inflated by [m].
  double clearance() const { return clearance_; }

  /// True when p is strictly inside an inflated footprint (by more than eps).
  bool blocked(const Eigen::Vector2d& p, double eps = 1e-6) const;
  /// A point outside every inflated footprint: p itself when it is not blocked, else the closest point
  /// of the boundary of the region it is in that no other region covers (ties: a side facing +-y first).
  Eigen::Vector2d projectOut(const Eigen::Vector2d& p) const;
  /// The closest point of the closest footprint, which the person faces after walking; nullopt on a
  /// map without footprints.
  std::optional<Eigen::Vector2d> nearestFixturePoint(const Eigen::Vector2d& p) const;
  /// The top of the highest footprint that covers p [m]; nullopt when p is over the bare floor.
  std::optional<double> surfaceTop(const Eigen::Vector2d& p) const;
  /// Waypoints of the shortest walk from a to b round every inflated footprint (b last, both projected
  /// out first, a projected start first in the list); nullopt when b cannot be reached.
  std::optional<std::vector<Eigen::Vector2d>> planPath(Eigen::Vector2d a, Eigen::Vector2d b) const;
  /// True when the segment a-b passes through the inside of an inflated footprint.
  bool crosses(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const;

 private:
  std::vector<Footprint> footprints_;
  std::vector<Region> regions_;
  std::vector<int> planning_;  // regions not inside another one
  std::vector<Eigen::Vector2d> corners_;  // corners of the planning regions that no region covers
  double clearance_;
};

/// Distance covered t seconds into a walk of length len at top speed v.
double walkDistance(double len, double v, double t);
/// Time of a walk of length len at top speed v.
double walkDuration(double len, double v);

}  // namespace workcell::human
