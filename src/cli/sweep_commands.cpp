#include "sweep_commands.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <thread>

#include "arguments.hpp"
#include "guard.hpp"
#include "mpi_world.hpp"
#include "run_support.hpp"
#include "workcell/alloc/availability_policy.hpp"
#include "workcell/episode/episode.hpp"
#include "workcell/episode/sweep.hpp"
#include "workcell/episode/sweep_plan.hpp"
#include "workcell/job/job.hpp"
#include "workcell/report/output_folder.hpp"
#include "workcell/report/sweep_folder.hpp"
#include "workcell/report/sweep_report.hpp"

namespace workcell::cli {

namespace fs = std::filesystem;

namespace {

struct SweepArgs : EpisodeArgs {
  std::vector<std::string> jobs;
  std::string policies;
  std::string seeds = "1-20";
  int threads = 0;  // 0: one per core
  bool resume = false;
  std::string shard;
  std::vector<std::string> merge_dirs;
};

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

void printOutcome(const std::vector<episode::SweepRow>& rows, const report::SweepSummary& summary,
                  const fs::path& dir) {
  report::printSweep(std::cout, summary);
  std::cout << "wrote " << (dir / "episodes.csv").string() << " (" << rows.size()
            << " episodes), summary.json, makespan.svg, paired.svg, timing.csv\n";
}

// the spec of the arguments: this process's share of the episodes (a --shard, or its MPI rank's)
episode::SweepSpec sweepSpec(const SweepArgs& a, const std::vector<job::Job>& jobs, const MpiWorld& world) {
  episode::SweepSpec spec;
  for (const auto& j : jobs) spec.jobs.push_back(&j);
  spec.policies = a.policies.empty() ? alloc::availabilityPolicyNames() : episode::splitList(a.policies);
  spec.seeds = episode::parseSeedList(a.seeds);
  spec.executor = a.executor;
  spec.solver = *alloc::parseSolverChoice(a.solver);
  spec.time_limit = a.time_limit;
  spec.threads = a.threads > 0 ? a.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  spec.cancel = &cancelFlag();
  if (!a.shard.empty()) {
    if (world.size() > 1)
      throw std::invalid_argument("--shard: mpirun already splits the sweep across its ranks; leave --shard out");
    std::tie(spec.shard_index, spec.shard_count) = episode::parseShard(a.shard);
  } else if (world.size() > 1) {
    spec.shard_index = world.rank();
    spec.shard_count = world.size();
  }
  episode::checkSweep(spec);
  return spec;
}

// the output folder of a sweep: --out, or out/FOLDER-sweep after the first job; the jobs are protected
report::OutputRequest sweepRequest(const SweepArgs& a, const std::vector<job::Job>& jobs) {
  report::OutputRequest request = outputRequest(jobs.front(), "--out", a.out,
                                                fs::path("out") / (folderName(jobs.front()) + "-sweep"), a.force);
  for (std::size_t k = 1; k < jobs.size(); ++k) {
    request.protected_paths.push_back(jobs[k].dir);
    request.protected_paths.push_back(jobs[k].file);
  }
  return request;
}

// every rank's rows to rank 0, which appends them to its journal and rows; false on the other ranks
bool gatherRows(const MpiWorld& world, const std::vector<episode::SweepRow>& mine, report::SweepFolder* folder,
                std::vector<episode::SweepRow>& rows) {
  std::string lines;
  for (const auto& r : mine) lines += report::rowJsonLine(r);
  const std::vector<std::string> gathered = world.gatherToRoot(lines);
  if (folder == nullptr) return false;
  for (std::size_t rank = 1; rank < gathered.size(); ++rank) {
    std::istringstream in(gathered[rank]);
    for (std::string line; std::getline(in, line);) {
      auto row = report::parseRowJsonLine(line);
      if (!row) throw std::runtime_error("sweep: a rank sent a malformed row");
      folder->append(*row);
      rows.push_back(std::move(*row));
    }
  }
  return true;
}

int sweep(const SweepArgs& a) {
  if (a.jobs.empty()) throw std::invalid_argument("sweep: expected one or more job folders (or: sweep merge DIR...)");
  std::vector<job::Job> jobs;
  jobs.reserve(a.jobs.size());
  for (const auto& j : a.jobs) jobs.push_back(job::loadJob(j));
  const MpiWorld& world = MpiWorld::get();
  const episode::SweepSpec spec = sweepSpec(a, jobs, world);
  // MPI ranks write one output, the shards of a batch scheduler one each
  const bool mpi = world.size() > 1;
  const bool writer = !mpi || world.rank() == 0;
  const report::OutputRequest request = sweepRequest(a, jobs);
  std::unique_ptr<report::SweepFolder> folder;
  std::vector<episode::SweepRow> previous;
  if (writer) {
    folder = std::make_unique<report::SweepFolder>(request, episode::sweepSettings(spec, !a.shard.empty()), a.resume);
    previous = folder->previous();
  }
  world.barrier();  // rank 0 has checked the folder and rewritten its journal before anyone reads it
  if (!writer && a.resume) previous = report::readJournal(request.dir);  // each rank skips what it holds
  if (folder) {
    setInterruptedNote("the finished episodes are kept in " + (folder->path() / report::kJournalName).string() +
                       "; run the same command with --resume to continue");
  }
  episode::SweepPlan plan = episode::planSweep(spec, previous, mpi);
  std::vector<episode::SweepRow>& rows = plan.rows;
  SweepProgress progress(rows.size() + plan.todo.size());
  progress.startAt(rows.size());
  std::vector<episode::SweepRow> mine;
  try {
    episode::runSweep(spec, plan.todo, [&](const episode::SweepKey&, episode::SweepRow row) {
      if (folder) folder->append(row);
      if (mpi) mine.push_back(row);
      rows.push_back(std::move(row));
      progress.done(rows.size());
    });
  } catch (const episode::Interrupted&) {
    if (folder) std::cerr << "sweep: interrupted after " << rows.size() << " of " << plan.total << " episodes\n";
    throw;
  }
  if (mpi && !gatherRows(world, mine, folder.get(), rows)) return 0;
  episode::sortSweepRows(rows, episode::sweepJobNames(spec), spec.policies);
  printOutcome(rows, report::finishSweep(*folder, rows, spec.policies), folder->path());
  return 0;
}

int merge(const SweepArgs& a) {
  report::MergedSweep merged = report::readSweepShards(a.merge_dirs);
  report::OutputRequest request;
  request.dir = a.out.empty() ? fs::path("out") / "sweep-merged" : fs::path(a.out);
  request.option = "--out";
  request.force = a.force;
  request.command = commandLine();
  for (const auto& d : a.merge_dirs) request.protected_paths.push_back(d);
  report::SweepFolder folder(request, merged.settings, false);
  for (const auto& r : merged.rows) folder.append(r);
  printOutcome(merged.rows, report::finishSweep(folder, merged.rows, merged.policies), folder.path());
  return 0;
}

}  // namespace

void addSweepCommands(CLI::App& app) {
  auto a = std::make_shared<SweepArgs>();
  auto* cmd = app.add_subcommand(
      "sweep", "Run jobs over many seeds under several policies and compare them with paired statistics");
  cmd->add_option("JOB", a->jobs, "job folders")->check(CLI::ExistingPath);
  cmd->add_option("--policies", a->policies,
                  "comma-separated policies (default: " + episode::joinList(alloc::availabilityPolicyNames()) + ")");
  cmd->add_option("--seeds", a->seeds, "seeds: 1-200, 1,5,9 or 1-10,20-30")->capture_default_str();
  EpisodeOptionHelp help;
  help.executor = "how tasks are executed (auto: physics when the job has a physics workcell)";
  help.seed.clear();
  help.time_limit = "simulated seconds after which an episode fails (default: 10 x nominal + 60)";
  help.out = "output folder (default out/FOLDER-sweep, FOLDER being the first job folder's name)";
  help.force = "replace an earlier workcell output in --out";
  addEpisodeOptions(*cmd, *a, help);
  cmd->add_option("--threads", a->threads, "episodes at once (default: one per core); the results do not depend on it")
      ->check(CLI::Range(1, 1024));
  cmd->add_flag("--resume", a->resume, "continue an interrupted sweep in --out from its results.jsonl");
  cmd->add_option("--shard", a->shard, "run share I of N of the episodes (batch job arrays); combine with sweep merge");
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
        std::cerr << e.what() << " (rank " << world.rank() << " of " << world.size() << ")\n";
        world.abortAll(isInputError(e) ? 2 : 1);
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
