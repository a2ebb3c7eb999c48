#include <cstdlib>
#include <filesystem>
#include "workcell/sim/scene.hpp"

#include "workcell/hash.hpp"
#include "workcell/human/human_proxy.hpp"
#include "workcell/mujoco/compile.hpp"
#include "workcell/mujoco/mesh_check.hpp"
#include "workcell/mujoco/mjcf_text.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iomanip>
#include <map>
#include <set>
#include <memory>
#include <sstream>
#include <stdexcept>

#include <tinyxml2.h>

namespace workcell::sim {
namespace {

constexpr const char* kTemplateFile = "workcell.xml";
constexpr const char* kArmFile = "arm6.urdf";

using mujoco::mjcf::num;

std::string readFile(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("buildScene: cannot read " + std::string(what) + " '" + path + "'");
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// constraint rows of one equality when it is active
int equalityRows(int type) {
  switch (type) {
    case mjEQ_CONNECT: return 3;
    case mjEQ_WELD: return 6;
    default: return 1;
  }
}

// replaces the <size .../> element (the template's defaults) so that the text compiles as the model
void writeSizes(std::string& xml, const BufferSizes& sizes) {
  const std::string element = "<size njmax=\"" + std::to_string(sizes.njmax) + "\" nconmax=\"" +
                              std::to_string(sizes.nconmax) + "\" nstack=\"" + std::to_string(sizes.nstack) +
                              "\"/>";
  const auto at = xml.find("<size ");
  const auto end = at == std::string::npos ? at : xml.find("/>", at);
  if (end != std::string::npos) {
    xml.replace(at, end + 2 - at, element);
    return;
  }
  const auto root = xml.find("<mujoco");
  const auto open_end = root == std::string::npos ? root : xml.find('>', root);
  if (open_end != std::string::npos) xml.insert(open_end + 1, "\n  " + element);
}

// 64-bit FNV-1a of a file's bytes, in hex: part of a VFS name, so that the scene text (the cache key)
// changes when a file it uses changes. It starts from the basis these names were first made with (a
// digit short of FNV's), so that exported scenes keep their names.
constexpr std::uint64_t kContentHashBasis = 1469598103934665603ULL;
std::string contentHash(const std::string& bytes) {
  const std::uint64_t h = fnv1a64(bytes, kContentHashBasis);
  std::ostringstream os;
  os << std::hex << std::setw(16) << std::setfill('0') << h;
  return os.str();
}

// adds a block <tag>content</tag> at the end of the document
void appendBlock(std::string& xml, const std::string& tag, const std::string& content, const std::string& where) {
  const auto end = xml.rfind("</mujoco>");
  if (end == std::string::npos) throw std::runtime_error("buildScene: '" + where + "' has no </mujoco>");
  xml.insert(end, "  <" + tag + ">\n" + content + "  </" + tag + ">\n");
}

// adds content inside the document's <tag> section (made when there is none)
void insertSection(std::string& xml, const std::string& tag, const std::string& content, const std::string& where) {
  const auto close = xml.find("</" + tag + ">");
  if (close != std::string::npos) {
    xml.insert(close, content);
    return;
  }
  const auto empty = xml.find("<" + tag + "/>");
  if (empty != std::string::npos) {
    xml.replace(empty, tag.size() + 3, "<" + tag + ">\n" + content + "  </" + tag + ">");
    return;
  }
  appendBlock(xml, tag, content, where);
}

// puts generated content at the template's marker comment, or at the end of its section without one
void placeAt(std::string& xml, const std::string& marker, const std::string& tag, const std::string& content,
             const std::string& where) {
  const auto at = xml.find(marker);
  if (at != std::string::npos) {
    xml.replace(at, marker.size(), content);
    return;
  }
  if (content.empty()) return;
  insertSection(xml, tag, content, where);
}

// one scene file, parsed
struct Fragment {
  std::string path;
  std::unique_ptr<tinyxml2::XMLDocument> doc;
  tinyxml2::XMLElement* root = nullptr;
};

[[noreturn]] void fragmentError(const std::string& path, const tinyxml2::XMLElement* e, const std::string& what) {
  throw std::runtime_error(path + ":" + std::to_string(e != nullptr ? e->GetLineNum() : 0) + ": " + what);
}

Fragment readFragment(const std::string& path) {
  Fragment f;
  f.path = path;
  const std::string text = readFile(path, "scene file");
  f.doc = std::make_unique<tinyxml2::XMLDocument>();
  if (f.doc->Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS) {
    throw std::runtime_error(path + ":" + std::to_string(f.doc->ErrorLineNum()) + ": not well-formed XML (" +
                             (f.doc->ErrorStr() != nullptr ? f.doc->ErrorStr() : "unknown error") +
                             "); expected an MJCF document <mujoco>...</mujoco>");
  }
  f.root = f.doc->RootElement();
  if (f.root == nullptr || std::string(f.root->Name()) != "mujoco") {
    fragmentError(path, f.root, "the root element is not <mujoco>; expected an MJCF document");
  }
  return f;
}

// every element below e (e included), depth first
template <typename Visit>
void eachElement(tinyxml2::XMLElement* e, const Visit& visit) {
  visit(e);
  for (auto* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) eachElement(c, visit);
}

// moves the files a fragment names (meshes, textures, height fields, skins) into the VFS under names of
// their own, relative to the fragment's folder and its compiler's meshdir/texturedir/assetdir
void collectFiles(Fragment& f, std::vector<mujoco::VirtualFile>& files) {
  const std::filesystem::path folder = std::filesystem::path(f.path).parent_path();
  std::string meshdir, texturedir;
  if (auto* c = f.root->FirstChildElement("compiler")) {
    const char* asset = c->Attribute("assetdir");
    const char* mesh = c->Attribute("meshdir");
    const char* tex = c->Attribute("texturedir");
    meshdir = mesh != nullptr ? mesh : (asset != nullptr ? asset : "");
    texturedir = tex != nullptr ? tex : (asset != nullptr ? asset : "");
    c->DeleteAttribute("assetdir");
    c->DeleteAttribute("meshdir");
    c->DeleteAttribute("texturedir");
  }
  eachElement(f.root, [&](tinyxml2::XMLElement* e) {
    const std::string name = e->Name();
    if (name == "include") fragmentError(f.path, e, "<include> is not supported in a scene file; list the file under scene: in job.yaml instead");
    const char* file = e->Attribute("file");
    if (file == nullptr || !(name == "mesh" || name == "texture" || name == "hfield" || name == "skin")) return;
    const std::string sub = name == "texture" ? texturedir : meshdir;
    const std::filesystem::path path = folder / sub / file;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
      fragmentError(f.path, e, "the " + name + " file '" + path.string() + "' is not a file");
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) fragmentError(f.path, e, "cannot read the " + name + " file '" + path.string() + "'");
    std::ostringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();
    if (const std::string problem = mujoco::meshProblem(bytes, path.string()); !problem.empty()) {
      fragmentError(f.path, e, "the " + name + " file '" + path.string() + "' " + problem);
    }
    const std::string vfs_name = "scene_" + contentHash(bytes) + "_" + path.filename().string();
    e->SetAttribute("file", vfs_name.c_str());
    bool known = false;
    for (const auto& v : files) known = known || v.name == vfs_name;
    if (!known) files.push_back({vfs_name, bytes});
  });
}

// drops every comment but the markers where generated content goes, so that no comment can hold a tag
// the text search for sections would find
void stripComments(tinyxml2::XMLNode* node) {
  for (tinyxml2::XMLNode* c = node->FirstChild(); c != nullptr;) {
    tinyxml2::XMLNode* next = c->NextSibling();
    if (const tinyxml2::XMLComment* comment = c->ToComment()) {
      const std::string text = comment->Value();
      if (text != " ARMS " && text != " PARTS " && text != " ACTUATORS " && text != " SENSORS ") node->DeleteChild(c);
    } else {
      stripComments(c);
    }
    c = next;
  }
}

// the first child <tag> of the root, made when there is none (assets and defaults first, as MJCF reads them
// before the world whatever their place)
tinyxml2::XMLElement* section(Fragment& base, const char* tag) {
  if (auto* e = base.root->FirstChildElement(tag)) return e;
  auto* e = base.doc->NewElement(tag);
  const std::string t = tag;
  if (t == "asset" || t == "default") base.root->InsertFirstChild(e);
  else base.root->InsertEndChild(e);
  return e;
}

// the scene text of several MJCF files: the first is the base document; each later one adds its assets,
// default classes, world bodies, contacts, equalities and tendons
std::string mergeFragments(const std::vector<std::string>& paths, std::vector<mujoco::VirtualFile>& files) {
  std::vector<Fragment> fragments;
  for (const auto& p : paths) fragments.push_back(readFragment(p));
  for (auto& f : fragments) {
    collectFiles(f, files);
    stripComments(f.root);
  }

  Fragment& base = fragments.front();
  auto angleOf = [](const Fragment& f) {
    const auto* c = f.root->FirstChildElement("compiler");
    const char* a = c != nullptr ? c->Attribute("angle") : nullptr;
    return std::string(a != nullptr ? a : "degree");
  };
  if (angleOf(base) != "radian") {
    fragmentError(base.path, base.root->FirstChildElement("compiler") ? base.root->FirstChildElement("compiler") : base.root,
                  "the first scene file reads angles in " + angleOf(base) +
                      "s; expected <compiler angle=\"radian\">, the unit the arms are written in");
  }
  for (std::size_t k = 1; k < fragments.size(); ++k) {
    Fragment& f = fragments[k];
    for (auto* top = f.root->FirstChildElement(); top != nullptr; top = top->NextSiblingElement()) {
      const std::string tag = top->Name();
      if (tag == "compiler") {
        if (angleOf(f) != angleOf(base)) {
          fragmentError(f.path, top, "<compiler angle=\"" + angleOf(f) + "\"> differs from the first scene file's (" +
                                         angleOf(base) + "); expected the same angle unit in every scene file");
        }
        continue;
      }
      if (tag == "asset" || tag == "worldbody" || tag == "contact" || tag == "equality" || tag == "tendon" ||
          tag == "default") {
        auto* into = section(base, tag.c_str());
        for (auto* c = top->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) {
          if (tag == "default" && std::string(c->Name()) != "default") {
            fragmentError(f.path, c, "a later scene file may add default classes only; expected <default class=\"...\">");
          }
          into->InsertEndChild(c->DeepClone(base.doc.get()));
        }
        continue;
      }
      fragmentError(f.path, top, "<" + tag + "> may only be set by the first scene file (" + base.path +
                                     "); expected asset, default, worldbody, contact, equality or tendon");
    }
  }
  tinyxml2::XMLPrinter printer;
  base.doc->Print(&printer);
  return printer.CStr();
}

}  // namespace

const std::vector<PartKind>& partKindTable() {
  // all graspable with the 0.08 m max opening
  static const std::vector<PartKind> kinds = {
      {"small_box", "box", {0.02, 0.02, 0.03}, 0.1, 0.03, "0.85 0.25 0.2 1"},
      {"cube", "box", {0.025, 0.025, 0.025}, 0.3, 0.025, "0.2 0.6 0.85 1"},
      {"slim_cylinder", "cylinder", {0.02, 0.04, 0.0}, 0.2, 0.04, "0.95 0.8 0.2 1"},
      {"heavy_cylinder", "cylinder", {0.025, 0.03, 0.0}, 0.8, 0.03, "0.55 0.3 0.75 1"},
  };
  return kinds;
}

std::vector<std::string> partKinds() {
  std::vector<std::string> out;
  for (const auto& k : partKindTable()) out.push_back(k.kind);
  return out;
}

const PartKind& partKind(const std::string& kind) {
  for (const auto& k : partKindTable()) {
    if (k.kind == kind) return k;
  }
  std::string known;
  for (const auto& k : partKindTable()) known += (known.empty() ? "" : ", ") + k.kind;
  throw std::runtime_error("unknown part kind '" + kind + "' (known: " + known + ")");
}

std::string partToMjcf(const PartKind& kind, const std::string& name,
                       const std::array<double, 3>& pos) {
  std::ostringstream os;
  const std::string size = kind.geom_type == "box"
                               ? num(kind.size[0]) + " " + num(kind.size[1]) + " " + num(kind.size[2])
                               : num(kind.size[0]) + " " + num(kind.size[1]);
  os << "    <body name=\"" << name << "\" pos=\"" << num(pos[0]) << " " << num(pos[1]) << " "
     << num(pos[2]) << "\">\n"
     << "      <freejoint name=\"" << name << "_joint\"/>\n"
     << "      <geom name=\"" << name << "\" type=\"" << kind.geom_type << "\" size=\"" << size
     << "\" mass=\"" << num(kind.mass) << "\" contype=\"" << robot::contact_bits::kPart
     << "\" conaffinity=\"" << (kind.geom_type == "cylinder" ? robot::contact_bits::kPartAffinity & ~robot::contact_bits::kStatic
                                                           : robot::contact_bits::kPartAffinity)
     << "\" condim=\"3\" friction=\"1 0.01 0.001\" rgba=\"" << kind.rgba << "\"/>\n"
     << "      <site name=\"" << name << "\" pos=\"0 0 0\" size=\"0.005\" group=\"4\"/>\n";
  if (kind.geom_type == "cylinder") {
    // MuJoCo 2.2 gives a cylinder standing on a box a single, wandering contact point, so it rocks and
    // topples; the cylinder itself touches only grippers and parts, and eight small massless spheres on
    // the rim of its base stand it on the table (the sides stay a true cylinder for grasping)
    const double r = kind.size[0] - 0.004, z = -kind.size[1] + 0.004;
    for (int k = 0; k < 8; ++k) {
      const double a = k * M_PI / 4;
      os << "      <geom name=\"" << name << "_foot" << k << "\" type=\"sphere\" size=\"0.004\" mass=\"0\" pos=\""
         << num(r * std::cos(a)) << " " << num(r * std::sin(a)) << " " << num(z) << "\" contype=\""
         << robot::contact_bits::kPart << "\" conaffinity=\"" << robot::contact_bits::kPartAffinity
         << "\" condim=\"3\" friction=\"1 0.01 0.001\" rgba=\"" << kind.rgba << "\"/>\n";
    }
  }
  os << "    </body>\n";
  return os.str();
}

BufferSizes sceneBufferSizes(const mjModel* m) {
  // contacts: only geoms with a conaffinity accept them (the parts, the people and the arms' links and
  // pads); a part or a person's geom rests on a few points (a box on the table on 4, each foot sphere
  // of a cylinder on 1), so 2 per geom plus a fixed reserve covers piles, grasps and pushes with margin.
  // An arm's link touches something only by accident (the planner keeps them clear): 1 per link geom
  int receivers = 0;
  int rich_pads = 0;  // extra rows of geoms whose condim exceeds 3 (the finger pads)
  for (int g = 0; g < m->ngeom; ++g) {
    const bool robot = m->geom_contype[g] == robot::contact_bits::kArm || m->geom_contype[g] == robot::contact_bits::kPad;
    if (m->geom_conaffinity[g] != 0 && m->geom_bodyid[g] != 0) receivers += robot ? 1 : 2;
    if (m->geom_condim[g] > 3 && (m->geom_contype[g] | m->geom_conaffinity[g]) != 0) {
      rich_pads += 4 * (m->geom_condim[g] - 3);
    }
  }
  const int contacts = receivers + 32;

  // rows: condim 3 contacts take 3 (elliptic cone) or 4 (pyramidal), one per limit and friction
  // loss, an active equality all of its rows; inactive welds that share body1 (a hand) carry one
  // part at a time, so only the largest of them counts
  const int per_contact = m->opt.cone == mjCONE_ELLIPTIC ? 3 : 4;
  int rows = per_contact * contacts + rich_pads;
  for (int j = 0; j < m->njnt; ++j) rows += m->jnt_limited[j] != 0 ? 1 : 0;
  for (int t = 0; t < m->ntendon; ++t) rows += (m->tendon_limited[t] != 0 ? 1 : 0) + (m->tendon_frictionloss[t] > 0 ? 1 : 0);
  for (int v = 0; v < m->nv; ++v) rows += m->dof_frictionloss[v] > 0 ? 1 : 0;
  std::map<int, int> inactive_by_body;
  for (int e = 0; e < m->neq; ++e) {
    const int r = equalityRows(m->eq_type[e]);
    if (m->eq_active[e] != 0) {
      rows += r;
    } else {
      int& largest = inactive_by_body[m->eq_obj1id[e]];
      largest = std::max(largest, r);
    }
  }
  for (const auto& [body, r] : inactive_by_body) rows += r;

  // the stack: in MuJoCo 2.2.2 the implicit integrator's dense nv x nv matrices dominate; measured
  // peaks are 43056 (nv = 46) and 311360 (nv = 140), independent of the contacts, which the
  // 14 nv^2 + 310 nv fit reproduces; half again more, and room for the solver's per-row vectors
  const long nv = m->nv;
  const long stack = (3 * (14 * nv * nv + 310 * nv)) / 2 + 16L * rows + 10000;

  BufferSizes sizes;
  sizes.nconmax = 2 * contacts;  // about 0.5 kB each, so be generous
  sizes.njmax = rows;
  sizes.nstack = static_cast<int>(std::min<long>(stack, 1L << 30));
  return sizes;
}

std::string modelsDir() {
  std::vector<std::string> tried;
  auto holds = [&](const std::filesystem::path& dir) {
    tried.push_back(dir.string());
    std::error_code ec;
    return std::filesystem::is_regular_file(dir / kTemplateFile, ec);
  };
  // the user's choice first, then next to an installed binary, the install prefix, the source tree
  if (const char* env = std::getenv("WORKCELL_MODELS_DIR"); env != nullptr && *env != '\0') {
    if (holds(env)) return env;
    throw std::runtime_error(std::string("WORKCELL_MODELS_DIR='") + env + "' holds no " + kTemplateFile);
  }
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const auto beside = exe.parent_path().parent_path() / "share" / "workcell" / "models";
    if (holds(beside)) return beside.string();
  }
  for (const char* dir : {WORKCELL_INSTALL_MODELS_DIR, WORKCELL_SOURCE_MODELS_DIR}) {
    if (holds(dir)) return dir;
  }
  std::string list;
  for (const auto& t : tried) list += (list.empty() ? "" : ", ") + t;
  throw std::runtime_error(std::string("cannot find the workcell models (") + kTemplateFile + "); looked in " + list +
                           "; set WORKCELL_MODELS_DIR");
}

SceneText generateScene(const SceneSpec& spec) {
  const std::string dir = spec.models_dir.empty() ? modelsDir() : spec.models_dir;

  SceneText scene;
  std::string xml;
  if (spec.fragments.empty()) {
    scene.template_path = dir + "/" + kTemplateFile;
    xml = readFile(scene.template_path, "scene template");
  } else {
    scene.template_path = spec.fragments.front();
    xml = mergeFragments(spec.fragments, scene.files);
  }
  std::string bodies;
  std::string assets;
  std::string actuators;
  std::string sensors;
  std::string equalities;
  std::string contacts;

  // each arm is imported with its own prefix (the shipped arm from models_dir/arm6.urdf)
  for (const auto& arm : spec.arms) {
    if (arm.name.empty()) throw std::runtime_error("buildScene: an arm has an empty name");
    try {
      scene.arms.push_back(robot::importRobot(arm.model, arm.name + "_", robot::MountPose{arm.pos, arm.yaw}, dir));
    } catch (const std::exception& e) {
      throw ArmImportError(arm.name, "arm '" + arm.name + "': " + e.what());
    }
    robot::RobotMjcf& r = scene.arms.back();
    bodies += r.body;
    assets += r.assets;
    actuators += r.actuators;
    sensors += r.sensors;
    equalities += r.equalities;
    contacts += r.contacts;
    for (auto& f : r.files) scene.files.push_back(f);
    for (const auto& w : r.warnings) scene.warnings.push_back("arm '" + arm.name + "': " + w);
  }

  // parts without a name are numbered per kind from 1
  std::string parts;
  std::map<std::string, int> counters;
  for (const auto& p : spec.parts) {
    const PartKind& kind = partKind(p.kind);
    const std::string name =
        p.name.empty() ? "part_" + p.kind + "_" + std::to_string(++counters[p.kind]) : p.name;
    parts += partToMjcf(kind, name, p.pos);
    scene.parts.push_back(name);
  }

  // people: a mocap body each, and an inactive weld per part that their hand may carry
  for (const auto& h : spec.humans) {
    bodies += humanToMjcf(h.name, h.pos, h.yaw);
    equalities += humanWeldsMjcf(h.name, scene.parts);
  }
  const std::string& where = scene.template_path;
  if (!assets.empty()) insertSection(xml, "asset", assets, where);
  if (!equalities.empty()) appendBlock(xml, "equality", equalities, where);
  if (!contacts.empty()) appendBlock(xml, "contact", contacts, where);
  placeAt(xml, "<!-- ARMS -->", "worldbody", bodies, where);
  placeAt(xml, "<!-- PARTS -->", "worldbody", parts, where);
  placeAt(xml, "<!-- ACTUATORS -->", "actuator", actuators, where);
  placeAt(xml, "<!-- SENSORS -->", "sensor", sensors, where);
  scene.xml = std::move(xml);
  return scene;
}

namespace {

ModelPtr compileText(const SceneText& text) {
  try {
    return mujoco::compileModel(text.xml, text.template_path, text.files);
  } catch (const mujoco::CompileError& e) {
    throw std::runtime_error("buildScene: MuJoCo failed to compile the scene built from '" + text.template_path +
                             "': " + e.reason());
  }
}

}  // namespace

Scene compileScene(SceneText text) {
  Scene scene;
  scene.model = compileText(text);
  // the template's <size> fits no particular scene: size the buffers from what was built
  const BufferSizes sizes = sceneBufferSizes(scene.model.get());
  scene.model->nconmax = sizes.nconmax;
  scene.model->njmax = sizes.njmax;
  scene.model->nstack = sizes.nstack;
  writeSizes(text.xml, sizes);
  scene.arms = std::move(text.arms);
  scene.parts = std::move(text.parts);
  scene.xml = std::move(text.xml);
  scene.warnings = std::move(text.warnings);
  return scene;
}

Scene buildScene(const SceneSpec& spec) { return compileScene(generateScene(spec)); }

}  // namespace workcell::sim
