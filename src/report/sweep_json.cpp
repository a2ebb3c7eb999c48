// The sweep's JSON: the journal lines a sweep resumes from, and summary.json.
#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <string_view>

#include "sweep_format.hpp"
#include "workcell/report/output_folder.hpp"
#include "workcell/report/sweep_report.hpp"
#include "workcell/version.hpp"

namespace workcell::report {

using Json = nlohmann::ordered_json;

namespace {

using sweep_format::kLevel;
using sweep_format::kNaN;

Json jsonNumber(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

// an interval as [lo, hi], either end null when it is not finite
Json interval(const stats::Interval& ci) { return Json::array({jsonNumber(ci.lo), jsonNumber(ci.hi)}); }

bool readText(const Json& j, const char* key, std::string& out) {
  const auto it = j.find(key);
  if (it == j.end() || !it->is_string()) return false;
  out = it->get<std::string>();
  return true;
}

bool readReal(const Json& value, double& out) {
  if (value.is_null()) {
    out = kNaN;
    return true;
  }
  if (!value.is_number()) return false;
  out = value.get<double>();
  return true;
}

bool readReal(const Json& j, const char* key, double& out) {
  const auto it = j.find(key);
  return it != j.end() && readReal(*it, out);
}

bool readInt(const Json& j, const char* key, int& out) {
  const auto it = j.find(key);
  if (it == j.end()) return false;
  if (it->is_number_unsigned()) {
    const auto v = it->get<std::uint64_t>();
    if (v > static_cast<std::uint64_t>(INT_MAX)) return false;
    out = static_cast<int>(v);
    return true;
  }
  if (!it->is_number_integer()) return false;
  const auto v = it->get<std::int64_t>();
  if (v < INT_MIN || v > INT_MAX) return false;
  out = static_cast<int>(v);
  return true;
}

// one policy of a job in summary.json
Json policyJson(const PolicyStats& ps) {
  return {{"policy", ps.policy},         {"episodes", ps.episodes},
          {"successes", ps.successes},   {"failures", ps.failures},
          {"mean", jsonNumber(ps.mean)}, {"std", jsonNumber(ps.std_dev)},
          {"ci95", interval(ps.ci)},     {"min", jsonNumber(ps.min)},
          {"max", jsonNumber(ps.max)},   {"mean_gap", jsonNumber(ps.mean_gap)}};
}

// one pair of policies of a job in summary.json
Json pairJson(const PairStats& pair) {
  return {{"first", pair.first},
          {"second", pair.second},
          {"difference", "second - first"},
          {"n", pair.n},
          {"mean_difference", jsonNumber(pair.mean_difference)},
          {"ci95", interval(pair.ci)},
          {"wins", pair.wins},
          {"ties", pair.ties},
          {"losses", pair.losses},
          {"sign_test_p", jsonNumber(pair.sign_test_p)}};
}

// one job in summary.json
Json jobJson(const JobSummary& job) {
  Json policies = Json::array();
  for (const auto& ps : job.policies) policies.push_back(policyJson(ps));
  Json pairs = Json::array();
  for (const auto& pair : job.pairs) pairs.push_back(pairJson(pair));
  return {{"job", job.job}, {"optimum", jsonNumber(job.optimum)}, {"seeds", job.seeds},      {"policies", policies},
          {"pairs", pairs}, {"sentence", job.sentence},           {"warnings", job.warnings}};
}

}  // namespace

std::string rowJsonLine(const episode::SweepRow& row) {
  Json idle = Json::object();
  for (const auto& [worker, seconds] : row.idle) idle[worker] = jsonNumber(seconds);
  const Json j = {{"job", row.job},
                  {"policy", row.policy},
                  {"seed", row.seed},
                  {"executor", row.executor},
                  {"solver", row.solver},
                  {"status", std::string(episode::toString(row.status))},
                  {"makespan", jsonNumber(row.makespan)},
                  {"optimum", jsonNumber(row.optimum)},
                  {"idle", idle},
                  {"human_wait", jsonNumber(row.human_wait)},
                  {"robot_utilisation", jsonNumber(row.robot_utilisation)},
                  {"solves", row.solves},
                  {"wall_ms", jsonNumber(row.wall_ms)}};
  return j.dump(-1, ' ', false, Json::error_handler_t::replace) + "\n";
}

std::optional<episode::SweepRow> parseRowJsonLine(std::string_view line) {
  const Json j = Json::parse(line.begin(), line.end(), nullptr, false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  episode::SweepRow row;
  const auto seed = j.find("seed");
  if (seed == j.end() || !seed->is_number_unsigned()) return std::nullopt;
  row.seed = seed->get<std::uint64_t>();
  const auto idle = j.find("idle");
  if (idle == j.end() || !idle->is_object()) return std::nullopt;
  for (const auto& [worker, value] : idle->items()) {
    double seconds = 0;
    if (!readReal(value, seconds)) return std::nullopt;
    row.idle.emplace_back(worker, seconds);
  }
  std::string status;
  const bool ok = readText(j, "job", row.job) && readText(j, "policy", row.policy) &&
                  readText(j, "executor", row.executor) && readText(j, "solver", row.solver) &&
                  readText(j, "status", status) && readReal(j, "makespan", row.makespan) &&
                  readReal(j, "optimum", row.optimum) && readReal(j, "human_wait", row.human_wait) &&
                  readReal(j, "robot_utilisation", row.robot_utilisation) && readInt(j, "solves", row.solves) &&
                  readReal(j, "wall_ms", row.wall_ms);
  if (!ok) return std::nullopt;
  const auto named = episode::rowStatusNamed(status);
  if (!named) return std::nullopt;
  row.status = *named;
  return row;
}

std::string sweepSummaryJson(const SweepSummary& summary, const std::vector<SummaryField>& extra) {
  Json j;
  j["schema_version"] = kSchemaVersion;
  j["workcell_version"] = kVersion;
  constexpr std::array<std::string_view, 4> kOwn = {"schema_version", "workcell_version", "bootstrap", "jobs"};
  for (const auto& field : extra) {
    if (std::find(kOwn.begin(), kOwn.end(), field.key) != kOwn.end() || j.contains(field.key)) {
      throw std::invalid_argument("sweepSummaryJson: the extra field \"" + field.key +
                                  "\" is already a field of summary.json");
    }
    j[field.key] = std::visit([](const auto& v) { return Json(v); }, field.value);
  }
  j["bootstrap"] = {{"method", "paired percentile"},
                    {"resamples", summary.resamples},
                    {"seed", summary.bootstrap_seed},
                    {"level", kLevel}};
  Json jobs = Json::array();
  for (const auto& job : summary.jobs) jobs.push_back(jobJson(job));
  j["jobs"] = jobs;
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace workcell::report
