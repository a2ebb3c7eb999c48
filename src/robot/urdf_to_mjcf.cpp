#include "fragments.hpp"
#include "workcell/mujoco/mjcf_text.hpp"
#include "workcell/robot/import.hpp"

#include <cmath>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <stdexcept>

#include <Eigen/Geometry>
#include <urdf_parser/urdf_parser.h>

namespace workcell::robot {
namespace {

// tuning that URDF cannot express; chosen for stability at a 2 ms step
constexpr double kHingeArmature = 0.1;
constexpr double kSlideArmature = 0.01;
constexpr double kDefaultHingeDamping = 1.0;
constexpr double kDefaultSlideDamping = 20.0;
constexpr double kFingerKp = 800.0;
constexpr const char* kPadFriction = "1.5 0.02 0.001";
constexpr const char* kPadSolref = "0.004 1";
constexpr const char* kPadSolimp = "0.95 0.99 0.001";
constexpr const char* kTcpLink = "tcp";

using detail::stripJointSuffix;
using mujoco::mjcf::num;

using mujoco::mjcf::vec3;

// mujoco quaternions are w x y z
std::string poseAttrs(const urdf::Pose& p) {
  double qx = 0, qy = 0, qz = 0, qw = 1;
  p.rotation.getQuaternion(qx, qy, qz, qw);
  return "pos=\"" + vec3(p.position.x, p.position.y, p.position.z) + "\" quat=\"" + num(qw) + " " +
         vec3(qx, qy, qz) + "\"";
}


// size attribute and type of an mjcf geom from a urdf primitive
std::string geomShape(const urdf::Geometry& g, const std::string& link_name) {
  switch (g.type) {
    case urdf::Geometry::BOX: {
      const auto& b = static_cast<const urdf::Box&>(g);
      return "type=\"box\" size=\"" + vec3(b.dim.x / 2, b.dim.y / 2, b.dim.z / 2) + "\"";
    }
    case urdf::Geometry::CYLINDER: {
      const auto& c = static_cast<const urdf::Cylinder&>(g);
      return "type=\"cylinder\" size=\"" + num(c.radius) + " " + num(c.length / 2) + "\"";
    }
    case urdf::Geometry::SPHERE: {
      const auto& s = static_cast<const urdf::Sphere&>(g);
      return "type=\"sphere\" size=\"" + num(s.radius) + "\"";
    }
    default:
      throw std::runtime_error("urdfToMjcf: link '" + link_name +
                               "' uses a mesh; only box, cylinder and sphere are supported");
  }
}

// box half sizes of a pad geometry, used to size the touch site around it
std::string inflatedBoxSize(const urdf::Geometry& g, double margin) {
  if (g.type == urdf::Geometry::BOX) {
    const auto& b = static_cast<const urdf::Box&>(g);
    return vec3(b.dim.x / 2 + margin, b.dim.y / 2 + margin, b.dim.z / 2 + margin);
  }
  if (g.type == urdf::Geometry::CYLINDER) {
    const auto& c = static_cast<const urdf::Cylinder&>(g);
    return vec3(c.radius + margin, c.radius + margin, c.length / 2 + margin);
  }
  const auto& s = static_cast<const urdf::Sphere&>(g);
  return vec3(s.radius + margin, s.radius + margin, s.radius + margin);
}

class Converter {
 public:
  Converter(const urdf::ModelInterface& model, std::string prefix)
      : model_(model), prefix_(std::move(prefix)) {
    out_.prefix = prefix_;
  }

  UrdfArmMjcf run(const MountPose& mount) {
    const auto root = model_.getRoot();
    if (!root) throw std::runtime_error("urdfToMjcf: URDF has no root link");
    if (!model_.getLink(kTcpLink)) {
      throw std::runtime_error("urdfToMjcf: URDF has no link named 'tcp'");
    }
    // the mount is a rotation about world z only
    const std::string mount_attrs = "pos=\"" + vec3(mount.pos[0], mount.pos[1], mount.pos[2]) +
                                    "\" quat=\"" + num(std::cos(mount.yaw / 2)) + " 0 0 " +
                                    num(std::sin(mount.yaw / 2)) + "\"";
    out_.base_body = prefix_ + root->name;
    out_.tcp_site = prefix_ + kTcpLink;
    // every link is a body here, so the chain bodies are the links from the root to the tcp
    for (auto link = model_.getLink(kTcpLink); link; link = link->getParent()) {
      out_.chain_bodies.insert(out_.chain_bodies.begin(), prefix_ + link->name);
    }
    emitLink(*root, mount_attrs, nullptr, 1);
    out_.body = body_.str();
    out_.actuators = actuators_.str();
    out_.sensors = sensors_.str();
    return std::move(out_);
  }

 private:
  void emitLink(const urdf::Link& link, const std::string& pose_attrs, const urdf::Joint* joint,
                int depth) {
    const std::string ind(static_cast<std::size_t>(depth) * 2, ' ');
    const std::string in2 = ind + "  ";
    const std::string name = prefix_ + link.name;
    body_ << ind << "<body name=\"" << name << "\" " << pose_attrs << ">\n";

    const bool is_pad_link = joint != nullptr && joint->type == urdf::Joint::PRISMATIC;
    if (joint != nullptr) emitJoint(*joint, in2);

    if (link.inertial) {
      // mujoco forbids quat with fullinertia, so rotate the tensor into the body frame
      const auto& in = *link.inertial;
      double qx = 0, qy = 0, qz = 0, qw = 1;
      in.origin.rotation.getQuaternion(qx, qy, qz, qw);
      const Eigen::Matrix3d r = Eigen::Quaterniond(qw, qx, qy, qz).normalized().toRotationMatrix();
      Eigen::Matrix3d inertia;
      inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
      const Eigen::Matrix3d body_inertia = r * inertia * r.transpose();
      const auto& p = in.origin.position;
      out_.mass += in.mass;
      body_ << in2 << "<inertial pos=\"" << vec3(p.x, p.y, p.z) << "\" mass=\"" << num(in.mass)
            << "\" fullinertia=\"" << num(body_inertia(0, 0)) << " " << num(body_inertia(1, 1))
            << " " << num(body_inertia(2, 2)) << " " << num(body_inertia(0, 1)) << " "
            << num(body_inertia(0, 2)) << " " << num(body_inertia(1, 2)) << "\"/>\n";
    }

    // visuals never collide and carry no mass (inertials come from the urdf)
    int idx = 0;
    for (const auto& vis : link.visual_array) {
      if (!vis || !vis->geometry) continue;
      body_ << in2 << "<geom name=\"" << name << "_visual" << idx++ << "\" "
            << geomShape(*vis->geometry, link.name) << " " << poseAttrs(vis->origin)
            << " contype=\"0\" conaffinity=\"0\" group=\"1\" mass=\"0\" rgba=\""
            << visualRgba(*vis) << "\"/>\n";
    }

    // collision geoms: pads squeeze parts, other links only push parts (hidden group 3)
    idx = 0;
    for (const auto& col : link.collision_array) {
      if (!col || !col->geometry) continue;
      const std::string gname = name + "_collision" + std::to_string(idx++);
      if (is_pad_link) {
        body_ << in2 << "<geom name=\"" << gname << "\" " << geomShape(*col->geometry, link.name)
              << " " << poseAttrs(col->origin) << " contype=\"" << contact_bits::kPad
              << "\" conaffinity=\"" << contact_bits::kPadAffinity << "\" group=\"3\" mass=\"0\" priority=\"1\" condim=\"4\" friction=\""
              << kPadFriction << "\" solref=\"" << kPadSolref << "\" solimp=\"" << kPadSolimp
              << "\" rgba=\"0.9 0.2 0.2 0.4\"/>\n";
        // the touch site wraps the pad so that its contacts fall inside the site volume
        if (touch_site_.empty()) {
          touch_site_ = prefix_ + stripJointSuffix(joint->name) + "_touch";
          body_ << in2 << "<site name=\"" << touch_site_ << "\" type=\"box\" size=\""
                << inflatedBoxSize(*col->geometry, 0.002) << "\" " << poseAttrs(col->origin)
                << " group=\"4\" rgba=\"0 1 0 0.2\"/>\n";
        }
      } else {
        body_ << in2 << "<geom name=\"" << gname << "\" " << geomShape(*col->geometry, link.name)
              << " " << poseAttrs(col->origin) << " contype=\"" << contact_bits::kArm
              << "\" conaffinity=\"" << contact_bits::kArmAffinity << "\" group=\"3\" mass=\"0\" condim=\"3\" rgba=\"0.5 0.5 0.5 0.3\"/>\n";
      }
    }
    if (is_pad_link) {
      if (touch_site_.empty()) {
        throw std::runtime_error("urdfToMjcf: finger link '" + link.name +
                                 "' has no collision geometry for its pad");
      }
      out_.touch_sensors.push_back(touch_site_);
      sensors_ << "  <touch name=\"" << touch_site_ << "\" site=\"" << touch_site_ << "\"/>\n";
      touch_site_.clear();
    }

    if (link.name == kTcpLink) {
      body_ << in2 << "<site name=\"" << out_.tcp_site
            << "\" pos=\"0 0 0\" size=\"0.006\" group=\"2\" rgba=\"1 0 1 0.8\"/>\n";
    }

    for (const auto& child_joint : link.child_joints) {
      const auto child = model_.getLink(child_joint->child_link_name);
      if (!child) continue;
      emitLink(*child, poseAttrs(child_joint->parent_to_joint_origin_transform), child_joint.get(),
               depth + 1);
    }
    body_ << ind << "</body>\n";
  }

  void emitJoint(const urdf::Joint& j, const std::string& ind) {
    const std::string jname = prefix_ + j.name;
    switch (j.type) {
      case urdf::Joint::FIXED:
        return;  // fixed joints become plain child bodies
      case urdf::Joint::REVOLUTE:
      case urdf::Joint::CONTINUOUS:
        break;
      case urdf::Joint::PRISMATIC:
        break;
      default:
        throw std::runtime_error("urdfToMjcf: joint '" + j.name +
                                 "' has an unsupported type (floating/planar)");
    }
    const bool slide = j.type == urdf::Joint::PRISMATIC;
    const bool limited = j.type != urdf::Joint::CONTINUOUS && j.limits;
    const double damping = j.dynamics ? j.dynamics->damping
                                      : (slide ? kDefaultSlideDamping : kDefaultHingeDamping);
    const double friction = j.dynamics ? j.dynamics->friction : 0.0;
    const double lower = limited ? j.limits->lower : -std::numbers::pi;
    const double upper = limited ? j.limits->upper : std::numbers::pi;
    const double effort = j.limits ? j.limits->effort : 0.0;
    const double velocity = j.limits ? j.limits->velocity : 0.0;
    if (effort <= 0.0) {
      throw std::runtime_error("urdfToMjcf: joint '" + j.name + "' needs a positive effort limit");
    }

    body_ << ind << "<joint name=\"" << jname << "\" type=\"" << (slide ? "slide" : "hinge")
          << "\" pos=\"0 0 0\" axis=\"" << vec3(j.axis.x, j.axis.y, j.axis.z) << "\" limited=\""
          << (limited ? "true" : "false") << "\"";
    if (limited) body_ << " range=\"" << num(lower) << " " << num(upper) << "\"";
    body_ << " damping=\"" << num(damping) << "\" armature=\""
          << num(slide ? kSlideArmature : kHingeArmature) << "\"";
    if (friction > 0.0) body_ << " frictionloss=\"" << num(friction) << "\"";
    body_ << "/>\n";

    if (slide) {
      // finger: force-limited position servo so it squeezes parts by friction
      const std::string aname = prefix_ + stripJointSuffix(j.name);
      actuators_ << "  <position name=\"" << aname << "\" joint=\"" << jname << "\" kp=\""
                 << num(kFingerKp) << "\" ctrllimited=\"true\" ctrlrange=\"" << num(lower) << " "
                 << num(upper) << "\" forcelimited=\"true\" forcerange=\"" << num(-effort) << " "
                 << num(effort) << "\"/>\n";
      out_.finger_joints.push_back(jname);
      out_.finger_actuators.push_back(aname);
      out_.finger_velocity_limits.push_back(velocity);
      out_.finger_effort_limits.push_back(effort);
      out_.finger_lower_limits.push_back(lower);
      out_.finger_upper_limits.push_back(upper);
      return;
    }
    // arm joint: raw torque motor, the controller does pd + gravity compensation
    detail::addArmJoint(out_, actuators_, sensors_, jname, velocity, effort, lower, upper);
  }

  std::string visualRgba(const urdf::Visual& vis) const {
    urdf::MaterialSharedPtr mat = vis.material;
    if (!mat && !vis.material_name.empty()) mat = model_.getMaterial(vis.material_name);
    if (!mat) return "0.7 0.7 0.7 1";
    const auto& c = mat->color;
    return num(c.r) + " " + num(c.g) + " " + num(c.b) + " " + num(c.a);
  }

  const urdf::ModelInterface& model_;
  std::string prefix_;
  UrdfArmMjcf out_;
  std::ostringstream body_;
  std::ostringstream actuators_;
  std::ostringstream sensors_;
  std::string touch_site_;
};

}  // namespace

UrdfArmMjcf urdfToMjcf(const std::string& urdf_xml, const std::string& prefix,
                       const MountPose& mount) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_xml);
  if (!model) throw std::runtime_error("urdfToMjcf: urdfdom failed to parse the URDF text");
  return Converter(*model, prefix).run(mount);
}

std::string urdfToMjcfBody(const std::string& urdf_xml, const std::string& prefix,
                           const MountPose& mount) {
  return urdfToMjcf(urdf_xml, prefix, mount).body;
}

}  // namespace workcell::robot
