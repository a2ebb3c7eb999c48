#pragma once

#include <string>

#include "workcell/bt/factory.hpp"
#include "workcell/bt/tree.hpp"
#include "workcell/bt/tree_document.hpp"

namespace workcell::bt {

/// Writes a document back as BehaviorTree.CPP v4 XML with a TreeNodesModel of every node type its trees use
/// (built-in types included when include_builtin), so that Groot2 can open it.
std::string writeDocumentXml(const TreeDocument& document, const Factory& factory, bool include_builtin = false);

/// Writes an instantiated tree as BehaviorTree.CPP's WriteTreeToXML does: one BehaviorTree per subtree
/// instance, with _uid and _fullpath metadata when add_metadata (the form embedded in .btlog files).
std::string writeTreeXml(const Tree& tree, bool add_metadata, bool include_builtin);

}  // namespace workcell::bt
