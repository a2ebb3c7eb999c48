#include "workcell/mujoco/schema.hpp"

#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <mujoco/mujoco.h>

namespace workcell::mujoco {

namespace {

// parent/tag -> attributes, from MuJoCo's own schema text: one element a line, nested by indentation,
// its attributes after the "(x)" marker and on the continuation lines below it
using Schema = std::map<std::string, std::set<std::string>>;

Schema readSchema() {
  std::vector<char> buffer(1 << 20);
  mj_printSchema(nullptr, buffer.data(), static_cast<int>(buffer.size()), 0, 0);
  Schema schema;
  std::vector<std::string> stack;  // the open elements, by depth
  std::set<std::string>* current = nullptr;
  std::istringstream in(buffer.data());
  std::string line;
  while (std::getline(in, line)) {
    const std::size_t indent = line.find_first_not_of(' ');
    if (indent == std::string::npos) continue;
    std::istringstream words(line.substr(indent));
    std::string first, second;
    words >> first >> second;
    const bool element = second.size() == 3 && second.front() == '(' && second.back() == ')';
    if (!element) {
      // a continuation line: more attributes of the element above
      if (current != nullptr) {
        std::istringstream more(line);
        for (std::string a; more >> a;) current->insert(a);
      }
      continue;
    }
    const std::size_t depth = indent / 3;
    // "(world)body" is the worldbody and every body below it
    const std::string tag = first == "(world)body" ? "body" : first;
    stack.resize(depth);
    const std::string parent = stack.empty() ? "" : stack.back();
    stack.push_back(tag);
    current = &schema[parent + "/" + tag];
    for (std::string a; words >> a;) current->insert(a);
  }
  // a body's children are listed once, under the body; the worldbody holds the same
  for (const auto& [key, attrs] : Schema(schema)) {
    if (key.rfind("body/", 0) == 0) schema["worldbody/" + key.substr(5)].insert(attrs.begin(), attrs.end());
  }
  // a body holds bodies, and so does the worldbody
  schema["body/body"] = schema["mujoco/body"];
  schema["worldbody/body"] = schema["mujoco/body"];
  return schema;
}

const Schema& schema() {
  static const Schema s = readSchema();
  return s;
}

}  // namespace

bool schemaKnows(const std::string& parent, const std::string& tag) {
  return schema().count(parent + "/" + tag) != 0;
}

bool schemaAccepts(const std::string& parent, const std::string& tag, const std::string& attribute) {
  const auto it = schema().find(parent + "/" + tag);
  return it != schema().end() && it->second.count(attribute) != 0;
}

}  // namespace workcell::mujoco
