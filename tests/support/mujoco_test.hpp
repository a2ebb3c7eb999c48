#pragma once

// A fixture that fails the test on any MuJoCo warning, whether reported through the callback or in mjData.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

namespace workcell::testing {

class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    warnings().clear();
    previous_ = mju_user_warning;
    mju_user_warning = &recordWarning;
  }
  void TearDown() override {
    mju_user_warning = previous_;
    for (const auto& w : warnings()) ADD_FAILURE() << "MuJoCo warning: " << w;
  }
  /// Expects no warning counted in d.
  static void expectNoSimWarnings(const mjData* d) {
    for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(d->warning[i].number, 0) << "mjData warning " << i;
  }

 private:
  static std::vector<std::string>& warnings() {
    static std::vector<std::string> w;
    return w;
  }
  static void recordWarning(const char* msg) { warnings().emplace_back(msg); }
  void (*previous_)(const char*) = nullptr;
};

}  // namespace workcell::testing
