#pragma once

// A fixture that fails the test on any MuJoCo warning it did not expect, whether raised through
// MuJoCo's handler (collected by a workcell::mujoco::MessageScope) or counted in mjData.
#include <gtest/gtest.h>
#include <mujoco/mujoco.h>

#include <optional>
#include <string>
#include <vector>

#include "workcell/mujoco/messages.hpp"

namespace workcell::testing {

class MujocoTest : public ::testing::Test {
 protected:
  void SetUp() override {
    expected_.clear();
    scope_.emplace();
  }
  void TearDown() override {
    if (!scope_) return;
    std::vector<bool> came(expected_.size(), false);
    for (const auto& w : scope_->warnings()) {
      bool wanted = false;
      for (std::size_t i = 0; i < expected_.size(); ++i) {
        if (w.find(expected_[i]) != std::string::npos) came[i] = wanted = true;
      }
      if (!wanted) ADD_FAILURE() << "MuJoCo warning: " << w;
    }
    for (std::size_t i = 0; i < expected_.size(); ++i) {
      if (!came[i]) ADD_FAILURE() << "expected a MuJoCo warning containing '" << expected_[i] << "'; none came";
    }
    scope_.reset();
  }

  /// Expects a warning containing `text` on this thread before the test ends; it is not reported
  /// as unexpected, and the test fails if none comes.
  void expectWarning(const std::string& text) { expected_.push_back(text); }

  /// The warnings collected on this thread so far.
  const std::vector<std::string>& mujocoWarnings() const { return scope_->warnings(); }

  /// Expects no warning counted in d.
  static void expectNoSimWarnings(const mjData* d) {
    for (int i = 0; i < mjNWARNING; ++i) EXPECT_EQ(d->warning[i].number, 0) << "mjData warning " << i;
  }

 private:
  std::optional<workcell::mujoco::MessageScope> scope_;
  std::vector<std::string> expected_;
};

}  // namespace workcell::testing
