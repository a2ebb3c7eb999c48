// The person's walk planner on its own: no MuJoCo scene needed.
#include <gtest/gtest.h>

#include "workcell/human/walk_planner.hpp"

namespace workcell::human {
namespace {

// Tests that a walk across the table goes round it by the shorter side and never enters the clearance.
TEST(WalkPlannerTest, GoesRoundTheTable) {
  const Eigen::Vector2d from(0, 1.4), to(0.5, -1.2);
  const auto path = planPath(from, to);
  ASSERT_GE(path.size(), 2u);
  EXPECT_TRUE(path.back().isApprox(to));
  Eigen::Vector2d a = from;
  double length = 0;
  for (const auto& b : path) {
    // sample every segment: no point strictly inside the walking rectangle
    for (int k = 0; k <= 20; ++k) EXPECT_FALSE(insideWalkArea(a + (b - a) * (k / 20.0)));
    length += (b - a).norm();
    a = b;
  }
  // round the +x side: shorter than round -x
  EXPECT_GT(path.front().x(), 0.0);
  EXPECT_LT(length, 2 * (kWalkHalfX + 0.5) + 2.6);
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
