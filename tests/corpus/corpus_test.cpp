// The malformed-input corpus: one test per folder of cases/ (the format is in README.md).
//
// Each case is copied into a fresh working folder, the workcell command of its `args` file runs there,
// and the test checks (1) the exit code, (2) the phrases its `expect` file requires on stderr (or
// stdout), and (3) that nothing was written: every file that was in the working folder before the run
// is still there with the same size and content, no new file appeared (except under the paths a case
// declares with `@writes`), and no staging folder (.NAME.workcell-PID-N) or MUJOCO_LOG.TXT is left.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <regex>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "../support/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using workcell::testing::readFile;

const fs::path kCorpus = WORKCELL_CORPUS_DIR;
const fs::path kJobs = WORKCELL_JOBS_DIR;
const std::string kBin = WORKCELL_BIN;

// ---------------------------------------------------------------------------------------------------
// Running a program without a shell: stdin from a file, stdout and stderr into files, and limits so a
// runaway input (an include of /dev/zero, say) cannot take the machine down with it.

struct Outcome {
  int code = -1;      // the exit code, or 128 + the signal that killed it
  int signal = 0;     // the signal that killed it, 0 when it exited
  std::string out;    // its stdout
  std::string err;    // its stderr
};

Outcome runProcess(const std::vector<std::string>& argv, const fs::path& cwd, const fs::path& stdinFile,
                   const fs::path& captureDir, const std::vector<std::pair<std::string, std::string>>& env = {},
                   rlim_t cpuSeconds = 10) {
  const fs::path outFile = captureDir / "stdout";
  const fs::path errFile = captureDir / "stderr";
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    if (chdir(cwd.c_str()) != 0) _exit(126);
    const int in = open(stdinFile.c_str(), O_RDONLY);
    const int out = open(outFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = open(errFile.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0) _exit(126);
    dup2(in, 0);
    dup2(out, 1);
    dup2(err, 2);
    close(in);
    close(out);
    close(err);
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    // 4 GiB of address space, 10 s of CPU (unless the case says less), 256 MiB per written file: far
    // above what any case needs (a physics case that is rejected late still ends within 2 s), so only a
    // runaway input reaches them
    const rlimit as{4ull << 30, 4ull << 30};
    const rlimit cpu{cpuSeconds, cpuSeconds};
    const rlimit fsize{256ull << 20, 256ull << 20};
#if !defined(__SANITIZE_ADDRESS__)
    // AddressSanitizer reserves terabytes of address space at start: a sanitized build goes without
    setrlimit(RLIMIT_AS, &as);
#else
    (void)as;
#endif
    setrlimit(RLIMIT_CPU, &cpu);
    setrlimit(RLIMIT_FSIZE, &fsize);
    execv(args[0], args.data());
    _exit(127);
  }
  Outcome o;
  if (pid < 0) return o;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  if (WIFEXITED(status)) {
    o.code = WEXITSTATUS(status);
  } else if (WIFSIGNALED(status)) {
    o.signal = WTERMSIG(status);
    o.code = 128 + o.signal;
  }
  o.out = readFile(outFile);
  o.err = readFile(errFile);
  return o;
}

// ---------------------------------------------------------------------------------------------------
// A listing of a folder: every entry's type, size and content hash.

struct Entry {
  char type = '?';  // f file, d folder, l link, o other
  std::uintmax_t size = 0;
  std::uint64_t hash = 0;
  std::string link;
  bool operator==(const Entry&) const = default;
};

std::uint64_t fnv1a(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::uint64_t h = 1469598103934665603ull;
  std::array<char, 65536> buf{};
  while (in) {
    in.read(buf.data(), buf.size());
    for (std::streamsize i = 0; i < in.gcount(); ++i) {
      h ^= static_cast<unsigned char>(buf[static_cast<std::size_t>(i)]);
      h *= 1099511628211ull;
    }
  }
  return h;
}

using Listing = std::map<std::string, Entry>;

Listing listFolder(const fs::path& root) {
  Listing l;
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(root, fs::directory_options::skip_permission_denied, ec);
       it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const auto st = it->symlink_status();
    Entry e;
    if (fs::is_symlink(st)) {
      e.type = 'l';
      e.link = fs::read_symlink(it->path(), ec).string();
    } else if (fs::is_directory(st)) {
      e.type = 'd';
    } else if (fs::is_regular_file(st)) {
      e.type = 'f';
      e.size = fs::file_size(it->path(), ec);
      e.hash = fnv1a(it->path());
    } else {
      e.type = 'o';
    }
    l[fs::relative(it->path(), root).generic_string()] = e;
  }
  return l;
}

std::string describe(const Entry& e) {
  std::ostringstream s;
  s << e.type;
  if (e.type == 'f') s << " " << e.size << " bytes, hash " << std::hex << e.hash;
  if (e.type == 'l') s << " -> " << e.link;
  return s.str();
}

// ---------------------------------------------------------------------------------------------------
// Reading a case.

/// Splits a command line into words: blanks separate words, '...' and "..." quote (so "" is an empty
/// word), and a backslash inside double quotes escapes the next character.
std::vector<std::string> splitWords(const std::string& line) {
  std::vector<std::string> words;
  std::string cur;
  bool inWord = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '\'' || c == '"') {
      inWord = true;
      for (++i; i < line.size() && line[i] != c; ++i) {
        if (c == '"' && line[i] == '\\' && i + 1 < line.size()) ++i;
        cur += line[i];
      }
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      if (inWord) words.push_back(cur);
      cur.clear();
      inWord = false;
    } else {
      cur += c;
      inWord = true;
    }
  }
  if (inWord) words.push_back(cur);
  return words;
}

std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

struct Check {
  enum Kind { StderrHas, StderrLacks, StdoutHas, StdoutLacks, Writes, Contains, Json } kind;
  std::string path;  // Writes, Contains: relative to the working folder
  std::string text;
};

struct Expectation {
  int code = -1;
  rlim_t cpuSeconds = 10;  // @cpu: the CPU time the command may take
  std::vector<Check> checks;
  std::string error;  // what is wrong with the expect file itself
};

std::string trimRight(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  return s;
}

/// A path of a check, relative to the working folder when it lies inside it.
std::string relativeToWork(const std::string& p, const fs::path& work) {
  fs::path path(p);
  if (path.is_absolute()) path = fs::relative(path, work);
  std::string s = path.lexically_normal().generic_string();
  while (s.size() > 1 && s.back() == '/') s.pop_back();
  return s;
}

Expectation readExpect(const fs::path& file, const std::function<std::string(std::string)>& expand, const fs::path& work) {
  Expectation x;
  std::istringstream in(readFile(file));
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    line = trimRight(line);
    if (first) {
      first = false;
      try {
        x.code = std::stoi(line);
      } catch (const std::exception&) {
        x.error = "line 1 of expect is not an exit code: '" + line + "'";
        return x;
      }
      continue;
    }
    if (line.empty() || line[0] == '#') continue;
    line = expand(line);
    if (line.rfind("@writes ", 0) == 0) {
      x.checks.push_back({Check::Writes, relativeToWork(line.substr(8), work), ""});
    } else if (line.rfind("@contains ", 0) == 0) {
      const std::string rest = line.substr(10);
      const auto sp = rest.find(' ');
      if (sp == std::string::npos) {
        x.error = "@contains needs a path and a text: " + line;
        return x;
      }
      x.checks.push_back({Check::Contains, relativeToWork(rest.substr(0, sp), work), rest.substr(sp + 1)});
    } else if (line.rfind("@cpu ", 0) == 0) {
      try {
        x.cpuSeconds = static_cast<rlim_t>(std::stoul(line.substr(5)));
      } catch (const std::exception&) {
        x.error = "@cpu needs a whole number of seconds: " + line;
        return x;
      }
    } else if (line.rfind("@json ", 0) == 0) {
      x.checks.push_back({Check::Json, relativeToWork(line.substr(6), work), ""});
    } else if (line.rfind("!stdout: ", 0) == 0) {
      x.checks.push_back({Check::StdoutLacks, "", line.substr(9)});
    } else if (line.rfind("stdout: ", 0) == 0) {
      x.checks.push_back({Check::StdoutHas, "", line.substr(8)});
    } else if (line.rfind("!", 0) == 0) {
      x.checks.push_back({Check::StderrLacks, "", line.substr(1)});
    } else if (line[0] == '@') {
      x.error = "unknown directive in expect: " + line;
      return x;
    } else {
      x.checks.push_back({Check::StderrHas, "", line});
    }
  }
  if (first) x.error = "expect is empty";
  return x;
}

std::vector<std::string> listCases() {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(kCorpus))
    if (e.is_directory()) names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string testName(const ::testing::TestParamInfo<std::string>& info) {
  std::string s = info.param;
  for (char& c : s)
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  return s;
}

/// At most n characters of s, for failure messages.
std::string head(const std::string& s, std::size_t n = 3000) {
  return s.size() <= n ? s : s.substr(0, n) + "... [" + std::to_string(s.size() - n) + " more bytes]";
}

/// Whether a file is one JSON value, or (a .jsonl file) one JSON value on each non-empty line.
bool validJson(const fs::path& p) {
  const std::string text = readFile(p);
  if (p.extension() != ".jsonl") return !text.empty() && nlohmann::json::accept(text);
  std::istringstream in(text);
  std::string line;
  bool any = false;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    if (!nlohmann::json::accept(line)) return false;
    any = true;
  }
  return any;
}

bool under(const std::string& rel, const std::string& dir) {
  return dir == "." || rel == dir || (rel.size() > dir.size() && rel.compare(0, dir.size(), dir) == 0 && rel[dir.size()] == '/');
}

// ---------------------------------------------------------------------------------------------------

class Corpus : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("workcell-corpus-" + std::to_string(getpid()) + "-" + GetParam());
    fs::remove_all(root_);
    fs::create_directories(root_ / "work");
    fs::create_directories(root_ / "capture");
  }
  void TearDown() override {
    if (std::getenv("WORKCELL_CORPUS_KEEP") == nullptr) {
      // a case may leave a read-only folder behind: make everything writable before removing it
      std::error_code ec;
      for (auto it = fs::recursive_directory_iterator(root_, ec); it != fs::recursive_directory_iterator(); it.increment(ec))
        fs::permissions(it->path(), fs::perms::owner_all, fs::perm_options::add, ec);
      fs::remove_all(root_, ec);
    }
  }
  fs::path root_;
};

// Tests that one case of the corpus exits with its code and message and writes nothing it should not.
TEST_P(Corpus, Case) {
  const fs::path dir = kCorpus / GetParam();
  const fs::path work = root_ / "work";
  const fs::path job = work / "job";
#ifndef WORKCELL_HAS_SIM
  if (fs::exists(dir / "needs-sim")) GTEST_SKIP() << "needs the physics workcell; this build has no MuJoCo";
#endif

  // the working folder: a copy of the named shipped job, the case's job/ over it, then the case's work/
  if (fs::exists(dir / "base")) {
    const std::string base = trimRight(readFile(dir / "base").substr(0, readFile(dir / "base").find('\n')));
    ASSERT_TRUE(fs::is_directory(kJobs / base)) << "base names no shipped job: " << base;
    fs::copy(kJobs / base, job, fs::copy_options::recursive);
  }
  if (fs::is_directory(dir / "job")) {
    fs::create_directories(job);
    fs::copy(dir / "job", job, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
  }
  if (fs::is_directory(dir / "work"))
    fs::copy(dir / "work", work, fs::copy_options::recursive | fs::copy_options::overwrite_existing);

  const auto expand = [&](std::string s) {
    s = replaceAll(std::move(s), "{job}", job.string());
    return replaceAll(std::move(s), "{tmp}", work.string());
  };

  // a case's setup.sh generates what is too big to ship, or runs workcell to make a previous output
  if (fs::exists(dir / "setup.sh")) {
    const Outcome s = runProcess({"/bin/sh", "-e", (dir / "setup.sh").string()}, work, "/dev/null", root_ / "capture",
                                 {{"WORKCELL_BIN", kBin}, {"CASE_DIR", dir.string()}});
    ASSERT_EQ(s.code, 0) << "setup.sh failed:\n" << head(s.out) << head(s.err);
  }

  ASSERT_TRUE(fs::exists(dir / "args")) << "a case needs an args file";
  ASSERT_TRUE(fs::exists(dir / "expect")) << "a case needs an expect file";
  const Expectation x = readExpect(dir / "expect", expand, work);
  ASSERT_TRUE(x.error.empty()) << x.error;

  std::vector<std::string> argv{kBin};
  for (auto& w : splitWords(readFile(dir / "args"))) argv.push_back(expand(w));
  const fs::path stdinFile = fs::exists(dir / "stdin") ? dir / "stdin" : fs::path("/dev/null");

  const Listing before = listFolder(work);
  const Outcome o = runProcess(argv, work, stdinFile, root_ / "capture", {}, x.cpuSeconds);
  const Listing after = listFolder(work);

  std::string cmd;
  for (std::size_t i = 1; i < argv.size(); ++i) cmd += " " + head(argv[i], 200);
  SCOPED_TRACE("workcell" + cmd);

  // (1) the exit code; a crash is called one
  EXPECT_EQ(o.signal, 0) << "killed by signal " << o.signal << " (" << strsignal(o.signal) << ")"
                         << (o.signal == SIGKILL || o.signal == SIGXCPU ? ", maybe at the limit of " + std::to_string(x.cpuSeconds) + " s of CPU" : "")
                         << "\nstderr:\n" << head(o.err);
  EXPECT_EQ(o.code, x.code) << "stderr:\n" << head(o.err) << "\nstdout:\n" << head(o.out, 1000);

  // (2) the messages
  std::vector<std::string> writes;
  for (const Check& c : x.checks) {
    switch (c.kind) {
      case Check::StderrHas:
        EXPECT_NE(o.err.find(c.text), std::string::npos) << "stderr lacks: " << c.text << "\nstderr:\n" << head(o.err);
        break;
      case Check::StderrLacks:
        EXPECT_EQ(o.err.find(c.text), std::string::npos) << "stderr has: " << c.text << "\nstderr:\n" << head(o.err);
        break;
      case Check::StdoutHas:
        EXPECT_NE(o.out.find(c.text), std::string::npos) << "stdout lacks: " << c.text << "\nstdout:\n" << head(o.out);
        break;
      case Check::StdoutLacks:
        EXPECT_EQ(o.out.find(c.text), std::string::npos) << "stdout has: " << c.text << "\nstdout:\n" << head(o.out);
        break;
      case Check::Json:
        EXPECT_TRUE(validJson(work / c.path)) << c.path << " is not valid JSON (or JSON lines)";
        break;
      case Check::Writes:
        writes.push_back(c.path);
        EXPECT_TRUE(fs::exists(work / c.path)) << "not written: " << c.path;
        break;
      case Check::Contains:
        EXPECT_NE(readFile(work / c.path).find(c.text), std::string::npos) << c.path << " lacks: " << c.text;
        break;
    }
  }
  const auto allowed = [&](const std::string& rel) {
    return std::any_of(writes.begin(), writes.end(), [&](const std::string& w) { return under(rel, w); });
  };

  // (3) nothing written: every file as it was, nothing new, no staging folder, no MuJoCo log
  for (const auto& [rel, e] : before) {
    if (allowed(rel)) continue;
    const auto it = after.find(rel);
    if (it == after.end()) {
      ADD_FAILURE() << "removed: " << rel;
    } else {
      EXPECT_EQ(it->second, e) << "changed: " << rel << ": " << describe(e) << " became " << describe(it->second);
    }
  }
  static const std::regex staging(R"(^\..+\.workcell-[0-9]+-[0-9]+$)");
  for (const auto& [rel, e] : after) {
    const std::string name = fs::path(rel).filename().string();
    EXPECT_FALSE(std::regex_match(name, staging)) << "staging folder left: " << rel;
    EXPECT_NE(name, "MUJOCO_LOG.TXT") << "MuJoCo log written: " << rel;
    if (!before.contains(rel) && !allowed(rel)) ADD_FAILURE() << "written: " << rel << " (" << describe(e) << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(Cases, Corpus, ::testing::ValuesIn(listCases()), testName);

}  // namespace
