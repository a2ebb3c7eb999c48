#include <gmock/gmock.h>
#include <gtest/gtest.h>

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

}  // namespace
}  // namespace workcell::job
