#include "workcell/report/run_report.hpp"

#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "workcell/episode/timeline.hpp"
#include "workcell/report/event_json.hpp"
#include "workcell/version.hpp"

namespace workcell::report {

using Json = nlohmann::ordered_json;

namespace {

std::string fixed(double v, int decimals) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

BarFailure barFailure(episode::TaskOutcome outcome) {
  switch (outcome) {
    case episode::TaskOutcome::kHalted:
      return BarFailure::kHalted;
    case episode::TaskOutcome::kTimedOut:
      return BarFailure::kTimedOut;
    case episode::TaskOutcome::kSucceeded:
    case episode::TaskOutcome::kFailed:
      break;
  }
  return BarFailure::kFailed;
}

MarkKind markKind(episode::IntervalKind kind) {
  switch (kind) {
    case episode::IntervalKind::kSlowdown:
      return MarkKind::kSlowdown;
    case episode::IntervalKind::kStop:
      return MarkKind::kStop;
    case episode::IntervalKind::kZoneWait:
      return MarkKind::kZoneWait;
    case episode::IntervalKind::kWorkerWait:
      return MarkKind::kWorkerWait;
  }
  return MarkKind::kSlowdown;
}

// the executor's figures as fields of summary.json
class JsonFigureWriter final : public exec::FigureWriter {
 public:
  explicit JsonFigureWriter(Json& root) : open_{&root} {}
  void number(std::string_view key, double value) override { put(key, value); }
  void integer(std::string_view key, long long value) override { put(key, value); }
  void text(std::string_view key, std::string_view value) override { put(key, std::string(value)); }
  void flag(std::string_view key, bool value) override { put(key, value); }
  void numbers(std::string_view key, const std::vector<double>& values) override { put(key, values); }
  void beginList(std::string_view key) override { open_.push_back(&(slot(key) = Json::array())); }
  void beginRecord(std::string_view key) override { open_.push_back(&(slot(key) = Json::object())); }
  void end() override { open_.pop_back(); }

 private:
  // where the next value goes: a new element of the open list, or the key of the open record
  Json& slot(std::string_view key) {
    Json& top = *open_.back();
    if (top.is_array()) return top.emplace_back();
    return top[std::string(key)];
  }
  template <typename T>
  void put(std::string_view key, const T& value) {
    slot(key) = value;
  }
  std::vector<Json*> open_;
};

}  // namespace

std::string summaryJson(const episode::RunResult& r) {
  Json s;
  s["schema_version"] = kSchemaVersion;
  s["workcell_version"] = kVersion;
  s["job"] = r.job;
  s["policy"] = r.policy;
  s["executor"] = r.executor;
  s["solver"] = r.solver;
  s["seed"] = r.seed;
  s["status"] = r.success ? "success" : "failure";
  if (!r.success) s["failure"] = r.failure();
  auto failures = Json::array();
  for (const auto& f : r.failures) {
    Json o;
    o["t"] = f.t;
    o["kind"] = f.kind;
    o["message"] = f.message;
    if (!f.task.empty()) o["task"] = f.task;
    if (!f.worker.empty()) o["worker"] = f.worker;
    failures.push_back(o);
  }
  s["failures"] = failures;
  s["makespan"] = r.makespan;
  auto tasks = Json::array();
  for (const auto& t : r.tasks) {
    Json o;
    o["task"] = t.task;
    o["worker"] = t.worker;
    o["group"] = t.group;
    o["start"] = t.start;
    o["end"] = t.end;
    o["estimated_duration"] = t.estimated;
    o["measured_duration"] = t.measured;
    if (t.failed) o["failed"] = t.reason;
    tasks.push_back(o);
  }
  s["tasks"] = tasks;
  auto workers = Json::array();
  for (const auto& w : r.workers) {
    Json o;
    o["worker"] = w.worker;
    o["kind"] = std::string(job::toString(w.kind));
    o["busy"] = w.busy;
    o["idle"] = w.idle;
    workers.push_back(o);
  }
  s["workers"] = workers;
  auto groups = Json::array();
  for (const auto& g : r.groups) {
    Json o;
    o["group"] = g.name;
    o["start"] = g.start;
    o["end"] = g.end;
    groups.push_back(o);
  }
  s["groups"] = groups;
  s["solves"] = r.solves;
  s["solve_time_ms"] = r.solve_time_ms;
  // what the executor measured
  const auto& f = r.figures;
  if (f.extension) {
    JsonFigureWriter writer(s);
    f.extension->write(writer);
  }
  if (!f.fault.empty()) s["fault"] = f.fault;
  return s.dump(2) + "\n";
}

std::string eventsJsonl(const episode::RunResult& r) {
  std::string out;
  for (const auto& e : r.events) {
    out += eventJson(e);
    out += '\n';
  }
  return out;
}

GanttPanel ganttPanel(const episode::RunResult& r, const std::string& title) {
  GanttPanel p;
  p.title = title;
  p.makespan = r.makespan;
  for (const auto& w : r.workers) p.workers.push_back(w.worker);
  for (const auto& t : r.tasks) {
    GanttBar bar{t.worker, t.task, t.start, t.end, t.failed};
    bar.failure = barFailure(t.outcome);
    // an estimate of 0 is none: the executor had nothing to plan the task with
    if (t.estimated > 0) bar.estimate = t.estimated;
    p.bars.push_back(std::move(bar));
  }
  for (const auto& g : r.groups) p.group_starts.push_back(g.start);
  for (const auto& i : episode::taskIntervals(r.events, r.tasks)) {
    p.marks.push_back({markKind(i.kind), i.worker, i.task, i.start, i.end, i.speed, i.zone});
  }
  return p;
}

void writeRunOutputs(const episode::RunResult& r, const OutputFolder& out) {
  out.write("events.jsonl", eventsJsonl(r));
  out.write("summary.json", summaryJson(r));
  out.write("gantt.svg", ganttSvg({ganttPanel(r, "job " + r.job + ", policy " + r.policy)}));
}

void printRun(std::ostream& out, const episode::RunResult& r) {
  out << r.job << ": " << (r.success ? "success" : "FAILURE") << ", makespan " << fixed(r.makespan, 1)
      << " s (policy " << r.policy << ", solver " << r.solver << ", " << r.executor << " executor, seed " << r.seed
      << ")\n";
  if (!r.success) out << "  failure: " << r.failure() << "\n";
  out << "  task           worker     start      end\n";
  for (const auto& t : r.tasks) {
    char line[256];
    std::snprintf(line, sizeof line, "  %-14s %-8s %7.1f  %7.1f%s\n", t.task.c_str(), t.worker.c_str(), t.start, t.end,
                  t.failed ? "  (failed)" : "");
    out << line;
  }
  out << "  " << r.solves << " allocation solves in " << fixed(r.solve_time_ms, 3) << " ms\n";
  if (r.figures.extension) {
    for (const auto& line : r.figures.extension->summaryLines()) out << "  " << line << "\n";
  }
  for (const auto& note : r.notes) out << note << "\n";
}

std::string compareCsv(const std::vector<episode::RunResult>& results) {
  std::ostringstream csv;
  csv << "job,policy,seed,executor,solver,status,makespan,solves";
  if (!results.empty()) {
    for (const auto& w : results.front().workers) csv << ",idle_" << w.worker;
  }
  csv << "\n";
  for (const auto& r : results) {
    csv << r.job << "," << r.policy << "," << r.seed << "," << r.executor << "," << r.solver << ","
        << (r.success ? "success" : "failure") << "," << r.makespan << "," << r.solves;
    for (const auto& w : r.workers) csv << "," << w.idle;
    csv << "\n";
  }
  return csv.str();
}

void printCompare(std::ostream& out, const std::vector<episode::RunResult>& results) {
  if (results.empty()) return;
  const auto& first = results.front();
  out << first.job << ": " << results.size() << " policies, " << first.executor << " executor, solver "
      << first.solver << ", seed " << first.seed << "\n";
  out << "  policy      status   makespan  solves";
  for (const auto& w : first.workers) out << "  idle " << w.worker;
  out << "\n";
  for (const auto& r : results) {
    char line[128];
    std::snprintf(line, sizeof line, "  %-10s  %-7s  %8.1f  %6d", r.policy.c_str(), r.success ? "success" : "FAILURE",
                  r.makespan, r.solves);
    out << line;
    for (const auto& w : r.workers) {
      std::snprintf(line, sizeof line, "  %7.1f", w.idle);
      out << line;
    }
    out << "\n";
  }
}

void writeCompareOutputs(const std::vector<episode::RunResult>& results, const OutputFolder& out) {
  out.write("compare.csv", compareCsv(results));
  std::vector<GanttPanel> panels;
  for (const auto& r : results) panels.push_back(ganttPanel(r, "policy: " + r.policy));
  out.write("gantt.svg", ganttSvg(panels));
  for (const auto& r : results) out.write("summary-" + r.policy + ".json", summaryJson(r));
}

}  // namespace workcell::report
