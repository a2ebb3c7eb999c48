#include "optimum_command.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "guard.hpp"
#include "run_support.hpp"
#include "workcell/alloc/availability_policy.hpp"
#include "workcell/alloc/solver.hpp"
#include "workcell/episode/optimum.hpp"
#include "workcell/episode/run.hpp"
#include "workcell/job/job.hpp"

namespace workcell::cli {

namespace {

// the episodes of optimum are nominal: the optimum is a figure of the nominal durations
struct OptimumArgs : EpisodeArgs {
  OptimumArgs() { executor = "nominal"; }
  std::string job;
  std::string policies;  // set to every policy name when the command is added
};

std::string joined(const std::vector<std::string>& items, const std::string& separator) {
  std::string out;
  for (const auto& item : items) out += (out.empty() ? "" : separator) + item;
  return out;
}

std::string seconds(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f", v);
  return text;
}

// the group table: tasks, optimum and the schedule reaching it, then the total
void printOptimum(std::ostream& out, const job::Job& job, const episode::JobOptimum& o) {
  out << job.name << ": offline optimum at nominal durations, groups in sequence\n";
  out << "  group     tasks  optimum (s)  assignment\n";
  std::size_t taskCount = 0;
  for (const auto& g : o.groups) {
    taskCount += g.tasks.size();
    char line[96];
    std::snprintf(line, sizeof line, "  %-8s  %5zu  %11s  ", g.name.c_str(), g.tasks.size(),
                  std::isnan(g.optimum) ? "-" : seconds(g.optimum).c_str());
    out << line;
    if (g.status == alloc::MakespanStatus::kInfeasible) {
      out << "infeasible: " << g.message << "\n";
      continue;
    }
    std::vector<std::string> pairs;
    for (const auto& t : g.tasks) pairs.push_back(t + "->" + g.assignment.at(t));
    out << joined(pairs, " ");
    if (g.status == alloc::MakespanStatus::kTimeLimit) out << "  (time limit: best found, not proven)";
    out << "\n";
  }
  char line[96];
  std::snprintf(line, sizeof line, "  %-8s  %5zu  %11s\n", "total", taskCount,
                std::isnan(o.total) ? "-" : seconds(o.total).c_str());
  out << line;
  if (!job.budgets.empty()) out << "  budgets are not modelled: the total is a lower bound\n";
}

// whether some human's nominal durations are scaled by a random or time-varying factor in an episode
bool durationsVary(const job::Job& job) {
  for (const auto& w : job.workers) {
    if (w.kind == job::WorkerKind::kHuman && (w.spread > 0 || w.fatigue > 0 || w.learning > 0)) return true;
  }
  for (const auto& t : job.tasks) {
    if (t.spread && *t.spread > 0) return true;
  }
  return false;
}

// each policy's makespan in one nominal episode, and its gap to the optimum
void printGaps(std::ostream& out, const job::Job& job, const episode::JobOptimum& o,
               const std::vector<episode::RunResult>& results) {
  out << "nominal episodes, solver " << (results.empty() ? "" : results.front().solver) << ", seed "
      << (results.empty() ? 0 : results.front().seed) << "\n";
  out << "  policy      status   makespan   gap (s)   gap (%)\n";
  for (const auto& r : results) {
    const bool measured = r.success && !std::isnan(o.total);
    char gap[32] = "-";
    char percent[32] = "-";
    if (measured) {
      std::snprintf(gap, sizeof gap, "%.1f", r.makespan - o.total);
      if (o.total > 0) std::snprintf(percent, sizeof percent, "%.2f", 100.0 * (r.makespan - o.total) / o.total);
    }
    char line[128];
    std::snprintf(line, sizeof line, "  %-10s  %-7s  %8s  %8s  %8s\n", r.policy.c_str(),
                  r.success ? "success" : "FAILURE", r.success ? seconds(r.makespan).c_str() : "-", gap, percent);
    out << line;
  }
  for (const auto& r : results) {
    if (!r.success) out << "  " << r.policy << " failed: " << r.failure() << "\n";
  }
  if (!o.proven() && !std::isnan(o.total)) out << "  the optimum is not proven: each gap is at least the one shown\n";
  if (durationsVary(job)) out << "  human durations vary in an episode, so a makespan may fall below the optimum\n";
}

int optimum(const OptimumArgs& a) {
  const std::vector<std::string> policies = parsePolicies(a.policies, false);
  (void)parseSeed(a.seed);  // a bad seed is found before the job is read
  const job::Job job = job::loadJob(a.job);
  const episode::JobOptimum o = episode::jobOptimum(job);

  std::vector<episode::RunResult> results;
  for (const auto& p : policies) results.push_back(episode::run(runSpecOf(a, job, p)));
  if (cancelFlag().load()) throw episode::Interrupted();

  // printed only once everything is known, so a failed command prints no half table
  std::ostringstream text;
  printOptimum(text, job, o);
  printGaps(text, job, o, results);
  std::cout << text.str();
  for (const auto& r : results) {
    if (!r.success) return 1;
  }
  return 0;
}

}  // namespace

void addOptimumCommand(CLI::App& app) {
  auto args = std::make_shared<OptimumArgs>();
  args->policies = joined(alloc::availabilityPolicyNames(), ",");
  auto* cmd = app.add_subcommand("optimum",
                                 "The offline optimum of a job (each group's least makespan at nominal durations, "
                                 "groups in sequence) and each policy's gap to it in a nominal episode");
  cmd->add_option("JOB", args->job, "job folder (holding job.yaml)")->required()->check(CLI::ExistingPath);
  cmd->add_option("--policies", args->policies, "comma-separated availability policies to run")->capture_default_str();
  EpisodeOptionHelp help;
  help.executor.clear();
  help.force.clear();
  help.seed = "seed of the episodes' random generator (0 to 2^64-1)";
  help.solver = "allocation solver of the episodes (the optimum always uses GLPK)";
  addEpisodeOptions(*cmd, *args, help);
  cmd->footer(
      "Exit code 1 when an episode fails. The optimum assumes the groups run one after another, as in the "
      "standard tree; the episodes run the job's tree.xml when it has one.\n");
  cmd->callback([args] { guarded([&] { return optimum(*args); }); });
}

}  // namespace workcell::cli
