#include "workcell/sim/separation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace workcell::sim {

double SeparationMonitor::scale(double distance) const {
  if (distance >= protective) return 1.0;
  if (distance <= minimum) return 0.0;
  return (distance - minimum) / (protective - minimum);
}

double pointSegmentDistance(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double u = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + u * ab - p).norm();
}

double separation(const std::vector<Eigen::Vector3d>& human, const std::vector<Eigen::Vector3d>& chain) {
  double best = std::numeric_limits<double>::infinity();
  if (chain.empty()) return best;
  for (const auto& p : human) {
    if (chain.size() == 1) best = std::min(best, (p - chain.front()).norm());
    for (std::size_t k = 1; k < chain.size(); ++k) best = std::min(best, pointSegmentDistance(p, chain[k - 1], chain[k]));
  }
  return best;
}

Capsule boundingCapsule(const mjModel* m, const mjData* d, int geom) {
  Capsule c;
  c.geom = geom;
  const Eigen::Vector3d centre(d->geom_xpos + 3 * geom);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rot(d->geom_xmat + 9 * geom);
  const mjtNum* size = m->geom_size + 3 * geom;
  c.a = c.b = centre;
  switch (m->geom_type[geom]) {
    case mjGEOM_CAPSULE:
    case mjGEOM_CYLINDER: {
      const Eigen::Vector3d axis = rot.col(2) * size[1];
      c.a = centre - axis;
      c.b = centre + axis;
      // a cylinder's rim lies sqrt(r^2 + 0) from the axis ends' discs: the capsule of its radius holds it
      c.radius = size[0];
      break;
    }
    case mjGEOM_SPHERE:
      c.radius = size[0];
      break;
    case mjGEOM_BOX: {
      int longest = 0;
      for (int k = 1; k < 3; ++k) longest = size[k] > size[longest] ? k : longest;
      const Eigen::Vector3d axis = rot.col(longest) * size[longest];
      c.a = centre - axis;
      c.b = centre + axis;
      double r2 = 0;
      for (int k = 0; k < 3; ++k) r2 += k == longest ? 0 : size[k] * size[k];
      c.radius = std::sqrt(r2);
      break;
    }
    default:
      c.radius = m->geom_rbound[geom];
      break;
  }
  return c;
}

double segmentDistance(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                       const Eigen::Vector3d& q1) {
  // the closest points p0 + s u and q0 + t v, clamped to the segments (Lumelsky's method)
  const Eigen::Vector3d u = p1 - p0, v = q1 - q0, w = p0 - q0;
  const double a = u.dot(u), b = u.dot(v), c = v.dot(v), dd = u.dot(w), e = v.dot(w);
  constexpr double kTiny = 1e-12;
  double s = 0, t = 0;
  if (a <= kTiny && c <= kTiny) return w.norm();
  if (a <= kTiny) {
    t = std::clamp(e / c, 0.0, 1.0);
  } else if (c <= kTiny) {
    s = std::clamp(-dd / a, 0.0, 1.0);
  } else {
    const double denom = a * c - b * b;
    // parallel (to rounding, relative to the lengths): any s will do
    s = denom > kTiny * a * c ? std::clamp((b * e - c * dd) / denom, 0.0, 1.0) : 0.0;
    t = (b * s + e) / c;
    if (t < 0) {
      t = 0;
      s = std::clamp(-dd / a, 0.0, 1.0);
    } else if (t > 1) {
      t = 1;
      s = std::clamp((b - dd) / a, 0.0, 1.0);
    }
  }
  return (p0 + s * u - (q0 + t * v)).norm();
}

ClosestPair closestPair(const std::vector<Capsule>& a, const std::vector<Capsule>& b) {
  ClosestPair best;
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t k = 0; k < b.size(); ++k) {
      const double gap = std::max(0.0, segmentDistance(a[i].a, a[i].b, b[k].a, b[k].b) - a[i].radius - b[k].radius);
      if (gap < best.distance) best = {gap, static_cast<int>(i), static_cast<int>(k)};
    }
  }
  return best;
}

}  // namespace workcell::sim
