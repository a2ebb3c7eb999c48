#include "workcell/episode/worker_board.hpp"

namespace workcell::episode {

WorkerBoard::WorkerBoard(const job::Job& job) {
  for (std::size_t i = 0; i < job.workers.size(); ++i) {
    keys_.push_back(busyKey(job.workers[i].name));
    index_[job.workers[i].name] = static_cast<int>(i);
  }
  current_.resize(job.workers.size());
  slot_.resize(job.workers.size());
}

void WorkerBoard::attach(bt::Blackboard::Ptr root) {
  root_ = std::move(root);
  for (std::size_t i = 0; i < keys_.size(); ++i) mirror(i);
}

int WorkerBoard::indexOf(const std::string& worker) const {
  auto it = index_.find(worker);
  return it == index_.end() ? -1 : it->second;
}

bool WorkerBoard::isBusy(const std::string& worker) const {
  const int i = indexOf(worker);
  return i >= 0 && isBusy(static_cast<std::size_t>(i));
}

const std::string& WorkerBoard::currentTask(const std::string& worker) const {
  static const std::string kNone;
  const int i = indexOf(worker);
  return i < 0 ? kNone : current_[static_cast<std::size_t>(i)];
}

void WorkerBoard::occupy(std::size_t i, const std::string& task) {
  // busy means "has a task name": an empty one frees the worker
  if (task.empty()) return release(i);
  if (current_[i].empty()) {
    slot_[i] = busy_.size();
    busy_.push_back(i);
  }
  current_[i] = task;
  mirror(i);
}

void WorkerBoard::release(std::size_t i) {
  if (!current_[i].empty()) {
    // the last busy worker takes the freed slot
    const std::size_t last = busy_.back();
    busy_[slot_[i]] = last;
    slot_[last] = slot_[i];
    busy_.pop_back();
  }
  current_[i].clear();
  mirror(i);
}

void WorkerBoard::mirror(std::size_t i) {
  if (root_) root_->set<bool>(keys_[i], !current_[i].empty());
}

}  // namespace workcell::episode
