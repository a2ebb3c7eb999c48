// Importing a robot arm for a worker (first version: the shipped arm only; the importer replaces it).
#include <fstream>
#include <sstream>
#include <stdexcept>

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
  if (!spec.shipped()) throw std::runtime_error("importRobot: only the shipped arm is supported so far");
  const std::string path = models_dir + "/arm6.urdf";
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read arm URDF '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  RobotMjcf out = urdfToMjcf(ss.str(), prefix, mount);
  out.source = path;
  out.gripper = GripperMode::kOwn;
  return out;
}

}  // namespace workcell::sim
