#include "workcell/episode/sweep.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <atomic>
#include <map>
#include <set>

namespace workcell::episode {
namespace {

using ::testing::HasSubstr;

// a job where a person's times vary (spread 0.3) and the policies can differ
const job::Job& stochasticJob() {
  static const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/paper-table2-stochastic");
  return job;
}

SweepSpec spec(const job::Job& job, int threads) {
  SweepSpec s;
  s.jobs = {&job};
  s.policies = {"none", "binary", "remaining", "wait", "greedy"};
  s.seeds = parseSeedList("1-12");
  s.executor = "nominal";
  s.threads = threads;
  return s;
}

// every field but the wall time, comparable
std::string text(const SweepRow& r) {
  std::string t = r.job + "," + r.policy + "," + std::to_string(r.seed) + "," + r.executor + "," + r.solver + "," +
                  std::string(toString(r.status)) + "," + std::to_string(r.makespan) + "," + std::to_string(r.optimum) + "," +
                  std::to_string(r.human_wait) + "," + std::to_string(r.robot_utilisation) + "," +
                  std::to_string(r.solves);
  for (const auto& [w, idle] : r.idle) t += "," + w + "=" + std::to_string(idle);
  return t;
}

std::map<SweepKey, std::string> runAll(const SweepSpec& s) {
  std::map<SweepKey, std::string> rows;
  runSweep(s, sweepKeys(s), [&](const SweepKey& k, SweepRow r) { EXPECT_TRUE(rows.emplace(k, text(r)).second); });
  return rows;
}

// Tests that seed lists parse as ranges and lists, and bad ones are refused naming --seeds.
TEST(SweepTest, SeedLists) {
  EXPECT_EQ(parseSeedList("1-3"), (std::vector<std::uint64_t>{1, 2, 3}));
  EXPECT_EQ(parseSeedList("9,1,5"), (std::vector<std::uint64_t>{1, 5, 9}));
  EXPECT_EQ(parseSeedList("1-2,7,10-11"), (std::vector<std::uint64_t>{1, 2, 7, 10, 11}));
  EXPECT_EQ(parseSeedList("18446744073709551615"), (std::vector<std::uint64_t>{18446744073709551615ULL}));
  for (const char* bad : {"", "1-", "-3", "a", "3-1", "1,,2", "1-2-3", "18446744073709551616", "1,1", "0-10000000"}) {
    try {
      parseSeedList(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr("--seeds")) << bad;
    }
  }
}

// Tests that one thread and two threads give the same rows, and that shards together give exactly the
// rows of the whole sweep.
TEST(SweepTest, ThreadsAndShardsGiveTheSameRows) {
  const auto one = runAll(spec(stochasticJob(), 1));
  EXPECT_EQ(one.size(), 5u * 12u);
  EXPECT_EQ(runAll(spec(stochasticJob(), 2)), one);
  std::map<SweepKey, std::string> merged;
  for (int i = 0; i < 3; ++i) {
    SweepSpec s = spec(stochasticJob(), 2);
    s.shard_index = i;
    s.shard_count = 3;
    for (auto& [k, row] : runAll(s)) EXPECT_TRUE(merged.emplace(k, row).second) << "twice: seed " << k.seed;
  }
  EXPECT_EQ(merged, one);
}

// Tests common random numbers: under one seed every policy sees the person take the same time for the
// same task, while another seed changes it.
TEST(SweepTest, CommonRandomNumbersAcrossPolicies) {
  const job::Job& job = stochasticJob();
  std::map<std::pair<std::uint64_t, std::string>, double> seen;  // (seed, task) -> the person's time
  int shared = 0;
  std::set<double> times_of_a_task;
  for (std::uint64_t seed : {3ULL, 4ULL}) {
    for (const auto& policy : alloc::availabilityPolicyNames()) {
      RunSpec r;
      r.job = &job;
      r.executor = "nominal";
      r.policy = policy;
      r.seed = seed;
      const RunResult result = run(r);
      ASSERT_TRUE(result.success) << result.failure();
      for (const auto& t : result.tasks) {
        if (t.worker != "w4") continue;
        auto [it, fresh] = seen.emplace(std::make_pair(seed, t.task), t.end - t.start);
        if (!fresh) {
          EXPECT_DOUBLE_EQ(t.end - t.start, it->second) << policy << " seed " << seed << " task " << t.task;
          ++shared;
        }
      }
    }
  }
  EXPECT_GT(shared, 10);  // the policies give the person many of the same tasks
  // and the seed matters: some task the person did under both seeds took a different time
  bool differs = false;
  for (const auto& [key, d] : seen) {
    auto other = seen.find({key.first == 3 ? 4 : 3, key.second});
    if (other != seen.end() && other->second != d) differs = true;
  }
  EXPECT_TRUE(differs);
}

// Tests the row of an episode: idle time per worker, the people's wait, the robots' utilisation.
TEST(SweepTest, RowFigures) {
  const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/paper-table2");
  RunSpec r;
  r.job = &job;
  r.executor = "nominal";
  r.policy = "remaining";
  const RunResult result = run(r);
  const SweepRow row = sweepRow(result, 100.0);
  EXPECT_EQ(row.status, RowStatus::kSuccess);
  EXPECT_DOUBLE_EQ(row.makespan, 119.0);
  ASSERT_EQ(row.idle.size(), 4u);
  double robot_busy = 0;
  for (const auto& w : result.workers) {
    if (w.worker != "w4") robot_busy += w.busy;
  }
  EXPECT_DOUBLE_EQ(row.human_wait, row.idle[3].second);
  EXPECT_DOUBLE_EQ(row.robot_utilisation, robot_busy / (3 * 119.0));
  EXPECT_EQ(row.optimum, 100.0);
}

// Tests that a sweep refuses bad settings before any episode, naming what is wrong.
TEST(SweepTest, BadSpecsAreRefused) {
  auto refused = [](SweepSpec s, const std::string& what) {
    try {
      checkSweep(s);
      ADD_FAILURE() << "accepted: " << what;
    } catch (const std::exception& e) {
      EXPECT_THAT(e.what(), HasSubstr(what));
    }
  };
  SweepSpec s = spec(stochasticJob(), 1);
  s.policies = {"none", "fastest"};
  refused(s, "unknown policy 'fastest'");
  s.policies = {"none", "none"};
  refused(s, "listed twice");
  s = spec(stochasticJob(), 0);
  refused(s, "--threads");
  s = spec(stochasticJob(), 1);
  s.shard_index = 2;
  s.shard_count = 2;
  refused(s, "--shard");
  s = spec(stochasticJob(), 1);
  s.jobs = {&stochasticJob(), &stochasticJob()};
  refused(s, "two jobs are named");
}

// Tests that a cancelled sweep stops and says so.
TEST(SweepTest, CancelStops) {
  std::atomic<bool> cancel{false};
  SweepSpec s = spec(stochasticJob(), 2);
  s.cancel = &cancel;
  int rows = 0;
  EXPECT_THROW(runSweep(s, sweepKeys(s),
                        [&](const SweepKey&, SweepRow) {
                          if (++rows == 5) cancel = true;
                        }),
               Interrupted);
  EXPECT_LT(rows, 60);
}

}  // namespace
}  // namespace workcell::episode

namespace workcell::episode {
namespace {

// Tests that every row status reads back from its name, and that a failure kind maps to the status of
// the same name.
TEST(SweepRowStatus, NamesRoundTrip) {
  for (RowStatus s : {RowStatus::kSuccess, RowStatus::kFailure, RowStatus::kTask, RowStatus::kStart, RowStatus::kAllocation,
                      RowStatus::kTree, RowStatus::kStall, RowStatus::kTimeLimit, RowStatus::kExecutor}) {
    EXPECT_EQ(rowStatusNamed(toString(s)), s) << toString(s);
  }
  EXPECT_EQ(toString(rowStatusOf(FailureKind::kTimeLimit)), "time_limit");
  EXPECT_EQ(failureKindNamed("allocation"), FailureKind::kAllocation);
  EXPECT_FALSE(rowStatusNamed("sucess"));
  EXPECT_FALSE(failureKindNamed("success"));
}

}  // namespace
}  // namespace workcell::episode
