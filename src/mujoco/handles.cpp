#include "workcell/mujoco/handles.hpp"

#include "workcell/mujoco/messages.hpp"

#include <string>
#include <vector>

namespace workcell::mujoco {
namespace {

// the reason MuJoCo gives for a failed allocation is a warning raised just before it returns null
std::string joined(const std::vector<std::string>& lines) {
  std::string out;
  for (const auto& l : lines) out += (out.empty() ? "" : "; ") + l;
  return out.empty() ? "no reason given" : out;
}

}  // namespace

DataPtr makeData(const mjModel* m) {
  if (m == nullptr) throw Error("makeData: the model is null");
  std::vector<std::string> warnings;
  DataPtr d;
  {
    const MessageScope scope;
    d.reset(mj_makeData(m));
    warnings = scope.warnings();
  }
  if (!d) {
    throw Error("mj_makeData could not allocate the data (nconmax = " + std::to_string(m->nconmax) +
                ", njmax = " + std::to_string(m->njmax) + ", nstack = " + std::to_string(m->nstack) +
                "): " + joined(warnings));
  }
  // a successful allocation's warnings belong to the caller's scope
  for (const auto& w : warnings) reportWarning(w);
  return d;
}

ModelPtr copyModel(const mjModel* m) {
  if (m == nullptr) throw Error("copyModel: the model is null");
  installMessageHandlers();
  ModelPtr copy(mj_copyModel(nullptr, m));
  if (!copy) throw Error("mj_copyModel could not allocate the copy");
  return copy;
}

}  // namespace workcell::mujoco
