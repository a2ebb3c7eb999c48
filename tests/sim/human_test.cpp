#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>
#include <string>
#include <vector>

#include "../support/mujoco_test.hpp"
#include "workcell/human/human_proxy.hpp"
#include "workcell/mujoco/compile.hpp"
#include "workcell/sim/scene.hpp"

namespace ws = workcell::sim;
namespace wh = workcell::human;
namespace job = workcell::job;
using ::testing::HasSubstr;

namespace {

constexpr double kDt = 0.002;
constexpr const char* kHuman = "worker";
const std::array<double, 3> kStart{0.0, 1.4, 0.0};

// Compiles the workcell with one person and the parts.
ws::ModelPtr buildHumanScene(const std::string& human, const std::array<double, 3>& start,
                         const std::vector<ws::PartSpec>& parts, std::string* xml_out = nullptr) {
  // one way to compose a scene: the scene builder, with a person facing the table centre
  ws::SceneSpec spec;
  spec.parts = parts;
  spec.humans.push_back({human, start, std::atan2(-start[1], -start[0])});
  ws::Scene scene = ws::buildScene(spec);
  if (xml_out != nullptr) *xml_out = std::move(scene.xml);
  return std::move(scene.model);
}


// every test fails on any MuJoCo warning
class HumanTest : public workcell::testing::MujocoTest {
 protected:
  // one cube on the +y half of the table
  void build() {
    model_ = buildHumanScene(kHuman, kStart, {{"cube", "cube", {0.3, 0.25, 0.775}}});
    data_ = ws::makeData(model_.get());
    mj_forward(model_.get(), data_.get());
  }

  // steps the runner with physics until it ends; each() sees the state before every mj_step
  wh::SkillOutcome run(wh::HumanSkillRunner& runner, double max_time = 30.0,
                       const std::function<void()>& each = {}) {
    mjModel* m = model_.get();
    mjData* d = data_.get();
    while (d->time < max_time) {
      if (auto out = runner.step(m, d, d->time, kDt)) {
        end_time_ = d->time;
        return *out;
      }
      if (each) each();
      mj_step(m, d);
    }
    return {false, "timeout"};
  }

  ws::ModelPtr model_;
  ws::DataPtr data_;
  double end_time_ = 0;
};

double distToTable(const Eigen::Vector3d& p) {
  const double dx = std::max(0.0, std::abs(p.x()) - 0.8);
  const double dy = std::max(0.0, std::abs(p.y()) - 0.4);
  return std::hypot(dx, dy);
}

Eigen::Vector3d bodyPos(const mjData* d, int b) { return {d->xpos[3 * b], d->xpos[3 * b + 1], d->xpos[3 * b + 2]}; }

TEST_F(HumanTest, MjcfHasMocapBodiesAndInactiveWelds) {
  std::string xml;
  model_ = buildHumanScene(kHuman, kStart, {{"cube", "", {0.3, 0.25, 0.775}}}, &xml);
  EXPECT_THAT(xml, HasSubstr("name=\"worker_holds_part_cube_1\""));
  const mjModel* m = model_.get();
  const int root = mj_name2id(m, mjOBJ_BODY, "worker");
  const int hand = mj_name2id(m, mjOBJ_BODY, "worker_hand");
  ASSERT_GE(root, 0);
  ASSERT_GE(hand, 0);
  EXPECT_GE(m->body_mocapid[root], 0);
  EXPECT_GE(m->body_mocapid[hand], 0);
  const int w = mj_name2id(m, mjOBJ_EQUALITY, "worker_holds_part_cube_1");
  ASSERT_GE(w, 0);
  EXPECT_EQ(m->eq_active[w], 0);
  for (int g = 0; g < m->ngeom; ++g) {
    if (m->geom_bodyid[g] != root && m->geom_bodyid[g] != hand) continue;
    EXPECT_EQ(m->geom_contype[g], 16);
    EXPECT_EQ(m->geom_conaffinity[g], 2);
  }
  wh::HumanProxy proxy(m, kHuman);
  EXPECT_EQ(proxy.weldFor("part_cube_1"), w);
  EXPECT_THROW(wh::HumanProxy(m, "nobody"), std::runtime_error);
}

TEST_F(HumanTest, WalksAroundTheTableAtWalkingSpeed) {
  build();
  wh::HumanProxy proxy(model_.get(), kHuman);
  wh::HumanSkillRunner runner(proxy, {job::GotoSkill{.position = job::Vec3{0.5, -1.2, 0}}});
  std::vector<Eigen::Vector3d> samples;
  int n = 0;
  const auto out = run(runner, 20.0, [&] {
    if (n++ % 5 == 0) samples.push_back(proxy.rootPosition(data_.get()));
  });
  ASSERT_TRUE(out.ok) << out.reason;
  ASSERT_GT(samples.size(), 10u);
  double min_dist = 1e9, max_speed = 0, max_x = -1e9;
  int at_speed = 0;
  for (size_t i = 0; i < samples.size(); ++i) {
    min_dist = std::min(min_dist, distToTable(samples[i]));
    max_x = std::max(max_x, samples[i].x());
    if (i == 0) continue;
    const double v = (samples[i] - samples[i - 1]).norm() / 0.01;
    max_speed = std::max(max_speed, v);
    if (std::abs(v - 1.2) < 0.02) ++at_speed;
  }
  EXPECT_GE(min_dist, 0.3);
  EXPECT_NEAR(max_speed, 1.2, 0.02);
  EXPECT_GT(at_speed, 50);  // at least half a second of straight walking at speed
  EXPECT_GT(max_x, 1.0);    // the shorter way round is by +x
  const wh::HumanPose end = proxy.pose(data_.get());
  EXPECT_NEAR(end.root.x(), 0.5, 1e-6);
  EXPECT_NEAR(end.root.y(), -1.2, 1e-6);
  EXPECT_NEAR(end.yaw, std::numbers::pi / 2, 1e-6);  // faces the table
  expectNoSimWarnings(data_.get());
}

TEST_F(HumanTest, ReachEndsOnTarget) {
  build();
  wh::HumanProxy proxy(model_.get(), kHuman);
  wh::HumanSkillRunner runner(proxy, {job::ReachSkill{.position = {0.2, 0.9, 1.1}}});
  const auto est = runner.estimate(data_.get());
  ASSERT_TRUE(est);
  const auto out = run(runner);
  ASSERT_TRUE(out.ok) << out.reason;
  EXPECT_NEAR(end_time_, *est, kDt + 1e-9);
  mj_forward(model_.get(), data_.get());
  EXPECT_LT((bodyPos(data_.get(), proxy.handBody()) - Eigen::Vector3d(0.2, 0.9, 1.1)).norm(), 0.005);
}

TEST_F(HumanTest, PicksCarriesAndPlacesAPart) {
  build();
  mjModel* m = model_.get();
  mjData* d = data_.get();
  wh::HumanProxy proxy(m, kHuman);
  const int w = proxy.weldFor("cube");
  const int cube = mj_name2id(m, mjOBJ_BODY, "cube");
  const int slot = mj_name2id(m, mjOBJ_SITE, "slot_2");
  ASSERT_GE(w, 0);
  wh::HumanSkillRunner runner(proxy, {job::PickSkill{.part = "cube"}, job::PlaceSkill{.part = "cube", .slot = "slot_2"}});
  ASSERT_TRUE(runner.estimate(d));
  double worst = 0, worst_residual = 0, attach_residual = -1;
  int carried = 0;
  bool moved_while_held = false;
  Eigen::Vector3d first_held;
  const auto out = run(runner, 30.0, [&] {
    if (!m->eq_active[w]) return;
    mj_forward(m, d);
    // the weld's own residual shows the relpose layout was written right
    for (int i = 0; i < d->nefc; ++i) {
      if (d->efc_type[i] == mjCNSTR_EQUALITY && d->efc_id[i] == w) {
        worst_residual = std::max(worst_residual, std::abs(d->efc_pos[i]));
        if (carried == 0) attach_residual = std::max(attach_residual, std::abs(d->efc_pos[i]));
      }
    }
    const Eigen::Vector3d hp = bodyPos(d, proxy.handBody());
    const wh::HumanPose pose = proxy.pose(d);
    const Eigen::Vector3d rel = bodyPos(d, cube) - hp;
    const double c = std::cos(-pose.yaw), s = std::sin(-pose.yaw);
    const Eigen::Vector3d local(c * rel.x() - s * rel.y(), s * rel.x() + c * rel.y(), rel.z());
    const mjtNum* relpose = m->eq_data + mjNEQDATA * w + 3;
    worst = std::max(worst, (local - Eigen::Vector3d(relpose[0], relpose[1], relpose[2])).norm());
    if (carried++ == 0) first_held = bodyPos(d, cube);
    if ((bodyPos(d, cube) - first_held).norm() > 0.2) moved_while_held = true;
  });
  ASSERT_TRUE(out.ok) << out.reason;
  EXPECT_GT(carried, 100);
  EXPECT_TRUE(moved_while_held);
  EXPECT_LT(worst, 0.01) << "part drifted in the hand frame while carried";
  RecordProperty("carry_drift_mm", std::to_string(worst * 1000));
  EXPECT_LT(worst_residual, 0.01);
  // the frozen relpose is exact at the grasp, so eq_data was written in the 2.2.2 layout
  EXPECT_GE(attach_residual, 0.0);
  EXPECT_LT(attach_residual, 1e-6);
  EXPECT_EQ(m->eq_active[w], 0);
  // let it settle after the release
  for (int i = 0; i < 250; ++i) mj_step(m, d);
  const Eigen::Vector3d target(d->site_xpos[3 * slot], d->site_xpos[3 * slot + 1], d->site_xpos[3 * slot + 2] + 0.025);
  EXPECT_LT((bodyPos(d, cube) - target).norm(), 0.02);
  expectNoSimWarnings(d);
}

TEST_F(HumanTest, WorkTakesItsDurationAndMovesTheHand) {
  build();
  wh::HumanProxy proxy(model_.get(), kHuman);
  wh::HumanSkillRunner runner(proxy, {job::WorkSkill{.duration = 2.0}});
  const Eigen::Vector3d h0 = proxy.pose(data_.get()).hand;
  double max_move = 0;
  const auto out = run(runner, 10.0, [&] { max_move = std::max(max_move, (proxy.pose(data_.get()).hand - h0).norm()); });
  ASSERT_TRUE(out.ok) << out.reason;
  EXPECT_NEAR(end_time_, 2.0, kDt + 1e-9);
  EXPECT_GT(max_move, 0.05);
}

std::vector<job::Skill> sequence() {
  return {job::GotoSkill{.to = "bin_right"}, job::ReachSkill{.position = {0.7, 0.3, 0.95}}, job::WorkSkill{.duration = 1}};
}

TEST_F(HumanTest, PaceStretchesTheSequence) {
  build();
  wh::HumanProxy proxy(model_.get(), kHuman);
  wh::HumanSkillRunner nominal(proxy, sequence());
  const auto est = nominal.estimate(data_.get());
  ASSERT_TRUE(est);
  ASSERT_TRUE(run(nominal).ok);
  const double t1 = end_time_;
  EXPECT_NEAR(t1, *est, kDt + 1e-9);

  build();
  wh::HumanProxy slow_proxy(model_.get(), kHuman);
  wh::HumanSkillRunner slow(slow_proxy, sequence(), 1.5);
  ASSERT_TRUE(run(slow).ok);
  EXPECT_NEAR(end_time_, 1.5 * t1, 2 * kDt);
}

TEST_F(HumanTest, IsDeterministic) {
  auto once = [&] {
    build();
    wh::HumanProxy proxy(model_.get(), kHuman);
    std::vector<job::Skill> skills = sequence();
    skills.insert(skills.begin(), {job::PickSkill{.part = "cube"}, job::PlaceSkill{.part = "cube", .position = job::Vec3{0.1, 0.2, 0}, .on_table = true}});
    wh::HumanSkillRunner runner(proxy, skills);
    std::vector<double> trace;
    EXPECT_TRUE(run(runner, 40.0, [&] {
      const mjData* d = data_.get();
      trace.insert(trace.end(), d->mocap_pos, d->mocap_pos + 3 * model_->nmocap);
      trace.insert(trace.end(), d->qpos, d->qpos + model_->nq);
    }).ok);
    return trace;
  };
  const auto a = once();
  const auto b = once();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_TRUE(a == b);
}

TEST_F(HumanTest, FailsOnUnknownNamesAndUnreachableTargets) {
  build();
  wh::HumanProxy proxy(model_.get(), kHuman);
  {
    wh::HumanSkillRunner runner(proxy, {job::GotoSkill{.to = "nowhere"}});
    std::string reason;
    EXPECT_FALSE(runner.estimate(data_.get(), &reason));
    EXPECT_THAT(reason, HasSubstr("nowhere"));
    const auto out = run(runner);
    EXPECT_FALSE(out.ok);
    EXPECT_THAT(out.reason, HasSubstr("nowhere"));
  }
  {
    wh::HumanSkillRunner runner(proxy, {job::PickSkill{.part = "ghost"}});
    EXPECT_FALSE(run(runner).ok);
  }
  {
    wh::HumanSkillRunner runner(proxy, {job::ReachSkill{.position = {0, 0, 0.2}}});
    const auto out = run(runner);
    EXPECT_FALSE(out.ok);
    EXPECT_THAT(out.reason, HasSubstr("too far"));
  }
}

// Tests that the map of the shipped workcell is its table: the legs, bins and tray lie within it.
TEST_F(HumanTest, ShippedSceneMapIsTheTable) {
  build();
  wh::HumanProxy proxy(model_.get(), kHuman);
  const wh::FloorMap& map = proxy.floorMap();
  ASSERT_EQ(map.regions().size(), map.footprints().size());
  // the table top's footprint, exactly, with the table's height
  const auto table = std::find_if(map.footprints().begin(), map.footprints().end(),
                                  [](const wh::Footprint& f) { return f.corners.size() == 4 && f.corners[0] == Eigen::Vector2d(0.8, 0.4); });
  ASSERT_NE(table, map.footprints().end());
  EXPECT_EQ(table->corners[2], Eigen::Vector2d(-0.8, -0.4));
  EXPECT_EQ(table->top, 0.75);
  EXPECT_EQ(table->name, "table");
  for (const auto& f : map.footprints()) {
    for (const auto& c : f.corners) {
      EXPECT_LE(std::abs(c.x()), 0.8) << f.name;
      EXPECT_LE(std::abs(c.y()), 0.4) << f.name;
    }
  }
  // one region is planned round: the table's, grown by the clearance with square corners
  EXPECT_TRUE(map.blocked({1.14, 0.74}));
  EXPECT_FALSE(map.blocked({1.16, 0.0}));
  EXPECT_FALSE(map.blocked({0.0, 0.76}));
  const auto path = map.planPath({0, 1.4}, {0.5, -1.2});
  ASSERT_TRUE(path);
  ASSERT_EQ(path->size(), 3u);
  EXPECT_EQ((*path)[0], Eigen::Vector2d(1.15, 0.75));
  EXPECT_EQ((*path)[1], Eigen::Vector2d(1.15, -0.75));
  // the person and the cube are not fixtures; the bins and tray are surfaces over the table
  EXPECT_DOUBLE_EQ(*map.surfaceTop({0.3, 0.25}), 0.75);
  EXPECT_NEAR(*map.surfaceTop({0.6, 0.15}), 0.76, 1e-9);
  EXPECT_FALSE(map.surfaceTop({0, 1.4}));
}

// two tables across an aisle 1.0 m wide (room for the 0.35 m clearances), the second higher, with a
// cylinder post and a turned crate by them; one person and a cube on the second table
std::string twoTables(const std::array<double, 3>& start) {
  return R"(<mujoco model="two_tables">
  <compiler angle="radian"/>
  <option timestep="0.002"/>
  <default>
    <default class="static"><geom contype="1" conaffinity="0" condim="3"/></default>
  </default>
  <worldbody>
    <geom name="floor" class="static" type="plane" size="5 5 0.1"/>
    <body name="north" pos="0 0.9 0">
      <geom name="north_top" class="static" type="box" size="0.8 0.4 0.02" pos="0 0 0.73"/>
      <geom name="north_leg" class="static" type="box" size="0.03 0.03 0.355" pos="0.75 0.35 0.355"/>
    </body>
    <body name="south" pos="0 -0.9 0">
      <geom name="south_top" class="static" type="box" size="0.8 0.4 0.02" pos="0 0 0.88"/>
    </body>
    <geom name="post" class="static" type="cylinder" size="0.1 0.6" pos="2.5 2.5 0.6"/>
    <body name="crate" pos="-2.5 -2.5 0" euler="0 0 0.6">
      <geom name="crate_box" class="static" type="box" size="0.3 0.2 0.25" pos="0.1 0 0.25"/>
    </body>
    <geom name="mat" class="static" type="box" size="0.5 0.5 0.005" pos="-2 2 0.005"/>
)" + ws::partToMjcf(ws::partKind("cube"), "cube", {0.3, -0.75, 0.9 + 0.025 + 0.001}) +
         wh::humanToMjcf(kHuman, start, 0.0) + R"(  </worldbody>
  <equality>
)" + wh::humanWeldsMjcf(kHuman, {"cube"}) +
         R"(  </equality>
</mujoco>
)";
}

// Tests that the footprints composed from the model alone equal those from the kinematics.
TEST_F(HumanTest, FootprintsFromTheModelMatchTheKinematics) {
  model_ = workcell::mujoco::compileModel(twoTables({-2.0, 0.0, 0.0}), "two_tables.xml");
  data_ = ws::makeData(model_.get());
  mj_forward(model_.get(), data_.get());
  const auto composed = wh::fixtureFootprints(model_.get());
  const auto read = wh::fixtureFootprints(model_.get(), data_.get());
  // the floor and the mat are stepped on; the person and the cube move (world geoms come first)
  std::vector<std::string> names;
  for (const auto& f : composed) names.push_back(f.name);
  EXPECT_THAT(names, ::testing::ElementsAre("post", "north", "north", "south", "crate"));
  ASSERT_EQ(composed.size(), read.size());
  for (std::size_t i = 0; i < composed.size(); ++i) {
    EXPECT_NEAR(composed[i].top, read[i].top, 1e-12);
    ASSERT_EQ(composed[i].corners.size(), read[i].corners.size());
    for (std::size_t k = 0; k < composed[i].corners.size(); ++k) EXPECT_LT((composed[i].corners[k] - read[i].corners[k]).norm(), 1e-12);
  }
  // the post's octagon holds its circle; the turned crate is a turned rectangle
  EXPECT_EQ(composed[0].corners.size(), 8u);
  for (const auto& c : composed[0].corners) EXPECT_GE((c - Eigen::Vector2d(2.5, 2.5)).norm(), 0.1);
  EXPECT_EQ(composed[4].corners.size(), 4u);
  EXPECT_NEAR(composed[4].top, 0.5, 1e-12);
}

// Tests that a person walks straight along the aisle between two tables, and round a table to reach
// behind it, never closer to a table than the clearance allows.
TEST_F(HumanTest, WalksBetweenTwoTables) {
  model_ = workcell::mujoco::compileModel(twoTables({-2.0, 0.0, 0.0}), "two_tables.xml");
  data_ = ws::makeData(model_.get());
  mj_forward(model_.get(), data_.get());
  wh::HumanProxy proxy(model_.get(), kHuman);
  wh::HumanSkillRunner runner(proxy, {job::GotoSkill{.position = job::Vec3{2.0, 0.0, 0}},
                                      job::GotoSkill{.position = job::Vec3{0.0, 1.8, 0}}});
  auto distToTables = [](const Eigen::Vector3d& p) {
    auto dist = [&](double cy) { return std::hypot(std::max(0.0, std::abs(p.x()) - 0.8), std::max(0.0, std::abs(p.y() - cy) - 0.4)); };
    return std::min(dist(0.9), dist(-0.9));
  };
  double min_dist = 1e9, max_abs_y_in_aisle = 0, to_corner = 1e9;
  bool reached_aisle_end = false;
  const auto out = run(runner, 30.0, [&] {
    const Eigen::Vector3d r = proxy.rootPosition(data_.get());
    min_dist = std::min(min_dist, distToTables(r));
    if (!reached_aisle_end) max_abs_y_in_aisle = std::max(max_abs_y_in_aisle, std::abs(r.y()));
    if ((r.head<2>() - Eigen::Vector2d(2.0, 0.0)).norm() < 1e-9) reached_aisle_end = true;
    to_corner = std::min(to_corner, (r.head<2>() - Eigen::Vector2d(1.15, 1.65)).norm());
  });
  ASSERT_TRUE(out.ok) << out.reason;
  EXPECT_TRUE(reached_aisle_end);
  EXPECT_LT(max_abs_y_in_aisle, 1e-9);  // straight down the aisle
  EXPECT_GE(min_dist, 0.35 - 1e-6);
  EXPECT_LT(to_corner, 0.02);  // round the +x end of the north table, by its clearance's corner
  const wh::HumanPose end = proxy.pose(data_.get());
  EXPECT_NEAR(end.root.x(), 0.0, 1e-9);
  EXPECT_NEAR(end.root.y(), 1.8, 1e-9);
  EXPECT_NEAR(end.yaw, -std::numbers::pi / 2, 1e-6);  // faces the north table
  expectNoSimWarnings(data_.get());
}

// Tests that a place "on the table" sets the part on the top of the fixture under it (the higher
// second table here), and that a place over the bare floor fails with a reason.
TEST_F(HumanTest, PlacesOnTheSurfaceUnderThePoint) {
  model_ = workcell::mujoco::compileModel(twoTables({0.0, -1.8, 0.0}), "two_tables.xml");
  data_ = ws::makeData(model_.get());
  mj_forward(model_.get(), data_.get());
  wh::HumanProxy proxy(model_.get(), kHuman);
  {
    wh::HumanSkillRunner runner(proxy, {job::PickSkill{.part = "cube"},
                                        job::PlaceSkill{.part = "cube", .position = job::Vec3{-0.3, -0.75, 0}, .on_table = true}});
    const auto out = run(runner, 30.0);
    ASSERT_TRUE(out.ok) << out.reason;
    for (int i = 0; i < 250; ++i) mj_step(model_.get(), data_.get());
    const int cube = mj_name2id(model_.get(), mjOBJ_BODY, "cube");
    EXPECT_LT((bodyPos(data_.get(), cube) - Eigen::Vector3d(-0.3, -0.75, 0.925)).norm(), 0.02);
  }
  {
    wh::HumanSkillRunner runner(proxy, {job::PickSkill{.part = "cube"},
                                        job::PlaceSkill{.part = "cube", .position = job::Vec3{0.0, 0.0, 0}, .on_table = true}});
    std::string reason;
    EXPECT_FALSE(runner.estimate(data_.get(), &reason));
    EXPECT_THAT(reason, HasSubstr("no surface under (0, 0)"));
    const auto out = run(runner, 60.0);
    EXPECT_FALSE(out.ok);
    EXPECT_THAT(out.reason, HasSubstr("no surface under"));
  }
}

// Tests that the hold starts only with the hand in contact: at the step the weld turns on, MuJoCo has
// a contact between the hand and the part, and the hand is no more than 1 mm into it.
TEST_F(HumanTest, TheHandTouchesThePartWhenTheHoldStarts) {
  build();
  wh::HumanProxy proxy(model_.get(), kHuman);
  const int weld = proxy.weldFor("cube");
  const int cube = mj_name2id(model_.get(), mjOBJ_BODY, "cube");
  ASSERT_GE(weld, 0);
  wh::HumanSkillRunner runner(proxy, {job::PickSkill{.part = "cube"}});
  bool was_active = false, checked = false;
  const auto out = run(runner, 30.0, [&] {
    const bool active = model_->eq_active[weld] != 0;
    if (active && !was_active) {
      checked = true;
      double depth = -1;
      for (int c = 0; c < data_->ncon; ++c) {
        const mjContact& con = data_->contact[c];
        const int b1 = model_->geom_bodyid[con.geom1], b2 = model_->geom_bodyid[con.geom2];
        if ((b1 == proxy.handBody() && b2 == cube) || (b1 == cube && b2 == proxy.handBody())) depth = std::max(depth, -con.dist);
      }
      EXPECT_GE(depth, 0.0) << "no contact between the hand and the part when the hold started";
      EXPECT_LT(depth, 0.001);
    }
    was_active = active;
  });
  ASSERT_TRUE(out.ok) << out.reason;
  EXPECT_TRUE(checked) << "the hold never started";
}

// Tests that the working arm follows the hand: the upper arm starts at the shoulder, the forearm ends at
// the hand, they meet at an elbow bent down (the segments keep their lengths) for a reach within the
// arm's length, and lie straight along the reach beyond it.
TEST_F(HumanTest, TheWorkingArmFollowsTheHand) {
  build();
  wh::HumanProxy proxy(model_.get(), kHuman);
  const int upper = mj_name2id(model_.get(), mjOBJ_GEOM, (std::string(kHuman) + "_upper_arm_right").c_str());
  const int fore = mj_name2id(model_.get(), mjOBJ_GEOM, (std::string(kHuman) + "_lower_arm_right").c_str());
  ASSERT_GE(upper, 0);
  ASSERT_GE(fore, 0);
  // a capsule's two axis ends in the world, the one nearer `first` first (MuJoCo may turn the axis)
  auto ends = [&](int g, const Eigen::Vector3d& first) {
    const Eigen::Vector3d c(data_->geom_xpos + 3 * g);
    const Eigen::Vector3d z(data_->geom_xmat[9 * g + 2], data_->geom_xmat[9 * g + 5], data_->geom_xmat[9 * g + 8]);
    const double half = model_->geom_size[3 * g + 1];
    const Eigen::Vector3d a = c - half * z, b = c + half * z;
    return (a - first).norm() <= (b - first).norm() ? std::pair{a, b} : std::pair{b, a};
  };
  wh::HumanPose pose = proxy.pose(data_.get());
  const Eigen::Vector3d shoulder = wh::HumanProxy::shoulder(pose);
  for (const Eigen::Vector3d& offset : {Eigen::Vector3d(0.3, 0.3, -0.4), Eigen::Vector3d(-0.2, 0.5, -0.2)}) {
    pose.hand = shoulder + offset;  // 0.58 and 0.57 m: within the 0.62 m arm
    proxy.setPose(data_.get(), pose);
    mj_forward(model_.get(), data_.get());
    const auto [u0, u1] = ends(upper, shoulder);
    const auto [f0, f1] = ends(fore, u1);
    EXPECT_LT((u0 - shoulder).norm(), 1e-6);
    EXPECT_LT((f1 - pose.hand).norm(), 1e-6);
    EXPECT_LT((u1 - f0).norm(), 1e-6) << "the elbow is one point";
    EXPECT_NEAR((u1 - u0).norm(), wh::HumanProxy::kUpperArm, 1e-6);
    EXPECT_LT(u1.z(), (shoulder.z() + pose.hand.z()) / 2) << "the elbow bends down";
  }
  pose.hand = shoulder + Eigen::Vector3d(0.0, 1.0, -0.3);  // 1.04 m: a leaning reach
  proxy.setPose(data_.get(), pose);
  mj_forward(model_.get(), data_.get());
  const auto [u0, u1] = ends(upper, shoulder);
  const auto [f0, f1] = ends(fore, shoulder);
  EXPECT_LT((f1 - pose.hand).norm(), 1e-6);
  const Eigen::Vector3d along = (pose.hand - shoulder).normalized();
  EXPECT_NEAR((u1 - u0).normalized().dot(along), 1.0, 1e-9);
  EXPECT_NEAR((f1 - f0).normalized().dot(along), 1.0, 1e-9);
}

TEST_F(HumanTest, BodyPointsFollowTheRoot) {
  build();
  wh::HumanProxy proxy(model_.get(), kHuman);
  const auto pts = proxy.bodyPoints(data_.get());
  ASSERT_GE(pts.size(), 8u);
  EXPECT_TRUE(pts.front().isApprox(proxy.rootPosition(data_.get())));
  for (const auto& p : pts) EXPECT_LT((p - proxy.rootPosition(data_.get())).head<2>().norm(), 0.5);
}

}  // namespace
