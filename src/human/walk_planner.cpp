#include "workcell/human/walk_planner.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <tuple>

namespace workcell::human {

namespace {

// the z of the cross product (b - o) x (c - o): positive when o, b, c turn counter-clockwise
double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& b, const Eigen::Vector2d& c) {
  return (b.x() - o.x()) * (c.y() - o.y()) - (b.y() - o.y()) * (c.x() - o.x());
}

// the point on both lines n1 . p = h1 and n2 . p = h2 (Cramer's rule; exact for axis-aligned normals)
Eigen::Vector2d meet(const Eigen::Vector2d& n1, double h1, const Eigen::Vector2d& n2, double h2) {
  const double det = n1.x() * n2.y() - n2.x() * n1.y();
  return {(h1 * n2.y() - h2 * n1.y()) / det, (n1.x() * h2 - n2.x() * h1) / det};
}

// outward unit normals and offsets of a counter-clockwise convex polygon's edges
void edgesOf(const std::vector<Eigen::Vector2d>& c, std::vector<Eigen::Vector2d>& normals, std::vector<double>& offsets) {
  const std::size_t n = c.size();
  normals.resize(n);
  offsets.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d d = (c[(i + 1) % n] - c[i]).normalized();
    normals[i] = {d.y(), -d.x()};
    offsets[i] = normals[i].x() * c[i].x() + normals[i].y() * c[i].y();
  }
}

double dot(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.x() + a.y() * b.y(); }

// a point on an edge line, with the coordinate an axis-aligned edge fixes taken from its corner exactly
Eigen::Vector2d onLine(Eigen::Vector2d q, const Eigen::Vector2d& n, const Eigen::Vector2d& corner) {
  if (n.x() == 0) q.y() = corner.y();
  if (n.y() == 0) q.x() = corner.x();
  return q;
}

// strictly inside a region by more than eps
bool inside(const FloorMap::Region& r, const Eigen::Vector2d& p, double eps) {
  if (p.x() <= r.lo.x() || p.x() >= r.hi.x() || p.y() <= r.lo.y() || p.y() >= r.hi.y()) return false;
  for (std::size_t i = 0; i < r.corners.size(); ++i) {
    if (!(dot(r.normals[i], p) < r.offsets[i] - eps)) return false;
  }
  return true;
}

// cyrus-beck clip against the open region shrunk by eps: true when the segment passes through it
bool crossesRegion(const FloorMap::Region& r, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  constexpr double eps = 1e-6;
  if (std::max(a.x(), b.x()) <= r.lo.x() || std::min(a.x(), b.x()) >= r.hi.x() || std::max(a.y(), b.y()) <= r.lo.y() ||
      std::min(a.y(), b.y()) >= r.hi.y()) {
    return false;
  }
  double t0 = 0, t1 = 1;
  const Eigen::Vector2d d = b - a;
  for (std::size_t i = 0; i < r.corners.size(); ++i) {
    const double num = (r.offsets[i] - eps) - dot(r.normals[i], a);
    const double den = dot(r.normals[i], d);
    if (std::abs(den) < 1e-12) {
      if (num <= 0) return false;
      continue;
    }
    const double t = num / den;
    if (den > 0) {
      t1 = std::min(t1, t);
    } else {
      t0 = std::max(t0, t);
    }
    if (t0 >= t1) return false;
  }
  return t1 - t0 > 1e-9;
}

// the footprint grown by the clearance: edges pushed out, mitred at right or wider angles, bevelled at
// sharper ones so that no corner reaches much farther than the clearance
FloorMap::Region inflate(const std::vector<Eigen::Vector2d>& c, double clearance) {
  std::vector<Eigen::Vector2d> normals;
  std::vector<double> offsets;
  edgesOf(c, normals, offsets);
  FloorMap::Region r;
  const std::size_t n = c.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    const Eigen::Vector2d& n1 = normals[prev];
    const Eigen::Vector2d& n2 = normals[i];
    const double h1 = offsets[prev] + clearance, h2 = offsets[i] + clearance;
    if (dot(n1, n2) >= -1e-9) {
      r.corners.push_back(meet(n1, h1, n2, h2));
    } else {
      const Eigen::Vector2d bis = (n1 + n2).normalized();
      const double hb = dot(bis, c[i]) + clearance;
      r.corners.push_back(meet(n1, h1, bis, hb));
      r.corners.push_back(meet(bis, hb, n2, h2));
    }
  }
  edgesOf(r.corners, r.normals, r.offsets);
  r.lo = r.hi = r.corners.front();
  for (const auto& p : r.corners) {
    r.lo = r.lo.cwiseMin(p);
    r.hi = r.hi.cwiseMax(p);
  }
  return r;
}

// every corner of inner inside outer or on its boundary
bool contains(const FloorMap::Region& outer, const FloorMap::Region& inner) {
  for (const auto& p : inner.corners) {
    for (std::size_t i = 0; i < outer.corners.size(); ++i) {
      if (dot(outer.normals[i], p) > outer.offsets[i] + 1e-9) return false;
    }
  }
  return true;
}

}  // namespace

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points) {
  auto less = [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  };
  std::sort(points.begin(), points.end(), less);
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  // monotone chain: the upper hull from the rightmost point, then the lower hull from the leftmost
  auto chain = [&](auto first, auto last) {
    std::vector<Eigen::Vector2d> h;
    for (auto it = first; it != last; ++it) {
      while (h.size() >= 2 && cross(h[h.size() - 2], h.back(), *it) <= 0) h.pop_back();
      h.push_back(*it);
    }
    h.pop_back();
    return h;
  };
  std::vector<Eigen::Vector2d> hull = chain(points.rbegin(), points.rend());
  const std::vector<Eigen::Vector2d> lower = chain(points.begin(), points.end());
  hull.insert(hull.end(), lower.begin(), lower.end());
  return hull;
}

FloorMap::FloorMap(std::vector<Footprint> footprints, double clearance) : clearance_(clearance) {
  for (auto& f : footprints) {
    std::vector<Eigen::Vector2d> hull = convexHull(f.corners);
    if (hull.empty()) continue;
    // a fixture seen edge-on (a line or a point) still blocks: give it a sliver of area
    if (hull.size() < 3) {
      std::vector<Eigen::Vector2d> grown;
      for (const auto& p : hull) {
        for (const double dx : {-1e-6, 1e-6}) {
          for (const double dy : {-1e-6, 1e-6}) grown.push_back(p + Eigen::Vector2d(dx, dy));
        }
      }
      hull = convexHull(grown);
    }
    f.corners = std::move(hull);
    regions_.push_back(inflate(f.corners, clearance));
    footprints_.push_back(std::move(f));
  }
  // a region inside another changes no path (of two equal ones the first stays)
  const int n = static_cast<int>(regions_.size());
  for (int j = 0; j < n; ++j) {
    bool inner = false;
    for (int i = 0; i < n && !inner; ++i) {
      if (i == j || !contains(regions_[i], regions_[j])) continue;
      inner = !contains(regions_[j], regions_[i]) || i < j;
    }
    if (!inner) planning_.push_back(j);
  }
  for (const int i : planning_) {
    for (const auto& c : regions_[i].corners) {
      if (!blocked(c)) corners_.push_back(c);
    }
  }
}

bool FloorMap::blocked(const Eigen::Vector2d& p, double eps) const {
  return std::any_of(planning_.begin(), planning_.end(), [&](int i) { return inside(regions_[i], p, eps); });
}

bool FloorMap::crosses(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
  return std::any_of(planning_.begin(), planning_.end(), [&](int i) { return crossesRegion(regions_[i], a, b); });
}

// the closest boundary point of the region p is in, unless another region covers it
Eigen::Vector2d FloorMap::projectOut(const Eigen::Vector2d& p) const {
  if (!blocked(p)) return p;
  struct Candidate {
    double dist, axis, side;
    Eigen::Vector2d q;
  };
  std::vector<Candidate> cands;
  for (const int k : planning_) {
    const Region& r = regions_[k];
    if (!inside(r, p, 1e-6)) continue;
    for (std::size_t i = 0; i < r.corners.size(); ++i) {
      const Eigen::Vector2d& n = r.normals[i];
      const double dist = r.offsets[i] - dot(n, p);
      // ties go to a side facing +-y, then to the one facing +x or +y
      cands.push_back({dist, -std::abs(n.y()), -(n.x() + n.y()), onLine(p + dist * n, n, r.corners[i])});
    }
  }
  std::stable_sort(cands.begin(), cands.end(), [](const Candidate& a, const Candidate& b) {
    return std::tie(a.dist, a.axis, a.side) < std::tie(b.dist, b.axis, b.side);
  });
  for (const auto& c : cands) {
    if (!blocked(c.q)) return c.q;
  }
  // walled in on every side: the nearest free corner
  const Eigen::Vector2d* best = nullptr;
  for (const auto& c : corners_) {
    if (best == nullptr || (c - p).squaredNorm() < (*best - p).squaredNorm()) best = &c;
  }
  return best != nullptr ? *best : p;
}

std::optional<Eigen::Vector2d> FloorMap::nearestFixturePoint(const Eigen::Vector2d& p) const {
  std::optional<Eigen::Vector2d> best;
  double best_dist = std::numeric_limits<double>::infinity();
  for (const auto& f : footprints_) {
    std::vector<Eigen::Vector2d> normals;
    std::vector<double> offsets;
    edgesOf(f.corners, normals, offsets);
    const std::size_t n = f.corners.size();
    bool in = true;
    for (std::size_t i = 0; i < n && in; ++i) in = dot(normals[i], p) <= offsets[i];
    if (in) return p;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d& a = f.corners[i];
      const Eigen::Vector2d& b = f.corners[(i + 1) % n];
      const Eigen::Vector2d d = b - a;
      const double t = dot(p - a, d) / dot(d, d);
      const Eigen::Vector2d q = t <= 0 ? a : t >= 1 ? b : onLine(p - dot(p - a, normals[i]) * normals[i], normals[i], a);
      const double dist = (q - p).norm();
      if (dist < best_dist) {
        best_dist = dist;
        best = q;
      }
    }
  }
  return best;
}

std::optional<double> FloorMap::surfaceTop(const Eigen::Vector2d& p) const {
  std::optional<double> top;
  for (const auto& f : footprints_) {
    std::vector<Eigen::Vector2d> normals;
    std::vector<double> offsets;
    edgesOf(f.corners, normals, offsets);
    bool in = true;
    for (std::size_t i = 0; i < normals.size() && in; ++i) in = dot(normals[i], p) <= offsets[i] + 1e-9;
    if (in && (!top || f.top > *top)) top = f.top;
  }
  return top;
}

// shortest path round the inflated footprints: dijkstra over start, goal and the free region corners
std::optional<std::vector<Eigen::Vector2d>> FloorMap::planPath(Eigen::Vector2d a, Eigen::Vector2d b) const {
  std::vector<Eigen::Vector2d> out;
  if (blocked(a)) {
    a = projectOut(a);
    out.push_back(a);
  }
  if (blocked(b)) b = projectOut(b);
  std::vector<Eigen::Vector2d> nodes = {a, b};
  nodes.insert(nodes.end(), corners_.begin(), corners_.end());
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
    if (u == 1) break;
    for (int v = 0; v < n; ++v) {
      if (done[v] || crosses(nodes[u], nodes[v])) continue;
      const double alt = dist[u] + (nodes[v] - nodes[u]).norm();
      if (alt < dist[v] - 1e-12) {
        dist[v] = alt;
        prev[v] = u;
      }
    }
  }
  if (!std::isfinite(dist[1])) return std::nullopt;
  std::vector<Eigen::Vector2d> rev;
  for (int v = 1; v > 0; v = prev[v]) rev.push_back(nodes[v]);
  out.insert(out.end(), rev.rbegin(), rev.rend());
  return out;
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
