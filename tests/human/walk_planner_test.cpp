// The person's walk planner on its own: floor maps from footprints, no MuJoCo scene needed.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "workcell/human/walk_planner.hpp"

namespace workcell::human {
namespace {

// an axis-aligned fixture of centre (x, y), half sizes (hx, hy) and top z
Footprint rect(double x, double y, double hx, double hy, double top = 0.75, const std::string& name = "table") {
  return {{{x + hx, y + hy}, {x - hx, y + hy}, {x - hx, y - hy}, {x + hx, y - hy}}, top, name};
}

// the shipped workcell's table: 1.6 by 0.8, centred at the origin
FloorMap shippedTable() { return FloorMap({rect(0, 0, 0.8, 0.4)}); }

double lengthOf(const Eigen::Vector2d& from, const std::vector<Eigen::Vector2d>& path) {
  double length = 0;
  Eigen::Vector2d a = from;
  for (const auto& b : path) {
    length += (b - a).norm();
    a = b;
  }
  return length;
}

// samples every segment of the path: no point strictly inside an inflated footprint
void expectClear(const FloorMap& map, const Eigen::Vector2d& from, const std::vector<Eigen::Vector2d>& path) {
  Eigen::Vector2d a = from;
  for (const auto& b : path) {
    for (int k = 0; k <= 50; ++k) {
      const Eigen::Vector2d p = a + (b - a) * (k / 50.0);
      EXPECT_FALSE(map.blocked(p, 1e-5)) << "at (" << p.x() << ", " << p.y() << ")";
    }
    a = b;
  }
}

// Tests that the hull drops inner and repeated points and runs counter-clockwise from the rightmost.
TEST(ConvexHullTest, CounterClockwiseFromTheRightmostPoint) {
  const auto hull = convexHull({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {1, 1}, {0.5, 0}});
  ASSERT_EQ(hull.size(), 4u);
  EXPECT_EQ(hull[0], Eigen::Vector2d(1, 1));
  EXPECT_EQ(hull[1], Eigen::Vector2d(0, 1));
  EXPECT_EQ(hull[2], Eigen::Vector2d(0, 0));
  EXPECT_EQ(hull[3], Eigen::Vector2d(1, 0));
}

// Tests that a rectangle grows by the clearance on every side with square corners, exactly.
TEST(FloorMapTest, InflatesARectangleWithSquareCorners) {
  const FloorMap map = shippedTable();
  ASSERT_EQ(map.regions().size(), 1u);
  const auto& c = map.regions()[0].corners;
  ASSERT_EQ(c.size(), 4u);
  EXPECT_EQ(c[0], Eigen::Vector2d(0.8 + kClearance, 0.4 + kClearance));
  EXPECT_EQ(c[2], Eigen::Vector2d(-(0.8 + kClearance), -(0.4 + kClearance)));
  EXPECT_TRUE(map.blocked({1.14, 0.74}));
  EXPECT_FALSE(map.blocked({1.16, 0.0}));
}

// Tests that a sharp corner is bevelled: no inflated corner lies much farther than the clearance.
TEST(FloorMapTest, BevelsSharpCorners) {
  const FloorMap map({{{{0, 0}, {2, 0}, {0, 0.3}}, 0.8, "wedge"}});
  for (const auto& c : map.regions()[0].corners) {
    const double d = std::min({c.norm(), (c - Eigen::Vector2d(2, 0)).norm(), (c - Eigen::Vector2d(0, 0.3)).norm()});
    EXPECT_LT(d, 2.0 * kClearance);
  }
}

// Tests that a walk across the table goes round it by the shorter side through the inflated corners.
TEST(WalkPlannerTest, GoesRoundTheTable) {
  const FloorMap map = shippedTable();
  const Eigen::Vector2d from(0, 1.4), to(0.5, -1.2);
  const auto path = map.planPath(from, to);
  ASSERT_TRUE(path);
  ASSERT_EQ(path->size(), 3u);
  EXPECT_EQ((*path)[0], Eigen::Vector2d(1.15, 0.75));
  EXPECT_EQ((*path)[1], Eigen::Vector2d(1.15, -0.75));
  EXPECT_EQ((*path)[2], to);
  expectClear(map, from, *path);
}

// Tests that the shortest walk past two separate tables runs along their far sides.
TEST(WalkPlannerTest, GoesRoundTwoSeparateTables) {
  const FloorMap map({rect(-1.5, 0, 0.5, 0.5), rect(1.5, 0, 0.5, 0.5)});
  const Eigen::Vector2d from(-3, 0), to(3, 0);
  const auto path = map.planPath(from, to);
  ASSERT_TRUE(path);
  expectClear(map, from, *path);
  // over the tops (or under the bottoms) of both clearances: 0.5 + 0.35 from each centre line
  EXPECT_NEAR(lengthOf(from, *path), 2 * std::hypot(0.65, 0.85) + 4.7, 1e-9);
  // from between the tables to beyond the second: round that one only
  const auto mid = map.planPath({0, 0}, to);
  ASSERT_TRUE(mid);
  expectClear(map, {0, 0}, *mid);
  EXPECT_NEAR(lengthOf({0, 0}, *mid), std::hypot(0.65, 0.85) + 1.7 + std::hypot(0.65, 0.85), 1e-9);
}

// Tests that a gap wider than twice the clearance is walked straight through.
TEST(WalkPlannerTest, WalksThroughAWideGap) {
  const FloorMap map({rect(0, 1.0, 1.0, 0.5), rect(0, -1.0, 1.0, 0.5)});  // a 1.0 m gap
  const auto path = map.planPath({-2, 0}, {2, 0});
  ASSERT_TRUE(path);
  ASSERT_EQ(path->size(), 1u);
  EXPECT_EQ(path->front(), Eigen::Vector2d(2, 0));
}

// Tests that a gap narrower than twice the clearance is closed: the walk goes round both tables.
TEST(WalkPlannerTest, GoesRoundANarrowGap) {
  const FloorMap map({rect(0, 0.8, 1.0, 0.5), rect(0, -0.8, 1.0, 0.5)});  // a 0.6 m gap
  EXPECT_TRUE(map.blocked({0, 0}));
  const Eigen::Vector2d from(-2, 0), to(2, 0);
  const auto path = map.planPath(from, to);
  ASSERT_TRUE(path);
  expectClear(map, from, *path);
  EXPECT_NEAR(lengthOf(from, *path), 2 * std::hypot(0.65, 1.65) + 2.7, 1e-9);
}

// Tests that a walk out of the inside corner of an L-shaped layout goes round one of its arms.
TEST(WalkPlannerTest, GoesRoundAnLShapedLayout) {
  const FloorMap map({rect(1.0, 0.3, 1.0, 0.3), rect(0.3, 1.0, 0.3, 1.0)});
  const Eigen::Vector2d from(1.5, 1.5), to(-1, -1);
  ASSERT_FALSE(map.blocked(from));
  const auto path = map.planPath(from, to);
  ASSERT_TRUE(path);
  expectClear(map, from, *path);
  EXPECT_NEAR(lengthOf(from, *path), std::hypot(0.55, 0.85) + 1.3 + std::hypot(0.65, 3.35), 1e-9);
  ASSERT_EQ(path->size(), 3u);
}

// Tests that a start inside the clearance first steps out to its nearest edge, then walks on.
TEST(WalkPlannerTest, StartInsideTheClearanceStepsOut) {
  const FloorMap map = shippedTable();
  const auto path = map.planPath({0.3, 0.6}, {0.3, 1.5});
  ASSERT_TRUE(path);
  ASSERT_EQ(path->size(), 2u);
  EXPECT_EQ(path->front(), Eigen::Vector2d(0.3, 0.75));
  EXPECT_EQ(path->back(), Eigen::Vector2d(0.3, 1.5));
  // a goal on the table ends at the edge of its clearance
  const auto onto = map.planPath({0.3, 1.5}, {-0.2, 0.1});
  ASSERT_TRUE(onto);
  EXPECT_EQ(onto->back(), Eigen::Vector2d(-0.2, 0.75));
}

// Tests that a start in the overlap of two clearances steps out of both, not into the other one.
TEST(WalkPlannerTest, StepsOutOfOverlappingClearances) {
  const FloorMap map({rect(0, 0.8, 1.0, 0.5), rect(0, -0.8, 1.0, 0.5)});
  const Eigen::Vector2d out = map.projectOut({0, 0.05});
  EXPECT_FALSE(map.blocked(out));
  EXPECT_NEAR(std::abs(out.x()), 1.35, 1e-12);
}

// Tests that no walk between random points of a crowded floor enters a clearance.
TEST(WalkPlannerTest, NeverEntersAClearance) {
  const FloorMap map({rect(0, 0, 0.8, 0.4), rect(2.2, 0.5, 0.4, 0.6), rect(-1.0, 2.0, 0.6, 0.3),
                      {{{-2.5, -1.0}, {-1.5, -1.6}, {-1.2, -0.6}}, 0.9, "wedge"}, rect(0.3, 0.1, 0.1, 0.1, 0.8, "bin")});
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.5, 3.5);
  for (int i = 0; i < 100; ++i) {
    const Eigen::Vector2d from(u(rng), u(rng)), to(u(rng), u(rng));
    const auto path = map.planPath(from, to);
    ASSERT_TRUE(path) << i;
    // a start inside a clearance steps out first: check from there
    expectClear(map, map.projectOut(from), *path);
    EXPECT_TRUE(path->back().isApprox(map.projectOut(to)));
  }
}

// Tests that a goal walled in by clearances on every side has no path.
TEST(WalkPlannerTest, WalledInGoalHasNoPath) {
  const FloorMap map({rect(0, 1.5, 2.0, 0.3), rect(0, -1.5, 2.0, 0.3), rect(1.5, 0, 0.3, 2.0), rect(-1.5, 0, 0.3, 2.0)});
  EXPECT_FALSE(map.blocked({0, 0}));
  EXPECT_FALSE(map.planPath({4, 4}, {0, 0}));
}

// Tests that the person faces the nearest point of the nearest fixture, and parts land on the highest top.
TEST(FloorMapTest, NearestPointAndSurfaceTop) {
  const FloorMap map({rect(0, 0, 0.8, 0.4), rect(0.6, 0.15, 0.11, 0.11, 0.8, "bin"), rect(3, 0, 0.5, 0.5, 0.9, "shelf")});
  EXPECT_EQ(*map.nearestFixturePoint({0.3, 1.4}), Eigen::Vector2d(0.3, 0.4));
  EXPECT_EQ(*map.nearestFixturePoint({1.2, -1.0}), Eigen::Vector2d(0.8, -0.4));
  EXPECT_EQ(*map.nearestFixturePoint({2.2, 0.1}), Eigen::Vector2d(2.5, 0.1));
  EXPECT_DOUBLE_EQ(*map.surfaceTop({0.6, 0.15}), 0.8);
  EXPECT_DOUBLE_EQ(*map.surfaceTop({-0.6, 0.15}), 0.75);
  EXPECT_DOUBLE_EQ(*map.surfaceTop({3.2, 0.2}), 0.9);
  EXPECT_FALSE(map.surfaceTop({1.5, 0}));
  EXPECT_FALSE(FloorMap().nearestFixturePoint({0, 0}));
}

// Tests that the trapezoidal profile covers the whole distance in exactly its duration.
TEST(WalkPlannerTest, ProfileEndsAtItsDuration) {
  for (const double len : {0.2, 3.0}) {
    const double t = walkDuration(len, 1.2);
    EXPECT_NEAR(walkDistance(len, 1.2, t), len, 1e-9);
    EXPECT_LT(walkDistance(len, 1.2, 0.5 * t), len);
    EXPECT_DOUBLE_EQ(walkDistance(len, 1.2, 2 * t), len);
  }
  // a long walk is at top speed in the middle
  EXPECT_NEAR(walkDistance(3.0, 1.2, 1.5) - walkDistance(3.0, 1.2, 1.0), 0.6, 1e-9);
}

}  // namespace
}  // namespace workcell::human
