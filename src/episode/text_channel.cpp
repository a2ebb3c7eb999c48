#include "workcell/episode/text_channel.hpp"

#include <algorithm>

#include "workcell/episode/event_log.hpp"

namespace workcell::episode {

TextChannelExecutor::TextChannelExecutor(const job::Job& job, std::unique_ptr<Executor> robots, std::istream& in,
                                         std::ostream& out)
    : job_(job), robots_(std::move(robots)), in_(in), out_(out) {}

double TextChannelExecutor::estimate(const std::string& task, const std::string& worker) const {
  return robots_->estimate(task, worker);
}

std::optional<std::string> TextChannelExecutor::start(const std::string& task, const std::string& worker) {
  const job::Worker* w = job_.findWorker(worker);
  if (w == nullptr || w->kind != job::WorkerKind::kHuman) return robots_->start(task, worker);
  const job::Task* t = job_.findTask(task);
  if (t == nullptr || !t->capable(worker)) return "worker '" + worker + "' cannot do task '" + task + "'";
  HumanTask h;
  h.worker = worker;
  h.start = clock_.now();
  h.nominal = t->duration.at(worker);
  humans_[task] = h;
  // the message: who, what, and how long it should take
  JsonWriter msg;
  msg.beginObject();
  msg.key("type");
  msg.value("task");
  msg.key("t");
  msg.value(clock_.now());
  msg.key("worker");
  msg.value(worker);
  msg.key("task");
  msg.value(task);
  msg.key("what");
  msg.value(t->description.empty() ? "do task " + task : t->description);
  msg.key("nominal");
  msg.value(h.nominal);
  msg.endObject();
  out_ << msg.str() << std::endl;
  return std::nullopt;
}

TaskProgress TextChannelExecutor::progress(const std::string& task) const {
  auto it = humans_.find(task);
  if (it == humans_.end()) return robots_->progress(task);
  const HumanTask& h = it->second;
  TaskProgress p;
  p.expected = h.nominal;
  const bool ended = h.end && clock_.now() >= *h.end;
  p.elapsed = (ended ? *h.end : clock_.now()) - h.start;
  if (ended) {
    p.state = h.failed ? TaskState::kFailed : TaskState::kSucceeded;
    p.measured = *h.end - h.start;
    p.reason = h.reason;
  }
  return p;
}

void TextChannelExecutor::halt(const std::string& task) {
  auto it = humans_.find(task);
  if (it == humans_.end()) {
    robots_->halt(task);
    return;
  }
  it->second.end = clock_.now();
  it->second.failed = true;
  it->second.reason = "halted";
}

bool TextChannelExecutor::readReport() const {
  std::string line;
  while (std::getline(in_, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    nlohmann::json report;
    try {
      report = nlohmann::json::parse(line);
    } catch (const nlohmann::json::exception&) {
      out_ << R"({"type":"error","what":"a report is one JSON object per line, e.g. {\"task\":\"a1\",\"status\":\"done\"}"})"
           << std::endl;
      continue;
    }
    const std::string task = report.value("task", "");
    auto it = humans_.find(task);
    if (it == humans_.end() || it->second.end) {
      out_ << R"({"type":"error","what":"no human task is waiting for a report named )" << task << "\"}" << std::endl;
      continue;
    }
    HumanTask& h = it->second;
    const std::string status = report.value("status", "done");
    const double duration = report.value("duration", h.nominal);
    h.end = h.start + std::max(0.0, duration);
    h.failed = status != "done";
    if (h.failed) h.reason = report.value("reason", "the worker reported failure");
    return true;
  }
  return false;
}

double TextChannelExecutor::nextEventTime() const {
  double next = robots_->nextEventTime();
  // a human task with no report yet: wait for one (the input decides the timing)
  auto waiting = [&] {
    return std::any_of(humans_.begin(), humans_.end(), [](const auto& kv) { return !kv.second.end.has_value(); });
  };
  while (waiting()) {
    if (!readReport()) {
      // the input ended: every waiting task fails now
      for (auto& [task, h] : humans_) {
        if (h.end) continue;
        h.end = clock_.now();
        h.failed = true;
        h.reason = "the text channel closed before the worker reported";
      }
    }
  }
  // each reported end is offered once as an event, even one that is now (a zero duration, or a failure)
  for (auto& [task, h] : humans_) {
    if (!h.end || h.announced) continue;
    if (*h.end <= clock_.now() + 1e-12) {
      h.announced = true;
      return clock_.now();
    }
    next = std::min(next, *h.end);
  }
  return next;
}

void TextChannelExecutor::advanceTo(double t) {
  robots_->advanceTo(t);
  clock_.set(t);
}

}  // namespace workcell::episode
