// The command line under stress: signals, a full disk, runs at the same time.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>
#include <vector>

#include "../support/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using workcell::testing::readFile;

class RobustnessTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("workcell_robust_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "job");
    std::ofstream(dir_ / "job" / "job.yaml") << R"(job: small
workers:
  - {name: r1, kind: robot}
  - {name: h1, kind: human}
tasks:
  - {name: t1, duration: {r1: 10}}
  - {name: t2, duration: {h1: 4}}
groups:
  - [t1, t2]
)";
  }
  void TearDown() override { fs::remove_all(dir_); }
  // runs workcell with args (no shell), stdout and stderr into files, and returns the exit status
  static int spawn(const std::vector<std::string>& args, const fs::path& log, pid_t* pid_out = nullptr,
                   long file_limit = -1) {
    const pid_t pid = fork();
    if (pid == 0) {
      const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      dup2(fd, 1);
      dup2(fd, 2);
      const int null = open("/dev/null", O_RDONLY);
      dup2(null, 0);
      if (file_limit >= 0) {
        const rlimit limit{static_cast<rlim_t>(file_limit), static_cast<rlim_t>(file_limit)};
        setrlimit(RLIMIT_FSIZE, &limit);
      }
      std::vector<char*> argv;
      std::string bin = WORKCELL_BIN;
      argv.push_back(bin.data());
      std::vector<std::string> copy = args;
      for (auto& a : copy) argv.push_back(a.data());
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    if (pid_out != nullptr) {
      *pid_out = pid;
      return 0;
    }
    return wait(pid);
  }
  static int wait(pid_t pid) {
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  }
  // the names of the entries of a folder that look like workcell's staging folders
  static std::vector<std::string> stagingIn(const fs::path& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir)) {
      if (e.path().filename().string().find(".workcell-") != std::string::npos) out.push_back(e.path().string());
    }
    return out;
  }
  fs::path dir_;
};

// Tests that SIGTERM while the person's task waits for a report removes the unfinished output, keeps the
// earlier one as it was, says so, and exits 143.
TEST_F(RobustnessTest, SigtermKeepsTheEarlierOutput) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(spawn({"run", (dir_ / "job").string(), "--executor", "nominal", "--out", out.string()}, dir_ / "first.log"), 0)
      << readFile(dir_ / "first.log");
  const std::string before = readFile(out / "summary.json");
  // the reports come through a pipe that stays open: the episode waits on it
  const fs::path fifo = dir_ / "reports";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  const fs::path msgs = dir_ / "msgs";
  ASSERT_EQ(mkfifo(msgs.c_str(), 0600), 0);
  pid_t pid = 0;
  spawn({"run", (dir_ / "job").string(), "--executor", "nominal", "--force", "--out", out.string(), "--human-in",
         fifo.string(), "--human-out", msgs.string()},
        dir_ / "second.log", &pid);
  const int writer = open(fifo.c_str(), O_WRONLY);  // blocks until workcell opens its end
  std::ifstream told(msgs);
  std::string line;
  ASSERT_TRUE(std::getline(told, line));  // the person was told the task: the episode waits for a report
  EXPECT_THAT(line, HasSubstr("\"task\":\"t2\""));
  EXPECT_FALSE(stagingIn(dir_).empty()) << "the new output is being staged";
  kill(pid, SIGTERM);
  EXPECT_EQ(wait(pid), 143);
  close(writer);
  EXPECT_THAT(readFile(dir_ / "second.log"), HasSubstr("stopped by SIGTERM"));
  EXPECT_EQ(readFile(out / "summary.json"), before);
  EXPECT_TRUE(stagingIn(dir_).empty());
}

// Tests that a write that fails (a file-size limit standing in for a full disk) is exit 1 with the file
// and the reason, and that the earlier output survives whole.
TEST_F(RobustnessTest, FailedWriteKeepsTheEarlierOutput) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(spawn({"run", (dir_ / "job").string(), "--executor", "nominal", "--out", out.string()}, dir_ / "first.log"), 0);
  const std::string before = readFile(out / "events.jsonl");
  const int code =
      spawn({"run", (dir_ / "job").string(), "--executor", "nominal", "--force", "--out", out.string()}, dir_ / "full.log",
            nullptr, 512);
  EXPECT_EQ(code, 1) << readFile(dir_ / "full.log");
  EXPECT_THAT(readFile(dir_ / "full.log"), HasSubstr("File too large"));
  EXPECT_EQ(readFile(out / "events.jsonl"), before);
  EXPECT_TRUE(stagingIn(dir_).empty());
}

// Tests that twelve runs at the same time into one folder all succeed, each staging apart, and leave one
// whole output and nothing else.
TEST_F(RobustnessTest, ConcurrentRunsNeverCollide) {
  const fs::path out = dir_ / "out";
  ASSERT_EQ(spawn({"run", (dir_ / "job").string(), "--executor", "nominal", "--out", out.string()}, dir_ / "first.log"), 0);
  std::vector<pid_t> pids(12);
  for (std::size_t k = 0; k < pids.size(); ++k) {
    spawn({"run", (dir_ / "job").string(), "--executor", "nominal", "--force", "--out", out.string(), "--seed",
           std::to_string(k)},
          dir_ / ("run" + std::to_string(k) + ".log"), &pids[k]);
  }
  for (std::size_t k = 0; k < pids.size(); ++k) {
    EXPECT_EQ(wait(pids[k]), 0) << readFile(dir_ / ("run" + std::to_string(k) + ".log"));
  }
  EXPECT_TRUE(stagingIn(dir_).empty());
  EXPECT_THAT(readFile(out / "summary.json"), HasSubstr("\"status\": \"success\""));
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(out)) ++files;
  EXPECT_EQ(files, 4);  // events.jsonl, summary.json, gantt.svg, the manifest
}

// Tests that `workcell run JOB --out .` in a folder with files exits 2 and every file is still there.
TEST_F(RobustnessTest, OutDotKeepsTheFolder) {
  std::ofstream(dir_ / "notes.txt") << "mine";
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(dir_.c_str()) != 0) _exit(126);
    const int null = open("/dev/null", O_WRONLY);
    dup2(null, 1);
    dup2(null, 2);
    execl(WORKCELL_BIN, WORKCELL_BIN, "run", "job", "--out", ".", static_cast<char*>(nullptr));
    _exit(127);
  }
  EXPECT_EQ(wait(pid), 2);
  EXPECT_EQ(readFile(dir_ / "notes.txt"), "mine");
  EXPECT_TRUE(fs::exists(dir_ / "job" / "job.yaml"));
}

}  // namespace

namespace {

std::size_t linesOf(const fs::path& file) {
  std::ifstream in(file);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

// Tests that an interrupted sweep keeps every finished episode in results.jsonl and writes no final file,
// that --resume continues it even after a line was cut short, and that the result is the file an
// uninterrupted sweep writes, byte for byte.
TEST_F(RobustnessTest, InterruptedSweepResumesLosingNothing) {
  const fs::path out = dir_ / "sweep";
  const std::vector<std::string> args{"sweep", (dir_ / "job").string(), "--policies", "none,wait", "--seeds", "1-20000",
                                      "--threads", "2", "--out", out.string()};
  pid_t pid = 0;
  spawn(args, dir_ / "first.log", &pid);
  // stop it once some episodes are in the journal
  for (int k = 0; k < 2000 && linesOf(out / "results.jsonl") < 200; ++k) usleep(5000);
  kill(pid, SIGINT);
  ASSERT_EQ(wait(pid), 130) << readFile(dir_ / "first.log");
  EXPECT_THAT(readFile(dir_ / "first.log"), HasSubstr("--resume"));
  const std::size_t kept = linesOf(out / "results.jsonl");
  ASSERT_GE(kept, 200u);
  ASSERT_LT(kept, 40000u) << "the sweep finished before it was interrupted";
  EXPECT_FALSE(fs::exists(out / "episodes.csv"));
  EXPECT_THAT(readFile(out / "workcell-manifest.json"), HasSubstr("\"state\": \"running\""));
  // a line cut short, as a crash in mid-write leaves it
  {
    std::ofstream cut(out / "results.jsonl", std::ios::app);
    cut << "{\"job\":\"small\",\"policy\":\"no";
  }
  // another sweep is refused there, and so is a resume with other settings
  EXPECT_EQ(spawn(args, dir_ / "again.log"), 2);
  std::vector<std::string> other = args;
  other[5] = "1-10";
  other.push_back("--resume");
  EXPECT_EQ(spawn(other, dir_ / "other.log"), 2);
  EXPECT_THAT(readFile(dir_ / "other.log"), HasSubstr("--resume continues the same sweep"));
  std::vector<std::string> resume = args;
  resume.push_back("--resume");
  ASSERT_EQ(spawn(resume, dir_ / "resume.log"), 0) << readFile(dir_ / "resume.log");
  EXPECT_EQ(linesOf(out / "results.jsonl"), 40000u);
  EXPECT_THAT(readFile(out / "workcell-manifest.json"), HasSubstr("\"state\": \"complete\""));
  // the same sweep in one go
  std::vector<std::string> whole = args;
  whole[9] = (dir_ / "whole").string();
  ASSERT_EQ(spawn(whole, dir_ / "whole.log"), 0);
  EXPECT_EQ(readFile(out / "episodes.csv"), readFile(dir_ / "whole" / "episodes.csv"));
  EXPECT_EQ(readFile(out / "summary.json"), readFile(dir_ / "whole" / "summary.json"));
}

}  // namespace
