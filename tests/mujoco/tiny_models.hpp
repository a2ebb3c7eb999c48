#pragma once

// Small MJCF scenes for the MuJoCo-layer tests.
#include <string>

namespace workcell::mujoco::testing {

/// A floor and `n` boxes of 5 cm resting on it in a row, each named "box<i>" with joint
/// "box<i>_joint"; `size` is inserted as the <size> element.
inline std::string boxesOnFloor(int n, const std::string& size) {
  std::string xml = "<mujoco model=\"boxes\">\n  " + size +
                    "\n  <option timestep=\"0.002\"/>\n  <worldbody>\n"
                    "    <geom name=\"floor\" type=\"plane\" size=\"2 2 0.1\"/>\n";
  for (int i = 0; i < n; ++i) {
    const std::string name = "box" + std::to_string(i);
    xml += "    <body name=\"" + name + "\" pos=\"" + std::to_string(-1.0 + 0.2 * i) +
           " 0 0.0499\">\n      <freejoint name=\"" + name + "_joint\"/>\n      <geom type=\"box\" size=\"0.05 0.05 0.05\"/>\n    </body>\n";
  }
  return xml + "  </worldbody>\n</mujoco>\n";
}

}  // namespace workcell::mujoco::testing
