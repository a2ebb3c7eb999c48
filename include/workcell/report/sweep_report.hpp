// What `workcell sweep` writes: episodes.csv, timing.csv, the journal lines it resumes from, the
// statistics per job and policy pair, summary.json, the table it prints and two charts.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "workcell/episode/sweep.hpp"
#include "workcell/report/statistics.hpp"

namespace workcell::report {

/// Two makespans closer than this (seconds) are a tie.
inline constexpr double kTieTolerance = 1e-9;

/// episodes.csv: one row per episode, job,policy,seed,executor,solver,status,makespan,optimum, then
/// idle_WORKER for the union of the workers of all rows (in order of first appearance; empty where a
/// job has no such worker), human_wait,robot_utilisation,solves. Numbers in the shortest form that
/// reads back to the same double, NaN as an empty cell; no wall time.
std::string episodesCsv(const std::vector<episode::SweepRow>& rows);
/// timing.csv: job,policy,seed,wall_ms.
std::string timingCsv(const std::vector<episode::SweepRow>& rows);

/// One journal line: the row as one JSON object (every field, wall_ms too; doubles exact, NaN as null)
/// and a newline.
std::string rowJsonLine(const episode::SweepRow& row);
/// The row of a journal line, or nullopt when it is not one (malformed, truncated, a field missing or of
/// the wrong type).
std::optional<episode::SweepRow> parseRowJsonLine(std::string_view line);

/// The makespans of one policy on one job.
struct PolicyStats {
  std::string policy;
  std::size_t episodes = 0;   ///< rows of this job and policy
  std::size_t successes = 0;  ///< rows with status "success"; the statistics below are over these
  std::size_t failures = 0;   ///< episodes - successes
  double mean = std::numeric_limits<double>::quiet_NaN();
  double std_dev = 0;  ///< sample standard deviation
  stats::Interval ci;  ///< 95% confidence interval of the mean (Student t)
  double min = std::numeric_limits<double>::quiet_NaN();
  double max = std::numeric_limits<double>::quiet_NaN();
  double mean_gap = std::numeric_limits<double>::quiet_NaN();  ///< mean of makespan - optimum where finite
  std::vector<double> makespans;                               ///< of the successful episodes, in seed order
};

/// Two policies of one job compared seed by seed: d = makespan(second) - makespan(first) over the seeds
/// where both succeeded; d < 0 means second was shorter.
struct PairStats {
  std::string first;
  std::string second;
  std::size_t n = 0;  ///< seeds where both succeeded
  double mean_difference = std::numeric_limits<double>::quiet_NaN();
  stats::Interval ci;               ///< paired bootstrap 95% percentile interval of the mean difference
  std::size_t wins = 0;             ///< second shorter (d < -kTieTolerance)
  std::size_t ties = 0;             ///< |d| <= kTieTolerance
  std::size_t losses = 0;           ///< second longer
  double sign_test_p = 1;           ///< two-sided exact sign test over wins and losses
  std::vector<double> differences;  ///< d, in seed order
};

/// Everything a sweep says about one job.
struct JobSummary {
  std::string job;
  double optimum = std::numeric_limits<double>::quiet_NaN();  ///< the first finite optimum of its rows
  std::size_t seeds = 0;                                      ///< distinct seeds
  std::vector<PolicyStats> policies;                          ///< in the given order, then policies only the rows name
  std::vector<PairStats> pairs;                               ///< every (p, q) with p before q in that order
  std::string sentence;                                       ///< the finding in one plain sentence
  std::vector<std::string> warnings;                          ///< caveats a reader must see
};

/// The statistics of a sweep.
struct SweepSummary {
  std::vector<JobSummary> jobs;  ///< in order of first appearance in the rows
  std::uint64_t bootstrap_seed = 0;
  std::size_t resamples = stats::kBootstrapResamples;
};

/// The statistics of sweep rows, per job and per policy (in the order of `policies`) and per pair of
/// policies. Each pair's bootstrap is seeded from bootstrap_seed and the names of the job and the two
/// policies, so pairs are independent, and adding a policy or a job changes no other pair's interval.
SweepSummary summariseSweep(const std::vector<episode::SweepRow>& rows, const std::vector<std::string>& policies,
                            std::uint64_t bootstrap_seed);

/// A value of an extra top-level field of summary.json.
using SummaryValue = std::variant<bool, std::int64_t, std::uint64_t, double, std::string, std::vector<std::string>>;
/// An extra top-level field of summary.json (the sweep's arguments, say).
struct SummaryField {
  std::string key;
  SummaryValue value;
};

/// summary.json of a sweep: schema_version, workcell_version, the extra fields in their order, the
/// bootstrap settings and per job its policies, pairs, sentence and warnings. The same summary gives the
/// same bytes. Throws std::invalid_argument for an extra key that is one of its own fields.
std::string sweepSummaryJson(const SweepSummary& summary, const std::vector<SummaryField>& extra = {});

/// The tables `workcell sweep` prints: per job its policies, its pairs, the sentence and the warnings.
void printSweep(std::ostream& out, const SweepSummary& summary);

/// Box plots of the successful makespans, one box per policy and one panel per job, with the job's
/// optimum as a dashed line when it has one; a standalone SVG document.
std::string makespanSvg(const SweepSummary& summary);
/// The paired differences of every pair of policies, one row per pair and one panel per job: a dot per
/// seed, the bootstrap interval of the mean as a bar, the mean as a tick and a line at zero; a standalone
/// SVG document.
std::string pairedSvg(const SweepSummary& summary);

}  // namespace workcell::report
