// Importing a robot arm for a worker: the shipped arm by its own rules, any other URDF or MJCF by the general ones.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

#include "import_mjcf.hpp"
#include "import_urdf.hpp"
#include "workcell/mujoco/compile.hpp"
#include "workcell/robot/report.hpp"
#include "workcell/robot/import.hpp"

namespace workcell::robot {

namespace {

// true when the geom takes part in collisions
bool collides(const mjModel* m, int g) { return (m->geom_contype[g] | m->geom_conaffinity[g]) != 0; }

}  // namespace

std::vector<std::pair<std::string, std::string>> selfCollisionExclusions(const mjModel* m,
                                                                         const std::vector<RobotMjcf>& arms) {
  std::vector<int> has_geoms(static_cast<std::size_t>(m->nbody), 0);
  for (int g = 0; g < m->ngeom; ++g) {
    if (!collides(m, g)) continue;
    has_geoms[static_cast<std::size_t>(m->geom_bodyid[g])] = 1;
  }
  // the nearest ancestor with collision geometry: links joined through frames without any are adjacent
  auto solidParent = [&](int b) {
    int p = m->body_parentid[b];
    while (p > 0 && has_geoms[static_cast<std::size_t>(p)] == 0) p = m->body_parentid[p];
    return p;
  };
  mujoco::DataPtr d(mj_makeData(m));
  std::set<std::pair<int, int>> excluded;
  for (const auto& arm : arms) {
    const int base = mj_name2id(m, mjOBJ_BODY, arm.base_body.c_str());
    if (base < 0) continue;
    const int root = m->body_rootid[base];
    std::vector<int> bodies;
    for (int b = 1; b < m->nbody; ++b) {
      if (m->body_rootid[b] == root && has_geoms[static_cast<std::size_t>(b)] != 0) bodies.push_back(b);
    }
    // pairs in contact in the arm's reference pose, and pairs in contact in every one of a set of
    // poses across the joint ranges (a fixed generator: the same scene gives the same exclusions)
    std::map<std::pair<int, int>, int> touching;
    constexpr int kPoses = 32;
    std::uint64_t state = 0x9E3779B97F4A7C15ULL;
    auto uniform = [&state] {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      return static_cast<double>(state >> 11) / 9007199254740992.0;
    };
    for (int pose = 0; pose <= kPoses; ++pose) {
      mj_resetData(m, d.get());
      if (pose > 0) {
        for (int j = 0; j < m->njnt; ++j) {
          if (m->body_rootid[m->jnt_bodyid[j]] != root) continue;
          const int t = m->jnt_type[j];
          if (t != mjJNT_HINGE && t != mjJNT_SLIDE) continue;
          const double lo = m->jnt_limited[j] != 0 ? m->jnt_range[2 * j] : -M_PI;
          const double hi = m->jnt_limited[j] != 0 ? m->jnt_range[2 * j + 1] : M_PI;
          d->qpos[m->jnt_qposadr[j]] = lo + (hi - lo) * uniform();
        }
      }
      mj_kinematics(m, d.get());
      mj_collision(m, d.get());
      std::set<std::pair<int, int>> now;
      for (int c = 0; c < d->ncon; ++c) {
        int a = m->geom_bodyid[d->contact[c].geom1], b = m->geom_bodyid[d->contact[c].geom2];
        if (m->body_rootid[a] != root || m->body_rootid[b] != root) continue;
        if (a > b) std::swap(a, b);
        now.insert({a, b});
      }
      for (const auto& pair : now) touching[pair] += pose == 0 ? kPoses + 1 : 1;
    }
    for (std::size_t i = 0; i < bodies.size(); ++i) {
      for (std::size_t k = i + 1; k < bodies.size(); ++k) {
        const int a = bodies[i], b = bodies[k];
        const bool adjacent = solidParent(a) == b || solidParent(b) == a;
        const auto it = touching.find({a, b});
        const bool in_reference = it != touching.end() && it->second > kPoses;
        const bool always = it != touching.end() && it->second % (kPoses + 1) == kPoses;
        if (adjacent || in_reference || always) excluded.insert({a, b});
      }
    }
  }
  std::vector<std::pair<std::string, std::string>> out;
  for (const auto& [a, b] : excluded) {
    const char* na = mj_id2name(m, mjOBJ_BODY, a);
    const char* nb = mj_id2name(m, mjOBJ_BODY, b);
    // MuJoCo leaves out parent and child itself (filterparent) unless the parent is fixed to the world,
    // as an arm's base is: those are written too. An exclusion needs both names.
    const bool filtered = (m->body_parentid[a] == b && m->body_weldid[b] != 0) ||
                          (m->body_parentid[b] == a && m->body_weldid[a] != 0);
    if (filtered || na == nullptr || nb == nullptr) continue;
    out.emplace_back(na, nb);
  }
  return out;
}

namespace {

// adds the arm's self-collision exclusions, found on the arm compiled alone, to its <contact> fragment;
// each distinct arm (its whole document: model, prefix and mount) is compiled for this once per process,
// since every episode imports its arms again
void excludeSelfCollisions(RobotMjcf& robot) {
  static std::mutex mutex;
  static std::map<std::string, std::string> known;  // robot document -> its <exclude> elements
  const std::string doc = robotDocument(robot);
  {
    const std::lock_guard lock(mutex);
    if (auto it = known.find(doc); it != known.end()) {
      robot.contacts += it->second;
      return;
    }
  }
  std::string excludes;
  try {
    const mujoco::ModelPtr m = mujoco::compileModel(doc, "robot.xml", robot.files);
    for (const auto& [a, b] : selfCollisionExclusions(m.get(), {robot})) {
      excludes += "    <exclude body1=\"" + a + "\" body2=\"" + b + "\"/>\n";
    }
  } catch (const mujoco::CompileError& e) {
    // the scene's compile reports what MuJoCo refuses, with the scene's file names
    robot.warnings.push_back(robot.source + ": compiled alone, MuJoCo refused it (" + e.reason() +
                             "); self-collision is on for every pair of its links");
  }
  {
    const std::lock_guard lock(mutex);
    known.emplace(doc, excludes);
  }
  robot.contacts += excludes;
}

}  // namespace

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
  RobotMjcf out = importRobotModel(spec, prefix, mount, models_dir);
  // self-collision as a robot description's SRDF sets it: on, but for links that never collide
  excludeSelfCollisions(out);
  return out;
}

RobotMjcf importRobotModel(const RobotModelSpec& spec, const std::string& prefix, const MountPose& mount,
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

}  // namespace workcell::robot
