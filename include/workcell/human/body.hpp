#pragma once

// The person's body in the physics workcell: its MJCF, and the proxy that poses it through mocap.
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "workcell/human/walk_planner.hpp"

namespace workcell::human {

/// Contact bits of the human proxy: its own contype bit, touching parts only.
namespace human_contact_bits {
inline constexpr int kHuman = 16;         ///< contype of every human geom
inline constexpr int kHumanAffinity = 2;  ///< conaffinity: collides with parts (bit 1) only
}  // namespace human_contact_bits

/// Returns the MJCF <body> elements of a kinematic humanoid: mocap root "<name>" (pelvis at
/// start[2] + 1.0 above start, facing yaw) with torso, head, legs and the left arm, mocap hand
/// "<name>_hand", and the working arm's mocap segments "<name>_upper_arm_right" and
/// "<name>_lower_arm_right", which setPose() poses from the shoulder to the hand.
std::string humanToMjcf(const std::string& name, const std::array<double, 3>& start, double yaw);

/// Returns one inactive weld "<name>_holds_<part>" (body1 "<name>_hand", body2 part) per part.
std::string humanWeldsMjcf(const std::string& name, const std::vector<std::string>& parts);

/// The kinematic pose of a human proxy: root on the floor plane, heading and hand position.
struct HumanPose {
  Eigen::Vector3d root{0.0, 0.0, 0.0};  ///< root (pelvis) in the world [m]; walking changes x y only
  double yaw = 0;                       ///< heading about world z [rad], 0 faces +x
  Eigen::Vector3d hand{0.0, 0.0, 0.0};  ///< hand centre in the world [m]
};

/// Binds one human of a compiled model (its mocap root, hand and hand welds) and moves it.
class HumanProxy {
 public:
  /// Binds "<name>" and "<name>_hand" mocap bodies and the "<name>_holds_*" welds, and maps the
  /// model's static fixtures (floorMapOf()) to walk round; throws std::runtime_error naming what is missing.
  HumanProxy(const mjModel* m, const std::string& name, double walk_speed = 1.2);

  /// The human's name (its root body).
  const std::string& name() const { return name_; }
  /// Walking speed [m/s].
  double walkSpeed() const { return walk_speed_; }
  /// Root mocap index into mocap_pos / mocap_quat.
  int rootMocap() const { return root_mocap_; }
  /// Hand mocap index into mocap_pos / mocap_quat.
  int handMocap() const { return hand_mocap_; }
  /// Hand body id.
  int handBody() const { return hand_body_; }
  /// Weld id holding the part, or -1 when the model has no such weld.
  int weldFor(const std::string& part) const;
  /// Pelvis height above the floor [m].
  static constexpr double kPelvisHeight = 1.0;

  /// The current pose read from the mocap targets.
  HumanPose pose(const mjData* d) const;
  /// Writes a pose into the mocap targets (root at pelvis height, hand turned with the root).
  void setPose(mjData* d, const HumanPose& p) const;
  /// The right shoulder in the world for a pose.
  static Eigen::Vector3d shoulder(const HumanPose& p);
  /// The working (right) arm for a pose: the upper arm from the shoulder to the elbow, the forearm from
  /// elbow_end (the elbow, but for a reach beyond the arm's length) to the wrist at the hand.
  struct ArmPose {
    Eigen::Vector3d shoulder, elbow, elbow_end, wrist;
  };
  static ArmPose armPose(const HumanPose& p);
  /// Lengths of the working arm's segments [m] (shoulder to elbow, elbow to the hand's centre).
  static constexpr double kUpperArm = 0.32;
  static constexpr double kForearm = 0.30;
  /// The floor the person walks on: the footprints of the model's static fixtures.
  const FloorMap& floorMap() const { return floor_; }
  /// Replaces the floor map (a planner's own layout, or one with another clearance).
  void setFloorMap(FloorMap floor) { floor_ = std::move(floor); }
  /// Every body of the person: root, hand and the working arm's segments (those the model has).
  std::vector<int> bodies() const;
  /// The model the proxy was bound to.
  const mjModel* model() const { return model_; }
  /// Root (pelvis) position in the world.
  Eigen::Vector3d rootPosition(const mjData* d) const;
  /// World positions of root, torso, head, hand and points along the arms, for separation monitoring.
  std::vector<Eigen::Vector3d> bodyPoints(const mjData* d) const;

 private:
  const mjModel* model_;
  std::string name_;
  double walk_speed_;
  int root_body_ = -1;
  int hand_body_ = -1;
  int root_mocap_ = -1;
  int hand_mocap_ = -1;
  int upper_mocap_ = -1;    // the working arm's segments, -1 when the model has none
  int forearm_mocap_ = -1;
  std::map<std::string, int> welds_;  // part body name -> weld id
  FloorMap floor_;
};

}  // namespace workcell::human
