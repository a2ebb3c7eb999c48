#pragma once

// What touched what during an episode: the deepest penetration and the steps with contact, per class of
// pair (robot against robot, robot against a fixture, ...), read from MuJoCo's contacts after each step.
#include <array>
#include <string_view>
#include <vector>

#include <mujoco/mujoco.h>

namespace workcell::sim {

/// The classes of contact pairs that summary.json reports.
/// kRobotRobot is two different arms; kRobotSelf two links of one arm (its own fingers and hand among them).
enum class ContactClass { kRobotRobot, kRobotFixture, kRobotHuman, kHumanHuman, kPartFixture, kRobotSelf };
inline constexpr int kContactClasses = 6;

/// "robot_robot", "robot_fixture", "robot_human", "human_human", "part_fixture" or "robot_self".
std::string_view toString(ContactClass c);

/// The largest penetration depth seen in a class [m] and the number of steps with such contacts.
struct ContactFigure {
  double max_penetration = 0;
  long steps = 0;
  long steps_while_moving = 0;  ///< robot_human only: steps at which the robot in contact was running a task
};

/// Classifies every geom of a model by the body tree it belongs to and tallies the contacts of each step.
class ContactMonitor {
 public:
  /// The role of a geom's body tree.
  enum class Role : unsigned char { kFixture, kRobot, kHuman, kPart };

  /// robot_roots: one root body per arm (its base); human_roots and part_roots: the root bodies of the
  /// people (each mocap body) and of the free parts. Every other geom is a fixture.
  ContactMonitor(const mjModel* m, const std::vector<int>& robot_roots, const std::vector<int>& human_roots,
                 const std::vector<int>& part_roots);

  /// Tallies the contacts of d; moving[k] says whether arm k (in robot_roots order) runs a task.
  void observe(const mjData* d, const std::vector<bool>& moving);
  /// Adds a penetration found outside MuJoCo's contacts (people are mocap bodies, which MuJoCo never
  /// collides with each other); depth > 0. Counted once per step with observe's step.
  void addHumanHuman(double depth);

  const ContactFigure& figure(ContactClass c) const { return figures_[static_cast<int>(c)]; }
  Role role(int geom) const { return roles_[static_cast<std::size_t>(geom)]; }
  /// The arm (robot_roots index) a robot geom belongs to, else -1.
  int armOf(int geom) const { return arm_[static_cast<std::size_t>(geom)]; }

 private:
  std::vector<Role> roles_;  // per geom
  std::vector<int> arm_;     // per geom: arm index or -1
  std::array<ContactFigure, kContactClasses> figures_{};
  bool human_human_this_step_ = false;
};

}  // namespace workcell::sim
