#include "workcell/human/floor_map.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <string>

namespace workcell::human {

namespace {

using Vec3 = std::array<mjtNum, 3>;

// points in the geom frame whose hull bounds the geom: box corners, or an octagon round each round cap
std::vector<Vec3> boundingPoints(const mjModel* m, int g) {
  const mjtNum* s = m->geom_size + 3 * g;
  std::vector<Vec3> pts;
  auto box = [&](mjtNum x, mjtNum y, mjtNum z) {
    for (const mjtNum sx : {x, -x}) {
      for (const mjtNum sy : {y, -y}) {
        for (const mjtNum sz : {z, -z}) pts.push_back({sx, sy, sz});
      }
    }
  };
  auto octagons = [&](mjtNum r, mjtNum h) {
    // circumscribed, so the octagon holds the circle
    const mjtNum R = r / std::cos(M_PI / 8);
    for (int k = 0; k < 8; ++k) {
      const mjtNum a = M_PI / 8 + k * M_PI / 4;
      pts.push_back({R * std::cos(a), R * std::sin(a), h});
      pts.push_back({R * std::cos(a), R * std::sin(a), -h});
    }
  };
  switch (m->geom_type[g]) {
    case mjGEOM_BOX: box(s[0], s[1], s[2]); break;
    case mjGEOM_ELLIPSOID: box(s[0], s[1], s[2]); break;
    case mjGEOM_CYLINDER: octagons(s[0], s[1]); break;
    case mjGEOM_CAPSULE: octagons(s[0], s[1] + s[0]); break;
    case mjGEOM_SPHERE: octagons(s[0], s[0]); break;
    case mjGEOM_MESH: {
      const int mesh = m->geom_dataid[g];
      if (mesh < 0 || m->mesh_vertnum[mesh] == 0) break;
      Vec3 lo{}, hi{};
      const float* v = m->mesh_vert + 3 * m->mesh_vertadr[mesh];
      for (int i = 0; i < 3; ++i) lo[i] = hi[i] = v[i];
      for (int k = 1; k < m->mesh_vertnum[mesh]; ++k) {
        for (int i = 0; i < 3; ++i) {
          lo[i] = std::min<mjtNum>(lo[i], v[3 * k + i]);
          hi[i] = std::max<mjtNum>(hi[i], v[3 * k + i]);
        }
      }
      for (const mjtNum x : {lo[0], hi[0]}) {
        for (const mjtNum y : {lo[1], hi[1]}) {
          for (const mjtNum z : {lo[2], hi[2]}) pts.push_back({x, y, z});
        }
      }
      break;
    }
    case mjGEOM_PLANE:
    case mjGEOM_HFIELD: break;
    default: box(m->geom_rbound[g], m->geom_rbound[g], m->geom_rbound[g]); break;
  }
  return pts;
}

}  // namespace

bool isStaticBody(const mjModel* m, int b) {
  for (; b > 0; b = m->body_parentid[b]) {
    if (m->body_jntnum[b] > 0 || m->body_mocapid[b] >= 0) return false;
  }
  return true;
}

std::vector<Footprint> fixtureFootprints(const mjModel* m, const mjData* d) {
  // world frames of the static bodies, composed as mj_kinematics does when no data is given
  std::vector<mjtNum> xpos(3 * m->nbody, 0), xquat(4 * m->nbody, 0), xmat(9 * m->nbody, 0);
  if (d == nullptr) {
    xquat[0] = 1;
    mju_quat2Mat(xmat.data(), xquat.data());
    for (int b = 1; b < m->nbody; ++b) {
      if (!isStaticBody(m, b)) continue;
      const int p = m->body_parentid[b];
      mju_mulMatVec(xpos.data() + 3 * b, xmat.data() + 9 * p, m->body_pos + 3 * b, 3, 3);
      mju_addTo3(xpos.data() + 3 * b, xpos.data() + 3 * p);
      mju_mulQuat(xquat.data() + 4 * b, xquat.data() + 4 * p, m->body_quat + 4 * b);
      mju_normalize4(xquat.data() + 4 * b);
      mju_quat2Mat(xmat.data() + 9 * b, xquat.data() + 4 * b);
    }
  }
  std::vector<Footprint> out;
  for (int g = 0; g < m->ngeom; ++g) {
    const int b = m->geom_bodyid[g];
    if ((m->geom_contype[g] & kStaticContactBit) == 0 || !isStaticBody(m, b)) continue;
    const std::vector<Vec3> local = boundingPoints(m, g);
    if (local.empty()) continue;
    mjtNum gpos[3], gmat[9];
    if (d != nullptr) {
      mju_copy3(gpos, d->geom_xpos + 3 * g);
      mju_copy(gmat, d->geom_xmat + 9 * g, 9);
    } else {
      mjtNum gquat[4];
      mju_mulMatVec(gpos, xmat.data() + 9 * b, m->geom_pos + 3 * g, 3, 3);
      mju_addTo3(gpos, xpos.data() + 3 * b);
      mju_mulQuat(gquat, xquat.data() + 4 * b, m->geom_quat + 4 * g);
      mju_normalize4(gquat);
      mju_quat2Mat(gmat, gquat);
    }
    Footprint f;
    double bottom = std::numeric_limits<double>::infinity();
    f.top = -std::numeric_limits<double>::infinity();
    for (const Vec3& q : local) {
      mjtNum w[3];
      for (int i = 0; i < 3; ++i) w[i] = gpos[i] + (gmat[3 * i] * q[0] + gmat[3 * i + 1] * q[1] + gmat[3 * i + 2] * q[2]);
      f.corners.emplace_back(w[0], w[1]);
      f.top = std::max(f.top, w[2]);
      bottom = std::min(bottom, w[2]);
    }
    if (f.top <= kStepOverHeight || bottom >= kHeadroom) continue;
    const char* gname = mj_id2name(m, mjOBJ_GEOM, g);
    const char* bname = mj_id2name(m, mjOBJ_BODY, b);
    f.name = b != 0 && bname != nullptr ? bname : gname != nullptr ? gname : "geom " + std::to_string(g);
    f.corners = convexHull(std::move(f.corners));
    out.push_back(std::move(f));
  }
  return out;
}

FloorMap floorMapOf(const mjModel* m, double clearance) { return FloorMap(fixtureFootprints(m), clearance); }

}  // namespace workcell::human
