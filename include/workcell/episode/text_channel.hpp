#pragma once

#include <istream>
#include <map>
#include <memory>
#include <ostream>
#include <string>

#include "workcell/episode/executor.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// Plays the human workers of a nominal episode through text, so that a person or another program can
/// do their tasks: each task given to a human is written to out as one JSON line
///   {"type":"task","t":12.0,"worker":"h1","task":"inspect","what":"check the seam","nominal":30.0}
/// and the episode waits for a report line on in:
///   {"task":"inspect","status":"done"}   or   {"task":"inspect","status":"failed","reason":"..."}
/// with an optional "duration" (simulated seconds the task took; the nominal time when absent). Robots
/// are left to the wrapped executor. The same input gives the same episode, byte for byte.
class TextChannelExecutor final : public Executor {
 public:
  TextChannelExecutor(const job::Job& job, std::unique_ptr<Executor> robots, std::istream& in, std::ostream& out);
  std::string_view name() const override { return robots_->name(); }
  const bt::Clock& clock() const override { return clock_; }
  double estimate(const std::string& task, const std::string& worker) const override;
  std::optional<std::string> start(const std::string& task, const std::string& worker) override;
  TaskProgress progress(const std::string& task) const override;
  void halt(const std::string& task) override;
  /// Waits for reports (reading in) when a human task has no end yet.
  double nextEventTime() const override;
  void advanceTo(double t) override;
  void annotate(nlohmann::ordered_json& summary) const override { robots_->annotate(summary); }

 private:
  struct HumanTask {
    std::string worker;
    double start = 0;
    double nominal = 0;
    std::optional<double> end;  // known once reported
    bool failed = false;
    bool announced = false;  // its end has been offered as an event time
    std::string reason;
  };
  // reads report lines until one names a waiting task; false at the end of the input
  bool readReport() const;

  const job::Job& job_;
  std::unique_ptr<Executor> robots_;
  std::istream& in_;
  std::ostream& out_;
  bt::ManualClock clock_;
  mutable std::map<std::string, HumanTask> humans_;
};

}  // namespace workcell::episode
