#pragma once

#include <map>
#include <string>

#include "workcell/bt/convert.hpp"

namespace workcell::episode {

/// The output of RoleAllocators: which worker each allocated task goes to. Written "a1=w2;a3=w1".
struct Allocation {
  std::map<std::string, std::string> worker_of;
  /// The worker allocated to task, or "".
  const std::string& workerOf(const std::string& task) const;
  std::string toString() const;
};

}  // namespace workcell::episode

namespace workcell::bt {
template <>
episode::Allocation convertFromString<episode::Allocation>(std::string_view text);
}  // namespace workcell::bt
