#include "workcell/episode/task_action.hpp"

#include "workcell/bt/errors.hpp"
#include "workcell/episode/allocation.hpp"

namespace workcell::episode {

using bt::NodeStatus;

TaskAction::TaskAction(std::string name, bt::NodeConfig config, EpisodeContext* context, job::WorkerKind kind)
    : StatefulActionNode(std::move(name), std::move(config)), ctx_(context), kind_(kind) {}

bt::PortsList TaskAction::providedPorts() {
  return {bt::InputPort<std::string>("task", "the task to run"),
          bt::InputPort<Allocation>("allocation", "{@allocation}", "the RoleAllocator's output")};
}

NodeStatus TaskAction::onStart() {
  if (ctx_ == nullptr) throw bt::LogicError("'" + name() + "' has no episode to run in");
  auto task = getInput<std::string>("task");
  auto allocation = getInput<Allocation>("allocation");
  if (!task) throw bt::RuntimeError(task.error());
  if (!allocation) throw bt::RuntimeError(allocation.error());
  task_ = *task;
  worker_ = allocation->workerOf(task_);
  const int index = ctx_->workerIndex(worker_);
  const job::Worker* worker = index < 0 ? nullptr : &ctx_->job().workers[static_cast<std::size_t>(index)];
  auto refuse = [&](const std::string& reason) {
    ctx_->events().add(ctx_->now(), exec::TaskFailed{task_, worker_, std::nullopt, reason});
    ctx_->addFailure(FailureKind::kStart, "task '" + task_ + "': " + reason, task_, worker_);
    return NodeStatus::kFailure;
  };
  if (worker == nullptr) return refuse("the task is not allocated to any worker");
  if (worker->kind != kind_) {
    return refuse(std::string("'") + registrationName() + "' cannot run on " + std::string(job::toString(worker->kind)) +
                  " worker '" + worker_ + "'");
  }
  if (kind_ == job::WorkerKind::kHuman) {
    // what the person is told; the channel that carries it to a person comes with the human proxy
    const job::Task* t = ctx_->findTask(task_);
    ctx_->events().add(ctx_->now(), exec::Message{worker_, task_,
                                                 t != nullptr && !t->description.empty() ? t->description
                                                                                         : "please do task " + task_});
  }
  if (auto error = ctx_->startTask(task_, worker_, name())) return refuse(*error);
  return onRunning();
}

NodeStatus TaskAction::onRunning() {
  const exec::TaskProgress p = ctx_->executor().progress(task_);
  if (p.state == exec::TaskState::kRunning) return NodeStatus::kRunning;
  return finish(p);
}

NodeStatus TaskAction::finish(const exec::TaskProgress& p) {
  ctx_->endTask(task_, p);
  return p.state == exec::TaskState::kSucceeded ? NodeStatus::kSuccess : NodeStatus::kFailure;
}

void TaskAction::onHalted() {
  ctx_->executor().halt(task_);
  exec::TaskProgress p = ctx_->executor().progress(task_);
  p.state = exec::TaskState::kFailed;
  p.reason = "halted";
  ctx_->endTask(task_, p);
}

}  // namespace workcell::episode
