#include "workcell/bt/actions/set_blackboard_node.hpp"

namespace workcell::bt {

NodeStatus SetBlackboardNode::syncTick() {
  // output_key names the entry; "{key}" is accepted as well as a bare key
  std::string key;
  std::string value_text;
  for (const PortRemap& p : config().input_ports) {
    if (p.name == "output_key") key = p.value;
    if (p.name == "value") value_text = p.value;
  }
  std::string_view stripped;
  if (isBlackboardPointer(key, &stripped)) key = std::string(stripped);
  if (key.empty()) throw RuntimeError("SetBlackboard '" + name() + "': missing port output_key");

  Blackboard& bb = *config().blackboard;
  if (isBlackboardPointer(value_text, &stripped)) {
    const Blackboard::Entry* src = bb.getEntry(stripped);
    if (src == nullptr || !src->value.has_value()) return NodeStatus::kFailure;
    Blackboard::Entry* dst = bb.getEntry(key);
    if (dst == nullptr) dst = &bb.createEntry(key, src->info);
    if (dst->info.isStronglyTyped() && src->info.isStronglyTyped() && dst->info.type() != src->info.type()) {
      throw RuntimeError("SetBlackboard '" + name() + "': cannot copy " + src->info.typeName() + " into '" + key +
                         "' of type " + dst->info.typeName());
    }
    dst->value = src->value;
    ++dst->sequence;
  } else {
    bb.set<std::string>(key, value_text);
  }
  return NodeStatus::kSuccess;
}

}  // namespace workcell::bt
