// Sweep folders on disk: finished with their files, resumed, and shards merged back into one sweep.
#include "workcell/report/sweep_folder.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <stdexcept>

namespace workcell::report {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;

class SweepFolderTest : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("workcell_sweep_folder_" + std::to_string(::getpid()) + "_" +
                                         ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(root_);
    fs::create_directories(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  static SweepSettings settings(const std::string& shard) {
    SweepSettings s{{"jobs", "/somewhere/j"}, {"job_names", "j"}, {"policies", "none,wait"}, {"seeds", "1-3"}};
    if (!shard.empty()) s["shard"] = shard;
    return s;
  }
  static episode::SweepRow row(const std::string& policy, std::uint64_t seed) {
    episode::SweepRow r;
    r.job = "j";
    r.policy = policy;
    r.seed = seed;
    r.executor = "nominal";
    r.solver = "auto";
    r.status = episode::RowStatus::kSuccess;
    r.makespan = 10.0 + static_cast<double>(seed) + (policy == "wait" ? 1.0 : 0.0);
    r.optimum = 10;
    return r;
  }
  OutputRequest at(const std::string& name) const {
    OutputRequest r;
    r.dir = root_ / name;
    r.option = "--out";
    return r;
  }
  // writes shard I/N of the sweep (its rows by sweepKeys' split), complete unless told
  std::string shard(int i, int n, bool complete = true) {
    const std::string name = "shard" + std::to_string(i) + "of" + std::to_string(n);
    SweepFolder folder(at(name), settings(std::to_string(i) + "/" + std::to_string(n)), false);
    std::vector<episode::SweepRow> rows;
    for (const auto& [job, policy, seed] : episode::shardEpisodes(settings(""), i - 1, n)) rows.push_back(row(policy, seed));
    episode::sortSweepRows(rows, {"j"}, {"none", "wait"});
    for (const auto& r : rows) folder.append(r);
    if (complete) finishSweep(folder, rows, {"none", "wait"});
    return (root_ / name).string();
  }
  static void refused(const std::vector<std::string>& dirs, const std::string& what) {
    try {
      readSweepShards(dirs);
      ADD_FAILURE() << "merged: " << what;
    } catch (const std::invalid_argument& e) {
      EXPECT_THAT(e.what(), HasSubstr(what));
    }
  }
  fs::path root_;
};

// Tests that a finished sweep folder holds the files of its rows and a complete manifest.
TEST_F(SweepFolderTest, FinishWritesTheFiles) {
  const std::string dir = shard(1, 1);
  for (const char* f : {"episodes.csv", "timing.csv", "summary.json", "makespan.svg", "paired.svg", kJournalName}) {
    EXPECT_TRUE(fs::exists(fs::path(dir) / f)) << f;
  }
  const auto m = readSweepManifest(dir);
  ASSERT_TRUE(m);
  EXPECT_TRUE(m->complete);
  EXPECT_EQ(m->settings.at("shard"), "1/1");
  EXPECT_EQ(readJournal(dir).size(), 6u);
}

// Tests that the shards of a sweep merge into its rows, in sweep order, without "shard" and "jobs".
TEST_F(SweepFolderTest, ShardsMerge) {
  const MergedSweep m = readSweepShards({shard(2, 2), shard(1, 2)});
  EXPECT_EQ(m.settings.count("shard"), 0u);
  EXPECT_EQ(m.settings.count("jobs"), 0u);
  EXPECT_EQ(m.policies, (std::vector<std::string>{"none", "wait"}));
  ASSERT_EQ(m.rows.size(), 6u);
  EXPECT_EQ(m.rows[0].policy, "none");
  EXPECT_EQ(m.rows[0].seed, 1u);
  EXPECT_EQ(m.rows[5].policy, "wait");
  EXPECT_EQ(m.rows[5].seed, 3u);
}

// Tests that shards that do not make one sweep are refused, naming the fault.
TEST_F(SweepFolderTest, BadShardsAreRefused) {
  const std::string one = shard(1, 2);
  refused({}, "expected the output folders of the shards");
  refused({one}, "shard(s) 2/2 missing");
  refused({one, one}, "is given twice");
  refused({one, shard(2, 3)}, "of another split");
  refused({one, shard(2, 2, false)}, "is not complete");
  refused({(root_ / "nothing").string()}, "holds no workcell sweep");
  SweepFolder whole(at("whole"), settings(""), false);
  finishSweep(whole, {}, {"none", "wait"});
  refused({(root_ / "whole").string()}, "is a whole sweep, not a shard");
  // a shard whose journal holds another shard's episode
  SweepFolder odd(at("odd"), settings("2/2"), false);
  odd.append(row("none", 1));
  finishSweep(odd, {row("none", 1)}, {"none", "wait"});
  refused({one, (root_ / "odd").string()}, "holds an episode that is not its shard's");
}

// Tests that a resume of other settings is refused, and one of the same settings sees the rows so far.
TEST_F(SweepFolderTest, Resume) {
  {
    SweepFolder folder(at("r"), settings(""), false);
    folder.append(row("none", 1));
  }
  OutputRequest again = at("r");
  SweepSettings other = settings("");
  other["seeds"] = "1-4";
  EXPECT_THROW(SweepFolder(again, other, true), OutputRefused);
  SweepFolder resumed(again, settings(""), true);
  ASSERT_EQ(resumed.previous().size(), 1u);
  EXPECT_EQ(resumed.previous()[0].seed, 1u);
}

}  // namespace
}  // namespace workcell::report
