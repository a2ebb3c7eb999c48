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

LiveExecutor::LiveExecutor(const job::Job& job, std::unique_ptr<episode::Executor> inner, LiveBoard& board,
                           double speed, double time_limit, const std::atomic<bool>* cancel)
    : job_(job), inner_(std::move(inner)), board_(board), speed_(speed), time_limit_(time_limit), cancel_(cancel) {}

double LiveExecutor::estimate(const std::string& task, const std::string& worker) const {
  return inner_->estimate(task, worker);
}

std::string LiveExecutor::cannotDo(const std::string& task, const std::string& worker) const {
  return inner_->cannotDo(task, worker);
}

std::optional<std::string> LiveExecutor::start(const std::string& task, const std::string& worker) {
  if (board_.people().count(worker) == 0) {
    auto refused = inner_->start(task, worker);
    if (!refused) board_.noteStart(task, worker, clock_.now(), inner_->estimate(task, worker));
    return refused;
  }
  const job::Task* t = job_.findTask(task);
  if (t == nullptr || !t->capable(worker)) return "worker '" + worker + "' cannot do task '" + task + "'";
  PersonTask p;
  p.worker = worker;
  p.start = clock_.now();
  p.nominal = t->duration.at(worker);
  people_tasks_[task] = p;
  board_.noteStart(task, worker, p.start, p.nominal);
  board_.waitForPerson(task, worker, p.start, p.nominal);
  return std::nullopt;
}

episode::TaskProgress LiveExecutor::progress(const std::string& task) const {
  auto it = people_tasks_.find(task);
  if (it == people_tasks_.end()) return inner_->progress(task);
  const PersonTask& p = it->second;
  episode::TaskProgress out;
  out.expected = p.nominal;
  out.elapsed = (p.end ? *p.end : clock_.now()) - p.start;
  if (p.end) {
    out.state = p.failed ? episode::TaskState::kFailed : episode::TaskState::kSucceeded;
    out.measured = *p.end - p.start;
    out.reason = p.reason;
  }
  return out;
}

void LiveExecutor::halt(const std::string& task) {
  auto it = people_tasks_.find(task);
  if (it == people_tasks_.end()) {
    inner_->halt(task);
    return;
  }
  if (!it->second.end) {
    it->second.end = clock_.now();
    it->second.failed = true;
    it->second.reason = "halted";
    board_.cancelWait(task);  // the page no longer offers it; a report that raced the halt is dropped
  }
}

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
  for (auto& [task, p] : people_tasks_) {
    // a reported task ends now: offered once, so that the tree sees it at this time
    if (p.end && !p.announced) {
      p.announced = true;
      return clock_.now();
    }
  }
  const double next = inner_->nextEventTime();
  const bool person_busy = personBusy();
  if (!person_busy) return next;
  // nothing else may be due while a person works: time goes on in stretches, each cut short by a report,
  // up to the time limit; at the limit, a time past it, so that the episode ends there as run's would
  const double now = clock_.now();
  if (time_limit_ > 0 && now >= time_limit_) return std::min(next, now + kPersonHorizon);
  const double stretch = time_limit_ > 0 ? std::min(now + kPersonHorizon, time_limit_) : now + kPersonHorizon;
  return std::min(next, stretch);
}

bool LiveExecutor::personBusy() const {
  return std::any_of(people_tasks_.begin(), people_tasks_.end(), [](const auto& kv) { return !kv.second.end; });
}

double LiveExecutor::paceTime() const {
  return std::chrono::duration<double>(Wall::now() - *wall_start_).count() * speed_;
}

void LiveExecutor::advanceTo(double t) {
  if (log_ != nullptr) board_.absorb(log_->lines());  // what the last tick wrote, before the wait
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
  inner_->advanceTo(t);
  clock_.set(t);
  board_.setTime(t);
}

void LiveExecutor::takeEvents(episode::EventLog& log) {
  inner_->takeEvents(log);
  log_ = &log;
  board_.absorb(log.lines());
}

}  // namespace workcell::serve
