#include "workcell/robot/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "workcell/mujoco/compile.hpp"

#include <fstream>
#include <functional>
#include <urdf_parser/urdf_parser.h>

namespace workcell::robot {

namespace {

// SplitMix64: the reach sample is the same on every platform
struct SplitMix {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

int require(const mjModel* m, mjtObj type, const std::string& name, const char* what) {
  const int id = mj_name2id(m, type, name.c_str());
  if (id < 0) throw std::runtime_error("the imported robot has no " + std::string(what) + " '" + name + "'");
  return id;
}

}  // namespace

std::string defaultToolLink(const RobotModelSpec& spec) {
  if (spec.urdf.empty()) return {};
  std::ifstream in(spec.urdf, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw std::runtime_error(spec.urdf + ": cannot read the URDF");
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  if (!model || !model->getRoot()) throw std::runtime_error(spec.urdf + ": not a valid URDF (urdfdom could not parse it)");
  std::string best;
  int best_hinges = -1, best_fixed = -1;
  std::function<void(const urdf::Link&, int, int)> walk = [&](const urdf::Link& link, int hinges, int fixed) {
    if (hinges > best_hinges || (hinges == best_hinges && fixed > best_fixed)) {
      best = link.name;
      best_hinges = hinges;
      best_fixed = fixed;
    }
    if (hinges + fixed > 1000) return;  // no arm is this deep (the import refuses it)
    // where the chain branches into two or more moving joints, or into one that mimics another, the
    // hand begins: its fingers are never the arm, hinged or sliding
    int moving = 0;
    for (const auto& j : link.child_joints) {
      moving += j->type != urdf::Joint::FIXED && j->type != urdf::Joint::FLOATING && j->type != urdf::Joint::PLANAR ? 1 : 0;
    }
    for (const auto& j : link.child_joints) {
      if (j->type != urdf::Joint::FIXED && (moving > 1 || j->mimic)) continue;
      const auto child = model->getLink(j->child_link_name);
      if (!child) continue;
      const bool hinge = j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS;
      // a fixed joint after a new hinge starts counting again: fixed links count only below the last hinge
      if (hinge) walk(*child, hinges + 1, 0);
      else if (j->type == urdf::Joint::FIXED) walk(*child, hinges, fixed + 1);
    }
  };
  walk(*model->getRoot(), 0, 0);
  return best;
}

std::string robotDocument(const RobotMjcf& robot) {
  std::string doc = "<mujoco model=\"robot\">\n"
                    "  <compiler angle=\"radian\" inertiafromgeom=\"auto\"/>\n"
                    "  <option timestep=\"0.002\" integrator=\"implicit\" cone=\"elliptic\" impratio=\"10\"/>\n";
  if (!robot.assets.empty()) doc += "  <asset>\n" + robot.assets + "  </asset>\n";
  doc += "  <worldbody>\n" + robot.body + "  </worldbody>\n";
  if (!robot.actuators.empty()) doc += "  <actuator>\n" + robot.actuators + "  </actuator>\n";
  if (!robot.sensors.empty()) doc += "  <sensor>\n" + robot.sensors + "  </sensor>\n";
  if (!robot.equalities.empty()) doc += "  <equality>\n" + robot.equalities + "  </equality>\n";
  if (!robot.contacts.empty()) doc += "  <contact>\n" + robot.contacts + "  </contact>\n";
  doc += "</mujoco>\n";
  return doc;
}

RobotReport checkRobot(const RobotModelSpec& spec, const std::string& models_dir, int samples, std::uint64_t seed) {
  RobotReport r;
  r.robot = importRobot(spec, "", MountPose{}, models_dir);
  r.mjcf = robotDocument(r.robot);
  const std::string source = r.robot.source.empty() ? std::string("robot") : r.robot.source;
  try {
    r.model = mujoco::compileModel(r.mjcf, "robot.xml", r.robot.files);
  } catch (const mujoco::CompileError& e) {
    throw std::runtime_error(source + ": MuJoCo refused the converted model: " + e.reason());
  }
  const mjModel* m = r.model.get();
  for (int b = 1; b < m->nbody; ++b) r.mass += m->body_mass[b];

  std::vector<int> qpos;
  std::vector<double> lo, hi;
  for (std::size_t k = 0; k < r.robot.arm_joints.size(); ++k) {
    qpos.push_back(m->jnt_qposadr[require(m, mjOBJ_JOINT, r.robot.arm_joints[k], "joint")]);
    lo.push_back(r.robot.lower_limits[k]);
    hi.push_back(r.robot.upper_limits[k]);
  }
  const int site = require(m, mjOBJ_SITE, r.robot.tcp_site, "site");
  const int first = mj_name2id(m, mjOBJ_JOINT, r.robot.arm_joints.empty() ? "" : r.robot.arm_joints.front().c_str());
  const mujoco::DataPtr d = mujoco::makeData(m);

  auto tcpAt = [&](const std::vector<double>& q) {
    for (std::size_t k = 0; k < q.size(); ++k) d->qpos[qpos[k]] = q[k];
    mj_kinematics(m, d.get());
    return std::array<double, 3>{d->site_xpos[3 * site], d->site_xpos[3 * site + 1], d->site_xpos[3 * site + 2]};
  };
  std::vector<double> q(qpos.size());
  for (std::size_t k = 0; k < q.size(); ++k) q[k] = std::clamp(0.0, lo[k], hi[k]);
  r.tool_at_zero = tcpAt(q);
  for (int axis = 0; axis < 3; ++axis) {
    for (int c = 0; c < 3; ++c) r.tool_axes[axis][c] = d->site_xmat[9 * site + 3 * c + axis];
  }
  if (r.robot.arm_joints.size() >= 2) {
    // the last joint turns the flange about its normal; the joint before it says which way is out
    const auto& joints = r.robot.arm_joints;
    const int last = mj_name2id(m, mjOBJ_JOINT, joints.back().c_str());
    const int before = mj_name2id(m, mjOBJ_JOINT, joints[joints.size() - 2].c_str());
    // the tool frame's origin (before the tcp offset and turn): where the flange is
    std::array<double, 3> flange = r.tool_at_zero;
    const int tool_body = mj_name2id(m, mjOBJ_BODY, r.robot.tool_body.c_str());
    if (tool_body >= 0) {
      for (int c = 0; c < 3; ++c) {
        flange[c] = d->xpos[3 * tool_body + c];
        for (int k = 0; k < 3; ++k) flange[c] += d->xmat[9 * tool_body + 3 * c + k] * r.robot.tool_frame_pos[k];
      }
    }
    double side = 0, along = 0;
    for (int c = 0; c < 3; ++c) {
      side += (flange[c] - d->xanchor[3 * before + c]) * d->xaxis[3 * last + c];
      along += d->xaxis[3 * last + c] * r.tool_axes[2][c];
    }
    r.approach_outward = side < 0 ? -along : along;
  }

  // the first joint's origin and axis, in the world (= base) frame at the zero pose
  std::array<double, 3> origin{0, 0, 0}, axis{0, 0, 1};
  if (first >= 0) {
    for (int c = 0; c < 3; ++c) {
      origin[c] = d->xanchor[3 * first + c];
      axis[c] = d->xaxis[3 * first + c];
    }
  }
  SplitMix rng{seed};
  r.samples = std::max(1, samples);
  r.radius_min = r.z_min = std::numeric_limits<double>::infinity();
  r.radius_max = r.z_max = -std::numeric_limits<double>::infinity();
  for (int s = 0; s < r.samples; ++s) {
    for (std::size_t k = 0; k < q.size(); ++k) q[k] = lo[k] + (hi[k] - lo[k]) * rng.uniform();
    const auto p = tcpAt(q);
    double v[3] = {p[0] - origin[0], p[1] - origin[1], p[2] - origin[2]};
    const double along = v[0] * axis[0] + v[1] * axis[1] + v[2] * axis[2];
    const double dist = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const double radial = std::sqrt(std::max(0.0, dist * dist - along * along));
    r.reach_max = std::max(r.reach_max, dist);
    r.radius_min = std::min(r.radius_min, radial);
    r.radius_max = std::max(r.radius_max, radial);
    r.z_min = std::min(r.z_min, p[2]);
    r.z_max = std::max(r.z_max, p[2]);
  }
  return r;
}

std::string formatRobotReport(const RobotReport& r) {
  const RobotMjcf& a = r.robot;
  std::ostringstream os;
  os << "robot: " << (a.source.empty() ? "(shipped arm)" : a.source) << "\n";
  os << "chain: ";
  for (std::size_t k = 0; k < a.chain_bodies.size(); ++k) os << (k ? " -> " : "") << a.chain_bodies[k];
  os << "\n";
  os << "degrees of freedom: " << a.arm_joints.size() << "\n";
  std::size_t width = 5;
  for (const auto& j : a.arm_joints) width = std::max(width, j.size());
  os << "  " << std::string("joint") << std::string(width - 5 + 2, ' ')
     << "   lower    upper  velocity   effort\n";
  for (std::size_t k = 0; k < a.arm_joints.size(); ++k) {
    char row[160];
    std::snprintf(row, sizeof row, "%8s %8s %9s %8s", fixed(a.lower_limits[k], 3).c_str(),
                  fixed(a.upper_limits[k], 3).c_str(), fixed(a.velocity_limits[k], 3).c_str(),
                  fixed(a.effort_limits[k], 1).c_str());
    os << "  " << a.arm_joints[k] << std::string(width - a.arm_joints[k].size() + 2, ' ') << row << "\n";
  }
  os << "  (rad, rad, rad/s, N m)\n";
  os << "gripper: " << toString(a.gripper);
  if (!a.finger_joints.empty()) {
    os << " (driven fingers";
    for (const auto& f : a.finger_joints) os << " " << f;
    double opening = std::numeric_limits<double>::infinity();
    for (std::size_t k = 0; k < a.finger_joints.size(); ++k) {
      opening = std::min(opening, a.finger_upper_limits[k] - a.finger_lower_limits[k]);
    }
    os << "; opening per finger 0.." << fixed(opening, 3) << " m)";
  }
  os << "\n";
  os << "mass: " << fixed(r.mass, 2) << " kg\n";
  os << "tool centre point '" << a.tcp_site << "' at zero joints: (" << fixed(r.tool_at_zero[0], 3) << ", "
     << fixed(r.tool_at_zero[1], 3) << ", " << fixed(r.tool_at_zero[2], 3) << ") m from the base\n";
  const char* names[] = {"x", "y", "z (approach)"};
  os << "tool frame axes at zero joints:";
  for (int axis = 0; axis < 3; ++axis) {
    os << (axis == 0 ? " " : ", ") << names[axis] << " (" << fixed(r.tool_axes[axis][0], 3) << ", "
       << fixed(r.tool_axes[axis][1], 3) << ", " << fixed(r.tool_axes[axis][2], 3) << ")";
  }
  os << "\n";
  if (r.approach_outward < -0.5) {
    os << "warning: the approach axis (the tool frame's z) points back into the arm (cosine "
       << fixed(r.approach_outward, 2) << " to the flange's normal, the last joint's axis); turn it with tcp_rpy, or "
       << "name the tool frame (a site or link) whose z leaves the flange\n";
  } else if (r.approach_outward < 0.5) {
    os << "warning: the approach axis (the tool frame's z) points sideways from the flange (cosine "
       << fixed(r.approach_outward, 2) << " to the flange's normal, the last joint's axis), so a gripper on it sits "
       << "sideways; turn it with tcp_rpy, or name the tool frame (a site or link) whose z leaves the flange\n";
  }
  os << "reach (" << r.samples << " sampled joint configurations): up to " << fixed(r.reach_max, 3)
     << " m from the first joint; " << fixed(r.radius_min, 3) << " to " << fixed(r.radius_max, 3)
     << " m from its axis; z " << fixed(r.z_min, 3) << " to " << fixed(r.z_max, 3) << " m\n";
  if (!a.warnings.empty()) {
    os << "warnings (" << a.warnings.size() << "):\n";
    for (const auto& w : a.warnings) os << "  " << w << "\n";
  }
  return os.str();
}

}  // namespace workcell::robot
