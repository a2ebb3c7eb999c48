#include "workcell/report/text_channel.hpp"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "workcell/report/json_writer.hpp"

namespace workcell::report {

TextChannelExecutor::TextChannelExecutor(const job::Job& job, std::unique_ptr<exec::Executor> robots, std::istream& in,
                                         std::ostream& out)
    : PersonInTheLoop(job, std::move(robots)), in_(in), out_(out) {}

bool TextChannelExecutor::playedByPerson(const std::string& worker) const {
  const job::Worker* w = job_.findWorker(worker);
  return w != nullptr && w->kind == job::WorkerKind::kHuman;
}

std::optional<std::string> TextChannelExecutor::tell(const std::string& task, const PersonTask& p, const job::Task& t) {
  // the message: who, what, and how long it should take
  JsonWriter msg;
  msg.beginObject();
  msg.key("type");
  msg.value("task");
  msg.key("t");
  msg.value(p.start);
  msg.key("worker");
  msg.value(p.worker);
  msg.key("task");
  msg.value(task);
  msg.key("what");
  msg.value(t.description.empty() ? "do task " + task : t.description);
  msg.key("nominal");
  msg.value(p.nominal);
  msg.endObject();
  if (!say(msg.str())) return std::string("the text channel's output is closed, so the worker cannot be told the task");
  return std::nullopt;
}

bool TextChannelExecutor::say(const std::string& json) const {
  if (out_closed_) return false;
  out_ << json << '\n';
  out_.flush();
  if (!out_) out_closed_ = true;
  return !out_closed_;
}

void TextChannelExecutor::badLine(const std::string& what) const {
  const std::string where = in_name_ + ":" + std::to_string(line_) + ": --human-in: ";
  if (!interactive_) throw TextChannelError(where + what);
  JsonWriter msg;
  msg.beginObject();
  msg.key("type");
  msg.value("error");
  msg.key("what");
  msg.value(what);
  msg.endObject();
  say(msg.str());
}

bool TextChannelExecutor::readReport() const {
  static const char* const kShape =
      R"(; expected one JSON object per line, e.g. {"task": "a1", "status": "done", "duration": 12.5} or )"
      R"({"task": "a1", "status": "failed", "reason": "..."})";
  std::string line;
  while (std::getline(in_, line)) {
    ++line_;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const nlohmann::json report = nlohmann::json::parse(line, nullptr, false);
    if (report.is_discarded() || !report.is_object()) {
      badLine(std::string(report.is_discarded() ? "not JSON" : "not a JSON object") + kShape);
      continue;
    }
    for (const auto& [key, value] : report.items()) {
      if (key != "task" && key != "status" && key != "duration" && key != "reason") {
        badLine("unknown key '" + key + "'" + kShape);
      }
    }
    const auto task_it = report.find("task");
    if (task_it == report.end() || !task_it->is_string()) {
      badLine("\"task\" must be the name of a task, as a string" + std::string(kShape));
      continue;
    }
    const std::string task = task_it->get<std::string>();
    auto it = people_tasks_.find(task);
    if (it == people_tasks_.end() || it->second.end) {
      badLine("no human task named '" + task + "' is waiting for a report");
      continue;
    }
    PersonTask& h = it->second;
    std::string status = "done";
    if (const auto s = report.find("status"); s != report.end()) {
      if (!s->is_string() || (*s != "done" && *s != "failed")) {
        badLine(R"("status" must be "done" or "failed")");
        continue;
      }
      status = s->get<std::string>();
    }
    double duration = h.nominal;
    if (const auto d = report.find("duration"); d != report.end()) {
      if (!d->is_number() || !std::isfinite(d->get<double>()) || d->get<double>() < 0 || d->get<double>() > 1e7) {
        badLine(R"("duration" must be a number of simulated seconds from 0 to 1e7)");
        continue;
      }
      duration = d->get<double>();
    }
    std::string reason = "the worker reported failure";
    if (const auto r = report.find("reason"); r != report.end()) {
      if (!r->is_string()) {
        badLine(R"("reason" must be a string)");
        continue;
      }
      reason = r->get<std::string>();
    }
    h.end = h.start + duration;
    h.failed = status != "done";
    if (h.failed) h.reason = reason;
    return true;
  }
  return false;
}

double TextChannelExecutor::nextEventTime() const {
  double next = inner().nextEventTime();
  // a human task with no report yet: wait for one (the input decides the timing)
  while (personBusy()) {
    if (!readReport()) {
      // the input ended: every waiting task fails now
      for (auto& [task, h] : people_tasks_) {
        if (h.end) continue;
        h.end = clock_.now();
        h.failed = true;
        h.reason = "the text channel closed before the worker reported";
      }
    }
  }
  // each reported end is offered once as an event, even one that is now (a zero duration, or a failure)
  if (announceEnd()) return clock_.now();
  for (const auto& [task, h] : people_tasks_) {
    if (h.end && !h.announced) next = std::min(next, *h.end);
  }
  return next;
}

void TextChannelExecutor::advanceTo(double t) {
  inner().advanceTo(t);
  clock_.set(t);
}

std::function<std::unique_ptr<exec::Executor>(std::unique_ptr<exec::Executor>)> textChannelWrap(const job::Job& job,
                                                                                               HumanChannel channel) {
  return [&job, channel](std::unique_ptr<exec::Executor> inner) -> std::unique_ptr<exec::Executor> {
    if (inner->name() != "nominal") {
      throw std::invalid_argument("--human-in: the text channel works with the nominal executor only");
    }
    auto wrapped = std::make_unique<TextChannelExecutor>(job, std::move(inner), *channel.in, *channel.out);
    wrapped->setInputName(channel.in_name, channel.interactive);
    return wrapped;
  };
}

}  // namespace workcell::report
