#include "workcell/mujoco/geometry.hpp"

#include <cmath>
#include <limits>

namespace workcell::mujoco {

double geomSupport(const mjModel* m, const mjData* d, int g, const double u[3]) {
  const mjtNum* c = d->geom_xpos + 3 * g;
  const mjtNum* r = d->geom_xmat + 9 * g;  // row-major: column k is the geom's axis k in the world
  const mjtNum* size = m->geom_size + 3 * g;
  // u in the geom's frame
  double local[3];
  for (int k = 0; k < 3; ++k) local[k] = r[k] * u[0] + r[3 + k] * u[1] + r[6 + k] * u[2];
  const double centre = c[0] * u[0] + c[1] * u[1] + c[2] * u[2];
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE: return centre + size[0];
    case mjGEOM_CAPSULE: return centre + std::abs(local[2]) * size[1] + size[0];
    case mjGEOM_CYLINDER:
      return centre + std::abs(local[2]) * size[1] + size[0] * std::sqrt(std::max(0.0, 1 - local[2] * local[2]));
    case mjGEOM_BOX:
      return centre + std::abs(local[0]) * size[0] + std::abs(local[1]) * size[1] + std::abs(local[2]) * size[2];
    case mjGEOM_ELLIPSOID:
      return centre + std::sqrt(std::pow(local[0] * size[0], 2) + std::pow(local[1] * size[1], 2) +
                                std::pow(local[2] * size[2], 2));
    case mjGEOM_MESH: {
      const int mesh = m->geom_dataid[g];
      double best = -std::numeric_limits<double>::infinity();
      const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
      for (int k = 0; k < m->mesh_vertnum[mesh]; ++k) {
        best = std::max(best, v[3 * k] * local[0] + v[3 * k + 1] * local[1] + v[3 * k + 2] * local[2]);
      }
      return centre + best;
    }
    default: return std::numeric_limits<double>::infinity();
  }
}

}  // namespace workcell::mujoco
