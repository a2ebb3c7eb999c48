#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "../support/mujoco_test.hpp"
#include "tiny_models.hpp"
#include "workcell/mujoco/compile.hpp"
#include "workcell/mujoco/faults.hpp"

namespace wm = workcell::mujoco;

using FaultsTest = workcell::testing::MujocoTest;

// Tests that a too small contact buffer is reported on the first step, naming nconmax.
TEST_F(FaultsTest, ContactBufferOverflowNamesTheBuffer) {
  expectWarning("Pre-allocated contact buffer is full. Increase nconmax above 4.");
  const wm::ModelPtr m = wm::compileModel(wm::testing::boxesOnFloor(6, "<size nconmax=\"4\"/>"), "boxes.xml");
  const wm::DataPtr d = wm::makeData(m.get());
  wm::WarningCounts seen = wm::snapshot(d.get());
  mj_step(m.get(), d.get());
  const std::optional<wm::SimFault> fault = wm::checkData(m.get(), d.get(), seen);
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->kind, wm::FaultKind::contact_buffer);
  EXPECT_EQ(wm::faultKindName(fault->kind), "contact_buffer");
  EXPECT_EQ(fault->message, "the contact buffer overflowed at t = 0.002 s (nconmax = 4 contacts; the scene needs more)");
  EXPECT_DOUBLE_EQ(fault->time, 0.002);
  // every further step drops contacts again, so it is reported again
  mj_step(m.get(), d.get());
  EXPECT_TRUE(wm::checkData(m.get(), d.get(), seen).has_value());
}

// Tests that a well sized scene steps without any fault.
TEST_F(FaultsTest, NoFaultWhenBuffersSuffice) {
  const wm::ModelPtr m = wm::compileModel(wm::testing::boxesOnFloor(6, "<size nconmax=\"100\" njmax=\"300\"/>"), "boxes.xml");
  const wm::DataPtr d = wm::makeData(m.get());
  wm::WarningCounts seen;
  for (int i = 0; i < 200; ++i) {
    mj_step(m.get(), d.get());
    const auto fault = wm::checkData(m.get(), d.get(), seen);
    ASSERT_FALSE(fault.has_value()) << fault->message;
  }
  EXPECT_GT(d->ncon, 6);
  expectNoSimWarnings(d.get());
}

// Tests that a too small constraint buffer is reported naming njmax.
TEST_F(FaultsTest, ConstraintBufferOverflowNamesTheBuffer) {
  expectWarning("Pre-allocated constraint buffer is full. Increase njmax above 6.");
  const wm::ModelPtr m = wm::compileModel(wm::testing::boxesOnFloor(3, "<size nconmax=\"100\" njmax=\"6\"/>"), "boxes.xml");
  const wm::DataPtr d = wm::makeData(m.get());
  wm::WarningCounts seen;
  mj_step(m.get(), d.get());
  const auto fault = wm::checkData(m.get(), d.get(), seen);
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->kind, wm::FaultKind::constraint_buffer);
  EXPECT_EQ(fault->message, "the constraint buffer overflowed at t = 0.002 s (njmax = 6 rows; the scene needs more)");
}

// Tests that a NaN velocity, which makes MuJoCo reset the state, is reported with its joint.
TEST_F(FaultsTest, BadVelocityIsAnInstabilityNamingTheJoint) {
  expectWarning("QVEL");
  const wm::ModelPtr m = wm::compileModel(wm::testing::boxesOnFloor(2, "<size nconmax=\"50\" njmax=\"200\"/>"), "boxes.xml");
  const wm::DataPtr d = wm::makeData(m.get());
  wm::WarningCounts seen;
  for (int i = 0; i < 5; ++i) {
    mj_step(m.get(), d.get());
    ASSERT_FALSE(wm::checkData(m.get(), d.get(), seen).has_value());
  }
  d->qvel[8] = std::numeric_limits<double>::quiet_NaN();  // box1's angular velocity
  mj_step(m.get(), d.get());
  const auto fault = wm::checkData(m.get(), d.get(), seen);
  ASSERT_TRUE(fault.has_value());
  EXPECT_EQ(fault->kind, wm::FaultKind::instability);
  EXPECT_EQ(fault->message,
            "the simulation became unstable at t = 0.010 s (bad qvel at dof 8, joint 'box1_joint'); MuJoCo reset the state");
  // nothing new on the next step
  mj_step(m.get(), d.get());
  EXPECT_FALSE(wm::checkData(m.get(), d.get(), seen).has_value());
}

// Tests that a stack overflow caught as mujoco::Error becomes a stack fault naming nstack.
TEST_F(FaultsTest, StackOverflowErrorBecomesStackFault) {
  const wm::ModelPtr m = wm::compileModel(wm::testing::boxesOnFloor(3, "<size nstack=\"100000\"/>"), "boxes.xml");
  m->nstack = 30;
  const wm::DataPtr d = wm::makeData(m.get());
  try {
    mj_step(m.get(), d.get());
    FAIL() << "mj_step returned";
  } catch (const wm::Error& e) {
    const auto fault = wm::faultFromError(m.get(), d.get(), e);
    ASSERT_TRUE(fault.has_value());
    EXPECT_EQ(fault->kind, wm::FaultKind::stack);
    EXPECT_EQ(fault->message, "the mjData stack overflowed at t = 0.000 s (nstack = 30 mjtNums; the scene needs more)");
  }
  EXPECT_FALSE(wm::faultFromError(m.get(), d.get(), wm::Error("Could not allocate memory")).has_value());
}
