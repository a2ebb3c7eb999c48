#include "workcell/job/robot_rules.hpp"

#include <algorithm>
#include <cmath>

namespace workcell::job {

std::optional<ModelFormat> modelFormatOf(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".urdf") return ModelFormat::kUrdf;
  if (ext == ".xml" || ext == ".mjcf") return ModelFormat::kMjcf;
  return std::nullopt;
}

bool tcpOffsetFits(const Vec3& offset) {
  return std::all_of(offset.begin(), offset.end(), [](double c) { return !(std::abs(c) > kTcpOffsetLimit); });
}

bool tcpRpyFits(const Vec3& rpy) {
  return std::all_of(rpy.begin(), rpy.end(), [](double c) { return !(std::abs(c) > kTcpAngleLimit); });
}

std::optional<Gripper> gripperNamed(std::string_view name) {
  if (name == "workcell") return Gripper::kWorkcell;
  if (name == "own") return Gripper::kOwn;
  if (name == "none") return Gripper::kNone;
  return std::nullopt;
}

FingersFit fingersFit(Gripper gripper, bool has_fingers) {
  if (gripper == Gripper::kOwn && !has_fingers) return FingersFit::kMissing;
  if (gripper != Gripper::kOwn && has_fingers) return FingersFit::kNotOwn;
  return FingersFit::kFits;
}

std::optional<std::size_t> repeatedFinger(const std::vector<std::string>& fingers) {
  for (std::size_t k = 0; k < fingers.size(); ++k) {
    if (std::find(fingers.begin(), fingers.begin() + static_cast<std::ptrdiff_t>(k), fingers[k]) !=
        fingers.begin() + static_cast<std::ptrdiff_t>(k))
      return k;
  }
  return std::nullopt;
}

}  // namespace workcell::job
