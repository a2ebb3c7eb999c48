#pragma once

#include <map>
#include <unordered_map>

#include "workcell/episode/executor.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// Runs each task for exactly its nominal duration from the job, jumping from event to event; the fast
/// mode for large studies, and deterministic.
class NominalExecutor final : public Executor {
 public:
  explicit NominalExecutor(const job::Job& job);
  std::string_view name() const override { return "nominal"; }
  const bt::Clock& clock() const override { return clock_; }
  double estimate(const std::string& task, const std::string& worker) const override;
  std::optional<std::string> start(const std::string& task, const std::string& worker) override;
  TaskProgress progress(const std::string& task) const override;
  void halt(const std::string& task) override;
  double nextEventTime() const override;
  void advanceTo(double t) override;

 private:
  struct Running {
    std::string worker;
    double start = 0;
    double duration = 0;
    bool halted = false;
  };
  const job::Job& job_;
  std::unordered_map<std::string, const job::Task*> task_index_;
  bt::ManualClock clock_;
  std::unordered_map<std::string, Running> tasks_;
};

}  // namespace workcell::episode
