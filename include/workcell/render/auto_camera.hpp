#pragma once

#include <mujoco/mujoco.h>

#include <array>
#include <optional>
#include <vector>

#include "workcell/render/renderer.hpp"

namespace workcell::render {

/// An axis-aligned box in the world [m].
struct WorldBox {
  std::array<double, 3> lo{};  ///< minimum corner
  std::array<double, 3> hi{};  ///< maximum corner
};

/// What the auto camera must keep in frame, read from a model and a state after mj_kinematics.
struct FramingTargets {
  std::vector<WorldBox> boxes;     ///< every drawn geom (not planes, height fields or huge ones),
                                   ///< each arm's reach above its base, and the people's walk area
  std::array<double, 2> facing{};  ///< horizontal unit vector from the scene towards the camera
};

/// Height a person's walk area is framed to: taller than the proxy's head, so it always shows [m].
inline constexpr double kPersonHeight = 1.8;
/// How far beyond a fixture's footprint a person may stand to work at it (body radius included) [m].
inline constexpr double kStandOff = 0.4;
/// How far the auto camera looks down [deg].
inline constexpr double kAutoElevation = 38;

/// The boxes to frame and the side to view them from. Arms are the articulated bodies; people are
/// mocap bodies, whose walk area is the footprint of the static fixtures grown by kStandOff plus
/// where each person starts, from the floor to kPersonHeight. The camera faces from the arms' bases
/// towards the people (the side people work from, where the arms hide nothing; from the fixtures'
/// centre without arms, away from the arms without people, from -y without either), turned 45
/// degrees towards the fixtures' centre so a person at the table stands beside, not in front of, what
/// the arms work on. d must hold the kinematics (mj_kinematics or mj_forward) of the state to frame.
FramingTargets framingTargets(const mjModel* m, const mjData* d);

/// A fixed free camera, looking down kAutoElevation from the side in targets.facing, placed so that
/// every box corner of targets projects inside a width x height image with a small margin, using the
/// model's free-camera field of view (vis.global.fovy). Deterministic: the same inputs give the same
/// camera.
CameraSpec fitCamera(const mjModel* m, const FramingTargets& targets, int width, int height);

/// fitCamera of framingTargets: the `--camera auto` view of a scene in state d.
CameraSpec autoCamera(const mjModel* m, const mjData* d, int width, int height);

/// Where a world point lands in a width x height image seen from a free camera with vertical field of
/// view fovy [deg]: pixel x right from the left edge, y down from the top; nullopt behind the camera.
std::optional<std::array<double, 2>> projectPoint(const CameraSpec& camera, double fovy, int width, int height,
                                                  const std::array<double, 3>& point);

}  // namespace workcell::render
