// The sweep's tables: episodes.csv and timing.csv, and the table `workcell sweep` prints.
#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

#include "sweep_format.hpp"
#include "workcell/report/sweep_report.hpp"

namespace workcell::report {
namespace {

using sweep_format::decimals;
using sweep_format::interval;
using sweep_format::plural;

// the printed table wraps its sentences to this width
constexpr std::size_t kTextWidth = 96;

// the shortest form that reads back to the same double; to_chars, so the same whatever the locale
std::string shortest(double v) {
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

std::string csvField(std::string_view text) {
  if (text.find_first_of(",\"\r\n") == std::string_view::npos) return std::string(text);
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

std::string csvNumber(double v) { return std::isnan(v) ? std::string() : shortest(v); }

// one line of fields, each quoted where it needs it
std::string csvRow(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i > 0) out += ',';
    out += csvField(fields[i]);
  }
  out += '\n';
  return out;
}

std::vector<std::string> wrap(std::string_view text, std::size_t width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view word = text.substr(start, end - start);
    if (!line.empty() && line.size() + 1 + word.size() > width) {
      lines.push_back(line);
      line.clear();
    }
    if (!line.empty()) line += ' ';
    line += word;
    start = end + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

std::string episodesCsv(const std::vector<episode::SweepRow>& rows) {
  std::vector<std::string> workers;
  for (const auto& row : rows) {
    for (const auto& [worker, idle] : row.idle) {
      if (std::find(workers.begin(), workers.end(), worker) == workers.end()) workers.push_back(worker);
    }
  }
  std::vector<std::string> header = {"job", "policy", "seed", "executor", "solver", "status", "makespan", "optimum"};
  for (const auto& w : workers) header.push_back("idle_" + w);
  header.insert(header.end(), {"human_wait", "robot_utilisation", "solves"});
  std::string out = csvRow(header);
  for (const auto& row : rows) {
    std::vector<std::string> fields = {row.job,    row.policy, std::to_string(row.seed), row.executor,
                                       row.solver, std::string(episode::toString(row.status)), csvNumber(row.makespan),  csvNumber(row.optimum)};
    for (const auto& w : workers) {
      const auto it = std::find_if(row.idle.begin(), row.idle.end(), [&w](const auto& e) { return e.first == w; });
      fields.push_back(it != row.idle.end() ? csvNumber(it->second) : std::string());
    }
    fields.push_back(csvNumber(row.human_wait));
    fields.push_back(csvNumber(row.robot_utilisation));
    fields.push_back(std::to_string(row.solves));
    out += csvRow(fields);
  }
  return out;
}

std::string timingCsv(const std::vector<episode::SweepRow>& rows) {
  std::string out = csvRow({"job", "policy", "seed", "wall_ms"});
  for (const auto& row : rows) out += csvRow({row.job, row.policy, std::to_string(row.seed), csvNumber(row.wall_ms)});
  return out;
}

void printSweep(std::ostream& out, const SweepSummary& summary) {
  for (std::size_t ji = 0; ji < summary.jobs.size(); ++ji) {
    const JobSummary& job = summary.jobs[ji];
    if (ji > 0) out << "\n";
    out << "job " << job.job << ": " << plural(job.seeds, "seed", "seeds") << ", "
        << plural(job.policies.size(), "policy", "policies");
    if (std::isfinite(job.optimum)) out << ", optimum " << decimals(job.optimum, 2) << " s";
    out << "\n";
    int width = 6;
    for (const auto& ps : job.policies) width = std::max(width, static_cast<int>(ps.policy.size()));
    width = std::min(width, 24);
    char buf[256];
    std::snprintf(buf, sizeof buf, "  %-*s %5s %5s %9s %8s  %-20s %8s\n", width, "policy", "n", "ok", "mean", "std",
                  "95% CI", "gap");
    out << buf;
    for (const auto& ps : job.policies) {
      const std::string ci = ps.successes > 0 ? interval(ps.ci, 2) : "-";
      std::snprintf(buf, sizeof buf, "  %-*s %5zu %5zu %9s %8s  %-20s %8s\n", width, ps.policy.c_str(), ps.episodes,
                    ps.successes, decimals(ps.mean, 2).c_str(),
                    ps.successes > 0 ? decimals(ps.std_dev, 2).c_str() : "-", ci.c_str(),
                    decimals(ps.mean_gap, 2).c_str());
      out << buf;
    }
    if (!job.pairs.empty()) {
      out << "  pairs: d = makespan(second) - makespan(first); W/T/L = second shorter / tie / longer\n";
      std::snprintf(buf, sizeof buf, "  %-*s %-*s %5s %9s  %-20s %11s  %9s\n", width, "first", width, "second", "n",
                    "mean d", "95% CI (bootstrap)", "W/T/L", "sign test");
      out << buf;
      for (const auto& pair : job.pairs) {
        const std::string wtl =
            std::to_string(pair.wins) + "/" + std::to_string(pair.ties) + "/" + std::to_string(pair.losses);
        const std::string p = pair.n == 0 ? "-" : pair.sign_test_p < 0.001 ? "< 0.001" : decimals(pair.sign_test_p, 3);
        std::snprintf(buf, sizeof buf, "  %-*s %-*s %5zu %9s  %-20s %11s  %9s\n", width, pair.first.c_str(), width,
                      pair.second.c_str(), pair.n, decimals(pair.mean_difference, 2).c_str(),
                      pair.n > 0 ? interval(pair.ci, 2).c_str() : "-", wtl.c_str(), p.c_str());
        out << buf;
      }
    }
    for (const auto& l : wrap(job.sentence, kTextWidth)) out << "  " << l << "\n";
    for (const auto& w : job.warnings) {
      const auto lines = wrap("warning: " + w, kTextWidth);
      for (std::size_t i = 0; i < lines.size(); ++i) out << (i == 0 ? "  " : "    ") << lines[i] << "\n";
    }
  }
}

}  // namespace workcell::report
