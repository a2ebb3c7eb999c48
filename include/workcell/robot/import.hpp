#pragma once

// Importing a robot arm from URDF (or MJCF) into MJCF fragments of the workcell scene.
#include <array>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <mujoco/mujoco.h>

#include "workcell/mujoco/compile.hpp"

namespace workcell::robot {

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
inline constexpr int kHuman = 16;  ///< the people's bodies (human_contact_bits::kHuman)
inline constexpr int kPartAffinity = kStatic | kPart | kArm | kPad;  ///< parts touch everything
/// Arm links touch fixtures, arm links and pads (their own arm's and the others') and people; parts
/// touch them through kPartAffinity. Within an arm, pairs of links that always touch are excluded
/// (selfCollisionExclusions).
inline constexpr int kArmAffinity = kStatic | kArm | kPad | kHuman;
/// Finger pads touch what arm links touch except other pads: a gripper's own pads meet only when it
/// closes on nothing, and their touch sensors must feel parts alone.
inline constexpr int kPadAffinity = kStatic | kArm | kHuman;
}  // namespace contact_bits

/// How an arm holds parts.
enum class GripperMode {
  kWorkcell,  ///< the shipped parallel gripper (models/gripper.urdf) is attached at the tool frame
  kOwn,       ///< the model's own finger joints are driven (mimic joints follow their leader)
  kNone,      ///< no gripper: the arm only moves, presses and holds
};

/// "workcell", "own" or "none".
std::string_view toString(GripperMode mode);

/// What a worker's `model:` asks for. Paths are absolute or relative to the process's working folder
/// (the job loader resolves them against the job folder).
struct RobotModelSpec {
  std::string urdf;  ///< a URDF file, or empty
  std::string mjcf;  ///< a MuJoCo model file (as MuJoCo Menagerie ships them), or empty
  /// Neither urdf nor mjcf: the shipped arm (models/arm6.urdf) with its own two-finger gripper and its
  /// link "tcp" as the tool; the other fields are then ignored.
  std::string tool;                            ///< the flange or hand link (MJCF: a body or a site) the tcp sits on
  std::array<double, 3> tcp_offset{0, 0, 0};   ///< the tool centre point in the tool frame [m]
  /// Roll, pitch and yaw [degrees] of the tool centre point's frame against the tool frame (URDF's
  /// convention: about the fixed x, then y, then z); its z is the approach axis.
  std::array<double, 3> tcp_rpy{0, 0, 0};
  std::string base;                            ///< the first link of the chain; empty: the root link
  GripperMode gripper = GripperMode::kWorkcell;
  std::vector<std::string> fingers;            ///< kOwn: the finger joints (URDF names)
  /// Roots of package://NAME/... URIs, by package name; after them each folder of ROS_PACKAGE_PATH is
  /// searched for a folder NAME.
  std::map<std::string, std::string> packages;
  /// True when this is the shipped arm (neither urdf nor mjcf given).
  bool shipped() const { return urdf.empty() && mjcf.empty(); }
};

/// MJCF fragments and metadata of one imported arm. All MuJoCo names carry the prefix.
struct RobotMjcf {
  std::string prefix;      ///< name prefix, e.g. "left_"
  std::string source;      ///< the model file it came from, for messages
  std::string body;        ///< <body> subtree for <worldbody>
  std::string assets;      ///< <mesh> elements for <asset> (names prefixed)
  std::string actuators;   ///< <motor>/<position> elements for <actuator>
  std::string sensors;     ///< <jointpos>/<jointvel>/<touch> elements for <sensor>
  std::string equalities;  ///< <joint> equalities (mimic joints) for <equality>
  std::string contacts;    ///< <exclude> elements for <contact>
  std::vector<mujoco::VirtualFile> files;  ///< the mesh files the assets name, by their VFS names
  std::vector<std::string> warnings;       ///< one line each, "FILE: link 'x': what was done"

  std::string base_body;  ///< root body of the arm, prefixed
  std::string tcp_site;   ///< "<prefix>tcp": the tool centre point
  std::string tool_body;  ///< the body the tool frame is fixed in, prefixed
  std::array<double, 3> tool_frame_pos{0, 0, 0};  ///< the tool frame's origin in tool_body (before tcp_offset) [m]

  /// Bodies from the base to the tool (the tcp's body last), for separation monitoring.
  std::vector<std::string> chain_bodies;
  std::vector<std::string> arm_joints;       ///< actuated hinge joints of the chain, base to tool
  std::vector<std::string> arm_actuators;    ///< a motor per arm joint, same order
  std::vector<std::string> arm_pos_sensors;  ///< "<joint>_pos", same order
  std::vector<std::string> arm_vel_sensors;  ///< "<joint>_vel", same order
  std::vector<double> velocity_limits;       ///< per arm joint [rad/s]
  std::vector<double> effort_limits;         ///< per arm joint [N m] (= ctrlrange)
  std::vector<double> lower_limits;          ///< per arm joint [rad]
  std::vector<double> upper_limits;          ///< per arm joint [rad]
  /// The arm joints' angles in the model's "home" keyframe (MJCF), same order; empty when it has none.
  std::vector<double> home;
  double mass = 0;                           ///< the arm's total mass with its gripper [kg]
  /// Bodies (prefixed) whose gravity the model compensates (MJCF `gravcomp`, which MuJoCo 2.2.2 lacks), and
  /// the share of it: the arm's controller applies it as a generalised force on exactly those bodies.
  std::vector<std::pair<std::string, double>> gravcomp;

  GripperMode gripper = GripperMode::kWorkcell;
  std::vector<std::string> finger_joints;      ///< driven finger slide or hinge joints (mimic followers excluded)
  std::vector<std::string> finger_actuators;   ///< a position servo per driven finger, same order
  std::vector<std::string> touch_sensors;      ///< touch sensors (and their sites) on the pads
  std::vector<double> finger_velocity_limits;  ///< per driven finger [m/s or rad/s]
  std::vector<double> finger_effort_limits;    ///< per driven finger [N or N m] (= forcerange)
  std::vector<double> finger_lower_limits;     ///< per driven finger: joint value when closed [m or rad]
  std::vector<double> finger_upper_limits;     ///< per driven finger: joint value when open [m or rad]
};

/// The former name of RobotMjcf.
using UrdfArmMjcf = RobotMjcf;

/// Imports the arm a spec asks for: reads the model file (models_dir/arm6.urdf when spec.shipped(), and
/// models_dir/gripper.urdf for GripperMode::kWorkcell), resolves package:// and relative mesh paths,
/// and converts it with every name prefixed. Throws std::runtime_error naming the model file and the
/// link or joint.
/// Self-collision is on, as an SRDF sets it: the arm compiled alone gives the pairs that never collide
/// (selfCollisionExclusions), written as <exclude> elements into RobotMjcf::contacts.
RobotMjcf importRobot(const RobotModelSpec& spec, const std::string& prefix, const MountPose& mount,
                      const std::string& models_dir);

/// importRobot() without the self-collision exclusions.
RobotMjcf importRobotModel(const RobotModelSpec& spec, const std::string& prefix, const MountPose& mount,
                           const std::string& models_dir);

/// The body pairs of each arm of a compiled model that never collide with each other, as an SRDF's
/// disabled collisions: links adjacent through bodies without collision geometry, links in contact in
/// the reference pose or in every one of 32 poses drawn across the joint ranges (a fixed generator).
/// (Finger pads never collide with pads: kPadAffinity.) Parent and child are left out where MuJoCo never collides them (the
/// parent moves). By body name; sorted by body id.
std::vector<std::pair<std::string, std::string>> selfCollisionExclusions(const mjModel* m,
                                                                         const std::vector<RobotMjcf>& arms);

/// Converts a URDF arm (text) into MJCF fragments with every name prefixed, the shipped arm's way: the
/// link "tcp" is the tool and the prismatic joints are the fingers; throws std::runtime_error.
RobotMjcf urdfToMjcf(const std::string& urdf_xml, const std::string& prefix, const MountPose& mount);

/// Returns only the MJCF <body> subtree of urdfToMjcf().
std::string urdfToMjcfBody(const std::string& urdf_xml, const std::string& prefix, const MountPose& mount);

}  // namespace workcell::robot
