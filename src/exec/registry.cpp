#include "workcell/exec/registry.hpp"

#include <algorithm>
#include <stdexcept>

namespace workcell::exec {

void ExecutorRegistry::add(const std::string& name, Factory factory, Suits suits) {
  for (auto& e : entries_) {
    if (e.name == name) {
      e = {name, std::move(factory), std::move(suits)};
      return;
    }
  }
  entries_.push_back({name, std::move(factory), std::move(suits)});
}

bool ExecutorRegistry::has(const std::string& name) const {
  return std::any_of(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.name == name; });
}

std::vector<std::string> ExecutorRegistry::names() const {
  std::vector<std::string> out;
  for (const auto& e : entries_) out.push_back(e.name);
  return out;
}

std::string ExecutorRegistry::namesText() const {
  std::string known;
  for (const auto& e : entries_) known += (known.empty() ? "" : ", ") + e.name;
  return known;
}

std::string ExecutorRegistry::resolve(const std::string& name, const job::Job& job) const {
  if (name != "auto") return name;
  for (const auto& e : entries_) {
    if (e.suits && e.suits(job)) return e.name;
  }
  return entries_.empty() ? name : entries_.front().name;
}

std::unique_ptr<Executor> ExecutorRegistry::make(const std::string& name, const ExecutorRequest& request) const {
  for (const auto& e : entries_) {
    if (e.name == name) return e.factory(request);
  }
  throw std::invalid_argument("--executor: '" + name + "' is not available in this build; expected one of: " +
                              namesText());
}

std::unique_ptr<EpisodeObserver> ExecutorRegistry::makeRecorder(Executor& executor, const RecorderSpec& spec) const {
  if (!recorder_) throw std::invalid_argument("--render: this build of workcell has no renderer");
  return recorder_(executor, spec);
}

}  // namespace workcell::exec
