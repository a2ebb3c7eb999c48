#pragma once

// Checks of a physics job against the workcell it runs in, made before any simulation, so that a wrong
// job fails with "job.yaml:LINE: key path: what is wrong; what was expected" (job::JobError).
#include <string>

#include <mujoco/mujoco.h>

#include "workcell/job/job.hpp"

namespace workcell::sim {

class SceneCache;
struct SceneSpec;

/// The scene files of a job (job.yaml `scene:`, an empty entry the shipped models/workcell.xml), without
/// arms, parts or people; no list, or only the shipped file, is the shipped workcell alone.
SceneSpec sceneSpecOf(const job::Job& job, const std::string& models_dir);

/// Checks what a physics job asks before its scene is built, against the job's own scene (job.scene,
/// else the shipped workcell) without workers or parts: every worker has a mount and stands sensibly
/// (an arm on a surface top, the top of any static box, or on the floor beside every surface; no one
/// inside a fixture or another worker), worker and part names are usable and do not clash with the
/// scene's own, part kinds are known, parts start above a surface, not below its top and not inside
/// each other or a fixture, and every part named by a step is a part of the job. models_dir holds the
/// shipped models; the scene is compiled once per distinct scene through scenes (null: the process's
/// SceneCache). Throws job::JobError at the job.yaml line, std::runtime_error when a scene file cannot
/// be read or merged.
void checkJobBeforeScene(const job::Job& job, const std::string& models_dir = {}, SceneCache* scenes = nullptr);

/// Checks a job against its compiled scene: every part's slot is a slot site, and every slot, `to` or
/// target named by a move, place or goto step is a site or body of the scene; throws job::JobError.
void checkJobAgainstScene(const job::Job& job, const mjModel* model);

/// Sets the job's `physics:` integrator and timestep in the model; an unset field keeps the model's own.
void applyPhysics(const job::Physics& physics, mjModel* model);

}  // namespace workcell::sim
