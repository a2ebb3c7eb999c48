#pragma once

#include <string>

#include "workcell/bt/ports.hpp"
#include "workcell/bt/status.hpp"

namespace workcell::bt {

/// What the factory knows of a node type: kind, ports, and how many children it takes.
struct NodeManifest {
  NodeType type = NodeType::kAction;
  std::string id;
  PortsList ports;
  std::string description;
  int min_children = 0;   // controls 1, decorators 1, leaves 0
  int max_children = 0;   // -1 = unbounded
  bool builtin = false;   // shipped with the engine (BehaviorTree.CPP's own nodes)
  bool model_only = false;  // declared in TreeNodesModel but not implemented here
};

}  // namespace workcell::bt
