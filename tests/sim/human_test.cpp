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

TEST_F(HumanTest, BodyPointsFollowTheRoot) {
  build();
  wh::HumanProxy proxy(model_.get(), kHuman);
  const auto pts = proxy.bodyPoints(data_.get());
  ASSERT_GE(pts.size(), 8u);
  EXPECT_TRUE(pts.front().isApprox(proxy.rootPosition(data_.get())));
  for (const auto& p : pts) EXPECT_LT((p - proxy.rootPosition(data_.get())).head<2>().norm(), 0.5);
}

}  // namespace
