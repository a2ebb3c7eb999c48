#pragma once

#include <istream>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <functional>
#include <string>

#include "workcell/exec/person_in_the_loop.hpp"
#include "workcell/job/job.hpp"

namespace workcell::report {

/// A person or a program playing the human workers over JSON lines (see TextChannelExecutor).
struct HumanChannel {
  std::istream* in = nullptr;
  std::ostream* out = nullptr;
  std::string in_name = "-";   ///< for messages: the file the reports come from
  bool interactive = false;    ///< a person at a terminal: a malformed line is answered, not fatal
};

/// A line of the text channel's input is not a report; what() reads "FILE:LINE: --human-in: ...".
class TextChannelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Plays the human workers of a nominal episode through text, so that a person or another program can
/// do their tasks: each task given to a human is written to out as one JSON line
///   {"type":"task","t":12.0,"worker":"h1","task":"inspect","what":"check the seam","nominal":30.0}
/// and the episode waits for a report line on in:
///   {"task":"inspect","status":"done"}   or   {"task":"inspect","status":"failed","reason":"..."}
/// with an optional "duration" (simulated seconds the task took; the nominal time when absent). Robots
/// are left to the wrapped executor. The same input gives the same episode, byte for byte.
class TextChannelExecutor final : public exec::PersonInTheLoop {
 public:
  TextChannelExecutor(const job::Job& job, std::unique_ptr<exec::Executor> robots, std::istream& in, std::ostream& out);
  /// How the input is named in messages, and whether a person types it: then a malformed line is
  /// answered on the output and skipped; otherwise it is an error (TextChannelError) naming the line.
  void setInputName(std::string name, bool interactive) {
    in_name_ = std::move(name);
    interactive_ = interactive;
  }
  /// Waits for reports (reading in) when a human task has no end yet.
  double nextEventTime() const override;
  void advanceTo(double t) override;

 private:
  bool playedByPerson(const std::string& worker) const override;
  std::optional<std::string> tell(const std::string& task, const PersonTask& p, const job::Task& t) override;
  // reads report lines until one names a waiting task; false at the end of the input
  bool readReport() const;
  // a line of the input is wrong: answered on the output (interactive) or thrown
  void badLine(const std::string& what) const;
  // writes one JSON line; false when the output is closed
  bool say(const std::string& json) const;

  std::istream& in_;
  std::ostream& out_;
  std::string in_name_ = "-";
  bool interactive_ = false;
  mutable int line_ = 0;             // lines read so far
  mutable bool out_closed_ = false;  // the output cannot be written any more (a closed pipe, a full disk)
};

/// The wrap of a run (episode::RunSpec::wrap) that gives the human workers of job to channel; it
/// throws std::invalid_argument for an executor other than the nominal one.
std::function<std::unique_ptr<exec::Executor>(std::unique_ptr<exec::Executor>)> textChannelWrap(const job::Job& job,
                                                                                               HumanChannel channel);

}  // namespace workcell::report
