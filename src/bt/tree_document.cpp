#include "workcell/bt/tree_document.hpp"

#include <tinyxml2.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "workcell/bt/errors.hpp"

namespace workcell::bt {

namespace {

namespace fs = std::filesystem;

const std::set<std::string, std::less<>> kExplicitTags = {"Action", "Condition", "Control", "Decorator"};

std::optional<NodeType> modelType(std::string_view tag) {
  if (tag == "Action") return NodeType::kAction;
  if (tag == "Condition") return NodeType::kCondition;
  if (tag == "Control") return NodeType::kControl;
  if (tag == "Decorator") return NodeType::kDecorator;
  if (tag == "SubTree") return NodeType::kSubTree;
  return std::nullopt;
}

class Reader {
 public:
  explicit Reader(TreeDocument& doc) : doc_(doc) {}

  void readFile(const fs::path& path) {
    const std::string file = path.string();
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ParseError(file, 0, "cannot open the file");
    std::stringstream ss;
    ss << in.rdbuf();
    readText(ss.str(), file, path.parent_path());
  }

  void readText(const std::string& text, const std::string& file, const fs::path& base_dir) {
    if (std::find(stack_.begin(), stack_.end(), file) != stack_.end()) {
      throw ParseError(file, 0, "the file includes itself");
    }
    stack_.push_back(file);
    doc_.files.push_back(file);

    tinyxml2::XMLDocument xml;
    if (xml.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS) {
      std::string what = xml.ErrorStr() != nullptr ? xml.ErrorStr() : "malformed XML";
      throw ParseError(file, xml.ErrorLineNum(), "malformed XML: " + what);
    }
    const tinyxml2::XMLElement* root = xml.RootElement();
    if (root == nullptr || std::string_view(root->Name()) != "root") {
      throw ParseError(file, root != nullptr ? root->GetLineNum() : 1, "the top element must be <root>");
    }
    if (const char* format = root->Attribute("BTCPP_format"); format != nullptr && std::string_view(format) != "4") {
      throw ParseError(file, root->GetLineNum(),
                       std::string("BTCPP_format=\"") + format + "\" is not supported; expected \"4\"");
    }
    if (const char* main = root->Attribute("main_tree_to_execute"); main != nullptr && doc_.main_tree.empty()) {
      doc_.main_tree = main;
    }

    for (const auto* child = root->FirstChildElement(); child != nullptr; child = child->NextSiblingElement()) {
      const std::string_view tag = child->Name();
      if (tag == "include") {
        const char* p = child->Attribute("path");
        if (p == nullptr) throw ParseError(file, child->GetLineNum(), "<include> needs a path attribute");
        fs::path included = fs::path(p).is_absolute() ? fs::path(p) : base_dir / p;
        if (!fs::exists(included)) {
          throw ParseError(file, child->GetLineNum(), "included file '" + included.string() + "' does not exist");
        }
        readFile(included);
      } else if (tag == "BehaviorTree") {
        readTree(*child, file);
      } else if (tag == "TreeNodesModel") {
        readModels(*child, file);
      } else {
        throw ParseError(file, child->GetLineNum(),
                         "unexpected <" + std::string(tag) + "> under <root>; expected BehaviorTree, include or "
                         "TreeNodesModel");
      }
    }
    stack_.pop_back();
  }

 private:
  void readTree(const tinyxml2::XMLElement& e, const std::string& file) {
    const char* id = e.Attribute("ID");
    if (id == nullptr || *id == '\0') throw ParseError(file, e.GetLineNum(), "<BehaviorTree> needs an ID attribute");
    if (doc_.findTree(id) != nullptr) {
      throw ParseError(file, e.GetLineNum(), std::string("BehaviorTree '") + id + "' is defined twice");
    }
    const tinyxml2::XMLElement* first = e.FirstChildElement();
    if (first == nullptr) {
      throw ParseError(file, e.GetLineNum(), std::string("BehaviorTree '") + id + "' has no root node");
    }
    if (first->NextSiblingElement() != nullptr) {
      throw ParseError(file, first->NextSiblingElement()->GetLineNum(),
                       std::string("BehaviorTree '") + id + "' must have exactly one root node");
    }
    TreeDefinition def;
    def.id = id;
    def.file = file;
    def.line = e.GetLineNum();
    def.root = readElement(*first, file);
    doc_.trees.push_back(std::move(def));
  }

  XmlElement readElement(const tinyxml2::XMLElement& e, const std::string& file) {
    XmlElement out;
    out.tag = e.Name();
    out.file = file;
    out.line = e.GetLineNum();
    const char* id = e.Attribute("ID");
    if (kExplicitTags.count(out.tag) != 0 || out.tag == "SubTree") {
      if (id == nullptr || *id == '\0') {
        throw ParseError(file, out.line, "<" + out.tag + "> needs an ID attribute");
      }
      out.id = id;
    } else {
      out.id = out.tag;
    }
    for (const auto* a = e.FirstAttribute(); a != nullptr; a = a->Next()) {
      const std::string_view name = a->Name();
      // ID is consumed above except in the compact form, where it is a port like any other
      if (name == "ID" && (kExplicitTags.count(out.tag) != 0 || out.tag == "SubTree")) continue;
      out.attributes.push_back({std::string(name), a->Value()});
    }
    for (const auto* c = e.FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
      out.children.push_back(readElement(*c, file));
    }
    return out;
  }

  void readModels(const tinyxml2::XMLElement& e, const std::string& file) {
    for (const auto* m = e.FirstChildElement(); m != nullptr; m = m->NextSiblingElement()) {
      auto type = modelType(m->Name());
      if (!type) {
        throw ParseError(file, m->GetLineNum(),
                         std::string("unexpected <") + m->Name() +
                             "> in TreeNodesModel; expected Action, Condition, Control, Decorator or SubTree");
      }
      const char* id = m->Attribute("ID");
      if (id == nullptr || *id == '\0') {
        throw ParseError(file, m->GetLineNum(), std::string("<") + m->Name() + "> in TreeNodesModel needs an ID");
      }
      NodeModel model;
      model.type = *type;
      model.id = id;
      model.file = file;
      model.line = m->GetLineNum();
      for (const auto* p = m->FirstChildElement(); p != nullptr; p = p->NextSiblingElement()) {
        const std::string_view tag = p->Name();
        PortModel port;
        if (tag == "input_port") port.direction = PortDirection::kInput;
        else if (tag == "output_port") port.direction = PortDirection::kOutput;
        else if (tag == "inout_port") port.direction = PortDirection::kInOut;
        else if (tag == "MetadataFields") continue;
        else {
          throw ParseError(file, p->GetLineNum(),
                           "unexpected <" + std::string(tag) + ">; expected input_port, output_port or inout_port");
        }
        const char* name = p->Attribute("name");
        if (name == nullptr || *name == '\0') throw ParseError(file, p->GetLineNum(), "a port needs a name");
        port.name = name;
        if (const char* t = p->Attribute("type")) port.type = t;
        if (const char* d = p->Attribute("default")) {
          port.default_value = d;
          port.has_default = true;
        }
        if (const char* text = p->GetText()) port.description = text;
        model.ports.push_back(std::move(port));
      }
      // a later declaration of the same ID (e.g. in an included file) must agree; keep the first
      if (doc_.findModel(model.id) == nullptr) doc_.models.push_back(std::move(model));
    }
  }

  TreeDocument& doc_;
  std::vector<std::string> stack_;
};

}  // namespace

const std::string* XmlElement::attribute(std::string_view name) const {
  for (const auto& a : attributes) {
    if (a.name == name) return &a.value;
  }
  return nullptr;
}

const TreeDefinition* TreeDocument::findTree(std::string_view id) const {
  for (const auto& t : trees) {
    if (t.id == id) return &t;
  }
  return nullptr;
}

const NodeModel* TreeDocument::findModel(std::string_view id) const {
  for (const auto& m : models) {
    if (m.id == id) return &m;
  }
  return nullptr;
}

namespace {
void finish(TreeDocument& doc, const std::string& file) {
  if (doc.main_tree.empty() && doc.trees.size() == 1) doc.main_tree = doc.trees.front().id;
  if (!doc.main_tree.empty() && doc.findTree(doc.main_tree) == nullptr) {
    throw ParseError(file, 1, "main_tree_to_execute names '" + doc.main_tree + "', which is not defined");
  }
}
}  // namespace

TreeDocument parseTreeFile(const std::filesystem::path& file) {
  TreeDocument doc;
  Reader(doc).readFile(file);
  finish(doc, file.string());
  return doc;
}

TreeDocument parseTreeText(const std::string& text, const std::string& file, const std::filesystem::path& base_dir) {
  TreeDocument doc;
  Reader(doc).readText(text, file, base_dir);
  finish(doc, file);
  return doc;
}

std::size_t countElements(const XmlElement& element) {
  std::size_t n = 1;
  for (const auto& c : element.children) n += countElements(c);
  return n;
}

}  // namespace workcell::bt
