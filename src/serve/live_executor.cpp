#include "workcell/serve/live_executor.hpp"

#include <algorithm>
#include <thread>

namespace workcell::serve {

namespace {
using Wall = std::chrono::steady_clock;
// how often a wait looks for a report and moves the page's clock
constexpr auto kPoll = std::chrono::milliseconds(20);
// a wait for a person with nothing else due is taken in stretches of this many simulated seconds
constexpr double kPersonHorizon = 60;

// at most a year, so that a far-off event time never overflows the clock's type
Wall::duration wallOf(double seconds) {
  return std::chrono::duration_cast<Wall::duration>(std::chrono::duration<double>(std::min(seconds, 3.2e7)));
}
}  // namespace

LiveExecutor::LiveExecutor(const job::Job& job, std::unique_ptr<exec::Executor> inner, LiveBoard& board,
                           double speed, double time_limit, const std::atomic<bool>* cancel)
    : PersonInTheLoop(job, std::move(inner)), board_(board), speed_(speed), time_limit_(time_limit), cancel_(cancel) {}

bool LiveExecutor::playedByPerson(const std::string& worker) const { return board_.people().count(worker) != 0; }

void LiveExecutor::innerStarted(const std::string& task, const std::string& worker) {
  board_.noteStart(task, worker, clock_.now(), inner().estimate(task, worker));
}

std::optional<std::string> LiveExecutor::tell(const std::string& task, const PersonTask& p, const job::Task& t) {
  (void)t;
  board_.noteStart(task, p.worker, p.start, p.nominal);
  board_.waitForPerson(task, p.worker, p.start, p.nominal);
  return std::nullopt;
}

// the page no longer offers it; a report that raced the halt is dropped
void LiveExecutor::halted(const std::string& task) { board_.cancelWait(task); }

bool LiveExecutor::collectReports() const {
  bool any = false;
  for (auto& [task, p] : people_tasks_) {
    if (p.end) continue;
    if (auto r = board_.takeReport(task)) {
      p.end = clock_.now();
      p.failed = r->failed;
      p.reason = r->failed ? r->reason : "";
      any = true;
    }
  }
  return any;
}

double LiveExecutor::nextEventTime() const {
  collectReports();
  // a reported task ends now: offered once, so that the tree sees it at this time
  if (announceEnd()) return clock_.now();
  const double next = inner().nextEventTime();
  const bool person_busy = personBusy();
  if (!person_busy) return next;
  // nothing else may be due while a person works: time goes on in stretches, each cut short by a report,
  // up to the time limit; at the limit, a time past it, so that the episode ends there as run's would
  const double now = clock_.now();
  if (time_limit_ > 0 && now >= time_limit_) return std::min(next, now + kPersonHorizon);
  const double stretch = time_limit_ > 0 ? std::min(now + kPersonHorizon, time_limit_) : now + kPersonHorizon;
  return std::min(next, stretch);
}

double LiveExecutor::paceTime() const {
  return std::chrono::duration<double>(Wall::now() - *wall_start_).count() * speed_;
}

void LiveExecutor::advanceTo(double t) {
  if (log_ != nullptr) board_.absorb(*log_);  // what the last tick wrote, before the wait
  if (!wall_start_) wall_start_ = Wall::now() - wallOf(clock_.now() / speed_);
  // behind the pace by more than half a second (a slow physics step): the pace starts again from here
  if (paceTime() > clock_.now() + 0.5 * speed_) wall_start_ = Wall::now() - wallOf(clock_.now() / speed_);
  const bool person_busy = personBusy();
  while (true) {
    const double now = paceTime();
    if (now >= t) break;
    // a report ends the wait at its own time, and so does an interrupt; the tree hears of it next step
    if ((person_busy && board_.hasReport()) || (cancel_ != nullptr && cancel_->load())) {
      t = std::clamp(now, clock_.now(), t);
      break;
    }
    board_.setTime(std::max(now, clock_.now()));
    const auto until = Wall::now() + std::min<Wall::duration>(kPoll, wallOf((t - now) / speed_));
    if (person_busy) {
      board_.waitForReport(until);  // woken by the report itself, so its time is exact
    } else {
      std::this_thread::sleep_until(until);
    }
  }
  inner().advanceTo(t);
  clock_.set(t);
  board_.setTime(t);
}

void LiveExecutor::takeEvents(exec::EventLog& log) {
  inner().takeEvents(log);
  log_ = &log;
  board_.absorb(log);
}

}  // namespace workcell::serve
