#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <sstream>

#include "workcell/episode/episode.hpp"
#include "workcell/episode/nodes.hpp"
#include "workcell/episode/nominal_executor.hpp"
#include "workcell/episode/text_channel.hpp"

namespace workcell::episode {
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

EpisodeResult runWith(const std::string& input, std::ostringstream& out) {
  std::istringstream in(input);
  const job::Job& job = mixedJob();
  auto ex = std::make_unique<TextChannelExecutor>(job, std::make_unique<NominalExecutor>(job, 0), in, out);
  return runEpisode(job, bt::parseTreeText(standardTreeXml(job), "tree.xml"), EpisodeOptions{}, std::move(ex));
}

// Tests the text channel round trip: the human's task goes out as a JSON line, the report comes back in,
// and the reported duration is what the task took.
TEST(TextChannelTest, MessageOutCompletionIn) {
  std::ostringstream out;
  const auto r = runWith(R"({"task":"inspect","status":"done","duration":7})"
                         "\n",
                         out);
  ASSERT_TRUE(r.success) << r.failure;
  const auto msg = nlohmann::json::parse(out.str().substr(0, out.str().find('\n')));
  EXPECT_EQ(msg["type"], "task");
  EXPECT_EQ(msg["worker"], "h");
  EXPECT_EQ(msg["task"], "inspect");
  EXPECT_EQ(msg["what"], "check the seam");
  for (const auto& t : r.summary["tasks"]) {
    if (t["task"] == "inspect") {
      EXPECT_DOUBLE_EQ(t["measured_duration"].get<double>(), 7);
    }
    if (t["task"] == "pack") {
      EXPECT_DOUBLE_EQ(t["start"].get<double>(), 7);  // the group waited for the person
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
  EXPECT_THAT(failed.failure, HasSubstr("seam cracked"));
  const auto closed = runWith("", out2);
  EXPECT_FALSE(closed.success);
  EXPECT_THAT(closed.failure, HasSubstr("closed"));
}

// Tests that lines that are not reports are answered with an error line and skipped.
TEST(TextChannelTest, BadLinesAreAnswered) {
  std::ostringstream out;
  const auto r = runWith("hello\n{\"task\":\"ghost\"}\n{\"task\":\"inspect\"}\n", out);
  EXPECT_TRUE(r.success) << r.failure;
  EXPECT_THAT(out.str(), HasSubstr("\"type\":\"error\""));
  EXPECT_THAT(out.str(), HasSubstr("ghost"));
}

}  // namespace
}  // namespace workcell::episode
