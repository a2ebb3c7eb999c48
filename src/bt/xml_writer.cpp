#include "workcell/bt/xml_writer.hpp"

#include <tinyxml2.h>

#include <set>

#include "workcell/bt/decorators/subtree_node.hpp"

namespace workcell::bt {

namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

void writeModel(XMLDocument& doc, XMLElement& models, const NodeManifest& m) {
  XMLElement* e = doc.NewElement(std::string(toString(m.type)).c_str());
  e->SetAttribute("ID", m.id.c_str());
  for (const auto& [name, info] : m.ports) {
    XMLElement* p = doc.NewElement(std::string(toXmlTag(info.direction())).c_str());
    p->SetAttribute("name", name.c_str());
    if (!info.typeName().empty()) p->SetAttribute("type", info.typeName().c_str());
    if (info.hasDefault()) p->SetAttribute("default", info.defaultValue().c_str());
    if (!info.description().empty()) p->SetText(info.description().c_str());
    e->InsertEndChild(p);
  }
  models.InsertEndChild(e);
}

void collectIds(const XmlElement& e, std::set<std::string>& ids) {
  if (!e.isSubTree()) ids.insert(e.id);
  for (const auto& c : e.children) collectIds(c, ids);
}

XMLElement* writeElement(XMLDocument& doc, const XmlElement& e) {
  // the compact form for every node but SubTree, as BehaviorTree.CPP writes it
  XMLElement* out = doc.NewElement(e.isSubTree() ? "SubTree" : e.id.c_str());
  if (e.isSubTree()) out->SetAttribute("ID", e.id.c_str());
  for (const auto& a : e.attributes) out->SetAttribute(a.name.c_str(), a.value.c_str());
  for (const auto& c : e.children) out->InsertEndChild(writeElement(doc, c));
  return out;
}

std::string print(XMLDocument& doc) {
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  return printer.CStr();
}

void writeModels(XMLDocument& doc, XMLElement& root, const std::set<std::string>& ids, const auto& lookup) {
  XMLElement* models = doc.NewElement("TreeNodesModel");
  for (const auto& id : ids) {
    if (auto m = lookup(id)) writeModel(doc, *models, *m);
  }
  root.InsertEndChild(models);
}

}  // namespace

std::string writeDocumentXml(const TreeDocument& document, const Factory& factory, bool include_builtin) {
  XMLDocument doc;
  XMLElement* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  if (!document.main_tree.empty()) root->SetAttribute("main_tree_to_execute", document.main_tree.c_str());
  doc.InsertEndChild(root);
  std::set<std::string> ids;
  for (const auto& t : document.trees) {
    XMLElement* bt = doc.NewElement("BehaviorTree");
    bt->SetAttribute("ID", t.id.c_str());
    bt->InsertEndChild(writeElement(doc, t.root));
    root->InsertEndChild(bt);
    collectIds(t.root, ids);
  }
  // declared-only models are kept too, so nothing a reader declared is lost
  for (const auto& m : document.models) {
    if (m.type != NodeType::kSubTree) ids.insert(m.id);
  }
  writeModels(doc, *root, ids, [&](const std::string& id) -> std::optional<NodeManifest> {
    auto m = factory.resolveManifest(id, document);
    if (!m || (m->builtin && !include_builtin)) return std::nullopt;
    return m;
  });
  return print(doc);
}

std::string writeTreeXml(const Tree& tree, bool add_metadata, bool include_builtin) {
  XMLDocument doc;
  XMLElement* root = doc.NewElement("root");
  root->SetAttribute("BTCPP_format", "4");
  doc.InsertEndChild(root);

  std::function<void(const TreeNode&, XMLElement&)> add = [&](const TreeNode& n, XMLElement& parent) {
    const auto* sub = dynamic_cast<const SubTreeNode*>(&n);
    XMLElement* e = doc.NewElement(sub != nullptr ? "SubTree" : n.registrationName().c_str());
    if (sub != nullptr) e->SetAttribute("ID", sub->subtreeId().c_str());
    e->SetAttribute("name", n.name().c_str());
    if (add_metadata) {
      e->SetAttribute("_uid", n.uid());
      e->SetAttribute("_fullpath", n.config().path.c_str());
    }
    if (sub != nullptr) {
      for (const auto& a : sub->remapping()) {
        if (a.name != "name" && a.name != "_uid" && a.name != "_fullpath") e->SetAttribute(a.name.c_str(), a.value.c_str());
      }
      parent.InsertEndChild(e);
      return;  // its content is written as a BehaviorTree of its own
    }
    for (const auto& p : n.config().input_ports) e->SetAttribute(p.name.c_str(), p.value.c_str());
    for (const auto& p : n.config().output_ports) e->SetAttribute(p.name.c_str(), p.value.c_str());
    if (const auto* c = dynamic_cast<const ControlNode*>(&n)) {
      for (const TreeNode* child : c->children()) add(*child, *e);
    } else if (const auto* d = dynamic_cast<const DecoratorNode*>(&n)) {
      if (d->child() != nullptr) add(*d->child(), *e);
    }
    parent.InsertEndChild(e);
  };
  for (const auto& s : tree.subtrees()) {
    XMLElement* bt = doc.NewElement("BehaviorTree");
    bt->SetAttribute("ID", s->tree_id.c_str());
    if (add_metadata) bt->SetAttribute("_fullpath", s->instance_name.c_str());
    root->InsertEndChild(bt);
    if (!s->nodes.empty()) add(*s->nodes.front(), *bt);
  }
  std::set<std::string> ids;
  for (const auto& [id, m] : tree.manifests()) ids.insert(id);
  writeModels(doc, *root, ids, [&](const std::string& id) -> std::optional<NodeManifest> {
    const NodeManifest& m = tree.manifests().at(id);
    if (m.builtin && !include_builtin) return std::nullopt;
    return m;
  });
  return print(doc);
}

}  // namespace workcell::bt
