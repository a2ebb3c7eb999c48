#pragma once

#include <istream>
#include <map>
#include <memory>
#include <ostream>
#include <stdexcept>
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
/// A line of the text channel's input is not a report; what() reads "FILE:LINE: --human-in: ...".
class TextChannelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class TextChannelExecutor final : public Executor {
 public:
  TextChannelExecutor(const job::Job& job, std::unique_ptr<Executor> robots, std::istream& in, std::ostream& out);
  std::string_view name() const override { return robots_->name(); }
  /// How the input is named in messages, and whether a person types it: then a malformed line is
  /// answered on the output and skipped; otherwise it is an error (TextChannelError) naming the line.
  void setInputName(std::string name, bool interactive) {
    in_name_ = std::move(name);
    interactive_ = interactive;
  }
  const bt::Clock& clock() const override { return clock_; }
  double estimate(const std::string& task, const std::string& worker) const override;
  std::string cannotDo(const std::string& task, const std::string& worker) const override;
  std::optional<std::string> start(const std::string& task, const std::string& worker) override;
  TaskProgress progress(const std::string& task) const override;
  void halt(const std::string& task) override;
  /// Waits for reports (reading in) when a human task has no end yet.
  double nextEventTime() const override;
  void advanceTo(double t) override;
  ExecutorFigures figures() const override { return robots_->figures(); }
  std::string fault() const override { return robots_->fault(); }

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
  // a line of the input is wrong: answered on the output (interactive) or thrown
  void badLine(const std::string& what) const;
  // writes one JSON line; false when the output is closed
  bool say(const std::string& json) const;

  const job::Job& job_;
  std::unique_ptr<Executor> robots_;
  std::istream& in_;
  std::ostream& out_;
  bt::ManualClock clock_;
  mutable std::map<std::string, HumanTask> humans_;
  std::string in_name_ = "-";
  bool interactive_ = false;
  mutable int line_ = 0;             // lines read so far
  mutable bool out_closed_ = false;  // the output cannot be written any more (a closed pipe, a full disk)
};

}  // namespace workcell::episode
