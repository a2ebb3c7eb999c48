// The statistics of a sweep: per job and policy the makespans, per pair of policies the paired
// differences, and the finding of each job in one sentence with the caveats a reader must see.
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "sweep_format.hpp"
#include "workcell/report/chart.hpp"
#include "workcell/report/sweep_report.hpp"

namespace workcell::report {
namespace {

using sweep_format::decimals;
using sweep_format::interval;
using sweep_format::kLevel;
using sweep_format::kNaN;
using sweep_format::plural;
using sweep_format::pValue;

// a name as the sentences quote it; appended for the same reason as sweep_format::interval
std::string ticked(std::string_view name) {
  std::string out = "`";
  out += name;
  out += '`';
  return out;
}

std::uint64_t pairSeed(std::uint64_t bootstrap_seed, std::string_view job, std::string_view first,
                       std::string_view second) {
  // names, not positions: a policy added to the sweep leaves the other pairs' draws as they were
  std::string key(job);
  key += '\x1f';
  key += first;
  key += '\x1f';
  key += second;
  return stats::SplitMix64(bootstrap_seed ^ chart::stableHash(key)).next();
}

PolicyStats policyStats(const std::string& policy, const std::vector<const episode::SweepRow*>& rows) {
  PolicyStats ps;
  ps.policy = policy;
  std::vector<double> gaps;
  for (const auto* row : rows) {
    ++ps.episodes;
    if (row->status != episode::RowStatus::kSuccess) continue;
    ++ps.successes;
    ps.makespans.push_back(row->makespan);
    if (std::isfinite(row->optimum)) gaps.push_back(row->makespan - row->optimum);
  }
  ps.failures = ps.episodes - ps.successes;
  if (!ps.makespans.empty()) {
    ps.mean = stats::mean(ps.makespans);
    ps.std_dev = stats::sampleStdDev(ps.makespans);
    ps.ci = stats::meanConfidenceInterval(ps.makespans, kLevel);
    const auto [lo, hi] = std::minmax_element(ps.makespans.begin(), ps.makespans.end());
    ps.min = *lo;
    ps.max = *hi;
  }
  ps.mean_gap = stats::mean(gaps);
  return ps;
}

PairStats pairStats(const std::string& job, const std::string& first, const std::map<std::uint64_t, double>& a,
                    const std::string& second, const std::map<std::uint64_t, double>& b, std::uint64_t bootstrap_seed,
                    std::size_t resamples) {
  PairStats pair;
  pair.first = first;
  pair.second = second;
  for (const auto& [seed, makespan_a] : a) {
    const auto it = b.find(seed);
    if (it == b.end()) continue;
    const double d = it->second - makespan_a;
    pair.differences.push_back(d);
    if (d < -kTieTolerance) {
      ++pair.wins;
    } else if (d > kTieTolerance) {
      ++pair.losses;
    } else {
      ++pair.ties;
    }
  }
  pair.n = pair.differences.size();
  pair.mean_difference = stats::mean(pair.differences);
  pair.ci =
      stats::pairedBootstrapInterval(pair.differences, pairSeed(bootstrap_seed, job, first, second), resamples, kLevel);
  pair.sign_test_p = stats::signTestP(pair.wins, pair.losses);
  return pair;
}

// The comparison of `best` with `other` in the orientation of the sentence: d = other - best.
struct Comparison {
  std::size_t n = 0;
  double mean = kNaN;
  stats::Interval ci;
  std::size_t best_shorter = 0;
  std::size_t other_shorter = 0;
  std::size_t ties = 0;
  double p = 1;
};

Comparison orient(const PairStats& pair, const std::string& best) {
  Comparison c;
  c.n = pair.n;
  c.ties = pair.ties;
  c.p = pair.sign_test_p;
  if (pair.first == best) {
    c.mean = pair.mean_difference;
    c.ci = pair.ci;
    c.best_shorter = pair.losses;
    c.other_shorter = pair.wins;
  } else {
    c.mean = -pair.mean_difference;
    c.ci = {-pair.ci.hi, -pair.ci.lo};
    c.best_shorter = pair.wins;
    c.other_shorter = pair.losses;
  }
  return c;
}

std::string sentenceFor(const JobSummary& job) {
  std::vector<const PolicyStats*> ranked;
  for (const auto& ps : job.policies) {
    if (ps.successes > 0) ranked.push_back(&ps);
  }
  // lowest mean first; equal means keep the given order
  std::stable_sort(ranked.begin(), ranked.end(),
                   [](const PolicyStats* a, const PolicyStats* b) { return a->mean < b->mean; });
  if (ranked.empty()) return "no episode succeeded on this job";
  if (ranked.size() == 1) {
    const PolicyStats& only = *ranked.front();
    const std::string what = job.policies.size() == 1
                                 ? ticked(only.policy) + " takes "
                                 : ticked(only.policy) + ", the only policy that succeeded, takes ";
    return what + decimals(only.mean, 1) + " s on average " + interval(only.ci, 1) + " over " +
           plural(only.successes, "successful episode", "successful episodes");
  }
  const std::string& best = ranked[0]->policy;
  const std::string& other = ranked[1]->policy;
  const auto pair = std::find_if(job.pairs.begin(), job.pairs.end(), [&](const PairStats& p) {
    return (p.first == best && p.second == other) || (p.first == other && p.second == best);
  });
  if (pair == job.pairs.end() || pair->n == 0) {
    return ticked(best) + " and " + ticked(other) + " cannot be compared on this job: no seed where both succeeded";
  }
  const Comparison c = orient(*pair, best);
  if (c.ties == c.n) {
    return ticked(best) + " and " + ticked(other) + " give the same makespan " +
           (c.n == 1 ? std::string("on the one seed where both succeeded")
                     : "on all " + std::to_string(c.n) + " seeds");
  }
  const std::string of_n = " of " + std::to_string(c.n) + " seeds";
  if (c.ci.lo > 0) {
    return ticked(best) + " is shorter than " + ticked(other) + " by " + decimals(c.mean, 1) + " s " +
           interval(c.ci, 1) + " on " + std::to_string(c.best_shorter) + of_n + " (sign test " + pValue(c.p) + ")";
  }
  if (c.ci.hi < 0) {
    // the lower mean came from seeds the other policy failed on; seed by seed the other is shorter
    return ticked(other) + " is shorter than " + ticked(best) + " by " + decimals(-c.mean, 1) + " s " +
           interval({-c.ci.hi, -c.ci.lo}, 1) + " on " + std::to_string(c.other_shorter) + of_n + " (sign test " +
           pValue(c.p) + ")";
  }
  if (c.mean >= 0) {
    return ticked(best) + " and " + ticked(other) + " cannot be told apart on this job: " + ticked(best) +
           " is shorter by " + decimals(c.mean, 1) + " s " + interval(c.ci, 1) + " on " +
           std::to_string(c.best_shorter) + of_n;
  }
  return ticked(other) + " and " + ticked(best) + " cannot be told apart on this job: " + ticked(other) +
         " is shorter by " + decimals(-c.mean, 1) + " s " + interval({-c.ci.hi, -c.ci.lo}, 1) + " on " +
         std::to_string(c.other_shorter) + of_n;
}

std::vector<std::string> warningsFor(const JobSummary& job) {
  std::vector<std::string> out;
  bool repeated = false;
  bool constant = true;
  std::size_t failures = 0;
  for (const auto& ps : job.policies) {
    failures += ps.failures;
    if (ps.successes > 1) repeated = true;
    if (ps.successes > 0 && ps.max - ps.min > kTieTolerance) constant = false;
  }
  if (repeated && constant) out.emplace_back("deterministic: every seed gives the same makespan under each policy");
  const bool compared = std::any_of(job.pairs.begin(), job.pairs.end(), [](const PairStats& p) { return p.n > 0; });
  const bool never_differ =
      std::all_of(job.pairs.begin(), job.pairs.end(), [](const PairStats& p) { return p.ties == p.n; });
  if (compared && never_differ) out.emplace_back("the policies never differ on this job");
  if (failures > 0) out.push_back(plural(failures, "episode", "episodes") + " failed");
  for (const auto& ps : job.policies) {
    if (ps.episodes == 0) out.push_back(ticked(ps.policy) + " has no episodes on this job");
  }
  return out;
}

}  // namespace

SweepSummary summariseSweep(const std::vector<episode::SweepRow>& rows, const std::vector<std::string>& policies,
                            std::uint64_t bootstrap_seed) {
  SweepSummary summary;
  summary.bootstrap_seed = bootstrap_seed;
  std::vector<std::string> jobs;
  for (const auto& row : rows) {
    if (std::find(jobs.begin(), jobs.end(), row.job) == jobs.end()) jobs.push_back(row.job);
  }
  for (const auto& name : jobs) {
    JobSummary job;
    job.job = name;
    std::vector<const episode::SweepRow*> job_rows;
    for (const auto& row : rows) {
      if (row.job == name) job_rows.push_back(&row);
    }
    // seed order inside each policy, whatever order the rows came in
    std::stable_sort(job_rows.begin(), job_rows.end(),
                     [](const episode::SweepRow* a, const episode::SweepRow* b) { return a->seed < b->seed; });
    std::set<std::uint64_t> seeds;
    for (const auto* row : job_rows) {
      seeds.insert(row->seed);
      if (!std::isfinite(job.optimum) && std::isfinite(row->optimum)) job.optimum = row->optimum;
    }
    job.seeds = seeds.size();

    // the given policies first, then any the rows name that were not given
    std::vector<std::string> order;
    for (const auto& p : policies) {
      if (std::find(order.begin(), order.end(), p) == order.end()) order.push_back(p);
    }
    for (const auto& row : rows) {
      if (row.job == name && std::find(order.begin(), order.end(), row.policy) == order.end()) {
        order.push_back(row.policy);
      }
    }
    std::vector<std::map<std::uint64_t, double>> successes;
    for (const auto& policy : order) {
      std::vector<const episode::SweepRow*> policy_rows;
      std::map<std::uint64_t, double> by_seed;
      for (const auto* row : job_rows) {
        if (row->policy != policy) continue;
        policy_rows.push_back(row);
        if (row->status == episode::RowStatus::kSuccess) by_seed.emplace(row->seed, row->makespan);
      }
      job.policies.push_back(policyStats(policy, policy_rows));
      successes.push_back(std::move(by_seed));
    }
    for (std::size_t i = 0; i < order.size(); ++i) {
      for (std::size_t k = i + 1; k < order.size(); ++k) {
        job.pairs.push_back(
            pairStats(name, order[i], successes[i], order[k], successes[k], bootstrap_seed, summary.resamples));
      }
    }
    job.sentence = sentenceFor(job);
    job.warnings = warningsFor(job);
    summary.jobs.push_back(std::move(job));
  }
  return summary;
}

}  // namespace workcell::report
