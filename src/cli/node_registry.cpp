#include "node_registry.hpp"

#include "workcell/episode/nodes.hpp"

namespace workcell::cli {

bt::Factory makeFactory() {
  bt::Factory factory;
  episode::registerWorkcellNodes(factory, nullptr);
  return factory;
}

}  // namespace workcell::cli
