#include "workcell/report/event_json.hpp"

#include "workcell/report/json_writer.hpp"

namespace workcell::report {

namespace {

// the fields of each kind of event, after "t" and "type"; the order is part of the format
struct Fields {
  JsonWriter& w;

  void field(std::string_view key, const auto& value) {
    w.key(key);
    w.value(value);
  }
  // a task is left out of the executors' events when there was none
  void taskIfAny(const std::string& task) {
    if (!task.empty()) field("task", task);
  }

  void operator()(const exec::EpisodeStarted& e) {
    field("job", e.job);
    field("policy", e.policy);
    field("executor", e.executor);
    field("solver", e.solver);
    field("seed", e.seed);
  }
  void operator()(const exec::EpisodeEnded& e) {
    field("status", e.success ? "success" : "failure");
    field("makespan", e.makespan);
    if (!e.success) field("reason", e.reason);
  }
  void operator()(const exec::TaskStarted& e) {
    field("task", e.task);
    field("worker", e.worker);
    field("estimated", e.estimated);
    field("node", e.node);
  }
  void operator()(const exec::TaskFinished& e) {
    field("task", e.task);
    field("worker", e.worker);
    field("measured", e.measured);
  }
  void operator()(const exec::TaskFailed& e) {
    field("task", e.task);
    field("worker", e.worker);
    if (e.measured) field("measured", *e.measured);
    field("reason", e.reason);
  }
  void operator()(const exec::Message& e) {
    field("worker", e.worker);
    field("task", e.task);
    field("text", e.text);
  }
  void operator()(const exec::GroupStarted& e) {
    field("allocator", e.allocator);
    field("tasks", e.tasks);
  }
  void operator()(const exec::GroupEnded& e) { field("allocator", e.allocator); }
  void operator()(const exec::AllocatorFailed& e) {
    field("allocator", e.allocator);
    field("reason", e.reason);
  }
  void operator()(const exec::Allocated& e) {
    field("allocator", e.allocator);
    field("status", e.status);
    if (e.status == "infeasible") {
      field("reason", e.reason);
      return;
    }
    w.key("pairs");
    w.beginArray();
    for (const auto& p : e.pairs) {
      w.beginObject();
      field("task", p.task);
      field("worker", p.worker);
      field("c", p.c);
      field("g", p.g);
      field("busy", p.busy);
      w.endObject();
    }
    w.endArray();
    field("waiting", e.waiting);
    field("unassigned", e.unassigned);
    w.key("availability");
    w.beginObject();
    for (const auto& [worker, g] : e.availability) field(worker, g);
    w.endObject();
    field("objective", e.objective);
  }
  void operator()(const exec::MujocoWarning& e) { field("text", e.text); }
  void operator()(const exec::SpeedChanged& e) {
    field("worker", e.worker);
    taskIfAny(e.task);
    field("speed", e.speed);
    field("separation", e.separation);
    // the closest pair of geoms: the person's and the robot's
    field("human_geom", e.human_geom);
    field("robot_geom", e.robot_geom);
  }
  void operator()(const exec::ZoneChanged& e) {
    field("worker", e.worker);
    taskIfAny(e.task);
    field("zone", e.zone);
    if (e.kind == exec::ZoneChanged::Kind::kWait) field("holder", e.holder);
    if (e.kind == exec::ZoneChanged::Kind::kEnter) field("waited", e.waited);
  }
  void operator()(const exec::SteppedBack& e) {
    field("worker", e.worker);
    taskIfAny(e.task);
  }
};

}  // namespace

std::string eventJson(const exec::Event& event) {
  JsonWriter w;
  w.reserve(256);
  w.beginObject();
  w.key("t");
  w.value(event.t);
  w.key("type");
  w.value(exec::typeName(event));
  std::visit(Fields{w}, event.what);
  w.endObject();
  return std::move(w).take();
}

void writeEventsJsonl(const exec::EventLog& log, std::ostream& out) {
  for (const auto& e : log) out << eventJson(e) << '\n';
}

}  // namespace workcell::report
