#pragma once

#include <map>
#include <memory>
#include <string>

#include "workcell/bt/convert.hpp"

namespace workcell::episode {

/// The output of RoleAllocators: which worker each allocated task goes to. Written "a1=w2;a3=w1".
/// The map is shared: reading the port costs no copy, and the RoleAllocators that write one blackboard
/// entry update one map in place.
struct Allocation {
  using Map = std::map<std::string, std::string>;
  Allocation() : entries(std::make_shared<Map>()) {}
  explicit Allocation(Map map) : entries(std::make_shared<Map>(std::move(map))) {}
  std::shared_ptr<Map> entries;
  /// The worker allocated to task, or "".
  const std::string& workerOf(const std::string& task) const;
  std::string toString() const;
};

}  // namespace workcell::episode

namespace workcell::bt {
template <>
episode::Allocation convertFromString<episode::Allocation>(std::string_view text);
}  // namespace workcell::bt
