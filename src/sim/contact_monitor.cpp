#include "workcell/sim/contact_monitor.hpp"

#include <algorithm>
#include <optional>

namespace workcell::sim {

std::string_view toString(ContactClass c) {
  switch (c) {
    case ContactClass::kRobotRobot: return "robot_robot";
    case ContactClass::kRobotFixture: return "robot_fixture";
    case ContactClass::kRobotHuman: return "robot_human";
    case ContactClass::kHumanHuman: return "human_human";
    case ContactClass::kPartFixture: return "part_fixture";
    case ContactClass::kRobotSelf: return "robot_self";
  }
  return "?";
}

ContactMonitor::ContactMonitor(const mjModel* m, const std::vector<int>& robot_roots,
                               const std::vector<int>& human_roots, const std::vector<int>& part_roots)
    : roles_(static_cast<std::size_t>(m->ngeom), Role::kFixture), arm_(static_cast<std::size_t>(m->ngeom), -1) {
  for (int g = 0; g < m->ngeom; ++g) {
    const int root = m->body_rootid[m->geom_bodyid[g]];
    const auto at = [root](const std::vector<int>& roots) {
      return static_cast<int>(std::find(roots.begin(), roots.end(), root) - roots.begin());
    };
    const auto k = static_cast<std::size_t>(g);
    if (const int a = at(robot_roots); a < static_cast<int>(robot_roots.size())) {
      roles_[k] = Role::kRobot;
      arm_[k] = a;
    } else if (at(human_roots) < static_cast<int>(human_roots.size())) {
      roles_[k] = Role::kHuman;
    } else if (at(part_roots) < static_cast<int>(part_roots.size())) {
      roles_[k] = Role::kPart;
    }
  }
}

void ContactMonitor::observe(const mjData* d, const std::vector<bool>& moving) {
  std::array<bool, kContactClasses> seen{};
  bool moving_human_contact = false;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.dist > 0) continue;  // within the margin, not touching
    const Role a = roles_[static_cast<std::size_t>(con.geom1)], b = roles_[static_cast<std::size_t>(con.geom2)];
    const auto is = [&](Role x, Role y) { return (a == x && b == y) || (a == y && b == x); };
    std::optional<ContactClass> cls;
    if (is(Role::kRobot, Role::kRobot)) {
      const bool same = arm_[static_cast<std::size_t>(con.geom1)] == arm_[static_cast<std::size_t>(con.geom2)];
      cls = same ? ContactClass::kRobotSelf : ContactClass::kRobotRobot;
    }
    else if (is(Role::kRobot, Role::kFixture)) cls = ContactClass::kRobotFixture;
    else if (is(Role::kRobot, Role::kHuman)) cls = ContactClass::kRobotHuman;
    else if (is(Role::kHuman, Role::kHuman)) cls = ContactClass::kHumanHuman;
    else if (is(Role::kPart, Role::kFixture)) cls = ContactClass::kPartFixture;
    if (!cls) continue;
    ContactFigure& f = figures_[static_cast<int>(*cls)];
    f.max_penetration = std::max(f.max_penetration, -con.dist);
    seen[static_cast<int>(*cls)] = true;
    if (*cls == ContactClass::kRobotHuman) {
      const int arm = std::max(arm_[static_cast<std::size_t>(con.geom1)], arm_[static_cast<std::size_t>(con.geom2)]);
      if (arm >= 0 && static_cast<std::size_t>(arm) < moving.size() && moving[static_cast<std::size_t>(arm)]) {
        moving_human_contact = true;
      }
    }
  }
  seen[static_cast<int>(ContactClass::kHumanHuman)] =
      seen[static_cast<int>(ContactClass::kHumanHuman)] || human_human_this_step_;
  human_human_this_step_ = false;
  for (int k = 0; k < kContactClasses; ++k) figures_[k].steps += seen[k] ? 1 : 0;
  figures_[static_cast<int>(ContactClass::kRobotHuman)].steps_while_moving += moving_human_contact ? 1 : 0;
}

void ContactMonitor::addHumanHuman(double depth) {
  ContactFigure& f = figures_[static_cast<int>(ContactClass::kHumanHuman)];
  f.max_penetration = std::max(f.max_penetration, depth);
  human_human_this_step_ = true;
}

}  // namespace workcell::sim
