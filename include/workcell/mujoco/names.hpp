#pragma once

// Names of a compiled model's elements as messages give them.
#include <string>

#include <mujoco/mujoco.h>

namespace workcell::mujoco {

/// A geom's name, or for an unnamed geom its body and its place among that body's geoms
/// ("left_link7, geom 2"), so that every geom of a message can be found in the model.
inline std::string geomLabel(const mjModel* m, int geom) {
  if (geom < 0 || geom >= m->ngeom) return "geom " + std::to_string(geom);
  if (const char* name = mj_id2name(m, mjOBJ_GEOM, geom)) return name;
  const int body = m->geom_bodyid[geom];
  const char* body_name = mj_id2name(m, mjOBJ_BODY, body);
  const int index = geom - m->body_geomadr[body];
  return (body_name != nullptr ? std::string(body_name) : "body " + std::to_string(body)) + ", geom " +
         std::to_string(index);
}

}  // namespace workcell::mujoco
