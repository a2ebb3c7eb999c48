#include "workcell/sim/separation.hpp"

#include <algorithm>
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

}  // namespace workcell::sim
