#pragma once

#include "workcell/bt/factory.hpp"

namespace workcell::cli {

/// A factory with the built-in node types and workcell's own, for loading and checking trees.
bt::Factory makeFactory();

}  // namespace workcell::cli
