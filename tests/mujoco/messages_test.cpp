#include <gtest/gtest.h>
#include <gtest/gtest-spi.h>
#include <dlfcn.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "../support/mujoco_test.hpp"
#include "tiny_models.hpp"
#include "workcell/mujoco/compile.hpp"
#include "workcell/mujoco/handles.hpp"
#include "workcell/mujoco/messages.hpp"

namespace wm = workcell::mujoco;

namespace {

// runs the test body in a fresh temporary folder, so that a MUJOCO_LOG.TXT would show there
class InTempFolder {
 public:
  InTempFolder() : previous_(std::filesystem::current_path()) {
    char pattern[] = "/tmp/workcell_mujoco_test_XXXXXX";
    const char* made = mkdtemp(pattern);
    if (made == nullptr) throw std::runtime_error("mkdtemp failed");
    folder_ = made;
    std::filesystem::current_path(folder_);
  }
  ~InTempFolder() {
    std::filesystem::current_path(previous_);
    std::error_code ec;
    std::filesystem::remove_all(folder_, ec);
  }
  const std::filesystem::path& folder() const { return folder_; }

 private:
  std::filesystem::path previous_;
  std::filesystem::path folder_;
};

// a fixture whose SetUp and TearDown a test can call, to check what the fixture reports
class ProbeFixture : public workcell::testing::MujocoTest {
 public:
  void TestBody() override {}
  using MujocoTest::expectWarning;
  using MujocoTest::SetUp;
  using MujocoTest::TearDown;
};

}  // namespace

// Tests that a warning raised on a thread reaches that thread's scope and no other thread's.
TEST(MessageScopeTest, WarningReachesTheScopeOfItsOwnThreadOnly) {
  const wm::MessageScope scope;
  mju_warning("first on the main thread");
  std::vector<std::string> other_seen;
  std::thread other([&other_seen] {
    const wm::MessageScope other_scope;
    mju_warning("raised on the other thread");
    other_seen = other_scope.warnings();
  });
  other.join();
  mju_warning("second on the main thread");
  EXPECT_EQ(scope.warnings(), (std::vector<std::string>{"first on the main thread", "second on the main thread"}));
  EXPECT_EQ(other_seen, (std::vector<std::string>{"raised on the other thread"}));
}

// Tests that nested scopes give each warning to the innermost one and hand back on destruction.
TEST(MessageScopeTest, InnermostScopeReceivesAndOuterResumes) {
  const wm::MessageScope outer;
  std::vector<std::string> heard;
  {
    const wm::MessageScope inner([&heard](const std::string& w) { heard.push_back("listener: " + w); });
    mju_warning("inner");
    EXPECT_EQ(inner.warnings(), (std::vector<std::string>{"inner"}));
  }
  mju_warning("outer");
  EXPECT_EQ(outer.warnings(), (std::vector<std::string>{"outer"}));
  EXPECT_EQ(heard, (std::vector<std::string>{"listener: inner"}));
}

// Tests that a warning with no scope on its thread goes to stderr with a "MuJoCo:" prefix.
TEST(MessageScopeTest, WarningWithoutScopeGoesToStderr) {
  wm::installMessageHandlers();
  ASSERT_TRUE(wm::messageHandlersInstalled());
  ::testing::internal::CaptureStderr();
  mju_warning("nobody is listening");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "MuJoCo: nobody is listening\n");
}

// Tests that replaced handlers are put back when the next scope opens.
TEST(MessageScopeTest, ScopeReinstallsReplacedHandlers) {
  wm::installMessageHandlers();
  mju_user_warning = nullptr;
  EXPECT_FALSE(wm::messageHandlersInstalled());
  const wm::MessageScope scope;
  EXPECT_TRUE(wm::messageHandlersInstalled());
  mju_warning("back in place");
  EXPECT_EQ(scope.warnings(), (std::vector<std::string>{"back in place"}));
}

// Tests that mju_error throws mujoco::Error and records the message in the scope.
TEST(MessageScopeTest, ErrorThrowsTypedException) {
  const wm::MessageScope scope;
  try {
    mju_error("deliberate");
    FAIL() << "mju_error returned";
  } catch (const wm::Error& e) {
    EXPECT_STREQ(e.what(), "MuJoCo error: deliberate");
    EXPECT_EQ(e.message(), "deliberate");
  }
  EXPECT_EQ(scope.errors(), (std::vector<std::string>{"deliberate"}));
}

// Tests that an error raised deep inside mj_step (a stack overflow) unwinds out of libmujoco as
// mujoco::Error, and that the data steps again after mj_resetData with a big enough stack.
TEST(MessageScopeTest, ErrorInsideStepUnwindsThroughLibmujoco) {
  const wm::MessageScope scope;
  const wm::ModelPtr m = wm::compileModel(wm::testing::boxesOnFloor(3, "<size nstack=\"100000\"/>"), "boxes.xml");
  m->nstack = 20;
  const wm::DataPtr d = wm::makeData(m.get());
  try {
    mj_step(m.get(), d.get());
    FAIL() << "mj_step returned with a 20-number stack";
  } catch (const wm::Error& e) {
    EXPECT_STREQ(e.what(), "MuJoCo error: Stack overflow");
  }
  m->nstack = 100000;
  const wm::DataPtr fresh = wm::makeData(m.get());
  for (int i = 0; i < 10; ++i) mj_step(m.get(), fresh.get());
  EXPECT_NEAR(fresh->time, 0.02, 1e-12);
  EXPECT_EQ(scope.errors(), (std::vector<std::string>{"Stack overflow"}));
}

// Tests that an impossible allocation throws with MuJoCo's reason instead of returning null.
TEST(MessageScopeTest, MakeDataFailureNamesTheReason) {
  const wm::MessageScope scope;
  const wm::ModelPtr m = wm::compileModel(wm::testing::boxesOnFloor(1, "<size njmax=\"100\"/>"), "boxes.xml");
  m->njmax = 2000000;
  try {
    wm::makeData(m.get());
    FAIL() << "makeData returned";
  } catch (const wm::Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("mj_makeData could not allocate the data (nconmax = "), std::string::npos) << what;
    EXPECT_NE(what.find("njmax = 2000000"), std::string::npos) << what;
    EXPECT_NE(what.find("efc_AR_colind too large"), std::string::npos) << what;
  }
  // the reason was folded into the exception, not left as a stray warning
  EXPECT_TRUE(scope.warnings().empty()) << scope.warnings().front();
}

// Tests that no MUJOCO_LOG.TXT appears in the current folder after warnings, errors and buffer
// overflows, with and without a scope.
TEST(MessageScopeTest, NoLogFileInTheCurrentFolder) {
  const InTempFolder temp;
  ::testing::internal::CaptureStderr();
  mju_warning("outside any scope");
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "MuJoCo: outside any scope\n");
  {
    const wm::MessageScope scope;
    // the boxes start 0.1 mm into the floor, so even the compiler's own step overflows nconmax
    const wm::ModelPtr m =
        wm::compileModel(wm::testing::boxesOnFloor(4, "<size nconmax=\"2\" nstack=\"100000\"/>"), "boxes.xml");
    m->nstack = 20;
    mju_warning("inside a scope");
    EXPECT_THROW(mju_error("an error"), wm::Error);
    const wm::DataPtr d = wm::makeData(m.get());
    EXPECT_THROW(mj_step(m.get(), d.get()), wm::Error);
    m->nstack = 100000;
    const wm::DataPtr ok = wm::makeData(m.get());
    mj_step(m.get(), ok.get());
    EXPECT_GT(ok->warning[mjWARN_CONTACTFULL].number, 0);
    ASSERT_EQ(scope.warnings().size(), 3u);
    EXPECT_EQ(scope.warnings()[0].rfind("compiling 'boxes.xml': Pre-allocated contact buffer is full.", 0), 0u)
        << scope.warnings()[0];
    EXPECT_EQ(scope.warnings()[1], "inside a scope");
    EXPECT_NE(scope.warnings()[2].find("Increase nconmax above 2"), std::string::npos) << scope.warnings()[2];
  }
  EXPECT_FALSE(std::filesystem::exists(temp.folder() / "MUJOCO_LOG.TXT"));
}

// Tests that the fixture passes when an expected warning comes.
TEST(MujocoFixtureTest, ExpectedWarningIsNotReported) {
  ProbeFixture f;
  f.SetUp();
  f.expectWarning("buffer is full");
  mju_warning("Pre-allocated contact buffer is full. Increase nconmax above 2.");
  f.TearDown();
}

// Tests that the fixture fails the test when an expected warning does not come.
TEST(MujocoFixtureTest, MissingExpectedWarningFails) {
  EXPECT_NONFATAL_FAILURE(
      {
        ProbeFixture f;
        f.SetUp();
        f.expectWarning("never raised");
        f.TearDown();
      },
      "expected a MuJoCo warning containing 'never raised'; none came");
}

// Tests that the fixture fails the test on a warning nobody expected.
TEST(MujocoFixtureTest, UnexpectedWarningFails) {
  EXPECT_NONFATAL_FAILURE(
      {
        ProbeFixture f;
        f.SetUp();
        f.expectWarning("something else");
        mju_warning("surprise");
        mju_warning("something else happened");
        f.TearDown();
      },
      "MuJoCo warning: surprise");
}

// Tests that the process resolves mju_warningText, for libmujoco's own calls too, to this layer's
// definition rather than the library's, which formats into one buffer shared by every thread.
TEST(WarningTextTest, TheProcessUsesTheLayersWarningText) {
  EXPECT_EQ(dlsym(RTLD_DEFAULT, "mju_warningText"), reinterpret_cast<void*>(&mju_warningText));
}

// Tests that a warning text formatted on one thread survives another thread formatting a different one,
// and still reads as MuJoCo's own text.
TEST(WarningTextTest, EachThreadKeepsItsOwnText) {
  const char* mine = mju_warningText(mjWARN_BADQVEL, 3);
  std::string theirs;
  std::thread other([&theirs] { theirs = mju_warningText(mjWARN_CONTACTFULL, 7); });
  other.join();
  EXPECT_STREQ(mine, "Nan, Inf or huge value in QVEL at DOF 3. The simulation is unstable.");
  EXPECT_EQ(theirs, "Pre-allocated contact buffer is full. Increase nconmax above 7.");
}

// Tests that mj_warning inside libmujoco still hands the scope MuJoCo's text with the time.
TEST(WarningTextTest, MjWarningReportsTheTextWithTheTime) {
  const wm::MessageScope scope;
  const wm::ModelPtr m = wm::compileModel(wm::testing::boxesOnFloor(1, "<size nstack=\"100000\"/>"), "boxes.xml");
  const wm::DataPtr d = wm::makeData(m.get());
  d->time = 1.5;
  mj_warning(d.get(), mjWARN_BADQACC, 2);
  ASSERT_EQ(scope.warnings().size(), 1u);
  EXPECT_EQ(scope.warnings()[0], "Nan, Inf or huge value in QACC at DOF 2. The simulation is unstable. Time = 1.5000.");
}
