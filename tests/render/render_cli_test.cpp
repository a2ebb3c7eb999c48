// End-to-end rendering of physics episodes through the workcell command line.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "../support/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

using Result = workcell::testing::CommandResult;
using workcell::testing::readFile;

Result workcell(const std::string& args, const std::string& env = "") {
  return workcell::testing::runCommand(env + " " + WORKCELL_BIN + " " + args);
}

class RenderCliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("workcell_render_cli_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string run(const std::string& frames, const std::string& out) {
    std::string args = "run " WORKCELL_JOBS_DIR "/kitting --render ";
    args += (dir_ / frames).string();
    args += " --fps 2 --size 64x48 --out ";
    args += (dir_ / out).string();
    return args;
  }
  fs::path dir_;
};

// Tests that a rendered episode writes duration x rate + 1 frames, and that two renders of the same
// seeded episode give identical frames.
TEST_F(RenderCliTest, FrameCountAndReproducibleFrames) {
  auto first = workcell(run("a", "out_a"));
  ASSERT_EQ(first.code, 0) << first.out;
  auto second = workcell(run("b", "out_b"));
  ASSERT_EQ(second.code, 0) << second.out;
  // the episode's end time, from its summary
  const std::string summary = readFile(dir_ / "out_a" / "summary.json");
  const auto pos = summary.find("\"makespan\": ");
  ASSERT_NE(pos, std::string::npos);
  const double makespan = std::stod(summary.substr(pos + 12));
  int frames = 0;
  for (const auto& e : fs::directory_iterator(dir_ / "a"))
    frames += e.path().filename().string().rfind("frame_", 0) == 0;
  EXPECT_EQ(frames, static_cast<int>(std::floor(makespan * 2 + 1e-6)) + 1);
  EXPECT_TRUE(fs::exists(dir_ / "a" / "frame_000000.png"));
  for (int k = 0; k < frames; k += 7) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", k);
    EXPECT_EQ(readFile(dir_ / "a" / name), readFile(dir_ / "b" / name)) << name;
  }
  EXPECT_NE(readFile(dir_ / "a" / "frame_000000.png"), readFile(dir_ / "a" / "frame_000010.png"));  // the arms moved
  // beside the frames only the contact sheet (the same in both renders) and the folder's manifest
  EXPECT_EQ(readFile(dir_ / "a" / "contact.png"), readFile(dir_ / "b" / "contact.png"));
  std::set<std::string> others;
  for (const auto& e : fs::directory_iterator(dir_ / "a"))
    if (e.path().filename().string().rfind("frame_", 0) != 0) others.insert(e.path().filename().string());
  EXPECT_EQ(others, (std::set<std::string>{"contact.png", "workcell-manifest.json"}));
}

// Tests that the default camera is auto, not the scene's overview camera, and that overview and
// --overlay none still work.
TEST_F(RenderCliTest, DefaultCameraIsAutoAndOthersStillWork) {
  auto byDefault = workcell(run("d", "od"));
  ASSERT_EQ(byDefault.code, 0) << byDefault.out;
  auto autoCam = workcell(run("a", "oa") + " --camera auto");
  ASSERT_EQ(autoCam.code, 0) << autoCam.out;
  auto overview = workcell(run("v", "ov") + " --camera overview --overlay none");
  ASSERT_EQ(overview.code, 0) << overview.out;
  EXPECT_EQ(readFile(dir_ / "d" / "frame_000000.png"), readFile(dir_ / "a" / "frame_000000.png"));
  EXPECT_NE(readFile(dir_ / "d" / "frame_000000.png"), readFile(dir_ / "v" / "frame_000000.png"));
  EXPECT_TRUE(fs::exists(dir_ / "v" / "contact.png"));
}

// Tests that a missing camera, a bad size, a bad overlay, --video without ffmpeg and rendering a nominal episode fail
// with clear messages before any simulation, leaving no output.
TEST_F(RenderCliTest, BadRenderOptionsFailUpFront) {
  auto camera = workcell(run("f", "o") + " --camera nope");
  EXPECT_EQ(camera.code, 2);
  EXPECT_THAT(camera.out, HasSubstr("unknown camera 'nope'"));
  EXPECT_THAT(camera.out, HasSubstr("overview"));
  auto free = workcell(run("f", "o") + " --camera free:1,2");
  EXPECT_EQ(free.code, 2);
  EXPECT_THAT(free.out, HasSubstr("free:x,y,z:tx,ty,tz"));
  auto size = workcell(run("f", "o") + " --size 10x10");
  EXPECT_EQ(size.code, 2);
  EXPECT_THAT(size.out, HasSubstr("--size"));
  fs::create_directories(dir_ / "emptybin");
  auto video = workcell(run("f", "o") + " --video " + (dir_ / "v.mp4").string(), "PATH=" + (dir_ / "emptybin").string());
  EXPECT_EQ(video.code, 2);
  EXPECT_THAT(video.out, HasSubstr("--video needs ffmpeg, which is not installed"));
  auto overlay = workcell(run("f", "o") + " --overlay tiny");
  EXPECT_EQ(overlay.code, 2);
  EXPECT_THAT(overlay.out, HasSubstr("--overlay: expected none, compact or full, found 'tiny'"));
  auto nominal = workcell(run("f", "o") + " --executor nominal");
  EXPECT_EQ(nominal.code, 2);
  EXPECT_THAT(nominal.out, HasSubstr("rendering needs the physics executor"));
  EXPECT_FALSE(fs::exists(dir_ / "o"));
  EXPECT_FALSE(fs::exists(dir_ / "v.mp4"));
}

}  // namespace
