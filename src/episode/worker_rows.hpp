#pragma once

#include <algorithm>
#include <cstddef>
#include <map>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "workcell/job/job.hpp"

namespace workcell::episode::detail {

// Reads the job's name-keyed per-worker maps (a task's durations, costs) into rows indexed by worker:
// the map and the names are both in name order, so one merge pass replaces a lookup per entry.
class WorkerRows {
 public:
  explicit WorkerRows(const std::vector<job::Worker>& workers) {
    by_name_.reserve(workers.size());
    for (std::size_t i = 0; i < workers.size(); ++i) by_name_.emplace_back(workers[i].name, i);
    // stable, so that a repeated name resolves to its first worker, as job::Job::findWorker does
    std::stable_sort(by_name_.begin(), by_name_.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
  }

  // row[i] = values[worker i's name] for each name the map holds; names of no worker are skipped
  template <typename T>
  void fill(const std::map<std::string, T>& values, T* row) const {
    std::size_t p = 0;
    for (const auto& [name, value] : values) {
      int order = 1;
      // one comparison per step: a map that names every worker takes one per entry
      while (p < by_name_.size() && (order = by_name_[p].first.compare(name)) < 0) ++p;
      if (p == by_name_.size()) return;
      if (order == 0) row[by_name_[p++].second] = value;
    }
  }

 private:
  std::vector<std::pair<std::string_view, std::size_t>> by_name_;
};

}  // namespace workcell::episode::detail
