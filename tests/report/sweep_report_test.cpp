#include "workcell/report/sweep_report.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "workcell/report/output_folder.hpp"
#include "workcell/version.hpp"

namespace workcell::report {
namespace {

using episode::SweepRow;
using ::testing::HasSubstr;
using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

SweepRow row(const std::string& job, const std::string& policy, std::uint64_t seed, double makespan,
             episode::RowStatus status = episode::RowStatus::kSuccess, double optimum = 50) {
  SweepRow r;
  r.job = job;
  r.policy = policy;
  r.seed = seed;
  r.executor = "nominal";
  r.solver = "auto";
  r.status = status;
  r.makespan = makespan;
  r.optimum = optimum;
  r.idle = {{"human", 1}, {"robot", 2}};
  r.solves = 4;
  return r;
}

// Rows of one job for policies and per-seed makespans (seeds 1, 2, ...), in sweep order.
std::vector<SweepRow> table(const std::string& job, const std::vector<std::string>& policies,
                            const std::vector<std::vector<double>>& makespans, double optimum = 50) {
  std::vector<SweepRow> rows;
  for (std::size_t p = 0; p < policies.size(); ++p) {
    for (std::size_t s = 0; s < makespans[p].size(); ++s) {
      rows.push_back(row(job, policies[p], s + 1, makespans[p][s], episode::RowStatus::kSuccess, optimum));
    }
  }
  return rows;
}

// The fixed table most tests use.
//   none: 60 62 61 63 64 -> mean 62, squared deviations 4 0 1 1 4, sd sqrt(10/4) = 1.581139
//   wait: 55 56 57 55 57 -> mean 56, squared deviations 1 0 1 1 1, sd 1
//   wait - none: -5 -6 -4 -8 -7 -> mean -6, wait shorter on all 5 seeds, sign test 2/32
// t(0.975, 4) = 2.776445: half widths 2.776445 * 1.581139 / sqrt(5) = 1.963243 and 2.776445 / sqrt(5) = 1.241663.
std::vector<SweepRow> clearTable(const std::string& job = "cell") {
  return table(job, {"none", "wait"}, {{60, 62, 61, 63, 64}, {55, 56, 57, 55, 57}});
}

const PolicyStats& policy(const JobSummary& job, const std::string& name) {
  for (const auto& ps : job.policies) {
    if (ps.policy == name) return ps;
  }
  throw std::runtime_error("no policy " + name);
}

// Tests the per-policy statistics of the fixed table against the hand-computed values above.
TEST(SummariseSweep, PolicyStatisticsByHand) {
  const SweepSummary s = summariseSweep(clearTable(), {"none", "wait"}, 1);
  ASSERT_EQ(s.jobs.size(), 1U);
  const JobSummary& job = s.jobs[0];
  EXPECT_EQ(job.job, "cell");
  EXPECT_EQ(job.seeds, 5U);
  EXPECT_EQ(job.optimum, 50);
  ASSERT_EQ(job.policies.size(), 2U);
  const PolicyStats& none = job.policies[0];
  EXPECT_EQ(none.policy, "none");
  EXPECT_EQ(none.episodes, 5U);
  EXPECT_EQ(none.successes, 5U);
  EXPECT_EQ(none.failures, 0U);
  EXPECT_DOUBLE_EQ(none.mean, 62);
  EXPECT_NEAR(none.std_dev, 1.581139, 1e-6);
  EXPECT_NEAR(none.ci.lo, 62 - 1.963243, 1e-6);
  EXPECT_NEAR(none.ci.hi, 62 + 1.963243, 1e-6);
  EXPECT_EQ(none.min, 60);
  EXPECT_EQ(none.max, 64);
  EXPECT_DOUBLE_EQ(none.mean_gap, 12);
  const PolicyStats& wait = job.policies[1];
  EXPECT_DOUBLE_EQ(wait.mean, 56);
  EXPECT_NEAR(wait.std_dev, 1, 1e-12);
  EXPECT_NEAR(wait.ci.lo, 56 - 1.241663, 1e-6);
  EXPECT_NEAR(wait.ci.hi, 56 + 1.241663, 1e-6);
  EXPECT_DOUBLE_EQ(wait.mean_gap, 6);
  EXPECT_EQ(wait.makespans, (std::vector<double>{55, 56, 57, 55, 57}));
}

// Tests the paired comparison of the fixed table: d = wait - none per seed.
TEST(SummariseSweep, PairStatisticsByHand) {
  const SweepSummary s = summariseSweep(clearTable(), {"none", "wait"}, 1);
  ASSERT_EQ(s.jobs[0].pairs.size(), 1U);
  const PairStats& pair = s.jobs[0].pairs[0];
  EXPECT_EQ(pair.first, "none");
  EXPECT_EQ(pair.second, "wait");
  EXPECT_EQ(pair.n, 5U);
  EXPECT_EQ(pair.differences, (std::vector<double>{-5, -6, -4, -8, -7}));
  EXPECT_DOUBLE_EQ(pair.mean_difference, -6);
  EXPECT_EQ(pair.wins, 5U);
  EXPECT_EQ(pair.ties, 0U);
  EXPECT_EQ(pair.losses, 0U);
  EXPECT_DOUBLE_EQ(pair.sign_test_p, 0.0625);
  // a percentile interval of resample means lies within the data and holds the mean
  EXPECT_GE(pair.ci.lo, -8);
  EXPECT_LT(pair.ci.hi, 0);
  EXPECT_TRUE(pair.ci.contains(-6));
}

// Tests the sentence for a clear winner: the paired interval excludes 0.
TEST(SummariseSweep, SentenceForClearWinner) {
  const SweepSummary s = summariseSweep(clearTable(), {"none", "wait"}, 1);
  const std::string& sentence = s.jobs[0].sentence;
  const std::regex form(
      R"(`wait` is shorter than `none` by 6\.0 s \[(\d+\.\d), (\d+\.\d)\] on 5 of 5 seeds \(sign test p = 0\.06[23]\))");
  std::smatch m;
  ASSERT_TRUE(std::regex_match(sentence, m, form)) << sentence;
  // the interval is the pair's, turned round to say how much shorter wait is
  const PairStats& pair = s.jobs[0].pairs[0];
  EXPECT_NEAR(std::stod(m[1]), -pair.ci.hi, 0.05);
  EXPECT_NEAR(std::stod(m[2]), -pair.ci.lo, 0.05);
}

// Tests the sentence when the paired interval holds 0. remaining - none = 1 -1 1 -1 -1: a resample mean is
// (2k - 5) / 5 with k ~ Bin(5, 2/5) plus signs; P[k = 0] = 0.078 and P[k >= 4] = 0.087 but P[k = 5] = 0.010,
// so the 2.5% and 97.5% points are -1 and 0.6, i.e. remaining shorter by 0.2 in [-0.6, 1.0].
TEST(SummariseSweep, SentenceForTie) {
  const auto rows = table("tie", {"none", "remaining"}, {{60, 62, 61, 63, 64}, {61, 61, 62, 62, 63}});
  const SweepSummary s = summariseSweep(rows, {"none", "remaining"}, 11);
  EXPECT_EQ(s.jobs[0].sentence,
            "`remaining` and `none` cannot be told apart on this job: `remaining` is shorter by 0.2 s [-0.6, 1.0] on 3 "
            "of 5 seeds");
  EXPECT_TRUE(s.jobs[0].warnings.empty());
}

// Tests that the same makespan on every seed earns the deterministic warning, and an exact sentence.
TEST(SummariseSweep, DeterministicWarning) {
  const auto rows = table("fixed", {"none", "wait"}, {{60, 60, 60, 60, 60}, {55, 55, 55, 55, 55}});
  const SweepSummary s = summariseSweep(rows, {"none", "wait"}, 1);
  EXPECT_EQ(s.jobs[0].warnings,
            (std::vector<std::string>{"deterministic: every seed gives the same makespan under each policy"}));
  EXPECT_EQ(s.jobs[0].sentence,
            "`wait` is shorter than `none` by 5.0 s [5.0, 5.0] on 5 of 5 seeds (sign test p = 0.062)");
  // seeds that differ do not earn it
  EXPECT_TRUE(summariseSweep(clearTable(), {"none", "wait"}, 1).jobs[0].warnings.empty());
}

// Tests that policies with equal makespans on every seed are reported as never differing.
TEST(SummariseSweep, NeverDifferWarning) {
  const auto rows = table("same", {"none", "wait"}, {{60, 61, 62}, {60, 61, 62}});
  const SweepSummary s = summariseSweep(rows, {"none", "wait"}, 1);
  EXPECT_EQ(s.jobs[0].warnings, (std::vector<std::string>{"the policies never differ on this job"}));
  EXPECT_EQ(s.jobs[0].sentence, "`none` and `wait` give the same makespan on all 3 seeds");
  EXPECT_EQ(s.jobs[0].pairs[0].ties, 3U);
}

// Tests that failed episodes are counted, left out of the statistics and of the pairs, and warned of.
TEST(SummariseSweep, FailuresAreExcludedAndWarned) {
  auto rows = clearTable();
  rows[7].status = episode::RowStatus::kTimeLimit;  // wait, seed 3 (57)
  rows[7].makespan = 300;
  const SweepSummary s = summariseSweep(rows, {"none", "wait"}, 1);
  const PolicyStats& wait = policy(s.jobs[0], "wait");
  EXPECT_EQ(wait.episodes, 5U);
  EXPECT_EQ(wait.successes, 4U);
  EXPECT_EQ(wait.failures, 1U);
  EXPECT_DOUBLE_EQ(wait.mean, (55 + 56 + 55 + 57) / 4.0);
  EXPECT_EQ(wait.max, 57);
  EXPECT_EQ(s.jobs[0].pairs[0].n, 4U);
  EXPECT_EQ(s.jobs[0].pairs[0].differences, (std::vector<double>{-5, -6, -8, -7}));
  EXPECT_EQ(s.jobs[0].warnings, (std::vector<std::string>{"1 episode failed"}));
}

// Tests the sentence of a job with a single policy: its mean and interval (56 -/+ 1.241663).
TEST(SummariseSweep, SentenceForOnePolicy) {
  const auto rows = table("solo", {"wait"}, {{55, 56, 57, 55, 57}});
  const SweepSummary s = summariseSweep(rows, {"wait"}, 1);
  EXPECT_TRUE(s.jobs[0].pairs.empty());
  EXPECT_EQ(s.jobs[0].sentence, "`wait` takes 56.0 s on average [54.8, 57.2] over 5 successful episodes");
}

// Tests that jobs keep their first-appearance order, policies the given order, and unlisted policies follow.
TEST(SummariseSweep, OrderOfJobsAndPolicies) {
  auto rows = clearTable("zeta");
  const auto more = table("alpha", {"none", "wait", "greedy"}, {{1, 2}, {3, 4}, {5, 6}});
  rows.insert(rows.end(), more.begin(), more.end());
  const SweepSummary s = summariseSweep(rows, {"wait", "none"}, 1);
  ASSERT_EQ(s.jobs.size(), 2U);
  EXPECT_EQ(s.jobs[0].job, "zeta");
  EXPECT_EQ(s.jobs[1].job, "alpha");
  ASSERT_EQ(s.jobs[1].policies.size(), 3U);
  EXPECT_EQ(s.jobs[1].policies[0].policy, "wait");
  EXPECT_EQ(s.jobs[1].policies[1].policy, "none");
  EXPECT_EQ(s.jobs[1].policies[2].policy, "greedy");
  // pairs (p, q) with p before q: (wait, none), (wait, greedy), (none, greedy)
  ASSERT_EQ(s.jobs[1].pairs.size(), 3U);
  EXPECT_EQ(s.jobs[1].pairs[0].first, "wait");
  EXPECT_EQ(s.jobs[1].pairs[0].second, "none");
  EXPECT_EQ(s.jobs[1].pairs[2].first, "none");
  EXPECT_EQ(s.jobs[1].pairs[2].second, "greedy");
  // d = none - wait on zeta is +6 per seed on average: none is longer
  EXPECT_DOUBLE_EQ(s.jobs[0].pairs[0].mean_difference, 6);
  EXPECT_EQ(s.jobs[0].pairs[0].losses, 5U);
}

// Tests that a pair's bootstrap depends on the job and pair only: adding a policy changes no interval.
TEST(SummariseSweep, PairIntervalsAreIndependent) {
  auto rows = table("cell", {"none", "wait"}, {{60, 62, 61, 63, 64, 66, 59}, {55, 56, 57, 55, 57, 52, 58}});
  const SweepSummary two = summariseSweep(rows, {"none", "wait"}, 8);
  const auto extra = table("cell", {"greedy"}, {{70, 71, 72, 73, 74, 75, 76}});
  rows.insert(rows.end(), extra.begin(), extra.end());
  const SweepSummary three = summariseSweep(rows, {"none", "greedy", "wait"}, 8);
  const PairStats& a = two.jobs[0].pairs[0];
  const PairStats& b = three.jobs[0].pairs[1];
  ASSERT_EQ(b.first, "none");
  ASSERT_EQ(b.second, "wait");
  EXPECT_EQ(a.ci.lo, b.ci.lo);
  EXPECT_EQ(a.ci.hi, b.ci.hi);
}

// Tests the csv header (union of workers in order of first appearance), empty cells, NaN and quoting.
TEST(EpisodesCsv, UnionOfWorkersEmptyCellsAndQuoting) {
  SweepRow a = row("a", "none", 1, 12.5, episode::RowStatus::kSuccess, 10);
  a.idle = {{"h1", 1.5}, {"r1", 0.25}};
  a.human_wait = 1.5;
  a.robot_utilisation = 0.8;
  a.solves = 3;
  SweepRow b = row("b,\"c\"", "none", 2, 0.1 + 0.2, episode::RowStatus::kTimeLimit, kNaN);
  b.idle = {{"h1", 2}, {"r2", 0.1}};
  b.human_wait = 2;
  b.robot_utilisation = 0.5;
  b.solves = 0;
  b.wall_ms = 99;
  EXPECT_EQ(episodesCsv({a, b}),
            "job,policy,seed,executor,solver,status,makespan,optimum,idle_h1,idle_r1,idle_r2,human_wait,"
            "robot_utilisation,solves\n"
            "a,none,1,nominal,auto,success,12.5,10,1.5,0.25,,1.5,0.8,3\n"
            "\"b,\"\"c\"\"\",none,2,nominal,auto,time_limit,0.30000000000000004,,2,,0.1,2,0.5,0\n");
}

// Tests timing.csv: wall time only there.
TEST(EpisodesCsv, TimingHoldsWallTime) {
  SweepRow a = row("a", "wait", 18446744073709551615ULL, 1);
  a.wall_ms = 3.25;
  EXPECT_EQ(timingCsv({a}), "job,policy,seed,wall_ms\na,wait,18446744073709551615,3.25\n");
  EXPECT_THAT(episodesCsv({a}), ::testing::Not(HasSubstr("3.25")));
}

SweepRow awkwardRow() {
  SweepRow r = row("job \"x\"\n", "wait", 18446744073709551615ULL, 0.1 + 0.2, episode::RowStatus::kTimeLimit, kNaN);
  r.idle = {{"zeta", 1.0 / 3}, {"alpha", 5e-324}, {"mid", -0.0}};
  r.human_wait = 1e300;
  r.robot_utilisation = 2.0 / 3;
  r.solves = 17;
  r.wall_ms = 12.345;
  return r;
}

// Tests that a journal line reads back to the same row, every double bit for bit and NaN as NaN.
TEST(RowJsonLine, RoundTrip) {
  const SweepRow r = awkwardRow();
  const std::string text = rowJsonLine(r);
  ASSERT_FALSE(text.empty());
  EXPECT_EQ(text.back(), '\n');
  EXPECT_EQ(text.find('\n'), text.size() - 1);
  EXPECT_THAT(text, HasSubstr("\"optimum\":null"));
  const auto back = parseRowJsonLine(text);
  ASSERT_TRUE(back.has_value());
  EXPECT_EQ(back->job, r.job);
  EXPECT_EQ(back->policy, r.policy);
  EXPECT_EQ(back->seed, r.seed);
  EXPECT_EQ(back->executor, r.executor);
  EXPECT_EQ(back->solver, r.solver);
  EXPECT_EQ(back->status, r.status);
  EXPECT_EQ(back->makespan, r.makespan);
  EXPECT_TRUE(std::isnan(back->optimum));
  ASSERT_EQ(back->idle.size(), 3U);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(back->idle[i].first, r.idle[i].first);
    EXPECT_EQ(back->idle[i].second, r.idle[i].second);
  }
  EXPECT_TRUE(std::signbit(back->idle[2].second));
  EXPECT_EQ(back->human_wait, r.human_wait);
  EXPECT_EQ(back->robot_utilisation, r.robot_utilisation);
  EXPECT_EQ(back->solves, r.solves);
  EXPECT_EQ(back->wall_ms, r.wall_ms);
  // and the round trip is a fixed point
  EXPECT_EQ(rowJsonLine(*back), text);
}

// Tests that a line cut short (as a killed process leaves it) is rejected, at every length.
TEST(RowJsonLine, TruncatedLineRejected) {
  const std::string text = rowJsonLine(awkwardRow());
  for (std::size_t n = 0; n + 1 < text.size(); ++n) {
    EXPECT_FALSE(parseRowJsonLine(std::string_view(text).substr(0, n)).has_value()) << n;
  }
  EXPECT_TRUE(parseRowJsonLine(std::string_view(text).substr(0, text.size() - 1)).has_value());
}

// Tests that a field of the wrong type or a missing field is rejected.
TEST(RowJsonLine, WrongFieldsRejected) {
  SweepRow r = row("a", "wait", 3, 1.5);
  r.wall_ms = 2;
  const std::string text = rowJsonLine(r);
  auto replaced = [&text](const std::string& from, const std::string& to) {
    std::string out = text;
    const auto at = out.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return out.replace(at, from.size(), to);
  };
  ASSERT_TRUE(parseRowJsonLine(text).has_value());
  EXPECT_FALSE(parseRowJsonLine(replaced("\"solves\":4", "\"solves\":\"4\"")).has_value());
  EXPECT_FALSE(parseRowJsonLine(replaced("\"seed\":3", "\"seed\":-3")).has_value());
  EXPECT_FALSE(parseRowJsonLine(replaced("\"makespan\":1.5", "\"makespan\":\"1.5\"")).has_value());
  EXPECT_FALSE(parseRowJsonLine(replaced(",\"wall_ms\":2.0", "")).has_value());
  EXPECT_FALSE(parseRowJsonLine(replaced("\"idle\":{", "\"idle\":[{")).has_value());
  EXPECT_FALSE(parseRowJsonLine(text + text).has_value());
  EXPECT_FALSE(parseRowJsonLine("[]").has_value());
}

// Tests summary.json: versions, extra fields in order, statistics exact, NaN as null, stable bytes.
TEST(SweepSummaryJson, FieldsAndDeterminism) {
  auto rows = clearTable();
  const auto other = table("no-optimum", {"none", "wait"}, {{1, 2}, {2, 3}}, kNaN);
  rows.insert(rows.end(), other.begin(), other.end());
  const SweepSummary s = summariseSweep(rows, {"none", "wait"}, 77);
  const std::vector<SummaryField> extra = {
      {"seeds", std::uint64_t{5}}, {"executor", "nominal"}, {"policies", std::vector<std::string>{"none", "wait"}}};
  const std::string text = sweepSummaryJson(s, extra);
  EXPECT_EQ(text, sweepSummaryJson(s, extra));
  const auto j = nlohmann::ordered_json::parse(text);
  EXPECT_EQ(j.at("schema_version"), kSchemaVersion);
  EXPECT_EQ(j.at("workcell_version"), kVersion);
  std::vector<std::string> keys;
  for (const auto& [key, value] : j.items()) keys.push_back(key);
  EXPECT_EQ(keys, (std::vector<std::string>{"schema_version", "workcell_version", "seeds", "executor", "policies",
                                            "bootstrap", "jobs"}));
  EXPECT_EQ(j.at("executor"), "nominal");
  EXPECT_EQ(j.at("bootstrap").at("seed"), 77);
  EXPECT_EQ(j.at("bootstrap").at("resamples"), 10000);
  const auto& job = j.at("jobs").at(0);
  EXPECT_EQ(job.at("job"), "cell");
  EXPECT_EQ(job.at("policies").at(0).at("mean").get<double>(), 62.0);
  EXPECT_EQ(job.at("policies").at(0).at("ci95").at(0).get<double>(), s.jobs[0].policies[0].ci.lo);
  EXPECT_EQ(job.at("pairs").at(0).at("ci95").at(1).get<double>(), s.jobs[0].pairs[0].ci.hi);
  EXPECT_EQ(job.at("pairs").at(0).at("wins"), 5);
  EXPECT_EQ(job.at("sentence"), s.jobs[0].sentence);
  EXPECT_TRUE(job.at("warnings").empty());
  const auto& second = j.at("jobs").at(1);
  EXPECT_TRUE(second.at("optimum").is_null());
  EXPECT_TRUE(second.at("policies").at(0).at("mean_gap").is_null());
}

// Tests that an extra field cannot overwrite one of summary.json's own.
TEST(SweepSummaryJson, ClashingExtraFieldThrows) {
  const SweepSummary s = summariseSweep(clearTable(), {"none", "wait"}, 1);
  try {
    sweepSummaryJson(s, {{"jobs", std::string("x")}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_THAT(e.what(), HasSubstr("\"jobs\""));
  }
}

// Tests the printed table: every policy and pair, the sentence, the warnings, short lines.
TEST(PrintSweep, TableHoldsStatisticsSentenceAndWarnings) {
  auto rows = clearTable();
  rows[2].status = episode::RowStatus::kAllocation;
  const SweepSummary s = summariseSweep(rows, {"none", "wait"}, 1);
  std::ostringstream out;
  printSweep(out, s);
  const std::string text = out.str();
  EXPECT_THAT(text, HasSubstr("job cell: 5 seeds, 2 policies, optimum 50.00 s"));
  EXPECT_THAT(text, HasSubstr("warning: 1 episode failed"));
  EXPECT_THAT(text, HasSubstr("4/0/0"));
  EXPECT_THAT(text, HasSubstr(s.jobs[0].sentence.substr(0, 40)));
  std::istringstream lines(text);
  std::string line;
  int count = 0;
  while (std::getline(lines, line)) {
    EXPECT_LT(line.size(), 100U) << line;
    ++count;
  }
  EXPECT_GE(count, 7);
}

/// The elements of the subtree of `root` (root included, document order) that satisfy `pred`.
std::vector<const XMLElement*> collect(const XMLElement* root, const std::function<bool(const XMLElement&)>& pred) {
  std::vector<const XMLElement*> out;
  std::function<void(const XMLElement*)> walk = [&](const XMLElement* e) {
    if (pred(*e)) out.push_back(e);
    for (const XMLElement* c = e->FirstChildElement(); c != nullptr; c = c->NextSiblingElement()) walk(c);
  };
  walk(root);
  return out;
}

std::vector<const XMLElement*> byClass(const XMLElement* root, const std::string& cls) {
  return collect(
      root, [&cls](const XMLElement& e) { return e.Attribute("class") != nullptr && cls == e.Attribute("class"); });
}

const XMLElement* panel(const XMLDocument& doc, const std::string& job) {
  for (const auto* p : byClass(doc.RootElement(), "panel")) {
    if (job == p->Attribute("data-job")) return p;
  }
  return nullptr;
}

double number(const XMLElement* e, const char* attribute) { return std::strtod(e->Attribute(attribute), nullptr); }

// Tests the box plots: one box per policy and job, quartiles of the data, larger makespans drawn higher,
// the optimum line only where there is an optimum.
TEST(MakespanSvg, BoxesQuartilesAndOptimum) {
  auto rows = clearTable();
  const auto other = table("open", {"none", "wait"}, {{1, 2, 3, 4, 100}, {2, 3}}, kNaN);
  rows.insert(rows.end(), other.begin(), other.end());
  const std::string svg = makespanSvg(summariseSweep(rows, {"none", "wait"}, 1));
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  EXPECT_STREQ(doc.RootElement()->Name(), "svg");
  EXPECT_EQ(byClass(doc.RootElement(), "box").size(), 4U);

  const XMLElement* cell = panel(doc, "cell");
  ASSERT_NE(cell, nullptr);
  const auto boxes = byClass(cell, "box");
  ASSERT_EQ(boxes.size(), 2U);
  // none: 60 61 62 63 64 sorted -> q1 61, median 62, q3 63
  EXPECT_EQ(number(boxes[0], "data-q1"), 61);
  EXPECT_EQ(number(boxes[0], "data-median"), 62);
  EXPECT_EQ(number(boxes[0], "data-q3"), 63);
  // none's median (62) above wait's (56): a smaller pixel y
  const double y_none = number(byClass(boxes[0], "median").at(0), "y1");
  const double y_wait = number(byClass(boxes[1], "median").at(0), "y1");
  EXPECT_LT(y_none, y_wait);
  // the median sits inside its quartile box
  const auto* box = byClass(boxes[0], "quartiles").at(0);
  EXPECT_GT(y_none, number(box, "y"));
  EXPECT_LT(y_none, number(box, "y") + number(box, "height"));
  ASSERT_EQ(byClass(cell, "optimum").size(), 1U);
  EXPECT_EQ(number(byClass(cell, "optimum")[0], "data-value"), 50);
  // the optimum (50) is below every box
  EXPECT_GT(number(byClass(cell, "optimum")[0], "y1"), y_wait);

  const XMLElement* open = panel(doc, "open");
  ASSERT_NE(open, nullptr);
  EXPECT_TRUE(byClass(open, "optimum").empty());
  const auto outliers = byClass(open, "outlier");
  ASSERT_EQ(outliers.size(), 1U);
  EXPECT_EQ(number(outliers[0], "data-value"), 100);
  EXPECT_FALSE(byClass(doc.RootElement(), "legend").empty());
}

// Tests the paired chart: a dot per paired seed, the bootstrap interval as drawn, left of the zero line
// when the second policy is shorter.
TEST(PairedSvg, DotsIntervalAndZeroLine) {
  auto rows = clearTable();
  rows[7].status = episode::RowStatus::kTimeLimit;
  const SweepSummary s = summariseSweep(rows, {"none", "wait"}, 1);
  const std::string svg = pairedSvg(s);
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const auto pairs = byClass(doc.RootElement(), "pair");
  ASSERT_EQ(pairs.size(), 1U);
  EXPECT_STREQ(pairs[0]->Attribute("data-first"), "none");
  EXPECT_EQ(byClass(pairs[0], "difference").size(), 4U);
  const auto* ci = byClass(pairs[0], "ci").at(0);
  EXPECT_EQ(number(ci, "data-lo"), s.jobs[0].pairs[0].ci.lo);
  EXPECT_EQ(number(ci, "data-hi"), s.jobs[0].pairs[0].ci.hi);
  const auto zero = byClass(doc.RootElement(), "zero");
  ASSERT_EQ(zero.size(), 1U);
  EXPECT_LT(number(ci, "x") + number(ci, "width"), number(zero[0], "x1"));
}

// Tests that charts of a job with one policy, and of no rows at all, are still well-formed documents.
TEST(PairedSvg, DegenerateSummariesParse) {
  const SweepSummary solo = summariseSweep(table("solo", {"wait"}, {{5, 6}}), {"wait"}, 1);
  const SweepSummary none = summariseSweep({}, {"wait"}, 1);
  for (const std::string& svg : {pairedSvg(solo), makespanSvg(solo), pairedSvg(none), makespanSvg(none)}) {
    XMLDocument doc;
    EXPECT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  }
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(pairedSvg(solo).c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_TRUE(byClass(doc.RootElement(), "pair").empty());
  EXPECT_EQ(byClass(doc.RootElement(), "no-pairs").size(), 1U);
}

}  // namespace
}  // namespace workcell::report
