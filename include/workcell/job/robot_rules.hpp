// The rules of a robot model's settings, kept once for a job's `model:` (job.yaml) and for
// `workcell robot check`: each reader words a broken rule for where the value was written.
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "workcell/job/job.hpp"

namespace workcell::job {

/// The two kinds of robot model file.
enum class ModelFormat { kUrdf, kMjcf };

/// The kind of model file a name says: .urdf, or .xml / .mjcf for MJCF; nullopt for anything else.
std::optional<ModelFormat> modelFormatOf(const std::filesystem::path& file);

/// Each coordinate of a tool centre point's offset is within this of the tool frame [m].
inline constexpr double kTcpOffsetLimit = 1.0;
/// Each angle of a tool centre point's turn is within this [deg].
inline constexpr double kTcpAngleLimit = 360.0;

bool tcpOffsetFits(const Vec3& offset);
bool tcpRpyFits(const Vec3& rpy);

/// The gripper of this name: workcell (the shipped gripper), own (the model's finger joints) or none;
/// nullopt for any other.
std::optional<Gripper> gripperNamed(std::string_view name);

/// How a model's finger joints fit its gripper: gripper own needs them, the others take none.
enum class FingersFit { kFits, kMissing, kNotOwn };
FingersFit fingersFit(Gripper gripper, bool has_fingers);

/// The place of the first finger joint that repeats an earlier one; nullopt when each is named once.
std::optional<std::size_t> repeatedFinger(const std::vector<std::string>& fingers);

}  // namespace workcell::job
