#pragma once

// The floor map of a compiled scene: the footprint of every static fixture the person walks round.
#include <vector>

#include <mujoco/mujoco.h>

#include "workcell/human/walk_planner.hpp"

namespace workcell::human {

/// Contact bit of the static scene; the same value as sim::contact_bits::kStatic (urdf_to_mjcf.hpp),
/// restated here because the person's library does not depend on the scene builder.
inline constexpr int kStaticContactBit = 1;
/// A fixture whose top is no higher than this is stepped over (a floor marker, a mat) [m].
inline constexpr double kStepOverHeight = 0.05;
/// A fixture whose bottom is higher than this is walked under (a lamp, a gantry beam) [m].
inline constexpr double kHeadroom = 2.0;

/// True when body b never moves: it and all its ancestors have no joints and none is a mocap body.
bool isStaticBody(const mjModel* m, int b);

/// The footprints of the static fixtures of a model: every geom of a static body whose contype has the
/// static bit, that is not a plane or height field, and that stands higher than kStepOverHeight (and
/// starts below kHeadroom); each is the convex hull of its box, cylinder or mesh bounds in the world,
/// seen from above, named after its body (or the geom on the world body). With d (after mj_kinematics
/// or mj_forward) the geoms' world poses are read from it, else they are composed from the model.
std::vector<Footprint> fixtureFootprints(const mjModel* m, const mjData* d = nullptr);

/// The floor map of a model's static fixtures, inflated by clearance.
FloorMap floorMapOf(const mjModel* m, double clearance = kClearance);

}  // namespace workcell::human
