#pragma once

// What the linked MuJoCo's MJCF parser accepts, read from the library itself (mj_printSchema), so that
// a model written for a newer MuJoCo can be told apart attribute by attribute.
#include <string>

namespace workcell::mujoco {

/// True when the linked MuJoCo knows element `tag` with `attribute` inside an element `parent`
/// ("body" for the children of a body or of the worldbody, "asset" for meshes, "default" for the
/// classes' entries, "equality", "contact", ...). Thread-safe.
bool schemaAccepts(const std::string& parent, const std::string& tag, const std::string& attribute);

/// True when the linked MuJoCo knows element `tag` inside an element `parent`. Thread-safe.
bool schemaKnows(const std::string& parent, const std::string& tag);

}  // namespace workcell::mujoco
