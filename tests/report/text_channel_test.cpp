#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "workcell/episode/episode.hpp"
#include "workcell/episode/nodes.hpp"
#include "workcell/episode/nominal_executor.hpp"
#include "workcell/episode/run.hpp"
#include <nlohmann/json.hpp>

#include "workcell/report/text_channel.hpp"

namespace workcell::report {
using episode::RunResult;
using episode::RunSpec;
using episode::run;
namespace {

using ::testing::HasSubstr;

const job::Job& mixedJob() {
  static const job::Job job = job::parseJob(R"(job: mixed
workers: [{name: r, kind: robot}, {name: h, kind: human}]
tasks:
  - {name: weld, duration: {r: 5}}
  - {name: inspect, description: check the seam, duration: {h: 3}}
  - {name: pack, duration: {r: 2}}
groups: [[weld, inspect], [pack]]
)", "mixed.yaml");
  return job;
}

RunResult runWith(const std::string& input, std::ostringstream& out, bool interactive = false) {
  std::istringstream in(input);
  RunSpec spec;
  spec.job = &mixedJob();
  spec.executor = "nominal";
  HumanChannel channel;
  channel.in = &in;
  channel.out = &out;
  channel.in_name = "reports.jsonl";
  channel.interactive = interactive;
  spec.wrap = textChannelWrap(mixedJob(), channel);
  return run(spec);
}

// Tests the text channel round trip: the human's task goes out as a JSON line, the report comes back in,
// and the reported duration is what the task took.
TEST(TextChannelTest, MessageOutCompletionIn) {
  std::ostringstream out;
  const auto r = runWith(R"({"task":"inspect","status":"done","duration":7})"
                         "\n",
                         out);
  ASSERT_TRUE(r.success) << r.failure();
  const auto msg = nlohmann::json::parse(out.str().substr(0, out.str().find('\n')));
  EXPECT_EQ(msg["type"], "task");
  EXPECT_EQ(msg["worker"], "h");
  EXPECT_EQ(msg["task"], "inspect");
  EXPECT_EQ(msg["what"], "check the seam");
  for (const auto& t : r.tasks) {
    if (t.task == "inspect") {
      EXPECT_DOUBLE_EQ(t.measured, 7);
    }
    if (t.task == "pack") {
      EXPECT_DOUBLE_EQ(t.start, 7);  // the group waited for the person
    }
  }
}

// Tests that a reported failure fails the episode, and that a closed channel does too, with reasons.
TEST(TextChannelTest, FailureAndClosedChannel) {
  std::ostringstream out1, out2;
  const auto failed = runWith(R"({"task":"inspect","status":"failed","reason":"seam cracked"})"
                              "\n",
                              out1);
  EXPECT_FALSE(failed.success);
  EXPECT_THAT(failed.failure(), HasSubstr("seam cracked"));
  const auto closed = runWith("", out2);
  EXPECT_FALSE(closed.success);
  EXPECT_THAT(closed.failure(), HasSubstr("closed"));
}

// Tests that, for a person at a terminal, lines that are not reports are answered with an error line and
// skipped.
TEST(TextChannelTest, BadLinesAreAnswered) {
  std::ostringstream out;
  const auto r = runWith("hello\n{\"task\":\"ghost\"}\n{\"task\":\"inspect\"}\n", out, true);
  EXPECT_TRUE(r.success) << r.failure();
  EXPECT_THAT(out.str(), HasSubstr("\"type\":\"error\""));
  EXPECT_THAT(out.str(), HasSubstr("ghost"));
}

// the message of the TextChannelError a file of reports raises
std::string channelError(const std::string& input) {
  std::ostringstream out;
  try {
    (void)runWith(input, out);
  } catch (const TextChannelError& e) {
    return e.what();
  }
  return "(no error)";
}

// Tests that, from a file, a line of the wrong shape is an error naming the file, the line and the shape.
TEST(TextChannelTest, BadLinesInAFileAreErrors) {
  EXPECT_THAT(channelError("\n[1,2]\n"), HasSubstr("reports.jsonl:2: --human-in: not a JSON object"));
  EXPECT_THAT(channelError("42\n"), HasSubstr("reports.jsonl:1: --human-in: not a JSON object"));
  EXPECT_THAT(channelError("{\"task\":1}\n"), HasSubstr("\"task\" must be the name of a task"));
  EXPECT_THAT(channelError(R"({"task":"inspect","duration":"five"})"), HasSubstr("\"duration\" must be a number"));
  EXPECT_THAT(channelError(R"({"task":"inspect","duration":-1})"), HasSubstr("\"duration\" must be a number"));
  EXPECT_THAT(channelError(R"({"task":"inspect","status":"maybe"})"), HasSubstr("\"status\" must be \"done\""));
  EXPECT_THAT(channelError(R"({"task":"inspect","colour":"red"})"), HasSubstr("unknown key 'colour'"));
  EXPECT_THAT(channelError("{\"task\":\"gh\\\"ost\"}\n"), HasSubstr("no human task named 'gh\"ost'"));
}

// Tests that answers to a person stay valid JSON whatever a task name holds.
TEST(TextChannelTest, AnswersAreValidJson) {
  std::ostringstream out;
  (void)runWith("{\"task\":\"a\\\"b\"}\n{\"task\":\"inspect\"}\n", out, true);
  std::istringstream lines(out.str());
  int n = 0;
  for (std::string line; std::getline(lines, line); ++n) {
    EXPECT_FALSE(nlohmann::json::parse(line, nullptr, false).is_discarded()) << line;
  }
  EXPECT_GE(n, 2);
}

// Tests that a closed output fails the person's task with a reason, instead of killing the process.
TEST(TextChannelTest, ClosedOutputIsAReportedFailure) {
  std::ostringstream out;
  out.setstate(std::ios::badbit);
  const auto r = runWith("{\"task\":\"inspect\"}\n", out);
  EXPECT_FALSE(r.success);
  EXPECT_THAT(r.failure(), HasSubstr("output is closed"));
}

}  // namespace
}  // namespace workcell::report
