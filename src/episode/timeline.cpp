#include "workcell/episode/timeline.hpp"

#include <algorithm>
#include <limits>
#include <map>

namespace workcell::episode {

namespace {

constexpr double kForever = std::numeric_limits<double>::infinity();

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

std::vector<TaskInterval> taskIntervals(const exec::EventLog& events, const std::vector<TaskRecord>& tasks) {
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
  for (const exec::Event& event : events) {
    const double t = event.t;
    if (const auto* a = exec::as<exec::Allocated>(event)) {
      for (const auto& task : a->waiting) waiting_since.try_emplace(task, t);
      continue;
    }
    if (const auto* z = exec::as<exec::ZoneChanged>(event)) {
      if (z->kind == exec::ZoneChanged::Kind::kLeave) continue;
      auto open = zone_of.find(z->worker);
      if (z->kind == exec::ZoneChanged::Kind::kEnter) {
        if (open != zone_of.end()) {
          closeZone(z->worker, open->second, t);
          zone_of.erase(open);
        }
      } else if (open == zone_of.end()) {
        zone_of[z->worker] = Open{IntervalKind::kZoneWait, t, 1.0, z->task, z->zone};
      }
      continue;
    }
    const auto* s = exec::as<exec::SpeedChanged>(event);
    if (s == nullptr) continue;
    using Kind = exec::SpeedChanged::Kind;
    auto open = speed_of.find(s->worker);
    const IntervalKind kind = s->kind == Kind::kStop ? IntervalKind::kStop : IntervalKind::kSlowdown;
    if (open != speed_of.end() && (s->kind == Kind::kResume || open->second.kind != kind)) {
      closeSpeed(s->worker, open->second, t);
      speed_of.erase(open);
      open = speed_of.end();
    }
    if (s->kind == Kind::kResume) continue;
    if (open == speed_of.end()) {
      speed_of[s->worker] = Open{kind, t, s->speed, s->task, {}};
    } else {
      open->second.speed = std::min(open->second.speed, s->speed);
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
