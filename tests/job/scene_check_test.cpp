// The job checked against the physics workcell before anything is simulated.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "workcell/sim/physics_executor.hpp"
#include "workcell/sim/scene_check.hpp"

namespace workcell::sim {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

std::string kittingText() {
  std::ifstream in(WORKCELL_JOBS_DIR "/kitting/job.yaml");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// the 1-based line of the first occurrence of needle in text
int lineOf(const std::string& text, const std::string& needle) {
  const auto pos = text.find(needle);
  EXPECT_NE(pos, std::string::npos) << needle;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(pos), '\n'));
}

// the kitting job with one edit; the error of building its physics executor, and the edited line
struct Failure {
  std::string message;
  int line = 0;
};
Failure errorOf(const std::string& from, const std::string& to) {
  std::string text = kittingText();
  const int line = lineOf(text, from);
  text.replace(text.find(from), from.size(), to);
  try {
    const job::Job job = job::parseJob(text, "jobs/kitting/job.yaml");
    PhysicsExecutor executor(job);
  } catch (const job::JobError& e) {
    return {e.what(), line};
  }
  ADD_FAILURE() << "no error for " << to;
  return {"", line};
}

std::string at(int line) { return "jobs/kitting/job.yaml:" + std::to_string(line) + ": "; }

// Tests that the shipped kitting job passes every check and builds its workcell.
TEST(SceneCheckTest, KittingPasses) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/kitting");
  EXPECT_NO_THROW(checkJobBeforeScene(job));
  PhysicsExecutor executor(job);
  EXPECT_NO_THROW(checkJobAgainstScene(job, executor.model()));
}

// Tests that a part's slot must be a slot site of the scene (today's "3 of 4 placed" is a load error).
TEST(SceneCheckTest, UnknownSlot) {
  const auto f = errorOf("slot: slot_1}", "slot: slot_9}");
  EXPECT_THAT(f.message, HasSubstr(at(f.line) + "parts[0].slot: unknown slot 'slot_9'; did you mean 'slot_1'?"));
  const auto g = errorOf("slot: slot_4}", "slot: tray_left}");
  EXPECT_THAT(g.message, HasSubstr(at(g.line) + "parts[1].slot: unknown slot 'tray_left'; expected one of: slot_1, slot_2, "
                                                "slot_3, slot_4"));
}

// Tests that an unknown part kind is an error at its line that suggests the nearest kind.
TEST(SceneCheckTest, UnknownPartKind) {
  const auto f = errorOf("kind: small_box", "kind: small_bx");
  EXPECT_THAT(f.message, HasSubstr(at(f.line) + "parts[0].kind: unknown part kind 'small_bx'; did you mean 'small_box'?"));
}

// Tests that a person without a mount in a physics job is an error at that worker's line.
TEST(SceneCheckTest, PersonWithoutMount) {
  const auto f = errorOf("kind: human, mount: [0.0, 1.4, 0.0, -90], ", "kind: human, ");
  EXPECT_THAT(f.message, HasSubstr(at(f.line) + "workers[2].mount: person 'ana' needs a mount [x, y, z, yaw_degrees] for the "
                                                "physics executor (robots of this job have mounts"));
}

// Tests that a robot without a mount in a physics job is an error at its line.
TEST(SceneCheckTest, RobotWithoutMount) {
  const auto f = errorOf("{name: right, kind: robot, mount: [0.45, -0.3, 0.75, 90]}", "{name: right, kind: robot}");
  EXPECT_THAT(f.message, HasSubstr(at(f.line) + "workers[1].mount: robot 'right' needs a mount"));
}

// Tests that part names clashing with the scene's names are errors at the job's line that never name the
// project's scene template.
TEST(SceneCheckTest, PartNameClashesWithTheScene) {
  const auto f = errorOf("{name: cap,", "{name: table,");
  EXPECT_THAT(f.message, HasSubstr(at(f.line) + "parts[4].name: part 'table' clashes with 'table' of the workcell scene"));
  EXPECT_THAT(f.message, Not(HasSubstr("workcell.xml")));
  const auto g = errorOf("{name: cap,", "{name: left_link1,");
  EXPECT_THAT(g.message, HasSubstr(at(g.line) + "parts[4].name: part 'left_link1' clashes with the names made for worker 'left'"));
}

// Tests that parts may not start inside each other, below the table top, off the table or in a fixture.
TEST(SceneCheckTest, BadPartPlacements) {
  const auto inside = errorOf("at: [0.0, 0.30, 0.775]", "at: [-0.6, 0.11, 0.79]");
  EXPECT_THAT(inside.message, HasSubstr(at(inside.line) + "parts[4].at: part 'cap' starts inside part 'box'"));
  const auto below = errorOf("at: [0.0, 0.30, 0.775]", "at: [0.0, 0.30, 0.70]");
  EXPECT_THAT(below.message, HasSubstr(at(below.line) + "parts[4].at: part 'cap' starts below the table top"));
  EXPECT_THAT(below.message, HasSubstr("expected z of at least 0.775 for a cube"));
  const auto off = errorOf("at: [0.0, 0.30, 0.775]", "at: [0.0, 1.30, 0.775]");
  EXPECT_THAT(off.message, HasSubstr(at(off.line) + "parts[4].at: part 'cap' is not above the table"));
  const auto fixture = errorOf("at: [0.0, 0.30, 0.775]", "at: [0.0, 0.0, 0.775]");
  EXPECT_THAT(fixture.message, HasSubstr(at(fixture.line) + "parts[4].at: part 'cap' starts inside the kit_tray"));
}

// Tests that workers must stand on something, not inside a fixture or too close to another worker.
TEST(SceneCheckTest, BadMounts) {
  const auto floating = errorOf("mount: [-0.45, -0.3, 0.75, 90]", "mount: [-0.45, -0.3, 0.5, 90]");
  EXPECT_THAT(floating.message, HasSubstr(at(floating.line) + "workers[0].mount: robot 'left' stands on nothing"));
  const auto in_bin = errorOf("mount: [-0.45, -0.3, 0.75, 90]", "mount: [-0.6, 0.15, 0.75, 90]");
  EXPECT_THAT(in_bin.message, HasSubstr(at(in_bin.line) + "workers[0].mount: robot 'left' would stand inside the bin_left"));
  const auto close = errorOf("mount: [0.45, -0.3, 0.75, 90]", "mount: [-0.35, -0.3, 0.75, 90]");
  EXPECT_THAT(close.message, HasSubstr(at(close.line) + "workers[1].mount: 'right' stands 0.1 m from 'left'"));
  const auto in_table = errorOf("mount: [0.0, 1.4, 0.0, -90]", "mount: [0.0, 0.2, 0.0, -90]");
  EXPECT_THAT(in_table.message, HasSubstr(at(in_table.line) + "workers[2].mount: person 'ana' would stand inside the table"));
}

// Tests that targets, slots and parts named by steps must exist, with the nearest name suggested.
TEST(SceneCheckTest, UnknownNamesInSteps) {
  const auto slot = errorOf("{type: place, slot: slot_1, height: 0.03}", "{type: place, slot: slot_7, height: 0.03}");
  EXPECT_THAT(slot.message, HasSubstr(at(slot.line) + "tasks.kit_box.primitives[1].slot: unknown slot 'slot_7'"));
  const auto part = errorOf("{type: pick, part: box}", "{type: pick, part: bx}");
  EXPECT_THAT(part.message, HasSubstr(at(part.line) + "tasks.stage_box.primitives[0].part: unknown part 'bx'; did you mean 'box'?"));
  const auto skill = errorOf("{type: goto, position: \"-0.3 0.75\"}", "{type: goto, to: bin_lft}");
  EXPECT_THAT(skill.message, HasSubstr(at(skill.line) + "tasks.inspect.skills[0].to: unknown target 'bin_lft'; did you mean "
                                                        "'bin_left'?"));
}

}  // namespace
}  // namespace workcell::sim
