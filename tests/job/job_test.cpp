#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "workcell/job/job.hpp"

namespace workcell::job {
namespace {

using ::testing::HasSubstr;

const char* kJob = R"(job: small
workers:
  - {name: r1, kind: robot}
  - {name: h1, kind: human}
tasks:
  - name: t1
    duration: {r1: 10, h1: 12}
    cost: {r1: 3}
  - name: t2
    description: inspect the part
    duration: {h1: 5}
groups:
  - [t1, t2]
budgets:
  - name: strain
    limit: 4
    usage: {h1: {t1: 2, t2: 3}}
)";

// Tests that a complete job file parses with defaults filled in (cost defaults to duration).
TEST(JobTest, ParsesAJob) {
  const Job job = parseJob(kJob, "small.yaml");
  EXPECT_EQ(job.name, "small");
  ASSERT_EQ(job.workers.size(), 2u);
  EXPECT_EQ(job.workers[1].kind, WorkerKind::kHuman);
  const Task* t1 = job.findTask("t1");
  ASSERT_NE(t1, nullptr);
  EXPECT_DOUBLE_EQ(t1->cost.at("r1"), 3);
  EXPECT_DOUBLE_EQ(t1->cost.at("h1"), 12);
  EXPECT_FALSE(job.findTask("t2")->capable("r1"));
  EXPECT_EQ(job.groupOf("t2"), 0);
  ASSERT_EQ(job.budgets.size(), 1u);
  EXPECT_DOUBLE_EQ((job.budgets[0].usage.at({"h1", "t2"})), 3);
}

// replaces the first occurrence of from in the sample job, parses it, and returns the error message
std::string errorOf(const std::string& from, const std::string& to) {
  std::string text = kJob;
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  text.replace(pos, from.size(), to);
  try {
    parseJob(text, "bad.yaml");
  } catch (const JobError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for " << to;
  return "";
}

// Tests that each kind of bad job gives FILE:LINE, the key path and what was expected.
TEST(JobTest, UnknownWorkerInDuration) {
  EXPECT_THAT(errorOf("{r1: 10, h1: 12}", "{r9: 10}"), HasSubstr("bad.yaml:7: tasks.t1.duration.r9: unknown worker 'r9'"));
}
TEST(JobTest, UnknownTaskInGroup) {
  EXPECT_THAT(errorOf("[t1, t2]", "[t1, t2, t3]"), HasSubstr("bad.yaml:13: groups[0][2]: unknown task 't3'"));
}
TEST(JobTest, TaskInNoGroup) {
  EXPECT_THAT(errorOf("[t1, t2]", "[t1]"), HasSubstr("task 't2' is in no group"));
}
TEST(JobTest, NegativeDuration) {
  EXPECT_THAT(errorOf("{r1: 10, h1: 12}", "{r1: -1, h1: 12}"),
              HasSubstr("bad.yaml:7: tasks.t1.duration.r1: expected a positive number, found -1"));
}
TEST(JobTest, NonNumericCost) {
  EXPECT_THAT(errorOf("{r1: 3}", "{r1: cheap}"), HasSubstr("bad.yaml:8: tasks.t1.cost.r1: expected a number, found 'cheap'"));
}
TEST(JobTest, TaskNoWorkerCanDo) {
  EXPECT_THAT(errorOf("duration: {h1: 5}", "duration: {}"), HasSubstr("tasks.t2.duration: expected a map {worker: seconds}"));
}
TEST(JobTest, CostForIncapableWorker) {
  EXPECT_THAT(errorOf("{r1: 3}", "{r1: 3, h2: 1}"), HasSubstr("tasks.t1.cost.h2: unknown worker 'h2'"));
}
TEST(JobTest, BudgetOnUnknownPair) {
  EXPECT_THAT(errorOf("{h1: {t1: 2, t2: 3}}", "{r1: {t2: 1}}"),
              HasSubstr("bad.yaml:17: budgets[0].usage.r1.t2: worker 'r1' cannot do task 't2'"));
  EXPECT_THAT(errorOf("{h1: {t1: 2, t2: 3}}", "{h1: {t7: 1}}"), HasSubstr("budget on unknown task 't7'"));
}
TEST(JobTest, BadWorkerKind) {
  EXPECT_THAT(errorOf("kind: human", "kind: cyborg"), HasSubstr("bad.yaml:4: workers[1].kind: expected robot or human, found 'cyborg'"));
}
TEST(JobTest, UnknownKey) {
  EXPECT_THAT(errorOf("groups:", "grups:"), HasSubstr("bad.yaml:12: grups: unknown key; expected one of:"));
}
TEST(JobTest, MalformedYaml) {
  EXPECT_THAT(errorOf("  - [t1, t2]", "  - [t1, t2"), HasSubstr("bad.yaml:"));
  EXPECT_THAT(errorOf("  - [t1, t2]", "  - [t1, t2"), HasSubstr("malformed YAML"));
}
TEST(JobTest, MissingFile) {
  try {
    loadJob("/nonexistent/job");
    FAIL();
  } catch (const JobError& e) {
    EXPECT_THAT(e.what(), HasSubstr("/nonexistent/job:0: job: the file does not exist; expected a job folder holding job.yaml"));
  }
}

// Tests that a key that is not a plain name is a job error at its line, not a yaml-cpp abort.
TEST(JobTest, NonScalarKey) {
  EXPECT_THAT(errorOf("description: inspect the part", "[a]: 1"),
              HasSubstr("bad.yaml:10: tasks[1]: a key must be a plain name, found a list or a map"));
}

// Tests that a key written twice is an error at the second one's line, at any depth.
TEST(JobTest, DuplicateKeys) {
  EXPECT_THAT(errorOf("budgets:", "groups:\n  - [t1, t2]\nbudgets:"),
              HasSubstr("bad.yaml:14: groups: duplicate key; it is already set at line 12, expected each key once"));
  EXPECT_THAT(errorOf("{r1: 10, h1: 12}", "{r1: 10, h1: 12, r1: 4}"),
              HasSubstr("bad.yaml:7: tasks[0].duration.r1: duplicate key; it is already set at line 7"));
}

// Tests that a walking speed outside the sensible range is an error that says the range.
TEST(JobTest, WalkSpeedOutOfRange) {
  EXPECT_THAT(errorOf("{name: h1, kind: human}", "{name: h1, kind: human, walk_speed: 1e-9}"),
              HasSubstr("bad.yaml:4: workers[1].walk_speed: out of range; expected a number from 0.1 to 3 m/s, found 1e-9"));
  EXPECT_THAT(errorOf("{name: r1, kind: robot}", "{name: r1, kind: robot, walk_speed: 1}"),
              HasSubstr("bad.yaml:3: workers[0].walk_speed: only a human walks"));
}

// Tests that an empty worker name, or one with a control character, is an error at its line.
TEST(JobTest, BadWorkerName) {
  EXPECT_THAT(errorOf("{name: h1, kind: human}", "{name: \"\", kind: human}"),
              HasSubstr("bad.yaml:4: workers[1].name: empty name; expected a non-empty name"));
  EXPECT_THAT(errorOf("{name: h1, kind: human}", "{name: \"h\\t1\", kind: human}"),
              HasSubstr("bad.yaml:4: workers[1].name: the name holds a control character"));
}

// Tests that the job's name, which names the output folder, must be one plain folder name.
TEST(JobTest, BadJobName) {
  const std::string allowed = "expected a name usable as a folder name: not empty, not '.' or '..', without '/', '\\' or "
                              "control characters";
  EXPECT_THAT(errorOf("job: small", "job: \"\""), HasSubstr("bad.yaml:1: job: bad job name ''; " + allowed));
  EXPECT_THAT(errorOf("job: small", "job: .."), HasSubstr("bad.yaml:1: job: bad job name '..'; " + allowed));
  EXPECT_THAT(errorOf("job: small", "job: \".\""), HasSubstr("bad job name '.'"));
  EXPECT_THAT(errorOf("job: small", "job: out/small"), HasSubstr("bad.yaml:1: job: bad job name 'out/small'"));
  EXPECT_THAT(errorOf("job: small", "job: \"a\\\\b\""), HasSubstr("bad job name 'a\\b'"));
  EXPECT_THAT(errorOf("job: small", "job: \"a\\nb\""), HasSubstr("bad.yaml:1: job: bad job name"));
}

// Tests that parts with the same name, or a worker's name, or a bad name, are errors at their lines.
TEST(JobTest, BadPartNames) {
  const std::string parts = "parts:\n  - {name: box, kind: cube, at: [0, 0, 0.8]}\n";
  EXPECT_THAT(errorOf("budgets:", parts + "  - {name: box, kind: cube, at: [0.1, 0, 0.8]}\nbudgets:"),
              HasSubstr("bad.yaml:16: parts[1].name: part 'box' is listed twice (first at line 15); expected unique part names"));
  EXPECT_THAT(errorOf("budgets:", parts + "  - {name: h1, kind: cube, at: [0.1, 0, 0.8]}\nbudgets:"),
              HasSubstr("bad.yaml:16: parts[1].name: part 'h1' has the name of a worker"));
  EXPECT_THAT(errorOf("budgets:", parts + "  - {name: \"a b\", kind: cube, at: [0.1, 0, 0.8]}\nbudgets:"),
              HasSubstr("bad.yaml:16: parts[1].name: bad part name 'a b'; expected letters, digits, '_' or '-'"));
  EXPECT_THAT(errorOf("budgets:", parts + "  - {name: c, kind: cube, at: [0.1, 0]}\nbudgets:"),
              HasSubstr("bad.yaml:16: parts[1].at: expected 3 numbers \"x y z\" in metres, found 2 numbers"));
}

// Tests that an unknown top-level key suggests the nearest, and an unknown task in a group too.
TEST(JobTest, UnknownNamesSuggestTheNearest) {
  EXPECT_THAT(errorOf("groups:", "grups:"), HasSubstr("did you mean 'groups'?"));
  EXPECT_THAT(errorOf("[t1, t2]", "[t1, t22]"), HasSubstr("bad.yaml:13: groups[0][1]: unknown task 't22'; did you mean 't2'?"));
  EXPECT_THAT(errorOf("{r1: 10, h1: 12}", "{r1: 10, h2: 12}"),
              HasSubstr("bad.yaml:7: tasks.t1.duration.h2: unknown worker 'h2'; did you mean 'h1'?"));
  EXPECT_EQ(nearestName("pik", {"move", "pick", "place"}), "pick");
  EXPECT_EQ(nearestName("slot_l", {"slot_1", "bin_left"}), "slot_1");
  EXPECT_FALSE(nearestName("teleport", {"move", "pick", "place"}).has_value());
}

// Tests that workers, tasks and the top level keep their lines and key lines, and that Job::fail cites them.
TEST(JobTest, KeepsSourceLines) {
  Job job = parseJob(kJob, "small.yaml");
  EXPECT_EQ(job.workers[1].source.line, 4);
  EXPECT_EQ(job.workers[1].source.path, "workers[1]");
  EXPECT_EQ(job.tasks[1].source.line, 9);
  EXPECT_EQ(job.tasks[1].source.path, "tasks.t2");
  EXPECT_EQ(job.tasks[1].source.at("duration").line, 11);
  EXPECT_EQ(job.source.at("groups").line, 12);
  // an absent key falls back to its entry's line
  EXPECT_EQ(job.workers[0].source.at("mount").line, 3);
  EXPECT_EQ(job.workers[0].source.at("mount").path, "workers[0].mount");
  try {
    job.fail(job.tasks[1].source.at("duration"), "something is wrong; expected something else");
    FAIL();
  } catch (const JobError& e) {
    EXPECT_STREQ(e.what(), "small.yaml:11: tasks.t2.duration: something is wrong; expected something else");
  }
}

// Tests that every job shipped in jobs/ loads without error.
TEST(ShippedJobs, AllLoad) {
  int loaded = 0;
  for (const auto& entry : std::filesystem::directory_iterator(WORKCELL_JOBS_DIR)) {
    if (!std::filesystem::exists(entry.path() / "job.yaml")) continue;
    EXPECT_NO_THROW(loadJob(entry.path())) << entry.path();
    ++loaded;
  }
  EXPECT_GE(loaded, 3);
}

}  // namespace
}  // namespace workcell::job
