#pragma once

// Numbers in generated MJCF, written one way for the arm, the people and the scene.
#include <iomanip>
#include <locale>
#include <sstream>
#include <string>

namespace workcell::mujoco::mjcf {

/// A number as MJCF text: up to 10 significant digits, always with a '.' decimal point.
inline std::string num(double v) {
  std::ostringstream os;
  os.imbue(std::locale::classic());
  os << std::setprecision(10) << v;
  return os.str();
}

/// Three numbers separated by spaces.
inline std::string vec3(double x, double y, double z) { return num(x) + " " + num(y) + " " + num(z); }

}  // namespace workcell::mujoco::mjcf
