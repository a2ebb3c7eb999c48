// RRT-Connect through OMPL, with MuJoCo as the collision checker, and a deterministic shortcut pass.
#include "workcell/robot/joint_planner.hpp"

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <mutex>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "workcell/hash.hpp"
#include "workcell/robot/arm.hpp"

namespace workcell::robot {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// FNV-1a over the query's bytes: the planner's seed. It starts from the basis the seeds were first drawn
// with (a digit short of FNV's), so that plans, and the episodes that use them, stay the same.
constexpr std::uint64_t kQuerySeedBasis = 1469598103934665603ULL;
std::uint32_t querySeed(const Eigen::VectorXd& q0, const Eigen::VectorXd& q1) {
  std::uint64_t h = kQuerySeedBasis;
  for (const Eigen::VectorXd* q : {&q0, &q1}) {
    const std::size_t size = static_cast<std::size_t>(q->size()) * sizeof(double);
    h = fnv1a64(std::string_view(reinterpret_cast<const char*>(q->data()), size), h);
  }
  return static_cast<std::uint32_t>(h ^ (h >> 32));
}

// uniform samples from a generator of the query's own
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

// RRT-Connect whose own generator is seeded too
class SeededRrtConnect : public og::RRTConnect {
 public:
  SeededRrtConnect(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

Eigen::VectorXd toVector(const ob::State* s, int n) {
  const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
  Eigen::VectorXd q(n);
  for (int k = 0; k < n; ++k) q[k] = v->values[k];
  return q;
}

// a straight joint-space segment is clear when every point at most `resolution` apart is
bool segmentClear(const Arm& arm, mjData* scratch, const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                  double resolution) {
  const int steps = std::max(1, static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / resolution)));
  for (int k = 1; k <= steps; ++k) {
    if (arm.collisionAt(scratch, a + (b - a) * (static_cast<double>(k) / steps))) return false;
  }
  return true;
}

class SegmentValidator : public ob::MotionValidator {
 public:
  SegmentValidator(const ob::SpaceInformationPtr& si, const Arm& arm, mjData* scratch, double resolution)
      : ob::MotionValidator(si), arm_(arm), scratch_(scratch), resolution_(resolution) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = segmentClear(arm_, scratch_, toVector(s1, arm_.dofs()), toVector(s2, arm_.dofs()), resolution_);
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last) const override {
    // RRT-Connect does not ask where a blocked motion stops; the start is a safe answer
    const bool ok = checkMotion(s1, s2);
    if (!ok) {
      si_->copyState(last.first, s1);
      last.second = 0;
    }
    return ok;
  }

 private:
  const Arm& arm_;
  mjData* scratch_;
  double resolution_;
};

// OMPL's console is silent: what went wrong is in the plan's reason
void silenceOmpl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::noOutputHandler(); });
}

std::atomic<long long> sequence_ns{0}, planner_ns{0};
std::atomic<long> planner_queries{0};

}  // namespace

PlanningTime planningTime() {
  PlanningTime t;
  t.sequence_seconds = static_cast<double>(sequence_ns.load()) * 1e-9;
  t.planner_seconds = static_cast<double>(planner_ns.load()) * 1e-9;
  t.planner_queries = planner_queries.load();
  return t;
}

void addSequencePlanningTime(double seconds) { sequence_ns += static_cast<long long>(seconds * 1e9); }

IkResult clearInverseKinematics(const Arm& arm, mjData* scratch, const Pose& target, const Eigen::VectorXd& seed,
                                int tries) {
  const Eigen::VectorXd lower = arm.lowerLimits(), upper = arm.upperLimits();
  // each joint turned by whole turns towards the seed where its range allows: the same pose, a shorter way
  auto nearSeed = [&](IkResult& r) {
    for (int j = 0; j < arm.dofs(); ++j) {
      while (r.q[j] - seed[j] > M_PI && r.q[j] - 2 * M_PI >= lower[j]) r.q[j] -= 2 * M_PI;
      while (seed[j] - r.q[j] > M_PI && r.q[j] + 2 * M_PI <= upper[j]) r.q[j] += 2 * M_PI;
    }
  };
  IkResult first = arm.inverseKinematics(scratch, target, seed);
  if (first.ok) nearSeed(first);
  if (!first.ok || !arm.collisionAt(scratch, first.q)) return first;
  // seeds spread over the joint ranges, drawn from the target's own generator
  Eigen::VectorXd key(7);
  key << target.position, target.orientation.coeffs();
  std::uint64_t state = querySeed(key, seed);
  auto uniform = [&state] {
    state += 0x9e3779b97f4a7c15ULL;
    std::uint64_t z = state;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return static_cast<double>((z ^ (z >> 31)) >> 11) * 0x1.0p-53;
  };
  const Eigen::VectorXd lo = arm.lowerLimits().cwiseMax(-M_PI), hi = arm.upperLimits().cwiseMin(M_PI);
  // of the clear answers, the one nearest the seed
  std::optional<IkResult> best;
  double best_distance = 0;
  for (int k = 0; k < tries; ++k) {
    Eigen::VectorXd s(arm.dofs());
    for (int j = 0; j < arm.dofs(); ++j) s[j] = lo[j] + (hi[j] - lo[j]) * uniform();
    IkResult r = arm.inverseKinematics(scratch, target, s, false, 1);
    if (!r.ok) continue;
    nearSeed(r);
    if (arm.collisionAt(scratch, r.q)) continue;
    const double distance = (r.q - seed).cwiseAbs().maxCoeff();
    if (!best || distance < best_distance) {
      best = std::move(r);
      best_distance = distance;
    }
  }
  return best ? *best : first;
}

JointPlan planCollisionFree(const Arm& arm, mjData* scratch, const Eigen::VectorXd& q0, const Eigen::VectorXd& q1,
                            const JointPlannerOptions& options) {
  silenceOmpl();
  // measured for the benchmarks only
  const auto started = std::chrono::steady_clock::now();
  struct Tally {
    std::chrono::steady_clock::time_point from;
    ~Tally() {
      planner_ns += std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - from).count();
      ++planner_queries;
    }
  } tally{started};
  JointPlan plan;
  const int n = arm.dofs();
  if (auto hit = arm.collisionAt(scratch, q0)) {
    plan.reason = "the start collides (" + *hit + ")";
    return plan;
  }
  if (auto hit = arm.collisionAt(scratch, q1)) {
    plan.reason = "the goal collides (" + *hit + ")";
    return plan;
  }
  auto space = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned>(n));
  ob::RealVectorBounds bounds(static_cast<unsigned>(n));
  const Eigen::VectorXd lo = arm.lowerLimits(), hi = arm.upperLimits();
  for (int k = 0; k < n; ++k) {
    bounds.setLow(static_cast<unsigned>(k), std::min(lo[k], std::min(q0[k], q1[k])));
    bounds.setHigh(static_cast<unsigned>(k), std::max(hi[k], std::max(q0[k], q1[k])));
  }
  space->setBounds(bounds);
  const std::uint32_t seed = querySeed(q0, q1);
  space->setStateSamplerAllocator([seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&arm, scratch, n](const ob::State* s) { return !arm.collisionAt(scratch, toVector(s, n)); });
  si->setMotionValidator(std::make_shared<SegmentValidator>(si, arm, scratch, options.resolution));
  si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (int k = 0; k < n; ++k) {
    start[static_cast<unsigned>(k)] = q0[k];
    goal[static_cast<unsigned>(k)] = q1[k];
  }
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(start, goal);
  auto planner = std::make_shared<SeededRrtConnect>(si, seed);
  // a step of a tenth of the widest joint range: long enough to cross a cell, short enough to go round
  planner->setRange(0.5);
  planner->setProblemDefinition(pdef);
  planner->setup();
  int iterations = 0;
  const ob::PlannerTerminationCondition ptc([&] { return ++iterations > options.max_iterations; });
  const ob::PlannerStatus status = planner->solve(ptc);
  plan.iterations = std::min(iterations, options.max_iterations);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) {
    plan.reason = "no collision-free path found in " + std::to_string(options.max_iterations) + " planner iterations";
    return plan;
  }
  const auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Eigen::VectorXd> points;
  for (std::size_t k = 0; k < path->getStateCount(); ++k) points.push_back(toVector(path->getState(k), n));
  // shortcuts, without a generator: from each kept point, straight to the farthest point it sees clearly
  plan.waypoints.push_back(points.front());
  for (std::size_t at = 0; at + 1 < points.size();) {
    std::size_t next = points.size() - 1;
    while (next > at + 1 && !segmentClear(arm, scratch, points[at], points[next], options.resolution)) --next;
    plan.waypoints.push_back(points[next]);
    at = next;
  }
  return plan;
}

}  // namespace workcell::robot
