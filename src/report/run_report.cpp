#include "workcell/report/run_report.hpp"

#include <algorithm>
#include <array>
#include <cstdio>
#include <sstream>
#include <utility>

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

// the report's value for an episode's: the one paired with it in `table`, else `fallback`
template <typename From, typename To, std::size_t N>
To lookup(const std::array<std::pair<From, To>, N>& table, From value, To fallback) {
  const auto it = std::find_if(table.begin(), table.end(), [value](const auto& entry) { return entry.first == value; });
  return it != table.end() ? it->second : fallback;
}

// succeeded is never asked for: a bar's failure is read only when it failed
BarFailure barFailure(episode::TaskOutcome outcome) {
  using episode::TaskOutcome;
  constexpr std::array<std::pair<TaskOutcome, BarFailure>, 2> kTable = {{
      {TaskOutcome::kHalted, BarFailure::kHalted},
      {TaskOutcome::kTimedOut, BarFailure::kTimedOut},
  }};
  return lookup(kTable, outcome, BarFailure::kFailed);
}

MarkKind markKind(episode::IntervalKind kind) {
  using episode::IntervalKind;
  constexpr std::array<std::pair<IntervalKind, MarkKind>, 4> kTable = {{
      {IntervalKind::kSlowdown, MarkKind::kSlowdown},
      {IntervalKind::kStop, MarkKind::kStop},
      {IntervalKind::kZoneWait, MarkKind::kZoneWait},
      {IntervalKind::kWorkerWait, MarkKind::kWorkerWait},
  }};
  return lookup(kTable, kind, MarkKind::kSlowdown);
}

// the items as a JSON array, each written by `write`
template <typename Item, typename Write>
Json arrayOf(const std::vector<Item>& items, Write write) {
  Json out = Json::array();
  for (const auto& item : items) out.push_back(write(item));
  return out;
}

Json failureJson(const episode::Failure& f) {
  Json o = {{"t", f.t}, {"kind", std::string(episode::toString(f.kind))}, {"message", f.message}};
  if (!f.task.empty()) o["task"] = f.task;
  if (!f.worker.empty()) o["worker"] = f.worker;
  return o;
}

Json taskJson(const episode::TaskRecord& t) {
  Json o = {{"task", t.task},
            {"worker", t.worker},
            {"group", t.group},
            {"start", t.start},
            {"end", t.end},
            {"estimated_duration", t.estimated},
            {"measured_duration", t.measured}};
  if (t.failed) o["failed"] = t.reason;
  return o;
}

Json workerJson(const episode::WorkerSummary& w) {
  return {{"worker", w.worker}, {"kind", std::string(job::toString(w.kind))}, {"busy", w.busy}, {"idle", w.idle}};
}

Json groupJson(const episode::GroupRecord& g) { return {{"group", g.name}, {"start", g.start}, {"end", g.end}}; }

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
  s["failures"] = arrayOf(r.failures, failureJson);
  s["makespan"] = r.makespan;
  s["tasks"] = arrayOf(r.tasks, taskJson);
  s["workers"] = arrayOf(r.workers, workerJson);
  s["groups"] = arrayOf(r.groups, groupJson);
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
  out << r.job << ": " << (r.success ? "success" : "FAILURE") << ", makespan " << fixed(r.makespan, 1) << " s (policy "
      << r.policy << ", solver " << r.solver << ", " << r.executor << " executor, seed " << r.seed << ")\n";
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
  out << first.job << ": " << results.size() << " policies, " << first.executor << " executor, solver " << first.solver
      << ", seed " << first.seed << "\n";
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
