// Scene-check tests for job-described scenes: parts and mounts checked against the job's own fixtures.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "workcell/job/job.hpp"
#include "workcell/sim/scene_cache.hpp"
#include "workcell/sim/scene_check.hpp"

namespace workcell::sim {
namespace {

// two tables across an aisle: north (top at 0.75) and south (top at 0.9), a bin on the north one
constexpr const char* kCell = R"(<mujoco model="two_tables">
  <compiler angle="radian"/>
  <option timestep="0.002"/>
  <default>
    <default class="static"><geom contype="1" conaffinity="0" condim="3"/></default>
  </default>
  <worldbody>
    <geom name="floor" class="static" type="plane" size="5 5 0.1"/>
    <body name="north" pos="0 0.9 0">
      <geom name="north_top" class="static" type="box" size="0.8 0.4 0.02" pos="0 0 0.73"/>
      <geom name="north_leg" class="static" type="box" size="0.03 0.03 0.355" pos="0.75 0.35 0.355"/>
    </body>
    <body name="north_bin" pos="-0.5 0.9 0.75">
      <geom name="north_bin_floor" class="static" type="box" size="0.1 0.1 0.005" pos="0 0 0.005"/>
    </body>
    <body name="south" pos="0 -0.9 0">
      <geom name="south_top" class="static" type="box" size="0.8 0.4 0.02" pos="0 0 0.88"/>
    </body>
  </worldbody>
</mujoco>
)";

// the lines of the job below, as the checks name them
constexpr int kArmLine = 4;
constexpr int kFirstPartLine = 7;

// a job folder in the temp directory with the two-table cell and a job whose first part is at `at`
// and whose arm is mounted at `mount`
class TwoTableJob {
 public:
  TwoTableJob(const std::string& at, const std::string& mount = "[0.0, -1.2, 0.9, 90]")
      : dir_(std::filesystem::temp_directory_path() / ("workcell_scene_check_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
    std::ofstream(dir_ / "cell.xml") << kCell;
    std::ofstream(dir_ / "job.yaml") << "job: two-tables\n"
                                        "scene: [cell.xml]\n"
                                        "workers:\n"
                                        "  - {name: arm, kind: robot, mount: " + mount + "}\n"
                                        "  - {name: ana, kind: human, mount: [-2.0, 0.0, 0.0, 0]}\n"
                                        "parts:\n"
                                        "  - {name: a, kind: cube, at: " + at + "}\n"
                                        "  - {name: b, kind: cube, at: [0.3, 0.9, 0.777]}\n"
                                        "  - {name: c, kind: cube, at: [-0.5, 0.9, 0.787]}\n"
                                        "tasks:\n"
                                        "  - name: carry\n"
                                        "    duration: {ana: 5}\n"
                                        "    skills:\n"
                                        "      - {type: pick, part: a}\n"
                                        "      - {type: place, part: a, position: \"0.2 0.9\"}\n"
                                        "groups:\n"
                                        "  - [carry]\n";
  }
  ~TwoTableJob() { std::filesystem::remove_all(dir_); }

  // the check's message, or "" when the job passes
  std::string check() const {
    const job::Job job = job::loadJob(dir_);
    SceneCache cache;
    try {
      checkJobBeforeScene(job, {}, &cache);
    } catch (const job::JobError& e) {
      return e.what();
    }
    return "";
  }

 private:
  std::filesystem::path dir_;
};

std::string line(int n) { return "job.yaml:" + std::to_string(n) + ": "; }

// Tests that parts resting on the second (higher) table and in a bin on the first pass the checks,
// as does an arm mounted on the second table's top.
TEST(JobSceneCheckTest, AcceptsPartsOnEitherTable) {
  EXPECT_EQ(TwoTableJob("[0.3, -0.75, 0.927]").check(), "");
}

// Tests that a part over the aisle between the tables is over no surface: an error at its line that
// lists the job's surfaces.
TEST(JobSceneCheckTest, RejectsAPartInTheAir) {
  const std::string message = TwoTableJob("[0.0, 0.0, 0.85]").check();
  EXPECT_NE(message.find(line(kFirstPartLine) + "parts[0].at: part 'a' is not above any surface at [0, 0]; expected x and y "
                                                "over one of: north (x from -0.8 to 0.8, y from 0.5 to 1.3, top at z 0.75), "
                                                "south (x from -0.8 to 0.8, y from -1.3 to -0.5, top at z 0.9)"),
            std::string::npos)
      << message;
}

// Tests that a part sunk into the second table is below that table's top, not the shipped table's.
TEST(JobSceneCheckTest, RejectsAPartBelowTheSecondTablesTop) {
  const std::string message = TwoTableJob("[0.3, -0.75, 0.8]").check();
  EXPECT_NE(message.find(line(kFirstPartLine) + "parts[0].at: part 'a' starts below the south top (its bottom at z 0.775); "
                                                "expected z of at least 0.925 for a cube"),
            std::string::npos)
      << message;
}

// Tests that an arm must stand on a surface top of the job's scene: at the first table's height over
// the second table it stands on nothing, and the message lists both tables.
TEST(JobSceneCheckTest, RejectsAMountOnNoSurface) {
  EXPECT_EQ(TwoTableJob("[0.3, -0.75, 0.927]", "[0.0, 1.2, 0.75, -90]").check(), "");
  const std::string message = TwoTableJob("[0.3, -0.75, 0.927]", "[0.0, -1.2, 0.75, 90]").check();
  EXPECT_NE(message.find(line(kArmLine) + "workers[0].mount: robot 'arm' stands on nothing at [0, -1.2, 0.75]; expected its "
                                          "base on a surface top (north (x from -0.8 to 0.8"),
            std::string::npos)
      << message;
  EXPECT_NE(message.find("south (x from -0.8 to 0.8, y from -1.3 to -0.5, top at z 0.9)) or on the floor (z 0)"), std::string::npos)
      << message;
}

// Tests that a part may not start inside a fixture of the job's scene.
TEST(JobSceneCheckTest, RejectsAPartInsideAFixture) {
  const std::string message = TwoTableJob("[-0.45, 0.9, 0.78]").check();
  EXPECT_NE(message.find(line(kFirstPartLine) + "parts[0].at: part 'a' starts inside the north_bin"), std::string::npos) << message;
}

}  // namespace
}  // namespace workcell::sim
