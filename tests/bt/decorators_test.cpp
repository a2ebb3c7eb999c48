#include <gtest/gtest.h>

#include "fake_nodes.hpp"

namespace workcell::bt {
namespace {

using testing::FakeFactory;
using testing::xmlTree;
constexpr auto S = NodeStatus::kSuccess;
constexpr auto F = NodeStatus::kFailure;
constexpr auto R = NodeStatus::kRunning;
constexpr auto I = NodeStatus::kIdle;

class DecoratorsTest : public ::testing::Test {
 protected:
  Tree build(const std::string& body) {
    Tree t = factory_.createTreeFromText(xmlTree(body));
    t.setClock(&clock_);
    return t;
  }
  testing::ScriptedAction& a(const std::string& n) { return *factory_.actions.at(n); }
  FakeFactory factory_;
  ManualClock clock_;
};

// Tests that Inverter swaps SUCCESS and FAILURE and passes RUNNING through.
TEST_F(DecoratorsTest, InverterSwapsResults) {
  Tree t = build(R"(<Inverter><A name="a"/></Inverter>)");
  EXPECT_EQ(t.tickOnce(), F);
  a("a").setNext(F);
  EXPECT_EQ(t.tickOnce(), S);
  a("a").setNext(R);
  EXPECT_EQ(t.tickOnce(), R);
}

// Tests that ForceSuccess and ForceFailure override a completed child and keep RUNNING.
TEST_F(DecoratorsTest, ForceSuccessAndForceFailure) {
  Tree t = build(R"(<Sequence><ForceSuccess><A name="a"/></ForceSuccess><ForceFailure><A name="b"/></ForceFailure></Sequence>)");
  a("a").setNext(F);
  EXPECT_EQ(t.tickOnce(), F);  // a forced to success, b forced to failure
  EXPECT_EQ(a("b").ticks, 1);
  a("a").setNext(R);
  EXPECT_EQ(t.tickOnce(), R);
}

// Tests that RetryUntilSuccessful ticks a failing child num_attempts times, then fails.
TEST_F(DecoratorsTest, RetryGivesUpAfterAttempts) {
  Tree t = build(R"(<RetryUntilSuccessful num_attempts="3"><A name="a"/></RetryUntilSuccessful>)");
  a("a").setNext(F);
  EXPECT_EQ(t.tickOnce(), F);
  EXPECT_EQ(a("a").ticks, 3);
}

// Tests that RetryUntilSuccessful stops at the first success.
TEST_F(DecoratorsTest, RetryStopsAtSuccess) {
  Tree t = build(R"(<RetryUntilSuccessful num_attempts="5"><A name="a"/></RetryUntilSuccessful>)");
  a("a").setNext(R);
  EXPECT_EQ(t.tickOnce(), R);
  a("a").setNext(S);
  EXPECT_EQ(t.tickOnce(), S);
  EXPECT_EQ(a("a").ticks, 2);
}

// Tests that Repeat runs a succeeding child num_cycles times and fails at the first failure.
TEST_F(DecoratorsTest, RepeatCountsCycles) {
  Tree t = build(R"(<Repeat num_cycles="4"><A name="a"/></Repeat>)");
  EXPECT_EQ(t.tickOnce(), S);
  EXPECT_EQ(a("a").ticks, 4);
  a("a").setNext(F);
  EXPECT_EQ(t.tickOnce(), F);
  EXPECT_EQ(a("a").ticks, 5);
}

// Tests that Timeout halts a child still running at the deadline of the tree clock and fails.
TEST_F(DecoratorsTest, TimeoutHaltsChildAtDeadline) {
  Tree t = build(R"(<Timeout msec="500"><A name="a"/></Timeout>)");
  a("a").setNext(R);
  EXPECT_EQ(t.tickOnce(), R);
  EXPECT_DOUBLE_EQ(t.nextWakeUp(), 0.5);
  clock_.set(0.499);
  EXPECT_EQ(t.tickOnce(), R);
  clock_.set(0.5);
  EXPECT_EQ(t.tickOnce(), F);
  EXPECT_EQ(a("a").halts, 1);
  EXPECT_EQ(a("a").status(), I);
}

// Tests that Timeout passes through a child that finishes in time.
TEST_F(DecoratorsTest, TimeoutPassesChildResultInTime) {
  Tree t = build(R"(<Timeout msec="500"><A name="a"/></Timeout>)");
  a("a").setNext(R);
  t.tickOnce();
  clock_.set(0.2);
  a("a").setNext(S);
  EXPECT_EQ(t.tickOnce(), S);
}

// Tests that Delay waits on the tree clock before ticking its child.
TEST_F(DecoratorsTest, DelayWaitsBeforeTickingChild) {
  Tree t = build(R"(<Delay delay_msec="250"><A name="a"/></Delay>)");
  EXPECT_EQ(t.tickOnce(), R);
  EXPECT_EQ(a("a").ticks, 0);
  EXPECT_DOUBLE_EQ(t.nextWakeUp(), 0.25);
  clock_.set(0.25);
  EXPECT_EQ(t.tickOnce(), S);
  EXPECT_EQ(a("a").ticks, 1);
}

// Tests that Sleep is RUNNING until msec of tree-clock time have passed, never reading the wall clock.
TEST_F(DecoratorsTest, SleepUsesTreeClock) {
  Tree t = build(R"(<Sleep msec="1000"/>)");
  EXPECT_EQ(t.tickOnce(), R);
  EXPECT_EQ(t.tickOnce(), R);
  clock_.set(1.0);
  EXPECT_EQ(t.tickOnce(), S);
}

// Tests that KeepRunningUntilFailure restarts a succeeding child and fails when it fails.
TEST_F(DecoratorsTest, KeepRunningUntilFailure) {
  Tree t = build(R"(<KeepRunningUntilFailure><A name="a"/></KeepRunningUntilFailure>)");
  EXPECT_EQ(t.tickOnce(), R);
  EXPECT_EQ(t.tickOnce(), R);
  EXPECT_EQ(a("a").ticks, 2);
  a("a").setNext(F);
  EXPECT_EQ(t.tickOnce(), F);
}

// Tests that halting a decorator halts its running child.
TEST_F(DecoratorsTest, HaltPropagatesToChild) {
  Tree t = build(R"(<Inverter><A name="a"/></Inverter>)");
  a("a").setNext(R);
  t.tickOnce();
  t.haltTree();
  EXPECT_EQ(a("a").halts, 1);
  EXPECT_EQ(t.rootNode()->status(), I);
}

}  // namespace
}  // namespace workcell::bt
