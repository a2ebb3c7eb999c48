#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../support/mujoco_test.hpp"
#include "tiny_models.hpp"
#include "workcell/mujoco/compile.hpp"
#include "workcell/mujoco/names.hpp"

namespace wm = workcell::mujoco;

using CompileTest = workcell::testing::MujocoTest;

// Tests that text compiles from memory, with an included file given as an extra in-memory file.
TEST_F(CompileTest, CompilesTextWithAnIncludedVirtualFile) {
  const std::string main =
      "<mujoco><worldbody><geom name=\"floor\" type=\"plane\" size=\"1 1 0.1\"/>"
      "<include file=\"part.xml\"/></worldbody></mujoco>";
  const std::string part = "<mujoco><body name=\"from_include\" pos=\"0 0 0.1\"><freejoint/>"
                           "<geom type=\"sphere\" size=\"0.05\"/></body></mujoco>";
  const wm::ModelPtr m = wm::compileModel(main, "/some/folder/scene.xml", {{"part.xml", part}});
  ASSERT_NE(m, nullptr);
  EXPECT_GE(mj_name2id(m.get(), mjOBJ_BODY, "from_include"), 0);
  EXPECT_EQ(m->nv, 6);
}

// Tests that a compile error names the file the caller gave and carries MuJoCo's reason.
TEST_F(CompileTest, ErrorNamesTheGivenFile) {
  try {
    wm::compileModel("<mujoco><worldbody><geom type=\"box\" size=\"0.1\" bogus=\"1\"/></worldbody></mujoco>",
                     "jobs/demo/broken.xml");
    FAIL() << "expected a CompileError";
  } catch (const wm::CompileError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind("MuJoCo could not compile 'jobs/demo/broken.xml': ", 0), 0u) << what;
    EXPECT_NE(e.reason().find("bogus"), std::string::npos) << e.reason();
    EXPECT_EQ(e.file(), "jobs/demo/broken.xml");
  }
}

// Tests that a missing included file is reported, and not looked for on disk in silence.
TEST_F(CompileTest, MissingIncludeIsAnError) {
  try {
    wm::compileModel("<mujoco><worldbody><include file=\"absent_part.xml\"/></worldbody></mujoco>", "main.xml");
    FAIL() << "expected a CompileError";
  } catch (const wm::CompileError& e) {
    EXPECT_NE(std::string(e.what()).find("absent_part.xml"), std::string::npos) << e.what();
  }
}

// Tests that two in-memory files with one name are refused with a message naming it.
TEST_F(CompileTest, DuplicateVirtualFileNamesAreRefused) {
  try {
    wm::compileModel(wm::testing::boxesOnFloor(1, ""), "boxes.xml", {{"a.xml", "x"}, {"dir/a.xml", "y"}});
    FAIL() << "expected a CompileError";
  } catch (const wm::CompileError& e) {
    EXPECT_STREQ(e.what(), "MuJoCo could not compile 'boxes.xml': two in-memory files are named 'a.xml'");
  }
}

// Tests that a warning of the compiler on a model that compiles goes to the current scope.
TEST_F(CompileTest, CompilerWarningGoesToTheScope) {
  expectWarning("compiling 'tight.xml': Pre-allocated constraint buffer is full. Increase njmax above 10.");
  const wm::ModelPtr m = wm::compileModel(wm::testing::boxesOnFloor(1, "<size njmax=\"10\"/>"), "tight.xml");
  EXPECT_NE(m, nullptr);
}

namespace workcell::mujoco {
namespace {

// Tests that a named geom is given by its name and an unnamed one by its body and its place there.
TEST(GeomLabel, UnnamedGeomsAreNamedByBodyAndIndex) {
  const ModelPtr m = compileModel(
      "<mujoco><worldbody><body name=\"link7\"><geom name=\"pad\" size=\"0.01\"/><geom size=\"0.01\"/>"
      "<geom size=\"0.02\"/></body><body><geom size=\"0.01\"/></body></worldbody></mujoco>",
      "labels.xml");
  EXPECT_EQ(geomLabel(m.get(), 0), "pad");
  EXPECT_EQ(geomLabel(m.get(), 2), "link7, geom 2");
  EXPECT_EQ(geomLabel(m.get(), 3), "body 2, geom 0");
  EXPECT_EQ(geomLabel(m.get(), 99), "geom 99");
}

}  // namespace
}  // namespace workcell::mujoco
