#include "workcell/episode/allocation.hpp"

namespace workcell::episode {

const std::string& Allocation::workerOf(const std::string& task) const {
  static const std::string kNone;
  auto it = entries->find(task);
  return it == entries->end() ? kNone : it->second;
}

std::string Allocation::toString() const {
  std::string out;
  for (const auto& [t, w] : *entries) out += (out.empty() ? "" : ";") + t + "=" + w;
  return out;
}

}  // namespace workcell::episode

namespace workcell::bt {
template <>
episode::Allocation convertFromString<episode::Allocation>(std::string_view text) {
  episode::Allocation::Map a;
  if (text.empty()) return episode::Allocation(std::move(a));
  for (std::string_view pair : splitString(text, ';')) {
    const auto eq = pair.find('=');
    if (eq == std::string_view::npos || eq == 0 || eq + 1 == pair.size()) {
      throw RuntimeError("an allocation is written task=worker;task=worker, not '" + std::string(text) + "'");
    }
    a[std::string(pair.substr(0, eq))] = std::string(pair.substr(eq + 1));
  }
  return episode::Allocation(std::move(a));
}
}  // namespace workcell::bt
