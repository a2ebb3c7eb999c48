#pragma once

// Runs a human task's skills on the proxy: plans walks, reaches and weld events, then plays them in time.
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "workcell/human/body.hpp"
#include "workcell/job/job.hpp"

namespace workcell::human {

/// The outcome of a human skill sequence that ended.
struct SkillOutcome {
  bool ok = true;      ///< false when a skill failed
  std::string reason;  ///< why it failed (empty when ok)
};

/// Runs the skills of one task on a human proxy as a pure function of the time since each phase
/// started; pace stretches every duration (1.3 = 30% slower).
class HumanSkillRunner {
 public:
  /// Takes the skills to run in order; the proxy must outlive the runner.
  HumanSkillRunner(HumanProxy& proxy, std::vector<job::Skill> skills, double pace = 1.0);
  ~HumanSkillRunner();
  HumanSkillRunner(HumanSkillRunner&&) noexcept;
  HumanSkillRunner& operator=(HumanSkillRunner&&) noexcept;

  /// Nominal duration (pace 1) of the whole sequence from the current state; nullopt (with the reason)
  /// on an unknown name or an unreachable target.
  std::optional<double> estimate(const mjData* d, std::string* reason = nullptr) const;
  /// Sets the mocap targets for time now (call once per physics step of dt, before mj_step);
  /// returns the outcome when all skills are done or one failed, nullopt while running.
  std::optional<SkillOutcome> step(mjModel* m, mjData* d, double now, double dt);
  /// Asked before each reach starts, with where it takes the hand: true lets it go, false keeps the
  /// person still and asks again at the next step (a shared zone another worker holds).
  using ReachGate = std::function<bool(const Eigen::Vector3d& hand)>;
  void setGate(ReachGate gate);
  /// Where the current reach takes the hand, once its gate let it go; null otherwise.
  const Eigen::Vector3d* heading() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace workcell::human
