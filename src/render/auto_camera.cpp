#include "workcell/render/auto_camera.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <set>

namespace workcell::render {

namespace {

using Vec3 = std::array<double, 3>;

// a geom larger than this is ground or backdrop, not part of the cell [m]
constexpr double kHugeGeom = 5;
// fixtures lower than this are floor markings, which people walk over [m]
constexpr double kFixtureMinTop = 0.1;
// how far round a person's start they may stand, body radius included [m]
constexpr double kPersonRadius = 0.3;
// how far an arm's tool may stick out past the fixtures it works on [m]
constexpr double kGripperSize = 0.15;
// a three-quarter view: the camera turns this far off the line from the arms to the people, so a
// person at their station does not stand straight between the camera and the tray (at 30 degrees
// they still hid a bin of jobs/kitting), and depth shows [deg]
constexpr double kSideView = 45;
// share of the field of view kept free at each edge of the image
constexpr double kMargin = 0.04;
// MuJoCo shows geom groups 0..2 by default (mjv_defaultOption); the rest stay hidden
constexpr int kDrawnGroups = 3;

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 axpy(double s, const Vec3& x, const Vec3& y) { return {s * x[0] + y[0], s * x[1] + y[1], s * x[2] + y[2]}; }

WorldBox emptyBox() {
  constexpr double inf = std::numeric_limits<double>::infinity();
  return {{inf, inf, inf}, {-inf, -inf, -inf}};
}
bool isEmpty(const WorldBox& b) { return b.lo[0] > b.hi[0]; }
void grow(WorldBox& b, const Vec3& p) {
  for (std::size_t i = 0; i < 3; ++i) {
    b.lo[i] = std::min(b.lo[i], p[i]);
    b.hi[i] = std::max(b.hi[i], p[i]);
  }
}
void grow(WorldBox& b, const WorldBox& other) {
  grow(b, other.lo);
  grow(b, other.hi);
}

bool drawn(const mjModel* m, int g) {
  if (m->geom_group[g] < 0 || m->geom_group[g] >= kDrawnGroups) return false;
  const int mat = m->geom_matid[g];
  const float alpha = mat >= 0 ? m->mat_rgba[4 * mat + 3] : m->geom_rgba[4 * g + 3];
  return alpha > 0;
}

// the world box of a geom in the pose of d: exact for meshes (their vertices), for the other
// primitives the box of their local half sizes turned into the world
WorldBox geomBox(const mjModel* m, const mjData* d, int g) {
  const mjtNum* pos = d->geom_xpos + 3 * g;
  const mjtNum* rot = d->geom_xmat + 9 * g;
  WorldBox box = emptyBox();
  if (m->geom_type[g] == mjGEOM_MESH && m->geom_dataid[g] >= 0) {
    const int mesh = m->geom_dataid[g];
    const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
    for (int k = 0; k < m->mesh_vertnum[mesh]; ++k, v += 3) {
      Vec3 w;
      for (int i = 0; i < 3; ++i) w[i] = pos[i] + rot[3 * i] * v[0] + rot[3 * i + 1] * v[1] + rot[3 * i + 2] * v[2];
      grow(box, w);
    }
    return box;
  }
  const mjtNum* s = m->geom_size + 3 * g;
  Vec3 half{s[0], s[1], s[2]};
  switch (m->geom_type[g]) {
    case mjGEOM_SPHERE:
      half = {s[0], s[0], s[0]};
      break;
    case mjGEOM_CAPSULE:
      half = {s[0], s[0], s[1] + s[0]};
      break;
    case mjGEOM_CYLINDER:
      half = {s[0], s[0], s[1]};
      break;
    case mjGEOM_BOX:
    case mjGEOM_ELLIPSOID:
      break;
    default: {
      // planes and height fields are skipped before; anything else gets its bounding sphere
      const double r = m->geom_rbound[g];
      half = {r, r, r};
      rot = nullptr;
    }
  }
  for (int i = 0; i < 3; ++i) {
    const double e = rot == nullptr ? half[static_cast<std::size_t>(i)]
                                    : std::abs(rot[3 * i]) * half[0] + std::abs(rot[3 * i + 1]) * half[1] +
                                          std::abs(rot[3 * i + 2]) * half[2];
    box.lo[i] = pos[i] - e;
    box.hi[i] = pos[i] + e;
  }
  return box;
}

// a body that never moves: no joint on it or its ancestors, and not driven as a mocap body
bool isStatic(const mjModel* m, int body) {
  for (int b = body; b > 0; b = m->body_parentid[b])
    if (m->body_jntnum[b] > 0 || m->body_mocapid[b] >= 0) return false;
  return true;
}

// an arm: a body hinged or slid to its parent (parts hang on free joints)
bool isArticulated(const mjModel* m, int body) {
  for (int j = m->body_jntadr[body]; j >= 0 && j < m->body_jntadr[body] + m->body_jntnum[body]; ++j)
    if (m->jnt_type[j] == mjJNT_HINGE || m->jnt_type[j] == mjJNT_SLIDE) return true;
  return false;
}

std::array<double, 2> unit2(double x, double y) {
  const double n = std::hypot(x, y);
  return {x / n, y / n};
}

}  // namespace

FramingTargets framingTargets(const mjModel* m, const mjData* d) {
  FramingTargets t;
  WorldBox fixtures = emptyBox();
  std::set<int> armRoots;
  std::vector<int> people;
  for (int b = 1; b < m->nbody; ++b) {
    // a person's root body carries torso, head and legs; their hand and working arm are mocap bodies
    // of one geom each, which follow the root and would only pull the people's centre off it
    if (m->body_mocapid[b] >= 0 && m->body_geomnum[b] >= 2) people.push_back(b);
    if (isArticulated(m, b)) armRoots.insert(m->body_rootid[b]);
  }

  // every geom drawn, as it stands now
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_type[g] == mjGEOM_PLANE || m->geom_type[g] == mjGEOM_HFIELD || !drawn(m, g)) continue;
    if (m->geom_rbound[g] > kHugeGeom) continue;
    const WorldBox box = geomBox(m, d, g);
    t.boxes.push_back(box);
    if (isStatic(m, m->geom_bodyid[g]) && box.hi[2] > kFixtureMinTop) grow(fixtures, box);
  }

  // an arm may reach anywhere within its bounding sphere round the base, above the base, but it
  // works on what the fixtures hold: beyond their footprint only by a gripper's size
  double bx = 0, by = 0;
  for (int root : armRoots) {
    const Vec3 base{d->xpos[3 * root], d->xpos[3 * root + 1], d->xpos[3 * root + 2]};
    double reach = 0;
    for (int g = 0; g < m->ngeom; ++g) {
      if (m->body_rootid[m->geom_bodyid[g]] != root) continue;
      const Vec3 at{d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]};
      reach = std::max(reach, std::sqrt(dot(axpy(-1, base, at), axpy(-1, base, at))) + m->geom_rbound[g]);
    }
    WorldBox box{{base[0] - reach, base[1] - reach, base[2]}, {base[0] + reach, base[1] + reach, base[2] + reach}};
    if (!isEmpty(fixtures)) {
      for (std::size_t i = 0; i < 2; ++i) {
        box.lo[i] = std::max(box.lo[i], std::min(base[i], fixtures.lo[i] - kGripperSize));
        box.hi[i] = std::min(box.hi[i], std::max(base[i], fixtures.hi[i] + kGripperSize));
      }
    }
    t.boxes.push_back(box);
    bx += base[0] / static_cast<double>(armRoots.size());
    by += base[1] / static_cast<double>(armRoots.size());
  }

  // people walk round the fixtures to work at them: the fixtures' footprint grown by a stand-off,
  // and where each starts, from the floor to above their head
  double px = 0, py = 0;
  if (!people.empty()) {
    WorldBox walk = emptyBox();
    if (!isEmpty(fixtures)) {
      grow(walk, Vec3{fixtures.lo[0] - kStandOff, fixtures.lo[1] - kStandOff, 0});
      grow(walk, Vec3{fixtures.hi[0] + kStandOff, fixtures.hi[1] + kStandOff, 0});
    }
    for (int b : people) {
      const double x = d->xpos[3 * b], y = d->xpos[3 * b + 1];
      grow(walk, Vec3{x - kPersonRadius, y - kPersonRadius, 0});
      grow(walk, Vec3{x + kPersonRadius, y + kPersonRadius, 0});
      px += x / static_cast<double>(people.size());
      py += y / static_cast<double>(people.size());
    }
    walk.hi[2] = kPersonHeight;
    for (const WorldBox& b : t.boxes) walk.hi[2] = std::max(walk.hi[2], b.hi[2]);
    walk.lo[2] = 0;
    t.boxes.push_back(walk);
  }

  // face the cell from the people's side of the arms; without one of them, from the open side
  const double cx = isEmpty(fixtures) ? 0 : (fixtures.lo[0] + fixtures.hi[0]) / 2;
  const double cy = isEmpty(fixtures) ? 0 : (fixtures.lo[1] + fixtures.hi[1]) / 2;
  std::array<double, 2> dir{0, 0};
  if (!armRoots.empty() && !people.empty())
    dir = {px - bx, py - by};
  else if (!people.empty())
    dir = {px - cx, py - cy};
  else if (!armRoots.empty())
    dir = {cx - bx, cy - by};
  const std::array<double, 2> axis =
      std::hypot(dir[0], dir[1]) > 1e-6 ? unit2(dir[0], dir[1]) : std::array<double, 2>{0, -1};
  // turn towards the side where the fixtures' centre lies, so the cell's far end is seen rather than
  // hidden behind its near arm; counter-clockwise when it lies on the axis
  const double side = axis[0] * (cy - by) - axis[1] * (cx - bx);
  const double turn = (side < -1e-6 ? -kSideView : kSideView) * std::numbers::pi / 180;
  t.facing = {std::cos(turn) * axis[0] - std::sin(turn) * axis[1], std::sin(turn) * axis[0] + std::cos(turn) * axis[1]};
  return t;
}

CameraSpec fitCamera(const mjModel* m, const FramingTargets& targets, int width, int height) {
  // the camera's frame: forward F down kAutoElevation towards -facing, right R, up U
  const double el = -kAutoElevation * std::numbers::pi / 180;
  const Vec3 f{-std::cos(el) * targets.facing[0], -std::cos(el) * targets.facing[1], std::sin(el)};
  const Vec3 up0{-std::sin(el) * -targets.facing[0], -std::sin(el) * -targets.facing[1], std::cos(el)};
  const Vec3 r = cross(f, up0);
  const Vec3 u = cross(r, f);
  const double tv = std::tan(m->vis.global.fovy * std::numbers::pi / 360) * (1 - 2 * kMargin);
  const double th = tv * static_cast<double>(width) / static_cast<double>(height);

  // each side of the view frustum is a plane through the eye; a point is inside when it is behind
  // all four. With the orientation fixed, each side bounds the eye's position linearly, so the
  // nearest eye that sees every corner is where opposite sides touch their outermost corners
  const std::array<Vec3, 4> normals{axpy(-th, f, r), axpy(-th, f, axpy(-2, r, r)), axpy(-tv, f, u),
                                    axpy(-tv, f, axpy(-2, u, u))};
  std::array<double, 4> bound;
  bound.fill(-std::numeric_limits<double>::infinity());
  WorldBox all = emptyBox();
  for (const WorldBox& b : targets.boxes) {
    grow(all, b);
    for (int c = 0; c < 8; ++c) {
      const Vec3 p{(c & 1) ? b.hi[0] : b.lo[0], (c & 2) ? b.hi[1] : b.lo[1], (c & 4) ? b.hi[2] : b.lo[2]};
      for (std::size_t k = 0; k < 4; ++k) bound[k] = std::max(bound[k], dot(p, normals[k]));
    }
  }
  CameraSpec cam;
  cam.free = true;
  if (isEmpty(all)) {
    cam.position = {0, -3, 2};
    cam.target = {0, 0, 0.75};
    return cam;
  }
  const double alpha = (bound[0] - bound[1]) / 2, beta = (bound[2] - bound[3]) / 2;
  const double gamma = std::min(-(bound[0] + bound[1]) / (2 * th), -(bound[2] + bound[3]) / (2 * tv));
  cam.position = axpy(alpha, r, axpy(beta, u, axpy(gamma, f, Vec3{0, 0, 0})));
  // look along F, as far as the middle of the boxes (the distance only sets MuJoCo's orbit radius)
  const Vec3 centre{(all.lo[0] + all.hi[0]) / 2, (all.lo[1] + all.hi[1]) / 2, (all.lo[2] + all.hi[2]) / 2};
  const double depth = std::max(0.5, dot(axpy(-1, cam.position, centre), f));
  cam.target = axpy(depth, f, cam.position);
  return cam;
}

CameraSpec autoCamera(const mjModel* m, const mjData* d, int width, int height) {
  return fitCamera(m, framingTargets(m, d), width, height);
}

std::optional<std::array<double, 2>> projectPoint(const CameraSpec& camera, double fovy, int width, int height,
                                                  const std::array<double, 3>& point) {
  // the frame MuJoCo gives a free camera of this azimuth and elevation
  const Vec3 dir = axpy(-1, camera.position, camera.target);
  const double dist = std::sqrt(dot(dir, dir));
  const double az = std::atan2(dir[1], dir[0]);
  const double el = std::asin(std::clamp(dir[2] / dist, -1.0, 1.0));
  const Vec3 f{std::cos(el) * std::cos(az), std::cos(el) * std::sin(az), std::sin(el)};
  const Vec3 u{-std::sin(el) * std::cos(az), -std::sin(el) * std::sin(az), std::cos(el)};
  const Vec3 r = cross(f, u);
  const Vec3 rel = axpy(-1, camera.position, point);
  const double z = dot(rel, f);
  if (z <= 0) return std::nullopt;
  const double tv = std::tan(fovy * std::numbers::pi / 360);
  const double th = tv * static_cast<double>(width) / static_cast<double>(height);
  return std::array<double, 2>{width / 2.0 * (1 + dot(rel, r) / (z * th)), height / 2.0 * (1 - dot(rel, u) / (z * tv))};
}

}  // namespace workcell::render
