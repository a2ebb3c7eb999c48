#include "workcell/episode/sweep_plan.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "workcell/alloc/solver.hpp"
#include "workcell/hash.hpp"
#include "workcell/version.hpp"

namespace workcell::episode {

namespace fs = std::filesystem;

namespace {

// the shortest text that reads back as the same number
std::string numberText(double v) {
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  return ec == std::errc() ? std::string(buf, end) : std::to_string(v);
}

// the settings value of a key, empty when it is missing
std::string settingOf(const SweepSettings& settings, const std::string& key) {
  const auto it = settings.find(key);
  return it == settings.end() ? std::string() : it->second;
}

}  // namespace

std::vector<std::string> splitList(const std::string& text) {
  std::vector<std::string> out;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  if (!text.empty() && text.back() == ',') out.push_back("");
  return out;
}

std::string joinList(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ",") + i;
  return out;
}

std::string seedListText(const std::vector<std::uint64_t>& seeds) {
  std::string out;
  for (std::size_t k = 0; k < seeds.size();) {
    std::size_t e = k;
    while (e + 1 < seeds.size() && seeds[e + 1] == seeds[e] + 1) ++e;
    // appended in steps: GCC 12 warns falsely (-Wrestrict) on "," + std::to_string(...)
    if (!out.empty()) out += ',';
    out += std::to_string(seeds[k]);
    if (e > k) {
      out += '-';
      out += std::to_string(seeds[e]);
    }
    k = e + 1;
  }
  return out;
}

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

std::string jobFilesHash(const job::Job& job) {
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

std::vector<std::string> sweepJobNames(const SweepSpec& spec) {
  std::vector<std::string> names;
  for (const job::Job* j : spec.jobs) names.push_back(j->name);
  return names;
}

SweepSettings sweepSettings(const SweepSpec& spec, bool with_shard) {
  std::vector<std::string> paths, hashes;
  for (const job::Job* j : spec.jobs) {
    paths.push_back(fs::absolute(j->dir).lexically_normal().string());
    hashes.push_back(jobFilesHash(*j));
  }
  SweepSettings s;
  s["jobs"] = joinList(paths);
  s["job_names"] = joinList(sweepJobNames(spec));
  s["job_files"] = joinList(hashes);
  s["workcell_version"] = kVersion;
  s["policies"] = joinList(spec.policies);
  s["seeds"] = seedListText(spec.seeds);
  s["executor"] = spec.executor;
  s["solver"] = std::string(alloc::toString(spec.solver));
  s["time_limit"] = numberText(spec.time_limit);
  if (with_shard) s["shard"] = std::to_string(spec.shard_index + 1) + "/" + std::to_string(spec.shard_count);
  return s;
}

std::set<SweepEpisode> shardEpisodes(const SweepSettings& settings, int index, int count) {
  const auto names = splitList(settingOf(settings, "job_names"));
  const auto policies = splitList(settingOf(settings, "policies"));
  const auto seeds = parseSeedList(settingOf(settings, "seeds"));
  std::set<SweepEpisode> episodes;
  std::size_t place = 0;
  for (const auto& job : names) {
    for (const auto& policy : policies) {
      for (std::uint64_t seed : seeds) {
        if (place++ % static_cast<std::size_t>(count) == static_cast<std::size_t>(index))
          episodes.insert({job, policy, seed});
      }
    }
  }
  return episodes;
}

SweepPlan planSweep(const SweepSpec& spec, const std::vector<SweepRow>& done, bool whole_output) {
  const std::vector<std::string> names = sweepJobNames(spec);
  auto episodeOf = [&](const SweepKey& k) { return SweepEpisode{names[k.job], spec.policies[k.policy], k.seed}; };
  SweepPlan plan;
  // this process's share, less the episodes already done
  std::set<SweepEpisode> have;
  for (const auto& r : done) have.insert({r.job, r.policy, r.seed});
  for (const auto& k : sweepKeys(spec)) {
    if (have.count(episodeOf(k)) == 0) plan.todo.push_back(k);
  }
  // the output's rows: those done that are episodes of the output
  SweepSpec output = spec;
  if (whole_output) {
    output.shard_index = 0;
    output.shard_count = 1;
  }
  const auto keys = sweepKeys(output);
  std::set<SweepEpisode> wanted;
  for (const auto& k : keys) wanted.insert(episodeOf(k));
  plan.total = keys.size();
  plan.rows.reserve(keys.size());
  for (const auto& r : done) {
    if (wanted.count({r.job, r.policy, r.seed}) != 0) plan.rows.push_back(r);
  }
  return plan;
}

void sortSweepRows(std::vector<SweepRow>& rows, const std::vector<std::string>& jobs,
                   const std::vector<std::string>& policies) {
  auto place = [](const std::vector<std::string>& list, const std::string& name) {
    return static_cast<std::size_t>(std::find(list.begin(), list.end(), name) - list.begin());
  };
  std::sort(rows.begin(), rows.end(), [&](const SweepRow& a, const SweepRow& b) {
    const auto ka = std::make_tuple(place(jobs, a.job), place(policies, a.policy), a.seed);
    const auto kb = std::make_tuple(place(jobs, b.job), place(policies, b.policy), b.seed);
    return ka < kb;
  });
}

}  // namespace workcell::episode
