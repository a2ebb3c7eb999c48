#pragma once

// Extents of a compiled model's geoms, for planning: how far a geom reaches along a direction.
#include <mujoco/mujoco.h>

namespace workcell::mujoco {

/// The farthest any point of geom g reaches along the unit direction u (world frame), as d's geom poses
/// place it: max over the geom's points p of p . u. Exact for spheres, capsules, cylinders, boxes,
/// ellipsoids and meshes (their vertices); a plane or height field reaches without bound (+infinity).
double geomSupport(const mjModel* m, const mjData* d, int g, const double u[3]);

}  // namespace workcell::mujoco
