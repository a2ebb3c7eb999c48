// The typed steps of tasks: every primitive and skill, and every way one can be written wrong.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <variant>

#include "workcell/job/job.hpp"

namespace workcell::job {
namespace {

using ::testing::HasSubstr;

const char* kSteps = R"(job: steps
workers:
  - {name: arm, kind: robot}
  - {name: ana, kind: human}
tasks:
  - name: t
    duration: {arm: 10, ana: 12}
    primitives:
      - {type: move, to: bin_left, height: 0.2, yaw: 90}
      - {type: place, slot: slot_1, height: 0.03}
      - {type: pick, part: box, grasp_height: -0.01}
      - {type: move, position: "0.1 0.2 1.0"}
      - {type: grasp, part: box}
      - {type: release}
      - {type: hold, duration: 2}
      - {type: press, force: 15, duration: 0.5}
      - {type: place, position: [0.1, 0.2, 0.75]}
    skills:
      - {type: goto, position: "-0.3 0.75"}
      - {type: reach, position: "0.2 0.9 1.1"}
      - {type: pick, part: box}
      - {type: place, part: box, slot: slot_1}
      - {type: work, duration: 5}
      - {type: goto, to: bin_right}
      - {type: place, part: box, position: "0.1 0.2"}
groups:
  - [t]
)";

// replaces the first occurrence of from in the sample, parses it, and returns the error message
std::string errorOf(const std::string& from, const std::string& to) {
  std::string text = kSteps;
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  try {
    parseJob(text, "job.yaml");
  } catch (const JobError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << to;
  return "";
}

// Tests that every primitive type parses into its typed struct with its fields, defaults and line.
TEST(StepsTest, PrimitivesAreTyped) {
  const Job job = parseJob(kSteps, "job.yaml");
  const auto& p = job.tasks[0].primitives;
  ASSERT_EQ(p.size(), 9u);
  const auto& move = std::get<MovePrimitive>(p[0]);
  EXPECT_EQ(move.to, "bin_left");
  EXPECT_DOUBLE_EQ(move.height, 0.2);
  EXPECT_DOUBLE_EQ(move.yaw_deg, 90);
  EXPECT_EQ(move.source.line, 9);
  EXPECT_EQ(move.source.path, "tasks.t.primitives[0]");
  EXPECT_EQ(std::get<PlacePrimitive>(p[1]).slot, "slot_1");
  EXPECT_DOUBLE_EQ(std::get<PickPrimitive>(p[2]).grasp_height, -0.01);
  const auto& to_position = std::get<MovePrimitive>(p[3]);
  EXPECT_TRUE(to_position.to.empty());
  EXPECT_EQ(to_position.position, (Vec3{0.1, 0.2, 1.0}));
  EXPECT_DOUBLE_EQ(to_position.height, 0.12);  // the default, unused with a position
  EXPECT_EQ(std::get<GraspPrimitive>(p[4]).part, "box");
  EXPECT_TRUE(std::holds_alternative<ReleasePrimitive>(p[5]));
  EXPECT_DOUBLE_EQ(std::get<HoldPrimitive>(p[6]).duration, 2);
  EXPECT_DOUBLE_EQ(std::get<PressPrimitive>(p[7]).force, 15);
  EXPECT_DOUBLE_EQ(std::get<PressPrimitive>(p[7]).duration, 0.5);
  // a list works as well as "x y z" text
  EXPECT_EQ(std::get<PlacePrimitive>(p[8]).position, (Vec3{0.1, 0.2, 0.75}));
  EXPECT_EQ(typeName(p[7]), "press");
  EXPECT_EQ(sourceOf(p[7]).line, 16);
}

// Tests that every skill type parses into its typed struct, "x y" positions included.
TEST(StepsTest, SkillsAreTyped) {
  const Job job = parseJob(kSteps, "job.yaml");
  const auto& s = job.tasks[0].skills;
  ASSERT_EQ(s.size(), 7u);
  EXPECT_EQ(std::get<GotoSkill>(s[0]).position, (Vec3{-0.3, 0.75, 0}));
  EXPECT_EQ(std::get<ReachSkill>(s[1]).position, (Vec3{0.2, 0.9, 1.1}));
  EXPECT_EQ(std::get<PickSkill>(s[2]).part, "box");
  EXPECT_EQ(std::get<PlaceSkill>(s[3]).slot, "slot_1");
  EXPECT_FALSE(std::get<PlaceSkill>(s[3]).position.has_value());
  EXPECT_DOUBLE_EQ(std::get<WorkSkill>(s[4]).duration, 5);
  EXPECT_EQ(std::get<GotoSkill>(s[5]).to, "bin_right");
  const auto& on_table = std::get<PlaceSkill>(s[6]);
  EXPECT_TRUE(on_table.on_table);
  EXPECT_EQ(on_table.position, (Vec3{0.1, 0.2, 0}));
  EXPECT_EQ(typeName(s[4]), "work");
  EXPECT_EQ(sourceOf(s[4]).line, 23);
  EXPECT_EQ(sourceOf(s[4]).path, "tasks.t.skills[4]");
}

// Tests that a misspelt primitive type is an error at its line that suggests the nearest name.
TEST(StepsTest, UnknownPrimitiveSuggestsTheNearest) {
  EXPECT_THAT(errorOf("{type: pick, part: box, grasp", "{type: pik, part: box, grasp"),
              HasSubstr("job.yaml:11: tasks.t.primitives[2].type: unknown primitive 'pik'; did you mean 'pick'?"));
  // nothing close: the list of types
  EXPECT_THAT(errorOf("{type: release}", "{type: teleport}"),
              HasSubstr("job.yaml:14: tasks.t.primitives[5].type: unknown primitive 'teleport'; expected one of: grasp, hold, "
                        "move, pick, place, press, release"));
}

// Tests that a misspelt skill type is an error at its line that suggests the nearest name.
TEST(StepsTest, UnknownSkillSuggestsTheNearest) {
  EXPECT_THAT(errorOf("{type: work, duration: 5}", "{type: wrok, duration: 5}"),
              HasSubstr("job.yaml:23: tasks.t.skills[4].type: unknown skill 'wrok'; did you mean 'work'?"));
  EXPECT_THAT(errorOf("{type: goto, position", "{type: press, position"),
              HasSubstr("job.yaml:19: tasks.t.skills[0].type: unknown skill 'press'; expected one of: goto, pick, place, "
                        "reach, work"));
}

// Tests that an unknown parameter is an error at its line naming the keys the type takes and the nearest.
TEST(StepsTest, UnknownParameterSuggestsTheNearest) {
  EXPECT_THAT(errorOf("slot: slot_1, height: 0.03", "slot: slot_1, hieght: 0.03"),
              HasSubstr("job.yaml:10: tasks.t.primitives[1].hieght: unknown key; expected one of: height, position, slot, "
                        "type, yaw; did you mean 'height'?"));
  EXPECT_THAT(errorOf("{type: work, duration: 5}", "{type: work, duraton: 5}"),
              HasSubstr("job.yaml:23: tasks.t.skills[4].duraton: unknown key; expected one of: duration, type; did you mean "
                        "'duration'?"));
  // a key of another type is not taken either
  EXPECT_THAT(errorOf("{type: release}", "{type: release, force: 3}"),
              HasSubstr("job.yaml:14: tasks.t.primitives[5].force: unknown key; expected one of: type"));
}

// Tests that a number that is not one is an error at its line with the key path, never an abort.
TEST(StepsTest, NonNumericValue) {
  EXPECT_THAT(errorOf("height: 0.03", "height: abc"),
              HasSubstr("job.yaml:10: tasks.t.primitives[1].height: expected a number, found 'abc'"));
  EXPECT_THAT(errorOf("force: 15", "force: [1]"), HasSubstr("job.yaml:16: tasks.t.primitives[7].force: expected a number"));
}

// Tests that vectors with the wrong count or a non-number are errors that say what a vector is.
TEST(StepsTest, BadVectors) {
  EXPECT_THAT(errorOf("position: \"0.1 0.2 1.0\"", "position: \"0.1 0.2\""),
              HasSubstr("job.yaml:12: tasks.t.primitives[3].position: expected 3 numbers \"x y z\" in metres, found 2 numbers"));
  EXPECT_THAT(errorOf("position: \"0.1 0.2 1.0\"", "position: \"0.1 y 1.0\""),
              HasSubstr("job.yaml:12: tasks.t.primitives[3].position: expected 3 numbers \"x y z\" in metres, found '0.1 y 1.0'"));
  EXPECT_THAT(errorOf("position: [0.1, 0.2, 0.75]", "position: [0.1, zz, 0.75]"),
              HasSubstr("job.yaml:17: tasks.t.primitives[8].position[1]: expected a number, found 'zz'"));
  EXPECT_THAT(errorOf("position: \"-0.3 0.75\"", "position: \"-0.3 0.75 1 2\""),
              HasSubstr("job.yaml:19: tasks.t.skills[0].position: expected 2 or 3 numbers \"x y [z]\" in metres, found 4 numbers"));
  EXPECT_THAT(errorOf("position: \"0.1 0.2 1.0\"", "position: \"0.1 0.2 99\""),
              HasSubstr("tasks.t.primitives[3].position: coordinate 99 is out of range; expected metres from -10 to 10"));
}

// Tests that a missing parameter, or two ways of saying where, are errors at the step's line.
TEST(StepsTest, MissingOrConflictingParameters) {
  EXPECT_THAT(errorOf("{type: grasp, part: box}", "{type: grasp}"),
              HasSubstr("job.yaml:13: tasks.t.primitives[4]: missing 'part'; expected the part to grasp"));
  EXPECT_THAT(errorOf("{type: work, duration: 5}", "{type: work}"),
              HasSubstr("job.yaml:23: tasks.t.skills[4]: missing 'duration'; expected the seconds of work"));
  EXPECT_THAT(errorOf("{type: move, position: \"0.1 0.2 1.0\"}", "{type: move}"),
              HasSubstr("job.yaml:12: tasks.t.primitives[3]: missing 'to' or 'position'"));
  EXPECT_THAT(errorOf("{type: goto, to: bin_right}", "{type: goto, to: bin_right, position: \"1 2\"}"),
              HasSubstr("job.yaml:24: tasks.t.skills[5].position: both 'to' and 'position' are given; expected one of them"));
  EXPECT_THAT(errorOf("{type: move, position: \"0.1 0.2 1.0\"}", "{type: move, position: \"0.1 0.2 1.0\", height: 0}"),
              HasSubstr("job.yaml:12: tasks.t.primitives[3].height: a height applies to 'to: NAME' only"));
  EXPECT_THAT(errorOf("{type: pick, part: box}", "{type: pick, part: \"\"}"),
              HasSubstr("job.yaml:21: tasks.t.skills[2].part: empty name; expected a non-empty name"));
}

// Tests that forces and durations out of range are errors that say the range.
TEST(StepsTest, BadRanges) {
  EXPECT_THAT(errorOf("force: 15", "force: -5"),
              HasSubstr("job.yaml:16: tasks.t.primitives[7].force: expected a force above 0 and at most 1000 newtons, found -5"));
  EXPECT_THAT(errorOf("{type: hold, duration: 2}", "{type: hold, duration: 0}"),
              HasSubstr("job.yaml:15: tasks.t.primitives[6].duration: expected a duration above 0 and at most 86400 seconds, found 0"));
  EXPECT_THAT(errorOf("{type: work, duration: 5}", "{type: work, duration: -1}"),
              HasSubstr("job.yaml:23: tasks.t.skills[4].duration: expected a duration above 0"));
  EXPECT_THAT(errorOf("yaw: 90", "yaw: 900"),
              HasSubstr("job.yaml:9: tasks.t.primitives[0].yaw: out of range; expected a number from -360 to 360 degrees, found 900"));
}

// Tests that NaN, infinities and huge numbers are errors, not values that run.
TEST(StepsTest, NonFiniteAndHugeNumbers) {
  EXPECT_THAT(errorOf("height: 0.03", "height: .nan"),
              HasSubstr("job.yaml:10: tasks.t.primitives[1].height: expected a finite number, found '.nan'"));
  EXPECT_THAT(errorOf("height: 0.03", "height: nan"), HasSubstr("tasks.t.primitives[1].height: expected a finite number"));
  EXPECT_THAT(errorOf("duration: 0.5", "duration: inf"), HasSubstr("tasks.t.primitives[7].duration: expected a finite number"));
  EXPECT_THAT(errorOf("force: 15", "force: 1e300"),
              HasSubstr("tasks.t.primitives[7].force: expected a number between -1e9 and 1e9, found '1e300'"));
  EXPECT_THAT(errorOf("position: \"0.1 0.2 1.0\"", "position: \"0.1 inf 1.0\""),
              HasSubstr("tasks.t.primitives[3].position: expected 3 numbers"));
}

// Tests that a step that is not a map, or has no type, is an error at its line.
TEST(StepsTest, StepWithoutType) {
  EXPECT_THAT(errorOf("{type: release}", "release"), HasSubstr("job.yaml:14: tasks.t.primitives[5]: expected a map {type: ..., ...}"));
  EXPECT_THAT(errorOf("{type: release}", "{part: box}"),
              HasSubstr("job.yaml:14: tasks.t.primitives[5].type: missing; expected the primitive's type"));
}

}  // namespace
}  // namespace workcell::job
