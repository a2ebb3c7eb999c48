#include "workcell/sim/scene_check.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <set>
#include <sstream>
#include <variant>
#include <vector>

#include "workcell/human/floor_map.hpp"
#include "workcell/sim/scene.hpp"
#include "workcell/sim/scene_cache.hpp"

namespace workcell::sim {

namespace {

constexpr double kArmBaseRadius = 0.06;   // the arm's base cylinder (models/arm6.urdf)
constexpr double kArmBaseHeight = 0.09;
constexpr double kPersonRadius = 0.15;    // the torso and legs of the human proxy
constexpr double kPersonHeight = 1.75;
constexpr double kStandTolerance = 0.01;  // a mount this close to a surface stands on it
constexpr double kTouch = 0.002;          // overlaps up to this much are resting contact, not inside
constexpr double kMinRobotGap = 0.25;     // between two arm bases
constexpr double kMinPersonGap = 0.3;     // between a person and anyone else

// an axis-aligned box in the world
struct Box {
  std::array<double, 3> lo{}, hi{};
  bool overlaps(const Box& o, double tolerance) const {
    for (int i = 0; i < 3; ++i) {
      if (hi[i] - tolerance <= o.lo[i] || o.hi[i] - tolerance <= lo[i]) return false;
    }
    return true;
  }
};

Box boxAround(const std::array<double, 3>& centre, const std::array<double, 3>& half) {
  Box b;
  for (int i = 0; i < 3; ++i) {
    b.lo[i] = centre[i] - half[i];
    b.hi[i] = centre[i] + half[i];
  }
  return b;
}

std::string fmt(double v) {
  std::ostringstream os;
  os.precision(3);
  os << v;
  return os.str();
}

// the top of a static box: where a part may rest and an arm may stand
struct Surface {
  std::string name;  // its body's name (or its geom's on the world body)
  Box box;           // its bounds; the top is box.hi[2]
  bool under(double x, double y) const { return x >= box.lo[0] && x <= box.hi[0] && y >= box.lo[1] && y <= box.hi[1]; }
};

// the fixed geometry of the scene without workers or parts: what a worker or part may not start inside
struct Fixtures {
  std::vector<std::pair<std::string, Box>> boxes;  // name (or body name) and bounds of each static geom
  std::vector<Surface> surfaces;                   // every static box geom
  std::vector<Surface> groups;                     // the surfaces of one name merged, those inside another dropped
  std::set<std::string> names;                     // every body, geom, site and joint name
};

}  // namespace

void applyPhysics(const job::Physics& physics, mjModel* model) {
  if (physics.integrator) {
    switch (*physics.integrator) {
      case job::Integrator::kEuler: model->opt.integrator = mjINT_EULER; break;
      case job::Integrator::kImplicit: model->opt.integrator = mjINT_IMPLICIT; break;
      case job::Integrator::kRk4: model->opt.integrator = mjINT_RK4; break;
    }
  }
  if (physics.timestep) model->opt.timestep = *physics.timestep;
}

SceneSpec sceneSpecOf(const job::Job& job, const std::string& models_dir) {
  SceneSpec spec;
  spec.models_dir = models_dir;
  const bool only_default = std::all_of(job.scene.begin(), job.scene.end(), [](const auto& f) { return f.empty(); });
  if (only_default) return spec;
  const std::string dir = models_dir.empty() ? modelsDir() : models_dir;
  for (const auto& f : job.scene) spec.fragments.push_back(f.empty() ? dir + "/workcell.xml" : f.string());
  return spec;
}

namespace {

// the surfaces merged by name, then those lying within another one dropped: what messages list
std::vector<Surface> surfaceGroups(const std::vector<Surface>& surfaces) {
  std::vector<Surface> merged;
  for (const auto& s : surfaces) {
    auto it = std::find_if(merged.begin(), merged.end(), [&](const Surface& m) { return m.name == s.name; });
    if (it == merged.end()) {
      merged.push_back(s);
      continue;
    }
    for (int i = 0; i < 3; ++i) {
      it->box.lo[i] = std::min(it->box.lo[i], s.box.lo[i]);
      it->box.hi[i] = std::max(it->box.hi[i], s.box.hi[i]);
    }
  }
  std::vector<Surface> out;
  for (std::size_t j = 0; j < merged.size(); ++j) {
    bool inner = false;
    for (std::size_t i = 0; i < merged.size() && !inner; ++i) {
      const Box& a = merged[i].box;
      const Box& b = merged[j].box;
      const bool within = a.lo[0] <= b.lo[0] && a.lo[1] <= b.lo[1] && a.hi[0] >= b.hi[0] && a.hi[1] >= b.hi[1];
      const bool same = within && a.lo[0] == b.lo[0] && a.lo[1] == b.lo[1] && a.hi[0] == b.hi[0] && a.hi[1] == b.hi[1];
      inner = i != j && within && (!same || i < j);
    }
    if (!inner) out.push_back(merged[j]);
  }
  return out;
}

Fixtures fixturesOf(const job::Job& job, const std::string& models_dir, SceneCache& scenes) {
  // the job's scene without workers or parts: compiled once per distinct scene, shared read-only
  const std::shared_ptr<const SharedScene> scene = scenes.get(sceneSpecOf(job, models_dir));
  const mjModel* m = scene->model();
  DataPtr d = makeData(m);
  mj_forward(m, d.get());
  Fixtures f;
  for (const mjtObj type : {mjOBJ_BODY, mjOBJ_GEOM, mjOBJ_SITE, mjOBJ_JOINT}) {
    const int n = type == mjOBJ_BODY ? m->nbody : type == mjOBJ_GEOM ? m->ngeom : type == mjOBJ_SITE ? m->nsite : m->njnt;
    for (int i = 0; i < n; ++i) {
      if (const char* name = mj_id2name(m, type, i); name != nullptr && *name != '\0') f.names.insert(name);
    }
  }
  for (int g = 0; g < m->ngeom; ++g) {
    // only solid static geometry: markers touch nothing, the floor is where people stand
    if ((m->geom_contype[g] & robot::contact_bits::kStatic) == 0 || m->geom_type[g] == mjGEOM_PLANE) continue;
    const mjtNum* size = m->geom_size + 3 * g;
    std::array<double, 3> local{};
    switch (m->geom_type[g]) {
      case mjGEOM_BOX: local = {size[0], size[1], size[2]}; break;
      case mjGEOM_CYLINDER: local = {size[0], size[0], size[1]}; break;
      case mjGEOM_CAPSULE: local = {size[0], size[0], size[1] + size[0]}; break;
      case mjGEOM_SPHERE: local = {size[0], size[0], size[0]}; break;
      default: local = {m->geom_rbound[g], m->geom_rbound[g], m->geom_rbound[g]}; break;
    }
    // the world half extents of a turned box
    const mjtNum* r = d->geom_xmat + 9 * g;
    std::array<double, 3> half{}, centre{};
    for (int i = 0; i < 3; ++i) {
      half[i] = std::abs(r[3 * i]) * local[0] + std::abs(r[3 * i + 1]) * local[1] + std::abs(r[3 * i + 2]) * local[2];
      centre[i] = d->geom_xpos[3 * g + i];
    }
    const char* gname = mj_id2name(m, mjOBJ_GEOM, g);
    const char* bname = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
    std::string name = m->geom_bodyid[g] != 0 && bname != nullptr ? bname : (gname != nullptr ? gname : "a fixture");
    if (gname != nullptr && std::string(gname).rfind("table", 0) == 0) name = "table";
    const Box box = boxAround(centre, half);
    f.boxes.emplace_back(name, box);
    // a box of a body that never moves is a surface (a turned one offers its highest point)
    if (m->geom_type[g] == mjGEOM_BOX && human::isStaticBody(m, m->geom_bodyid[g])) f.surfaces.push_back({name, box});
  }
  f.groups = surfaceGroups(f.surfaces);
  return f;
}

// "table (x from -0.8 to 0.8, y from -0.4 to 0.4, top at z 0.75), ..." for messages
std::string listSurfaces(const std::vector<Surface>& groups) {
  std::string out;
  for (const auto& s : groups) {
    out += (out.empty() ? "" : ", ") + s.name + " (x from " + fmt(s.box.lo[0]) + " to " + fmt(s.box.hi[0]) + ", y from " +
           fmt(s.box.lo[1]) + " to " + fmt(s.box.hi[1]) + ", top at z " + fmt(s.box.hi[2]) + ")";
  }
  return out.empty() ? "none in this scene" : out;
}

bool mjcfSafe(const std::string& name) {
  return std::all_of(name.begin(), name.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-';
  });
}

// the fixture a box starts inside, if any
const std::string* insideFixture(const Fixtures& f, const Box& b) {
  for (const auto& [name, box] : f.boxes) {
    if (box.overlaps(b, kTouch)) return &name;
  }
  return nullptr;
}

void checkWorkers(const job::Job& job, const Fixtures& f) {
  bool physics = false;
  for (const auto& w : job.workers) physics = physics || (w.kind == job::WorkerKind::kRobot && w.mount);
  for (const auto& w : job.workers) {
    const bool robot = w.kind == job::WorkerKind::kRobot;
    const std::string who = std::string(robot ? "robot" : "person") + " '" + w.name + "'";
    if (!w.mount) {
      job.fail(w.source.at("mount"),
               who + " needs a mount [x, y, z, yaw_degrees] for the physics executor" +
                   (physics && !robot ? " (robots of this job have mounts, so it runs in the physics workcell)" : ""));
    }
    if (!mjcfSafe(w.name)) {
      job.fail(w.source.at("name"), "bad name '" + w.name + "' for the physics workcell; expected letters, digits, '_' or '-'");
    }
    // the scene names each person's body and hand after them, and each arm's links with its name as a prefix
    const std::vector<std::string> own = robot ? std::vector<std::string>{} : std::vector<std::string>{w.name, w.name + "_hand"};
    for (const auto& n : own) {
      if (f.names.count(n) != 0) {
        job.fail(w.source.at("name"), "worker '" + w.name + "' clashes with '" + n + "' of the workcell scene; expected another name");
      }
    }
    if (robot) {
      for (const auto& n : f.names) {
        if (n.rfind(w.name + "_", 0) == 0) {
          job.fail(w.source.at("name"), "robot '" + w.name + "': its links are named '" + w.name +
                                            "_...', as is '" + n + "' of the workcell scene; expected another name");
        }
      }
    }
  }
  // where each stands: an arm on a surface top or the floor beside every surface
  auto standsOnTop = [&](const std::array<double, 4>& m) {
    return std::any_of(f.surfaces.begin(), f.surfaces.end(), [&](const Surface& s) {
      return std::abs(m[2] - s.box.hi[2]) <= kStandTolerance && s.under(m[0], m[1]);
    });
  };
  auto standsOnFloor = [&](const std::array<double, 4>& m) {
    return std::abs(m[2]) <= kStandTolerance && std::none_of(f.surfaces.begin(), f.surfaces.end(), [&](const Surface& s) {
             return s.box.hi[2] > kStandTolerance && s.under(m[0], m[1]);
           });
  };
  for (std::size_t i = 0; i < job.workers.size(); ++i) {
    const job::Worker& w = job.workers[i];
    const auto& m = *w.mount;
    const job::Source at = w.source.at("mount");
    Box body;
    if (w.kind == job::WorkerKind::kRobot) {
      if (!standsOnTop(m) && !standsOnFloor(m)) {
        // one surface (the shipped table, with its bins and tray on it) is named; several are listed
        const std::string where = f.groups.size() == 1
                                      ? "the " + f.groups[0].name + " top (z " + fmt(f.groups[0].box.hi[2]) + ", x and y on the " +
                                            f.groups[0].name + ")"
                                      : "a surface top (" + listSurfaces(f.groups) + ")";
        job.fail(at, "robot '" + w.name + "' stands on nothing at [" + fmt(m[0]) + ", " + fmt(m[1]) + ", " + fmt(m[2]) +
                         "]; expected its base on " + where + " or on the floor (z 0)");
      }
      body = boxAround({m[0], m[1], m[2] + kArmBaseHeight / 2 + kTouch}, {kArmBaseRadius, kArmBaseRadius, kArmBaseHeight / 2});
    } else {
      body = boxAround({m[0], m[1], kPersonHeight / 2 + 0.05}, {kPersonRadius, kPersonRadius, kPersonHeight / 2});
    }
    if (const std::string* fixture = insideFixture(f, body)) {
      job.fail(at, std::string(w.kind == job::WorkerKind::kRobot ? "robot" : "person") + " '" + w.name +
                       "' would stand inside the " + *fixture + "; expected a free spot");
    }
    for (std::size_t k = 0; k < i; ++k) {
      const job::Worker& o = job.workers[k];
      const double gap = std::hypot(m[0] - (*o.mount)[0], m[1] - (*o.mount)[1]);
      const bool both_robots = w.kind == job::WorkerKind::kRobot && o.kind == job::WorkerKind::kRobot;
      // two arms on different levels (table and floor) do not share a footprint
      if (both_robots && std::abs(m[2] - (*o.mount)[2]) > 0.5) continue;
      const double need = both_robots ? kMinRobotGap : kMinPersonGap + (w.kind == o.kind ? kPersonRadius : 0);
      if (gap < need) {
        job.fail(at, "'" + w.name + "' stands " + fmt(gap) + " m from '" + o.name + "' (line " + std::to_string(o.source.line) +
                         "); expected at least " + fmt(need) + " m between them");
      }
    }
  }
}

void checkParts(const job::Job& job, const Fixtures& f) {
  std::vector<std::string> kinds;
  for (const auto& k : partKindTable()) kinds.push_back(k.kind);
  std::vector<Box> boxes;
  for (std::size_t i = 0; i < job.parts.size(); ++i) {
    const job::Part& p = job.parts[i];
    const auto kind = std::find_if(partKindTable().begin(), partKindTable().end(), [&](const PartKind& k) { return k.kind == p.kind; });
    if (kind == partKindTable().end()) job.fail(p.source.at("kind"), job::unknownName("part kind", p.kind, kinds));
    // a part's body, geom and site carry its name, its joint "<name>_joint"
    for (const std::string& n : {p.name, p.name + "_joint"}) {
      if (f.names.count(n) != 0) {
        job.fail(p.source.at("name"), "part '" + p.name + "' clashes with '" + n + "' of the workcell scene; expected a name of its own");
      }
    }
    for (const auto& w : job.workers) {
      if (p.name.rfind(w.name + "_", 0) == 0) {
        job.fail(p.source.at("name"), "part '" + p.name + "' clashes with the names made for worker '" + w.name + "' (" +
                                          w.name + "_...); expected a name of its own");
      }
    }
    const std::array<double, 3> half = kind->geom_type == "box"
                                           ? std::array<double, 3>{kind->size[0], kind->size[1], kind->size[2]}
                                           : std::array<double, 3>{kind->size[0], kind->size[0], kind->size[1]};
    const job::Source at = p.source.at("at");
    // it rests above some surface: the lowest one under it is the least it must clear
    const Surface* lowest = nullptr;
    for (const auto& s : f.surfaces) {
      if (s.under(p.at[0], p.at[1]) && (lowest == nullptr || s.box.hi[2] < lowest->box.hi[2])) lowest = &s;
    }
    if (lowest == nullptr) {
      if (f.groups.size() == 1) {
        const Box& b = f.groups[0].box;
        job.fail(at, "part '" + p.name + "' is not above the " + f.groups[0].name + "; expected x from " + fmt(b.lo[0]) + " to " +
                         fmt(b.hi[0]) + " and y from " + fmt(b.lo[1]) + " to " + fmt(b.hi[1]));
      }
      job.fail(at, "part '" + p.name + "' is not above any surface at [" + fmt(p.at[0]) + ", " + fmt(p.at[1]) +
                       "]; expected x and y over one of: " + listSurfaces(f.groups));
    }
    const double top = lowest->box.hi[2];
    if (p.at[2] - kind->half_height < top - kTouch) {
      job.fail(at, "part '" + p.name + "' starts below the " + lowest->name + " top (its bottom at z " +
                       fmt(p.at[2] - kind->half_height) + "); expected z of at least " + fmt(top + kind->half_height) + " for a " +
                       p.kind);
    }
    const Box box = boxAround(p.at, half);
    if (const std::string* fixture = insideFixture(f, box)) {
      job.fail(at, "part '" + p.name + "' starts inside the " + *fixture + "; expected a free spot on the table or in a bin");
    }
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      if (boxes[k].overlaps(box, kTouch)) {
        job.fail(at, "part '" + p.name + "' starts inside part '" + job.parts[k].name + "' (line " +
                         std::to_string(job.parts[k].source.line) + "); expected parts apart");
      }
    }
    boxes.push_back(box);
  }
}

// every part a step names is a part of the job: the scene has no other free bodies
void checkStepParts(const job::Job& job) {
  std::vector<std::string> parts;
  for (const auto& p : job.parts) parts.push_back(p.name);
  auto check = [&](const job::Source& step, const std::string& part) {
    if (std::find(parts.begin(), parts.end(), part) != parts.end()) return;
    job.fail(step.at("part"), job::unknownName("part", part, parts, "a part listed in parts"));
  };
  for (const auto& t : job.tasks) {
    for (const auto& step : t.primitives) {
      if (const auto* p = std::get_if<job::PickPrimitive>(&step)) check(p->source, p->part);
      if (const auto* p = std::get_if<job::GraspPrimitive>(&step)) check(p->source, p->part);
    }
    for (const auto& step : t.skills) {
      if (const auto* s = std::get_if<job::PickSkill>(&step)) check(s->source, s->part);
      if (const auto* s = std::get_if<job::PlaceSkill>(&step)) check(s->source, s->part);
    }
  }
}

std::vector<std::string> namesOf(const mjModel* m, mjtObj type, int n, const std::string& prefix = "") {
  std::vector<std::string> out;
  for (int i = 0; i < n; ++i) {
    const char* name = mj_id2name(m, type, i);
    if (name != nullptr && *name != '\0' && std::string_view(name).rfind(prefix, 0) == 0) out.emplace_back(name);
  }
  return out;
}

}  // namespace

void checkJobBeforeScene(const job::Job& job, const std::string& models_dir, SceneCache* scenes) {
  const Fixtures f = fixturesOf(job, models_dir, scenes != nullptr ? *scenes : SceneCache::global());
  checkWorkers(job, f);
  checkParts(job, f);
  checkStepParts(job);
}

void checkJobAgainstScene(const job::Job& job, const mjModel* model) {
  const std::vector<std::string> slots = namesOf(model, mjOBJ_SITE, model->nsite, "slot_");
  for (const auto& p : job.parts) {
    if (p.slot.empty() || std::find(slots.begin(), slots.end(), p.slot) != slots.end()) continue;
    job.fail(p.source.at("slot"), job::unknownName("slot", p.slot, slots));
  }
  // steps name sites and bodies; what the arm and the person can go to
  std::vector<std::string> targets = namesOf(model, mjOBJ_SITE, model->nsite);
  for (auto& b : namesOf(model, mjOBJ_BODY, model->nbody)) targets.push_back(std::move(b));
  auto known = [&](const std::string& name) { return std::find(targets.begin(), targets.end(), name) != targets.end(); };
  auto check = [&](const job::Source& step, const char* key, const std::string& name, const char* what) {
    if (name.empty() || known(name)) return;
    job.fail(step.at(key), job::unknownName(what, name, targets, "a site or body of the workcell"));
  };
  for (const auto& t : job.tasks) {
    for (const auto& step : t.primitives) {
      if (const auto* p = std::get_if<job::MovePrimitive>(&step)) check(p->source, "to", p->to, "target");
      if (const auto* p = std::get_if<job::PlacePrimitive>(&step)) check(p->source, "slot", p->slot, "slot");
    }
    for (const auto& step : t.skills) {
      if (const auto* s = std::get_if<job::GotoSkill>(&step)) check(s->source, "to", s->to, "target");
      if (const auto* s = std::get_if<job::PlaceSkill>(&step)) check(s->source, "slot", s->slot, "slot");
    }
  }
}

}  // namespace workcell::sim
