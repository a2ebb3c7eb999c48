#include "sweep_commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <memory>
#include <set>
#include <sstream>
#include <thread>

#include "arguments.hpp"
#include "guard.hpp"
#include "mpi_world.hpp"
#include "run_support.hpp"
#include "workcell/alloc/availability_policy.hpp"
#include "workcell/bt/errors.hpp"
#include "workcell/episode/episode.hpp"
#include "workcell/episode/sweep.hpp"
#include "workcell/hash.hpp"
#include "workcell/job/job.hpp"
#include "workcell/report/output_folder.hpp"
#include "workcell/report/sweep_folder.hpp"
#include "workcell/report/sweep_report.hpp"
#include "workcell/version.hpp"

namespace workcell::cli {

namespace fs = std::filesystem;

namespace {

// the seed of the paired bootstrap: fixed, so a sweep's summary is a function of its rows
constexpr std::uint64_t kBootstrapSeed = 20261213;

struct SweepArgs {
  std::vector<std::string> jobs;
  std::string policies;
  std::string seeds = "1-20";
  std::string executor = "auto";
  std::string solver = "auto";
  int threads = 0;  // 0: one per core
  std::string out;
  bool resume = false;
  bool force = false;
  std::string shard;
  double time_limit = 0;
  std::vector<std::string> merge_dirs;
};

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  if (!text.empty() && text.back() == ',') out.push_back("");
  return out;
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ",") + i;
  return out;
}

// seeds as ranges: 1-200,250
std::string seedText(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  for (std::size_t k = 0; k < seeds.size();) {
    std::size_t e = k;
    while (e + 1 < seeds.size() && seeds[e + 1] == seeds[e] + 1) ++e;
    out += (out.empty() ? "" : ",") + std::to_string(seeds[k]);
    if (e > k) out += "-" + std::to_string(seeds[e]);
    k = e + 1;
  }
  return out;
}

// I/N, 1 <= I <= N
std::pair<int, int> parseShard(const std::string& text) {
  const std::string expected = "--shard: expected I/N with 1 <= I <= N <= 100000, found '" + text + "'";
  const auto slash = text.find('/');
  if (slash == std::string::npos || slash == 0 || slash + 1 >= text.size() || slash > 6 || text.size() - slash > 7 ||
      text.find_first_not_of("0123456789/") != std::string::npos || text.find('/', slash + 1) != std::string::npos) {
    throw std::invalid_argument(expected);
  }
  const int i = std::stoi(text.substr(0, slash)), n = std::stoi(text.substr(slash + 1));
  if (i < 1 || n < 1 || i > n || n > 100000) throw std::invalid_argument(expected);
  return {i - 1, n};
}

// FNV-1a of the job's files, so that a resume or a merge sees an edited job as another sweep
std::string jobHash(const job::Job& job) {
  std::uint64_t h = kFnv1aBasis;
  for (const fs::path& f : {job.file, job.dir / "tree.xml"}) {
    std::ifstream in(f, std::ios::binary);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    h = fnv1a64(f.filename().string() + "\n" + text, h);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

// the shortest text that reads back as the same number
std::string numberText(double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

// count, rate and time left on a terminal, a few times a second; silent otherwise
class SweepProgress {
 public:
  explicit SweepProgress(std::size_t total) : total_(total), tty_(isatty(STDERR_FILENO) != 0) {}
  ~SweepProgress() {
    if (shown_) std::fprintf(stderr, "\r%78s\r", "");
  }
  void done(std::size_t count) {
    if (!tty_) return;
    const auto now = std::chrono::steady_clock::now();
    if (count < total_ && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const double wall = std::chrono::duration<double>(now - start_).count();
    const double rate = wall > 0 ? static_cast<double>(count - first_) / wall : 0.0;
    const double left = rate > 0 ? static_cast<double>(total_ - count) / rate : 0.0;
    std::fprintf(stderr, "\rsweep: %zu/%zu episodes, %.1f/s, %.0f s left   ", count, total_, rate, left);
    shown_ = true;
  }
  void startAt(std::size_t count) { first_ = count; }

 private:
  std::size_t total_;
  std::size_t first_ = 0;
  bool tty_;
  bool shown_ = false;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point last_ = start_;
};

// the files every sweep (a single run, a shard, a merge) writes from its rows
std::map<std::string, std::string> sweepFiles(std::vector<episode::SweepRow> rows,
                                              const std::vector<std::string>& policies,
                                              const report::SweepSettings& settings,
                                              const report::SweepSummary& summary) {
  std::vector<report::SummaryField> extra;
  // the settings, but not where the job folders are: the same sweep elsewhere gives the same summary
  for (const auto& [k, v] : settings) {
    if (k != "jobs") extra.push_back({"sweep_" + k, v});
  }
  extra.push_back({"episodes", static_cast<std::uint64_t>(rows.size())});
  (void)policies;
  return {{"episodes.csv", report::episodesCsv(rows)},
          {"timing.csv", report::timingCsv(rows)},
          {"summary.json", report::sweepSummaryJson(summary, extra)},
          {"makespan.svg", report::makespanSvg(summary)},
          {"paired.svg", report::pairedSvg(summary)}};
}

// rows in the order of the sweep: job (as given), policy (as given), seed
void sortRows(std::vector<episode::SweepRow>& rows, const std::vector<std::string>& jobs,
              const std::vector<std::string>& policies) {
  auto place = [](const std::vector<std::string>& list, const std::string& name) {
    return static_cast<std::size_t>(std::find(list.begin(), list.end(), name) - list.begin());
  };
  std::sort(rows.begin(), rows.end(), [&](const episode::SweepRow& a, const episode::SweepRow& b) {
    const auto ka = std::make_tuple(place(jobs, a.job), place(policies, a.policy), a.seed);
    const auto kb = std::make_tuple(place(jobs, b.job), place(policies, b.policy), b.seed);
    return ka < kb;
  });
}

void printOutcome(const std::vector<episode::SweepRow>& rows, const report::SweepSummary& summary,
                  const fs::path& dir) {
  report::printSweep(std::cout, summary);
  std::cout << "wrote " << (dir / "episodes.csv").string() << " (" << rows.size()
            << " episodes), summary.json, makespan.svg, paired.svg, timing.csv\n";
}

int sweep(const SweepArgs& a) {
  if (a.jobs.empty()) throw std::invalid_argument("sweep: expected one or more job folders (or: sweep merge DIR...)");
  std::vector<job::Job> jobs;
  jobs.reserve(a.jobs.size());
  for (const auto& j : a.jobs) jobs.push_back(job::loadJob(j));
  episode::SweepSpec spec;
  for (const auto& j : jobs) spec.jobs.push_back(&j);
  spec.policies = a.policies.empty() ? alloc::availabilityPolicyNames() : splitList(a.policies);
  spec.seeds = episode::parseSeedList(a.seeds);
  spec.executor = a.executor;
  spec.solver = *alloc::parseSolverChoice(a.solver);
  spec.time_limit = a.time_limit;
  spec.threads = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  spec.cancel = &cancelFlag();
  const MpiWorld& world = MpiWorld::get();
  if (!a.shard.empty()) {
    if (world.size() > 1)
      throw std::invalid_argument("--shard: mpirun already splits the sweep across its ranks; leave --shard out");
    std::tie(spec.shard_index, spec.shard_count) = parseShard(a.shard);
  } else if (world.size() > 1) {
    spec.shard_index = world.rank();
    spec.shard_count = world.size();
  }
  episode::checkSweep(spec);

  // what makes this sweep this sweep: a resume and a merge check it
  report::SweepSettings settings;
  std::vector<std::string> job_paths, job_names;
  for (const auto& j : jobs) {
    job_paths.push_back(fs::absolute(j.dir).lexically_normal().string());
    job_names.push_back(j.name);
  }
  std::vector<std::string> hashes;
  for (const auto& j : jobs) hashes.push_back(jobHash(j));
  settings["jobs"] = joined(job_paths);
  settings["job_names"] = joined(job_names);
  settings["job_files"] = joined(hashes);
  settings["workcell_version"] = kVersion;
  settings["policies"] = joined(spec.policies);
  settings["seeds"] = seedText(spec.seeds);
  settings["executor"] = a.executor;
  settings["solver"] = a.solver;
  settings["time_limit"] = numberText(a.time_limit);
  // MPI ranks write one output, the shards of a batch scheduler one each
  const bool mpi = world.size() > 1;
  const bool writer = !mpi || world.rank() == 0;
  if (!a.shard.empty())
    settings["shard"] = std::to_string(spec.shard_index + 1) + "/" + std::to_string(spec.shard_count);

  report::OutputRequest request;
  request.dir = a.out.empty() ? fs::path("out") / (folderName(jobs.front()) + "-sweep") : fs::path(a.out);
  request.option = "--out";
  request.force = a.force;
  request.command = commandLine();
  for (const auto& j : jobs) {
    request.protected_paths.push_back(j.dir);
    request.protected_paths.push_back(j.file);
  }
  std::unique_ptr<report::SweepFolder> folder;
  std::vector<episode::SweepRow> previous;
  if (writer) {
    folder = std::make_unique<report::SweepFolder>(request, settings, a.resume);
    previous = folder->previous();
  }
  world.barrier();  // rank 0 has checked the folder and rewritten its journal before anyone reads it
  if (!writer && a.resume) previous = report::readJournal(request.dir);  // each rank skips what it holds
  if (folder) {
    setInterruptedNote("the finished episodes are kept in " + (folder->path() / report::kJournalName).string() +
                       "; run the same command with --resume to continue");
  }

  // the episodes still to run: this process's share, less those in the journal
  std::set<std::tuple<std::string, std::string, std::uint64_t>> have;
  for (const auto& r : previous) have.insert({r.job, r.policy, r.seed});
  std::vector<episode::SweepKey> todo;
  for (const auto& k : episode::sweepKeys(spec)) {
    if (have.count({job_names[k.job], spec.policies[k.policy], k.seed}) == 0) todo.push_back(k);
  }
  // the output's rows: the journal's (of every rank, under MPI) and the new ones
  episode::SweepSpec whole = spec;
  if (mpi) {
    whole.shard_index = 0;
    whole.shard_count = 1;
  }
  const auto keys = episode::sweepKeys(whole);
  std::set<std::tuple<std::string, std::string, std::uint64_t>> wanted;
  for (const auto& k : keys) wanted.insert({job_names[k.job], spec.policies[k.policy], k.seed});
  std::vector<episode::SweepRow> rows;
  rows.reserve(keys.size());
  rows.insert(rows.end(), previous.begin(), previous.end());
  std::erase_if(rows, [&](const episode::SweepRow& r) { return wanted.count({r.job, r.policy, r.seed}) == 0; });

  SweepProgress progress(rows.size() + todo.size());
  progress.startAt(rows.size());
  std::vector<episode::SweepRow> mine;
  try {
    episode::runSweep(spec, todo, [&](const episode::SweepKey&, episode::SweepRow row) {
      if (folder) folder->append(row);
      if (mpi) mine.push_back(row);
      rows.push_back(std::move(row));
      progress.done(rows.size());
    });
  } catch (const episode::Interrupted&) {
    if (folder) std::cerr << "sweep: interrupted after " << rows.size() << " of " << keys.size() << " episodes\n";
    throw;
  }
  if (mpi) {
    // every rank's rows to rank 0, which writes the one output
    std::string lines;
    for (const auto& r : mine) lines += report::rowJsonLine(r);
    const std::vector<std::string> gathered = world.gatherToRoot(lines);
    if (!writer) return 0;
    for (std::size_t rank = 1; rank < gathered.size(); ++rank) {
      std::istringstream in(gathered[rank]);
      for (std::string line; std::getline(in, line);) {
        auto row = report::parseRowJsonLine(line);
        if (!row) throw std::runtime_error("sweep: a rank sent a malformed row");
        folder->append(*row);
        rows.push_back(std::move(*row));
      }
    }
  }
  sortRows(rows, job_names, spec.policies);
  const report::SweepSummary summary = report::summariseSweep(rows, spec.policies, kBootstrapSeed);
  folder->finish(sweepFiles(rows, spec.policies, settings, summary));
  printOutcome(rows, summary, folder->path());
  return 0;
}

int merge(const SweepArgs& a) {
  if (a.merge_dirs.empty()) throw std::invalid_argument("sweep merge: expected the output folders of the shards");
  report::SweepSettings common;
  std::set<int> shards;
  int count = 0;
  std::vector<episode::SweepRow> rows;
  for (const auto& d : a.merge_dirs) {
    const auto m = report::readSweepManifest(d);
    if (!m) throw std::invalid_argument("sweep merge: '" + d + "' holds no workcell sweep (no sweep manifest)");
    if (!m->complete)
      throw std::invalid_argument("sweep merge: '" + d + "' is not complete; finish it with --resume first");
    report::SweepSettings s = m->settings;
    auto shard = s.find("shard");
    if (shard == s.end())
      throw std::invalid_argument("sweep merge: '" + d + "' is a whole sweep, not a shard (--shard I/N)");
    const std::string shard_text = shard->second;
    const auto [i, n] = parseShard(shard_text);
    s.erase(shard);
    // where the job folders were does not matter (shards run on other machines); what they held does
    s.erase("jobs");
    if (count == 0) {
      common = s;
      count = n;
    } else {
      if (n != count)
        throw std::invalid_argument("sweep merge: '" + d + "' is shard " + shard_text + ", of another split");
      for (const auto& [key, value] : common) {
        auto it = s.find(key);
        if (it == s.end() || it->second != value) {
          throw std::invalid_argument("sweep merge: '" + d + "' is a shard of another sweep: its " + key + " is " +
                                      (it == s.end() ? std::string("(none)") : it->second) + ", not " + value);
        }
      }
      if (s.size() != common.size())
        throw std::invalid_argument("sweep merge: '" + d + "' is a shard of another sweep");
    }
    if (!shards.insert(i).second) throw std::invalid_argument("sweep merge: shard " + shard_text + " is given twice");
    std::size_t dropped = 0;
    auto part = report::readJournal(d, &dropped);
    if (dropped > 0) throw std::invalid_argument("sweep merge: '" + d + "' has a damaged results.jsonl");
    // the shard's rows must be exactly its episodes: none missing, none twice, none of another shard
    std::set<std::tuple<std::string, std::string, std::uint64_t>> expected, seen;
    {
      const auto names = splitList(s["job_names"]);
      const auto policies = splitList(s["policies"]);
      const auto seeds = episode::parseSeedList(s["seeds"]);
      std::size_t place = 0;
      for (const auto& job : names) {
        for (const auto& policy : policies) {
          for (std::uint64_t seed : seeds) {
            if (place++ % static_cast<std::size_t>(n) == static_cast<std::size_t>(i))
              expected.insert({job, policy, seed});
          }
        }
      }
    }
    for (const auto& r : part) {
      const auto key = std::make_tuple(r.job, r.policy, r.seed);
      if (expected.count(key) == 0 || !seen.insert(key).second) {
        throw std::invalid_argument("sweep merge: '" + d +
                                    "' holds an episode that is not its shard's, or one twice (" + r.job + ", " +
                                    r.policy + ", seed " + std::to_string(r.seed) + ")");
      }
    }
    if (seen.size() != expected.size()) {
      throw std::invalid_argument("sweep merge: '" + d + "' holds " + std::to_string(seen.size()) + " of its shard's " +
                                  std::to_string(expected.size()) + " episodes");
    }
    rows.insert(rows.end(), part.begin(), part.end());
  }
  if (static_cast<int>(shards.size()) != count) {
    std::string missing;
    for (int i = 0; i < count; ++i) {
      if (shards.count(i) == 0)
        missing += (missing.empty() ? "" : ", ") + std::to_string(i + 1) + "/" + std::to_string(count);
    }
    throw std::invalid_argument("sweep merge: shard(s) " + missing + " missing");
  }
  const std::vector<std::string> policies = splitList(common["policies"]);
  // jobs in the order the sweep gave them
  sortRows(rows, splitList(common["job_names"]), policies);
  report::OutputRequest request;
  request.dir = a.out.empty() ? fs::path("out") / "sweep-merged" : fs::path(a.out);
  request.option = "--out";
  request.force = a.force;
  request.command = commandLine();
  for (const auto& d : a.merge_dirs) request.protected_paths.push_back(d);
  report::SweepFolder folder(request, common, false);
  for (const auto& r : rows) folder.append(r);
  const report::SweepSummary summary = report::summariseSweep(rows, policies, kBootstrapSeed);
  folder.finish(sweepFiles(rows, policies, common, summary));
  printOutcome(rows, summary, folder.path());
  return 0;
}

}  // namespace

void addSweepCommands(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand(
      "sweep", "Run jobs over many seeds under several policies and compare them with paired statistics");
  cmd->add_option("JOB", a->jobs, "job folders")->check(CLI::ExistingPath);
  std::string names;
  for (const auto& n : alloc::availabilityPolicyNames()) names += (names.empty() ? "" : ",") + n;
  cmd->add_option("--policies", a->policies, "comma-separated policies (default: " + names + ")");
  cmd->add_option("--seeds", a->seeds, "seeds: 1-200, 1,5,9 or 1-10,20-30")->capture_default_str();
  cmd->add_option("--executor", a->executor,
                  "how tasks are executed (auto: physics when the job has a physics workcell)")
      ->capture_default_str();
  cmd->add_option("--solver", a->solver, "allocation solver")
      ->check(CLI::IsMember({"auto", "glpk", "lsap"}))
      ->capture_default_str();
  cmd->add_option("--threads", a->threads, "episodes at once (default: one per core); the results do not depend on it")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--out", a->out,
                  "output folder (default out/FOLDER-sweep, FOLDER being the first job folder's name)");
  cmd->add_flag("--resume", a->resume, "continue an interrupted sweep in --out from its results.jsonl");
  cmd->add_flag("--force", a->force, "replace an earlier workcell output in --out");
  cmd->add_option("--shard", a->shard, "run share I of N of the episodes (batch job arrays); combine with sweep merge");
  cmd->add_option("--time-limit", a->time_limit,
                  "simulated seconds after which an episode fails (default: 10 x nominal + 60)")
      ->check(finiteNumber() & CLI::Range(0.0, 1e9));
  cmd->callback([a, cmd] {
    if (!cmd->get_subcommands().empty()) return;
    guarded([&] {
      const MpiWorld& world = MpiWorld::get();
      if (world.size() == 1) return sweep(*a);
      // under mpirun, a rank that stops on an error ends every rank, so none waits in a collective
      try {
        return sweep(*a);
      } catch (const episode::Interrupted&) {
        world.abortAll(130);
        throw;
      } catch (const std::exception& e) {
        const bool input = dynamic_cast<const std::invalid_argument*>(&e) != nullptr ||
                           dynamic_cast<const report::OutputRefused*>(&e) != nullptr ||
                           dynamic_cast<const job::JobError*>(&e) != nullptr ||
                           dynamic_cast<const bt::RuntimeError*>(&e) != nullptr;
        std::cerr << e.what() << " (rank " << world.rank() << " of " << world.size() << ")\n";
        world.abortAll(input ? 2 : 1);
        throw;
      }
    });
  });

  auto* m = cmd->add_subcommand("merge",
                                "Combine the output folders of the shards of one sweep into the files one run writes");
  m->add_option("DIR", a->merge_dirs, "the shards' output folders")->required()->check(CLI::ExistingDirectory);
  m->add_option("--out", a->out, "output folder (default out/sweep-merged)");
  m->add_flag("--force", a->force, "replace an earlier workcell output in --out");
  m->callback([a] { guarded([&] { return merge(*a); }); });
}

}  // namespace workcell::cli
