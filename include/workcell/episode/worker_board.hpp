#pragma once

#include <string>
#include <unordered_map>
#include <vector>

#include "workcell/bt/blackboard.hpp"
#include "workcell/job/job.hpp"

namespace workcell::episode {

/// Who is busy with what: the one owner of a worker's busy state in an episode. It mirrors each worker's
/// state into the tree's root blackboard entry busy_<worker>, and is the only writer of those entries.
class WorkerBoard {
 public:
  explicit WorkerBoard(const job::Job& job);
  /// The blackboard that shows the busy_<worker> entries (the tree's root); all workers start free.
  void attach(bt::Blackboard::Ptr root);
  /// The blackboard key of a worker's busy flag.
  static std::string busyKey(const std::string& worker) { return "busy_" + worker; }
  /// The index of a worker in job order, or -1.
  int indexOf(const std::string& worker) const;
  /// True while worker i (job order) runs a task.
  bool isBusy(std::size_t i) const { return !current_[i].empty(); }
  bool isBusy(const std::string& worker) const;
  /// The task worker i runs ("" when free).
  const std::string& currentTask(std::size_t i) const { return current_[i]; }
  const std::string& currentTask(const std::string& worker) const;
  /// Marks worker i busy with task.
  void occupy(std::size_t i, const std::string& task);
  /// Marks worker i free.
  void release(std::size_t i);
  /// The busy workers' indices, in no particular order: what changes, without a scan of every worker.
  const std::vector<std::size_t>& busyWorkers() const { return busy_; }

 private:
  void mirror(std::size_t i);
  std::vector<std::string> keys_;
  std::vector<std::string> current_;
  // busy_[slot_[i]] == i while worker i is busy, so occupy and release stay constant time
  std::vector<std::size_t> busy_;
  std::vector<std::size_t> slot_;
  std::unordered_map<std::string, int> index_;
  bt::Blackboard::Ptr root_;
};

}  // namespace workcell::episode
