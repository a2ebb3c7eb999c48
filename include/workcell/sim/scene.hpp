#pragma once

#include <array>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "workcell/sim/mujoco_handles.hpp"
#include "workcell/robot/import.hpp"

namespace workcell::sim {

/// One arm of the scene: its name (the prefix without the trailing '_') and mount pose.
struct ArmMount {
  std::string name;                          ///< e.g. "left" -> names "left_joint1", ...
  std::array<double, 3> pos{0.0, 0.0, 0.0};  ///< base position in the world [m]
  double yaw = 0;                            ///< base rotation about world z [rad]
  robot::RobotModelSpec model{};                    ///< which robot; default: the shipped arm
};

/// One free part: kind from partKinds(), optional name, and the position of its centre.
struct PartSpec {
  std::string kind;                          ///< one of partKinds()
  std::string name;                          ///< body name; empty -> "part_<kind>_<n>"
  std::array<double, 3> pos{0.0, 0.0, 0.0};  ///< centre of the part in the world [m]
};

/// What buildScene() assembles.
/// A person in the workcell: the human proxy, standing on the floor at pos, facing yaw (radians).
struct HumanMount {
  std::string name;
  std::array<double, 3> pos{0.0, 0.0, 0.0};
  double yaw = 0;
};

struct SceneSpec {
  std::vector<ArmMount> arms;  ///< arms, in this order in Scene::arms
  std::vector<PartSpec> parts; ///< free parts
  std::vector<HumanMount> humans;  ///< human proxies, each with a weld per part for carrying
  std::string models_dir;      ///< directory of workcell.xml and arm6.urdf; empty -> modelsDir()
  /// The scene's MJCF files, merged in order (the first is the base document, the others add their
  /// assets, defaults, bodies, contacts and equalities); empty: models_dir/workcell.xml alone.
  std::vector<std::string> fragments;
};

/// A compiled scene with the metadata of each generated arm.
struct Scene {
  ModelPtr model;                 ///< compiled model
  std::vector<robot::UrdfArmMjcf> arms;  ///< per arm, same order as SceneSpec::arms
  std::vector<std::string> parts; ///< part body names, same order as SceneSpec::parts
  std::string xml;                ///< the full generated MJCF text
  std::vector<std::string> warnings;  ///< what importing the arms warned of, one line each
};

/// Geometry and mass of a part kind.
struct PartKind {
  std::string kind;              ///< kind name used in PartSpec::kind
  std::string geom_type;         ///< "box" or "cylinder" (axis vertical)
  std::array<double, 3> size{};  ///< MJCF half sizes (box: x y z; cylinder: radius halfheight 0)
  double mass = 0;               ///< [kg]
  double half_height = 0;        ///< centre height above the surface it rests on [m]
  std::string rgba;              ///< display colour
};

/// Names of the available part kinds.
std::vector<std::string> partKinds();

/// Full table of the available part kinds.
const std::vector<PartKind>& partKindTable();

/// Looks up a part kind; throws std::runtime_error listing the known kinds if absent.
const PartKind& partKind(const std::string& kind);

/// Returns the MJCF <body> of one free part (body, geom and site named `name`, freejoint "<name>_joint").
std::string partToMjcf(const PartKind& kind, const std::string& name,
                       const std::array<double, 3>& pos);

/// MuJoCo 2.2.2's preallocated per-mjData buffers (mjModel::nconmax, njmax, nstack).
struct BufferSizes {
  int nconmax = 0;  ///< contacts
  int njmax = 0;    ///< constraint rows; each mjData holds njmax x njmax matrices, so keep it tight
  int nstack = 0;   ///< mjtNums of scratch stack
};

/// The buffers a compiled scene needs, from its geoms that accept contacts, its joints, limits,
/// equalities and degrees of freedom; buildScene() sets them in the model and its <size> element.
BufferSizes sceneBufferSizes(const mjModel* m);

/// The folder of the shipped models (workcell.xml, arm6.urdf): $WORKCELL_MODELS_DIR when set, else
/// share/workcell/models beside the installed binary, the install prefix's, or the source tree's;
/// throws std::runtime_error naming every folder it tried.
std::string modelsDir();

/// An arm's robot model could not be imported; what() names the arm, the model file and the link or joint.
class ArmImportError : public std::runtime_error {
 public:
  ArmImportError(std::string arm, const std::string& what) : std::runtime_error(what), arm_(std::move(arm)) {}
  /// The arm's name (SceneSpec::arms).
  const std::string& arm() const noexcept { return arm_; }

 private:
  std::string arm_;
};

/// The MJCF text of a scene and what it holds, before MuJoCo compiles it.
struct SceneText {
  std::vector<robot::UrdfArmMjcf> arms;  ///< per arm, same order as SceneSpec::arms
  std::vector<std::string> parts; ///< part body names, same order as SceneSpec::parts
  std::string xml;                ///< the generated MJCF, still with the template's <size>
  std::string template_path;      ///< the template it was built from, for messages
  std::vector<mujoco::VirtualFile> files;  ///< meshes the text names, compiled through the VFS
  std::vector<std::string> warnings;       ///< what importing the arms warned of, one line each
};

/// Generates the scene's MJCF text without compiling it (reads the template and the URDF); throws
/// std::runtime_error naming the file on any error. The same spec and files give the same text.
SceneText generateScene(const SceneSpec& spec);

/// Compiles generated text and sizes the buffers (sceneBufferSizes); throws std::runtime_error naming the
/// template when MuJoCo rejects it.
Scene compileScene(SceneText text);

/// Builds and compiles the scene (compileScene of generateScene); throws std::runtime_error naming the
/// file on any error. Every call compiles: episodes share compiled scenes through SceneCache instead.
Scene buildScene(const SceneSpec& spec);

}  // namespace workcell::sim
