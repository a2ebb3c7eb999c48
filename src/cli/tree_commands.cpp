#include "tree_commands.hpp"

#include "guard.hpp"

#include <iostream>

#include "node_registry.hpp"
#include "workcell/bt/errors.hpp"
#include "workcell/bt/factory.hpp"
#include "workcell/bt/xml_writer.hpp"
#include "workcell/episode/run.hpp"

namespace workcell::cli {

namespace {

// checks every BehaviorTree of the file, not only the main one, so that no broken definition hides
int checkTree(const std::string& file) {
  const bt::Factory factory = makeFactory();
  bt::TreeDocument doc = bt::parseTreeFile(file);
  bt::TreeOptions options;
  options.allow_model_only = true;
  // every tree is built, within a bound on the nodes of all of them together
  factory.checkDocument(doc, options);
  episode::checkRoleAllocators(doc);
  std::cout << file << ": ok (BTCPP_format 4";
  if (!doc.main_tree.empty()) std::cout << ", main tree '" << doc.main_tree << "'";
  std::cout << ", " << doc.trees.size() << (doc.trees.size() == 1 ? " tree" : " trees") << ")\n";
  for (const auto& def : doc.trees) {
    std::cout << "  BehaviorTree " << def.id << ": " << bt::countElements(def.root) << " nodes\n";
  }
  if (!doc.main_tree.empty()) {
    const bt::Tree tree = factory.createTree(doc, {}, nullptr, options);
    std::cout << "  instantiated '" << doc.main_tree << "': " << tree.nodeCount() << " nodes in "
              << tree.subtrees().size() << (tree.subtrees().size() == 1 ? " tree instance" : " tree instances")
              << "\n";
  }
  std::size_t declared = 0;
  for (const auto& m : doc.models) declared += factory.manifest(m.id) == nullptr ? 1 : 0;
  if (declared > 0) std::cout << "  " << declared << " node types known only from TreeNodesModel\n";
  return 0;
}

int exportTree(const std::string& file, bool builtin) {
  const bt::Factory factory = makeFactory();
  bt::TreeDocument doc = bt::parseTreeFile(file);
  bt::TreeOptions options;
  options.allow_model_only = true;
  // every tree is built, within a bound on the nodes of all of them together
  factory.checkDocument(doc, options);
  std::cout << bt::writeDocumentXml(doc, factory, builtin) << std::flush;
  return 0;
}

}  // namespace

void addTreeCommands(CLI::App& app) {
  auto* tree = app.add_subcommand("tree", "Check, export and generate BehaviorTree.CPP v4 tree files");
  tree->require_subcommand(1);

  auto* check = tree->add_subcommand("check", "Load a tree file with the built-in, workcell and declared node types");
  auto check_file = std::make_shared<std::string>();
  check->add_option("FILE", *check_file, "tree XML file")->required()->check(CLI::ExistingFile);
  check->callback([check_file] { guarded([&] { return checkTree(*check_file); }); });

  auto* exp = tree->add_subcommand("export", "Print a tree file back with a TreeNodesModel of every node type it uses");
  auto export_file = std::make_shared<std::string>();
  auto builtin = std::make_shared<bool>(false);
  exp->add_option("FILE", *export_file, "tree XML file")->required()->check(CLI::ExistingFile);
  exp->add_flag("--builtin", *builtin, "also list BehaviorTree.CPP's built-in node types in the model");
  exp->callback([export_file, builtin] { guarded([&] { return exportTree(*export_file, *builtin); }); });
}

}  // namespace workcell::cli
