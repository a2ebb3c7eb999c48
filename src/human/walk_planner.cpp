#include "workcell/human/walk_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace workcell::human {

namespace {

// liang-barsky clip against the open walking rectangle: true when the segment passes through it
bool crossesWalkArea(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  constexpr double eps = 1e-6;
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  const double lo[2] = {-kWalkHalfX + eps, -kWalkHalfY + eps};
  const double hi[2] = {kWalkHalfX - eps, kWalkHalfY - eps};
  for (int i = 0; i < 2; ++i) {
    if (std::abs(d[i]) < 1e-12) {
      if (a[i] <= lo[i] || a[i] >= hi[i]) return false;
      continue;
    }
    double ta = (lo[i] - a[i]) / d[i], tb = (hi[i] - a[i]) / d[i];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
    if (t0 >= t1) return false;
  }
  return t1 - t0 > 1e-9;
}

}  // namespace

bool insideWalkArea(const Eigen::Vector2d& p, double eps) {
  return std::abs(p.x()) < kWalkHalfX - eps && std::abs(p.y()) < kWalkHalfY - eps;
}

// the closest point of the walking boundary to a point inside it
Eigen::Vector2d projectToBoundary(const Eigen::Vector2d& p) {
  const double dx = kWalkHalfX - std::abs(p.x());
  const double dy = kWalkHalfY - std::abs(p.y());
  if (dx < dy) return {std::copysign(kWalkHalfX, p.x() == 0 ? 1.0 : p.x()), p.y()};
  return {p.x(), std::copysign(kWalkHalfY, p.y() == 0 ? 1.0 : p.y())};
}

// shortest path around the walking rectangle: dijkstra over start, goal and its four corners
std::vector<Eigen::Vector2d> planPath(Eigen::Vector2d a, Eigen::Vector2d b) {
  std::vector<Eigen::Vector2d> out;
  if (insideWalkArea(a)) {
    a = projectToBoundary(a);
    out.push_back(a);
  }
  if (insideWalkArea(b)) b = projectToBoundary(b);
  const std::vector<Eigen::Vector2d> nodes = {a,
                                              b,
                                              {kWalkHalfX, kWalkHalfY},
                                              {-kWalkHalfX, kWalkHalfY},
                                              {-kWalkHalfX, -kWalkHalfY},
                                              {kWalkHalfX, -kWalkHalfY}};
  const int n = static_cast<int>(nodes.size());
  std::vector<double> dist(n, std::numeric_limits<double>::infinity());
  std::vector<int> prev(n, -1);
  std::vector<bool> done(n, false);
  dist[0] = 0;
  for (int it = 0; it < n; ++it) {
    int u = -1;
    for (int i = 0; i < n; ++i) {
      if (!done[i] && (u < 0 || dist[i] < dist[u])) u = i;
    }
    if (u < 0 || !std::isfinite(dist[u])) break;
    done[u] = true;
    for (int v = 0; v < n; ++v) {
      if (done[v] || crossesWalkArea(nodes[u], nodes[v])) continue;
      const double alt = dist[u] + (nodes[v] - nodes[u]).norm();
      if (alt < dist[v] - 1e-12) {
        dist[v] = alt;
        prev[v] = u;
      }
    }
  }
  std::vector<Eigen::Vector2d> rev;
  for (int v = 1; v > 0; v = prev[v]) rev.push_back(nodes[v]);
  out.insert(out.end(), rev.rbegin(), rev.rend());
  return out;
}

// the closest point of the table footprint, which the human faces after walking
Eigen::Vector2d nearestTablePoint(const Eigen::Vector2d& p) {
  return {std::clamp(p.x(), -kTableHalfX, kTableHalfX), std::clamp(p.y(), -kTableHalfY, kTableHalfY)};
}

// trapezoidal walking profile: distance covered after t of a walk of length len
double walkDistance(double len, double v, double t) {
  const double ramp = v / kWalkAccel;
  if (len < v * ramp) {
    const double half = std::sqrt(len / kWalkAccel);
    if (t <= half) return 0.5 * kWalkAccel * t * t;
    const double tt = std::min(t, 2 * half);
    return len - 0.5 * kWalkAccel * (2 * half - tt) * (2 * half - tt);
  }
  const double total = len / v + ramp;
  if (t <= ramp) return 0.5 * kWalkAccel * t * t;
  if (t >= total) return len;
  if (t >= total - ramp) return len - 0.5 * kWalkAccel * (total - t) * (total - t);
  return 0.5 * v * ramp + v * (t - ramp);
}

double walkDuration(double len, double v) {
  const double ramp = v / kWalkAccel;
  if (len < v * ramp) return 2 * std::sqrt(len / kWalkAccel);
  return len / v + ramp;
}

}  // namespace workcell::human
