// Importing a robot arm for a worker: the shipped arm by its own rules, any other URDF or MJCF by the general ones.
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "robot_import_mjcf.hpp"
#include "robot_import_urdf.hpp"
#include "workcell/sim/urdf_to_mjcf.hpp"

namespace workcell::sim {

std::string_view toString(GripperMode mode) {
  switch (mode) {
    case GripperMode::kWorkcell: return "workcell";
    case GripperMode::kOwn: return "own";
    case GripperMode::kNone: return "none";
  }
  return "workcell";
}

RobotMjcf importRobot(const RobotModelSpec& spec, const std::string& prefix, const MountPose& mount,
                      const std::string& models_dir) {
  if (!spec.mjcf.empty()) return detail::importMjcfRobot(spec, prefix, mount, models_dir);
  if (!spec.urdf.empty()) return detail::importUrdfRobot(spec, prefix, mount, models_dir);

  // the shipped arm keeps the converter that recorded episodes were made with, byte for byte
  const std::string path = models_dir + "/arm6.urdf";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read arm URDF '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  RobotMjcf out;
  try {
    out = urdfToMjcf(ss.str(), prefix, mount);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
  out.source = path;
  out.gripper = GripperMode::kOwn;
  return out;
}

}  // namespace workcell::sim
