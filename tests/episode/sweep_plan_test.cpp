// A sweep as data: its identity, its shards, and what is left after an interruption.
#include "workcell/episode/sweep_plan.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <stdexcept>

namespace workcell::episode {
namespace {

using ::testing::HasSubstr;

const job::Job& stochasticJob() {
  static const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/paper-table2-stochastic");
  return job;
}

SweepSpec spec() {
  SweepSpec s;
  s.jobs = {&stochasticJob()};
  s.policies = {"none", "wait"};
  s.seeds = parseSeedList("1-3,7");
  s.executor = "nominal";
  return s;
}

SweepRow row(const std::string& job, const std::string& policy, std::uint64_t seed) {
  SweepRow r;
  r.job = job;
  r.policy = policy;
  r.seed = seed;
  return r;
}

// Tests that lists and seed lists read back as they were written.
TEST(SweepPlanTest, ListsRoundTrip) {
  EXPECT_EQ(splitList("a,b"), (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(splitList("a,"), (std::vector<std::string>{"a", ""}));
  EXPECT_TRUE(splitList("").empty());
  EXPECT_EQ(joinList({"a", "b", "c"}), "a,b,c");
  EXPECT_EQ(seedListText({1, 2, 3, 5, 9, 10}), "1-3,5,9-10");
  EXPECT_EQ(parseSeedList(seedListText({0, 4, 5, 6, 100})), (std::vector<std::uint64_t>{0, 4, 5, 6, 100}));
}

// Tests that shards parse as I/N, 0-based, and bad ones are refused naming --shard.
TEST(SweepPlanTest, Shards) {
  EXPECT_EQ(parseShard("1/1"), (std::pair<int, int>{0, 1}));
  EXPECT_EQ(parseShard("3/4"), (std::pair<int, int>{2, 4}));
  EXPECT_EQ(parseShard("100000/100000"), (std::pair<int, int>{99999, 100000}));
  // the message a shard is refused with; empty when it is taken
  auto refusal = [](const std::string& text) -> std::string {
    try {
      parseShard(text);
      return "";
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
  };
  for (const char* bad : {"", "1", "/2", "2/", "0/2", "3/2", "1/2/3", "a/2", "1/100001", "-1/2"}) {
    EXPECT_THAT(refusal(bad), HasSubstr("--shard: expected I/N")) << bad;
  }
}

// Tests the identity of a sweep: canonical text of each setting, the shard only when asked.
TEST(SweepPlanTest, Settings) {
  SweepSpec s = spec();
  s.time_limit = 0.5;
  s.shard_index = 1;
  s.shard_count = 3;
  const SweepSettings whole = sweepSettings(s, false);
  EXPECT_EQ(whole.count("shard"), 0u);
  EXPECT_EQ(whole.at("job_names"), stochasticJob().name);
  EXPECT_EQ(whole.at("policies"), "none,wait");
  EXPECT_EQ(whole.at("seeds"), "1-3,7");
  EXPECT_EQ(whole.at("executor"), "nominal");
  EXPECT_EQ(whole.at("solver"), "auto");
  EXPECT_EQ(whole.at("time_limit"), "0.5");
  EXPECT_EQ(whole.at("job_files"), jobFilesHash(stochasticJob()));
  EXPECT_EQ(whole.at("job_files").size(), 16u);
  EXPECT_EQ(sweepSettings(s, true).at("shard"), "2/3");
}

// Tests that the shards' episodes by name are those of sweepKeys, and together the whole sweep.
TEST(SweepPlanTest, ShardEpisodesMatchKeys) {
  SweepSpec s = spec();
  const SweepSettings settings = sweepSettings(s, false);
  std::set<SweepEpisode> all;
  for (int i = 0; i < 3; ++i) {
    s.shard_index = i;
    s.shard_count = 3;
    std::set<SweepEpisode> expected;
    for (const auto& k : sweepKeys(s)) expected.insert({stochasticJob().name, s.policies[k.policy], k.seed});
    const auto got = shardEpisodes(settings, i, 3);
    EXPECT_EQ(got, expected);
    all.insert(got.begin(), got.end());
  }
  EXPECT_EQ(all, shardEpisodes(settings, 0, 1));
  EXPECT_EQ(all.size(), 8u);
}

// Tests a resumed plan: what is done is not run again, and rows of other sweeps are left out.
TEST(SweepPlanTest, ResumeSkipsWhatIsDone) {
  const std::string name = stochasticJob().name;
  const SweepSpec s = spec();
  const std::vector<SweepRow> done{row(name, "wait", 2), row(name, "none", 1), row(name, "greedy", 1),
                                   row("other", "none", 1), row(name, "none", 99)};
  const SweepPlan plan = planSweep(s, done, false);
  EXPECT_EQ(plan.total, 8u);
  ASSERT_EQ(plan.rows.size(), 2u);
  EXPECT_EQ(plan.rows[0].policy, "wait");
  EXPECT_EQ(plan.rows[1].policy, "none");
  EXPECT_EQ(plan.todo.size(), 6u);
  for (const auto& k : plan.todo) {
    EXPECT_FALSE(k.policy == 0 && k.seed == 1);
    EXPECT_FALSE(k.policy == 1 && k.seed == 2);
  }
}

// Tests a shard's plan: its own share to run, and with whole_output the rows of every shard kept.
TEST(SweepPlanTest, ShardPlans) {
  const std::string name = stochasticJob().name;
  SweepSpec s = spec();
  s.shard_index = 0;
  s.shard_count = 2;
  const std::vector<SweepRow> done{row(name, "none", 1), row(name, "none", 2)};  // shard 0's, shard 1's
  const SweepPlan own = planSweep(s, done, false);
  EXPECT_EQ(own.total, 4u);
  ASSERT_EQ(own.rows.size(), 1u);
  EXPECT_EQ(own.rows[0].seed, 1u);
  EXPECT_EQ(own.todo.size(), 3u);
  const SweepPlan whole = planSweep(s, done, true);
  EXPECT_EQ(whole.total, 8u);
  EXPECT_EQ(whole.rows.size(), 2u);
  EXPECT_EQ(whole.todo.size(), 3u);
}

// Tests the order of rows: job and policy as given, then seed.
TEST(SweepPlanTest, SortRows) {
  std::vector<SweepRow> rows{row("b", "x", 1), row("a", "y", 2), row("a", "x", 3), row("a", "y", 1)};
  sortSweepRows(rows, {"b", "a"}, {"y", "x"});
  std::vector<std::string> order;
  for (const auto& r : rows) order.push_back(r.job + r.policy + std::to_string(r.seed));
  EXPECT_EQ(order, (std::vector<std::string>{"bx1", "ay1", "ay2", "ax3"}));
}

}  // namespace
}  // namespace workcell::episode
