#include "workcell/episode/timeline.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <string_view>

namespace workcell::episode {

namespace {

constexpr double kForever = std::numeric_limits<double>::infinity();

// the type of an event line without parsing it: lines start {"t":...,"type":"...", and an episode
// writes many lines the timeline has no use for
std::string_view typeOf(std::string_view line) {
  constexpr std::string_view kKey = "\"type\":\"";
  const auto at = line.find(kKey);
  if (at == std::string_view::npos) return {};
  const auto begin = at + kKey.size();
  const auto end = line.find('"', begin);
  return end == std::string_view::npos ? std::string_view() : line.substr(begin, end - begin);
}

// a stretch seen in the log, not yet cut to the tasks it overlaps
struct Open {
  IntervalKind kind = IntervalKind::kSlowdown;
  double start = 0;
  double speed = 1;
  std::string task;
  std::string zone;
};

}  // namespace

std::string_view toString(IntervalKind kind) {
  switch (kind) {
    case IntervalKind::kSlowdown:
      return "slowdown";
    case IntervalKind::kStop:
      return "stop";
    case IntervalKind::kZoneWait:
      return "zone_wait";
    case IntervalKind::kWorkerWait:
      return "worker_wait";
  }
  return "slowdown";
}

std::vector<TaskInterval> taskIntervals(const EventLog& events, const std::vector<TaskRecord>& tasks) {
  std::map<std::string, std::vector<const TaskRecord*>> by_worker;
  std::map<std::string, const TaskRecord*> by_task;
  for (const auto& r : tasks) {
    by_worker[r.worker].push_back(&r);
    by_task[r.task] = &r;
  }
  std::vector<TaskInterval> out;

  // a speed stretch may outlast a task (the arm's monitor keeps its state between tasks), so it is
  // cut to every task of its worker it overlaps; time between tasks is nobody's
  auto closeSpeed = [&](const std::string& worker, const Open& o, double end) {
    auto it = by_worker.find(worker);
    if (it == by_worker.end()) return;
    for (const TaskRecord* r : it->second) {
      const double from = std::max(o.start, r->start);
      const double to = std::min(end, r->end);
      if (to > from) out.push_back({o.kind, worker, r->task, from, to, o.speed, {}});
    }
  };
  // a zone wait belongs to the task it was logged with; it ends at the task's end if the zone never came
  auto closeZone = [&](const std::string& worker, const Open& o, double end) {
    auto it = by_task.find(o.task);
    if (it == by_task.end()) return;
    const double to = std::min(end, it->second->end);
    if (to > o.start) out.push_back({IntervalKind::kZoneWait, worker, o.task, o.start, to, 1.0, o.zone});
  };

  std::map<std::string, Open> speed_of;         // by worker
  std::map<std::string, Open> zone_of;          // by worker
  std::map<std::string, double> waiting_since;  // by task
  for (const auto& line : events.lines()) {
    const std::string_view type = typeOf(line);
    const bool speed_event = type == "slowdown" || type == "stop" || type == "resume";
    const bool zone_event = type == "wait_zone" || type == "enter_zone";
    if (!speed_event && !zone_event && type != "allocate") continue;
    const auto e = nlohmann::json::parse(line);
    const double t = e.value("t", 0.0);
    if (type == "allocate") {
      for (const auto& task : e.value("waiting", nlohmann::json::array())) {
        waiting_since.try_emplace(task.get<std::string>(), t);
      }
      continue;
    }
    const std::string worker = e.value("worker", "");
    if (zone_event) {
      auto open = zone_of.find(worker);
      if (type == "enter_zone") {
        if (open != zone_of.end()) {
          closeZone(worker, open->second, t);
          zone_of.erase(open);
        }
      } else if (open == zone_of.end()) {
        zone_of[worker] = Open{IntervalKind::kZoneWait, t, 1.0, e.value("task", ""), e.value("zone", "")};
      }
      continue;
    }
    const double speed = e.value("speed", 1.0);
    auto open = speed_of.find(worker);
    const IntervalKind kind = type == "stop" ? IntervalKind::kStop : IntervalKind::kSlowdown;
    if (open != speed_of.end() && (type == "resume" || open->second.kind != kind)) {
      closeSpeed(worker, open->second, t);
      speed_of.erase(open);
      open = speed_of.end();
    }
    if (type == "resume") continue;
    if (open == speed_of.end()) {
      speed_of[worker] = Open{kind, t, speed, e.value("task", ""), {}};
    } else {
      open->second.speed = std::min(open->second.speed, speed);
    }
  }
  // what the log left open ends with the tasks
  for (const auto& [worker, o] : speed_of) closeSpeed(worker, o, kForever);
  for (const auto& [worker, o] : zone_of) closeZone(worker, o, kForever);
  for (const auto& r : tasks) {
    auto since = waiting_since.find(r.task);
    if (since != waiting_since.end() && r.start > since->second) {
      out.push_back({IntervalKind::kWorkerWait, r.worker, r.task, since->second, r.start, 1.0, {}});
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const TaskInterval& a, const TaskInterval& b) { return a.start < b.start; });
  return out;
}

}  // namespace workcell::episode
