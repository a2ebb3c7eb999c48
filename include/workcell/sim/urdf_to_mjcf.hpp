#pragma once

#include <array>
#include <string>
#include <vector>

namespace workcell::sim {

/// Pose of an arm's root link in the world: position and rotation about world z.
struct MountPose {
  std::array<double, 3> pos{0.0, 0.0, 0.0};  ///< root position [m]
  double yaw = 0.0;                          ///< rotation about world z [rad]
};

/// Contact bits shared by the scene template and the converter (see models/workcell.xml).
namespace contact_bits {
inline constexpr int kStatic = 1;  ///< floor, table, bins, tray
inline constexpr int kPart = 2;    ///< free parts (the only geoms with conaffinity)
inline constexpr int kArm = 4;     ///< arm links and gripper body
inline constexpr int kPad = 8;     ///< finger pads
inline constexpr int kPartAffinity = kStatic | kPart | kArm | kPad;  ///< parts touch everything
}  // namespace contact_bits

/// MJCF fragments and metadata generated from one URDF arm. All names carry the prefix.
struct UrdfArmMjcf {
  std::string prefix;     ///< name prefix, e.g. "left_"
  std::string body;       ///< <body> subtree for <worldbody>
  std::string actuators;  ///< <motor>/<position> elements for <actuator>
  std::string sensors;    ///< <jointpos>/<jointvel>/<touch> elements for <sensor>

  std::string base_body;  ///< root body, "<prefix><root link>"
  std::string tcp_site;   ///< "<prefix>tcp" (site at the tcp link origin)

  std::vector<std::string> arm_joints;       ///< hinge joints in chain order, "<prefix>joint1".."6"
  std::vector<std::string> arm_actuators;    ///< motors, same names and order as arm_joints
  std::vector<std::string> arm_pos_sensors;  ///< "<prefix>jointN_pos", same order
  std::vector<std::string> arm_vel_sensors;  ///< "<prefix>jointN_vel", same order
  std::vector<double> velocity_limits;       ///< URDF velocity limit per arm joint [rad/s]
  std::vector<double> effort_limits;         ///< URDF effort limit per arm joint [N m] (= ctrlrange)
  std::vector<double> lower_limits;          ///< joint lower limit per arm joint [rad]
  std::vector<double> upper_limits;          ///< joint upper limit per arm joint [rad]

  std::vector<std::string> finger_joints;     ///< slide joints, "<prefix>finger_left_joint", "..right.."
  std::vector<std::string> finger_actuators;  ///< "<prefix>finger_left", "<prefix>finger_right"
  std::vector<std::string> touch_sensors;     ///< "<prefix>finger_left_touch", ... (sites too)
  std::vector<double> finger_velocity_limits; ///< URDF velocity limit per finger [m/s]
  std::vector<double> finger_effort_limits;   ///< URDF effort limit per finger [N] (= forcerange)
  std::vector<double> finger_upper_limits;    ///< max opening per finger [m] (ctrlrange upper)
};

/// Converts a URDF arm (text) into MJCF fragments with every name prefixed; throws std::runtime_error.
UrdfArmMjcf urdfToMjcf(const std::string& urdf_xml, const std::string& prefix,
                       const MountPose& mount);

/// Returns only the MJCF <body> subtree of urdfToMjcf().
std::string urdfToMjcfBody(const std::string& urdf_xml, const std::string& prefix,
                           const MountPose& mount);

}  // namespace workcell::sim
