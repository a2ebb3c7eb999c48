// Output folders: written all or nothing, never over data workcell did not write.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "workcell/report/output_folder.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using workcell::report::OutputFolder;
using workcell::report::OutputRefused;
using workcell::report::OutputRequest;

class OutputFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() /
            ("workcell_out_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }
  static std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  static OutputRequest at(const fs::path& dir, bool force = false) {
    OutputRequest r;
    r.dir = dir;
    r.force = force;
    r.command = "workcell test";
    return r;
  }
  // writes one output of a single file into dir
  static void writeOutput(const fs::path& dir, const std::string& text, bool force = false) {
    OutputFolder out(at(dir, force));
    out.write("a.txt", text);
    out.commit();
  }
  // the message of the OutputRefused that making an output at r throws
  static std::string refusal(const OutputRequest& r) {
    try {
      OutputFolder out(r);
    } catch (const OutputRefused& e) {
      return e.what();
    }
    return "(accepted)";
  }
  fs::path root_;
};

// Tests that a committed output holds its files and a manifest naming them, and no staging folder is left.
TEST_F(OutputFolderTest, CommitWritesFilesAndManifest) {
  writeOutput(root_ / "out", "hello");
  EXPECT_EQ(read(root_ / "out" / "a.txt"), "hello");
  const auto m = workcell::report::readManifest(root_ / "out");
  ASSERT_TRUE(m.has_value());
  EXPECT_EQ(m->files, std::vector<std::string>{"a.txt"});
  EXPECT_EQ(m->command, "workcell test");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(root_)) ++entries;
  EXPECT_EQ(entries, 1);
}

// Tests that an output not committed (an error, an interrupt) leaves nothing behind.
TEST_F(OutputFolderTest, UncommittedLeavesNothing) {
  {
    OutputFolder out(at(root_ / "out"));
    out.write("a.txt", "x");
  }
  EXPECT_TRUE(fs::is_empty(root_));
}

// Tests that a folder with files workcell did not write is refused and kept as it was.
TEST_F(OutputFolderTest, RefusesForeignFolder) {
  fs::create_directories(root_ / "mine");
  std::ofstream(root_ / "mine" / "thesis.tex") << "precious";
  EXPECT_THAT(refusal(at(root_ / "mine", true)), HasSubstr("is not empty and was not written by workcell"));
  EXPECT_EQ(read(root_ / "mine" / "thesis.tex"), "precious");
}

// Tests that an existing file, the current folder, the root and a protected input are refused.
TEST_F(OutputFolderTest, RefusesDangerousDestinations) {
  std::ofstream(root_ / "file.txt") << "data";
  EXPECT_THAT(refusal(at(root_ / "file.txt")), HasSubstr("exists and is not a folder"));
  EXPECT_EQ(read(root_ / "file.txt"), "data");
  EXPECT_THAT(refusal(at("/")), HasSubstr("root folder"));
  EXPECT_THAT(refusal(at(".")), HasSubstr("current folder"));
  EXPECT_THAT(refusal(at("..")), HasSubstr("current folder or one above it"));
  fs::create_directories(root_ / "job");
  OutputRequest r = at(root_);
  r.protected_paths = {root_ / "job" / "job.yaml"};
  EXPECT_THAT(refusal(r), HasSubstr("an input of this run"));
}

// Tests that a symbolic link is refused rather than followed or replaced.
TEST_F(OutputFolderTest, RefusesSymlink) {
  fs::create_directories(root_ / "real");
  fs::create_directory_symlink(root_ / "real", root_ / "link");
  EXPECT_THAT(refusal(at(root_ / "link")), HasSubstr("symbolic link"));
}

// Tests that a previous output is replaced only with force, and then wholly by the new one.
TEST_F(OutputFolderTest, ReplacesPreviousOutputOnlyWithForce) {
  writeOutput(root_ / "out", "first");
  EXPECT_THAT(refusal(at(root_ / "out")), HasSubstr("pass --force"));
  writeOutput(root_ / "out", "second", true);
  EXPECT_EQ(read(root_ / "out" / "a.txt"), "second");
  int entries = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(root_)) ++entries;
  EXPECT_EQ(entries, 1) << "the old output and the staging folder are gone";
}

// Tests that a previous output holding a file its manifest does not name is not replaced.
TEST_F(OutputFolderTest, KeepsOutputWithForeignFile) {
  writeOutput(root_ / "out", "first");
  std::ofstream(root_ / "out" / "notes.txt") << "mine";
  EXPECT_THAT(refusal(at(root_ / "out", true)), HasSubstr("'notes.txt', which workcell did not write"));
  EXPECT_EQ(read(root_ / "out" / "notes.txt"), "mine");
}

// Tests that an empty folder is accepted, and a trailing separator names the same folder.
TEST_F(OutputFolderTest, EmptyFolderAndTrailingSlash) {
  fs::create_directories(root_ / "empty");
  writeOutput(root_ / "empty/", "x");
  EXPECT_EQ(read(root_ / "empty" / "a.txt"), "x");
}

// Tests that a destination under a file fails before any work, naming the folder that cannot be made.
TEST_F(OutputFolderTest, RefusesUnderAFile) {
  std::ofstream(root_ / "file.txt") << "data";
  EXPECT_THAT(refusal(at(root_ / "file.txt" / "out")), HasSubstr("cannot create the folder"));
}

// Tests that two outputs of one process stage in different folders.
TEST_F(OutputFolderTest, StagingNamesAreUnique) {
  OutputFolder a(at(root_ / "x"));
  OutputFolder b(at(root_ / "x"));
  EXPECT_NE(a.path(), b.path());
}

// Tests that a write that fails (a full device) is a WriteError naming the file and the reason.
TEST_F(OutputFolderTest, FailedWriteIsReported) {
  try {
    workcell::report::writeFileChecked("/dev/full", "some bytes");
    FAIL() << "no error";
  } catch (const workcell::report::WriteError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/dev/full"));
    EXPECT_THAT(e.what(), HasSubstr("No space left on device"));
  }
}

}  // namespace
