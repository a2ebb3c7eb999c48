#include "workcell/report/sweep_report.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <climits>
#include <cmath>
#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <stdexcept>
#include <system_error>

#include "svg.hpp"
#include "workcell/report/output_folder.hpp"
#include "workcell/version.hpp"

namespace workcell::report {

using Json = nlohmann::ordered_json;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// the confidence level of every interval a sweep reports
constexpr double kLevel = 0.95;
// the printed table wraps its sentences to this width
constexpr std::size_t kTextWidth = 96;

// ---------------------------------------------------------------------------------------------------
// number formatting: to_chars, so the output is the same whatever the locale

std::string shortest(double v) {
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return std::string(buf.data(), res.ptr);
}

// fixed decimals; "-0.0" becomes "0.0" so that a rounded zero carries no sign
std::string decimals(double v, int places) {
  if (std::isnan(v)) return "-";
  std::array<char, 512> buf{};
  auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, places);
  if (res.ec != std::errc{}) res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  std::string out(buf.data(), res.ptr);
  if (out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos) out.erase(0, 1);
  return out;
}

std::string interval(const stats::Interval& ci, int places) {
  return "[" + decimals(ci.lo, places) + ", " + decimals(ci.hi, places) + "]";
}

std::string pValue(double p) { return p < 0.001 ? "p < 0.001" : "p = " + decimals(p, 3); }

std::string plural(std::size_t n, std::string_view one, std::string_view many) {
  return std::to_string(n) + " " + std::string(n == 1 ? one : many);
}

std::string ticked(std::string_view name) { return "`" + std::string(name) + "`"; }

// ---------------------------------------------------------------------------------------------------
// csv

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

// ---------------------------------------------------------------------------------------------------
// journal lines

Json jsonNumber(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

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

// ---------------------------------------------------------------------------------------------------
// statistics

std::uint64_t pairSeed(std::uint64_t bootstrap_seed, std::string_view job, std::string_view first,
                       std::string_view second) {
  // names, not positions: a policy added to the sweep leaves the other pairs' draws as they were
  std::string key(job);
  key += '\x1f';
  key += first;
  key += '\x1f';
  key += second;
  return stats::SplitMix64(bootstrap_seed ^ svg::stableHash(key)).next();
}

PolicyStats policyStats(const std::string& policy, const std::vector<const episode::SweepRow*>& rows) {
  PolicyStats ps;
  ps.policy = policy;
  std::vector<double> gaps;
  for (const auto* row : rows) {
    ++ps.episodes;
    if (row->status != "success") continue;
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

// ---------------------------------------------------------------------------------------------------
// printing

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

// ---------------------------------------------------------------------------------------------------
// charts

constexpr std::array<std::string_view, 8> kColors = {
    "#1f6fb4", "#e8731a", "#2b9a3e", "#c9302c", "#7b52ab", "#8a5a44", "#d6549e", "#5f6b78",
};
constexpr std::string_view kTextColor = "#1b1f24";
constexpr std::string_view kAxisColor = "#4a5260";
constexpr std::string_view kMutedColor = "#5f6b78";
constexpr std::string_view kOptimumColor = "#c9302c";
constexpr double kTitleFont = 15;
constexpr double kPanelTitleFont = 13;
constexpr double kLabelFont = 12;
constexpr double kTickFont = 11;
constexpr double kSmallFont = 10;
constexpr double kLegendFont = 11;

std::string color(std::size_t i) { return std::string(kColors[i % kColors.size()]); }

// a linear axis with "nice" ticks covering the data and a little room on each side
struct Scale {
  double lo = 0;
  double hi = 1;
  double from = 0;  // pixel of lo
  double to = 1;    // pixel of hi
  int places = 0;   // tick label decimals
  std::vector<double> ticks;
  [[nodiscard]] double pixel(double v) const { return from + (v - lo) / (hi - lo) * (to - from); }
  [[nodiscard]] std::string label(double v) const { return svg::num(v, places); }
};

Scale niceScale(const std::vector<double>& values, int target_ticks) {
  double lo = INFINITY;
  double hi = -INFINITY;
  for (const double v : values) {
    if (std::isfinite(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }
  if (!(lo <= hi)) {
    lo = 0;
    hi = 1;
  }
  const double pad = hi > lo ? (hi - lo) * 0.06 : (lo != 0 ? std::abs(lo) * 0.05 : 1.0);
  lo -= pad;
  hi += pad;
  Scale s;
  const double step = svg::niceStep(hi - lo, target_ticks);
  s.lo = std::floor(lo / step + 1e-9) * step;
  s.hi = std::ceil(hi / step - 1e-9) * step;
  s.ticks = svg::ticks(s.lo, s.hi, step);
  s.places = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 10);
  return s;
}

double widestTick(const Scale& s, double font) {
  double widest = 0;
  for (const double v : s.ticks) widest = std::max(widest, svg::textWidth(s.label(v), font));
  return widest;
}

std::string text(double x, double y, double size, std::string_view anchor, std::string_view fill,
                 std::string_view content, std::string_view cls = "", std::string_view extra = "") {
  std::string out = "<text";
  if (!cls.empty()) out += " class=\"" + std::string(cls) + "\"";
  out += " x=\"" + svg::num(x) + "\" y=\"" + svg::num(y) + "\" font-size=\"" + svg::num(size) + "\"";
  if (anchor != "start") out += " text-anchor=\"" + std::string(anchor) + "\"";
  out += " fill=\"" + std::string(fill) + "\"" + std::string(extra) + ">" + svg::escape(content) + "</text>\n";
  return out;
}

std::string line(double x1, double y1, double x2, double y2, std::string_view stroke, double width,
                 std::string_view extra = "") {
  return "<line x1=\"" + svg::num(x1) + "\" y1=\"" + svg::num(y1) + "\" x2=\"" + svg::num(x2) + "\" y2=\"" +
         svg::num(y2) + "\" stroke=\"" + std::string(stroke) + "\" stroke-width=\"" + svg::num(width) + "\"" +
         std::string(extra) + "/>\n";
}

std::string diamond(double cx, double cy, double r, std::string_view stroke, std::string_view extra = "") {
  return "<polygon" + std::string(extra) + " points=\"" + svg::num(cx) + "," + svg::num(cy - r) + " " +
         svg::num(cx + r) + "," + svg::num(cy) + " " + svg::num(cx) + "," + svg::num(cy + r) + " " + svg::num(cx - r) +
         "," + svg::num(cy) + "\" fill=\"#ffffff\" stroke=\"" + std::string(stroke) + "\" stroke-width=\"1.5\"/>\n";
}

// the legend's glyphs, each drawn in a 26 x 16 px cell
enum class Glyph { kBox, kWhisker, kOutlier, kMean, kOptimum, kSeed, kInterval, kTick, kZero };

struct LegendItem {
  Glyph glyph;
  std::string label;
};

constexpr double kGlyphCell = 26;
constexpr double kLegendRow = 20;

std::string glyph(Glyph g, double x, double cy) {
  const std::string sample(kColors[0]);
  switch (g) {
    case Glyph::kBox:
      return "<rect x=\"" + svg::num(x + 5) + "\" y=\"" + svg::num(cy - 7) + "\" width=\"16\" height=\"14\" fill=\"" +
             sample + "\" fill-opacity=\"0.25\" stroke=\"" + sample + "\" stroke-width=\"1.5\"/>\n" +
             line(x + 5, cy, x + 21, cy, kTextColor, 2.5);
    case Glyph::kWhisker:
      return line(x + 13, cy - 7, x + 13, cy + 7, sample, 1.5) + line(x + 9, cy - 7, x + 17, cy - 7, sample, 1.5) +
             line(x + 9, cy + 7, x + 17, cy + 7, sample, 1.5);
    case Glyph::kOutlier:
      return "<circle cx=\"" + svg::num(x + 13) + "\" cy=\"" + svg::num(cy) + "\" r=\"2.8\" fill=\"" + sample +
             "\"/>\n";
    case Glyph::kMean:
      return diamond(x + 13, cy, 4.5, kTextColor);
    case Glyph::kOptimum:
      return line(x + 1, cy, x + 25, cy, kOptimumColor, 1.5, " stroke-dasharray=\"6 4\"");
    case Glyph::kSeed:
      return "<circle cx=\"" + svg::num(x + 13) + "\" cy=\"" + svg::num(cy) + "\" r=\"2.8\" fill=\"" + sample +
             "\" fill-opacity=\"0.6\"/>\n";
    case Glyph::kInterval:
      return "<rect x=\"" + svg::num(x + 2) + "\" y=\"" + svg::num(cy - 3) + "\" width=\"22\" height=\"6\" fill=\"" +
             std::string(kTextColor) + "\" fill-opacity=\"0.8\"/>\n";
    case Glyph::kTick:
      return line(x + 13, cy - 8, x + 13, cy + 8, kTextColor, 2.5);
    case Glyph::kZero:
      return line(x + 13, cy - 8, x + 13, cy + 8, kAxisColor, 1.5);
  }
  return {};
}

// legend items laid out in rows no wider than max_width; returns the markup, adds the height used
std::string legend(const std::vector<LegendItem>& items, double x, double y, double max_width, double& height) {
  std::string out = "<g class=\"legend\">\n";
  double cx = x;
  double cy = y + kLegendRow / 2;
  for (const auto& item : items) {
    const double w = kGlyphCell + 4 + svg::textWidth(item.label, kLegendFont) + 18;
    if (cx > x && cx + w > x + max_width) {
      cx = x;
      cy += kLegendRow;
    }
    out += glyph(item.glyph, cx, cy);
    out += text(cx + kGlyphCell + 4, cy + kLegendFont * 0.35, kLegendFont, "start", kTextColor, item.label,
                "legend-label");
    cx += w;
  }
  out += "</g>\n";
  height = cy + kLegendRow / 2 - y;
  return out;
}

std::string emptyDocument(std::string_view message) {
  std::string out = svg::documentStart(360, 60);
  out += text(180, 34, kLabelFont, "middle", kMutedColor, message, "no-data");
  return out + svg::documentEnd();
}

std::string yAxis(const Scale& s, double left, double right, double top, double bottom) {
  std::string out = "<g class=\"y-axis\">\n";
  for (const double v : s.ticks) {
    const double py = s.pixel(v);
    out += line(left, py, right, py, "#e3e6ea", 1);
    out += line(left - 5, py, left, py, kAxisColor, 1);
    out += text(left - 8, py + kTickFont * 0.35, kTickFont, "end", "#333a44", s.label(v), "tick-label",
                " data-value=\"" + svg::exact(v) + "\"");
  }
  out += "</g>\n";
  out += "<rect class=\"frame\" x=\"" + svg::num(left) + "\" y=\"" + svg::num(top) + "\" width=\"" +
         svg::num(right - left) + "\" height=\"" + svg::num(bottom - top) + "\" fill=\"none\" stroke=\"" +
         std::string(kAxisColor) + "\" stroke-width=\"1\"/>\n";
  return out;
}

std::string xAxis(const Scale& s, double top, double bottom) {
  std::string out = "<g class=\"x-axis\">\n";
  for (const double v : s.ticks) {
    const double px = s.pixel(v);
    out += line(px, top, px, bottom, "#e3e6ea", 1);
    out += line(px, bottom, px, bottom + 5, kAxisColor, 1);
    out += text(px, bottom + 17, kTickFont, "middle", "#333a44", s.label(v), "tick-label",
                " data-value=\"" + svg::exact(v) + "\"");
  }
  out += "</g>\n";
  return out;
}

// makespan chart layout, pixels
constexpr double kBoxSlot = 78;
constexpr double kMinBoxPlotWidth = 220;
constexpr double kBoxPlotHeight = 280;
constexpr double kPanelGap = 28;
constexpr double kMaxFigureWidth = 1240;

std::string boxPanel(const JobSummary& job, double ox, double oy, double left, double plot_width) {
  std::string out = "<g class=\"panel\" data-job=\"" + svg::escape(job.job) + "\">\n";
  const double x0 = ox + left;
  const double x1 = x0 + plot_width;
  const double y0 = oy + 26;
  const double y1 = y0 + kBoxPlotHeight;
  std::vector<double> values;
  for (const auto& ps : job.policies) values.insert(values.end(), ps.makespans.begin(), ps.makespans.end());
  if (std::isfinite(job.optimum)) values.push_back(job.optimum);
  Scale s = niceScale(values, 6);
  s.from = y1;
  s.to = y0;

  out += text(x0 + plot_width / 2, oy + 15, kPanelTitleFont, "middle", kTextColor,
              svg::fitText("job " + job.job, kPanelTitleFont, plot_width + left - 10), "panel-title",
              " font-weight=\"bold\"");
  out += yAxis(s, x0, x1, y0, y1);
  const std::string cy = svg::num((y0 + y1) / 2);
  const std::string cx = svg::num(ox + 14);
  out += "<text class=\"y-label\" x=\"" + cx + "\" y=\"" + cy + "\" transform=\"rotate(-90 " + cx + " " + cy +
         ")\" font-size=\"" + svg::num(kLabelFont) + "\" text-anchor=\"middle\" fill=\"" + std::string(kTextColor) +
         "\">makespan [s]</text>\n";

  const double slot = plot_width / static_cast<double>(std::max<std::size_t>(job.policies.size(), 1));
  const double half = std::min(20.0, slot * 0.28);
  for (std::size_t i = 0; i < job.policies.size(); ++i) {
    const PolicyStats& ps = job.policies[i];
    const double px = x0 + (static_cast<double>(i) + 0.5) * slot;
    const std::string c = color(i);
    out += text(px, y1 + 17, kTickFont, "middle", kTextColor, svg::fitText(ps.policy, kTickFont, slot - 6),
                "policy-label");
    const std::string count = ps.failures == 0
                                  ? "n = " + std::to_string(ps.episodes)
                                  : std::to_string(ps.successes) + " of " + std::to_string(ps.episodes) + " ok";
    out +=
        text(px, y1 + 31, kSmallFont, "middle", kMutedColor, svg::fitText(count, kSmallFont, slot - 4), "count-label");
    if (ps.makespans.empty()) {
      out += text(px, (y0 + y1) / 2, kSmallFont, "middle", kMutedColor,
                  svg::fitText(ps.episodes == 0 ? "no runs" : "all failed", kSmallFont, slot - 4), "no-box");
      continue;
    }
    const stats::BoxSummary box = stats::boxSummary(ps.makespans);
    out += "<g class=\"box\" data-policy=\"" + svg::escape(ps.policy) + "\" data-q1=\"" + svg::exact(box.q1) +
           "\" data-median=\"" + svg::exact(box.median) + "\" data-q3=\"" + svg::exact(box.q3) +
           "\" data-whisker-lo=\"" + svg::exact(box.whisker_lo) + "\" data-whisker-hi=\"" + svg::exact(box.whisker_hi) +
           "\" data-mean=\"" + svg::exact(ps.mean) + "\">\n";
    out += "<title>" + svg::escape(ps.policy) + ": median " + svg::num(box.median, 2) + " s, quartiles " +
           svg::num(box.q1, 2) + " to " + svg::num(box.q3, 2) + " s, mean " + svg::num(ps.mean, 2) + " s</title>\n";
    const std::string whisker = " class=\"whisker\"";
    out += line(px, s.pixel(box.whisker_hi), px, s.pixel(box.q3), c, 1.5, whisker);
    out += line(px, s.pixel(box.q1), px, s.pixel(box.whisker_lo), c, 1.5, whisker);
    out += line(px - half / 2, s.pixel(box.whisker_hi), px + half / 2, s.pixel(box.whisker_hi), c, 1.5, whisker);
    out += line(px - half / 2, s.pixel(box.whisker_lo), px + half / 2, s.pixel(box.whisker_lo), c, 1.5, whisker);
    const double top = s.pixel(box.q3);
    out += "<rect class=\"quartiles\" x=\"" + svg::num(px - half) + "\" y=\"" + svg::num(top) + "\" width=\"" +
           svg::num(2 * half) + "\" height=\"" + svg::num(std::max(s.pixel(box.q1) - top, 0.0)) + "\" fill=\"" + c +
           "\" fill-opacity=\"0.25\" stroke=\"" + c + "\" stroke-width=\"1.5\"/>\n";
    out += line(px - half, s.pixel(box.median), px + half, s.pixel(box.median), kTextColor, 2.5, " class=\"median\"");
    for (const double v : box.outliers) {
      out += "<circle class=\"outlier\" data-value=\"" + svg::exact(v) + "\" cx=\"" + svg::num(px) + "\" cy=\"" +
             svg::num(s.pixel(v)) + "\" r=\"2.8\" fill=\"" + c + "\"/>\n";
    }
    out += diamond(px, s.pixel(ps.mean), 4.5, kTextColor, " class=\"mean\"");
    out += "</g>\n";
  }
  if (std::isfinite(job.optimum)) {
    const double py = s.pixel(job.optimum);
    out += "<line class=\"optimum\" data-value=\"" + svg::exact(job.optimum) + "\" x1=\"" + svg::num(x0) + "\" y1=\"" +
           svg::num(py) + "\" x2=\"" + svg::num(x1) + "\" y2=\"" + svg::num(py) + "\" stroke=\"" +
           std::string(kOptimumColor) + "\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"><title>optimum " +
           svg::num(job.optimum, 2) + " s</title></line>\n";
  }
  out += "</g>\n";
  return out;
}

// paired chart layout, pixels
constexpr double kPairRow = 30;
constexpr double kPairPlotWidth = 520;
constexpr double kPairPanelTop = 28;
constexpr double kPairAxisRoom = 48;

std::string pairLabel(const PairStats& pair) { return pair.second + " \xE2\x88\x92 " + pair.first; }  // U+2212

std::string pairNote(const PairStats& pair) {
  if (pair.n == 0) return "";
  return "n = " + std::to_string(pair.n) + ", " + pValue(pair.sign_test_p);
}

std::string pairPanel(const JobSummary& job, double oy, double label_width, double note_width, double width) {
  std::string out = "<g class=\"panel\" data-job=\"" + svg::escape(job.job) + "\">\n";
  const double x0 = 16 + label_width;
  const double x1 = x0 + kPairPlotWidth;
  const double y0 = oy + kPairPanelTop;
  const double rows = static_cast<double>(std::max<std::size_t>(job.pairs.size(), 1));
  const double y1 = y0 + rows * kPairRow;
  out += text(16, oy + 16, kPanelTitleFont, "start", kTextColor,
              svg::fitText("job " + job.job + ": makespan of the first-named minus the second, per seed",
                           kPanelTitleFont, width - 32),
              "panel-title", " font-weight=\"bold\"");
  if (job.pairs.empty()) {
    out +=
        text(x0, y0 + kPairRow * 0.6, kLabelFont, "start", kMutedColor, "one policy: nothing to compare", "no-pairs");
    return out + "</g>\n";
  }
  std::vector<double> values = {0};
  for (const auto& pair : job.pairs) {
    values.insert(values.end(), pair.differences.begin(), pair.differences.end());
    values.push_back(pair.ci.lo);
    values.push_back(pair.ci.hi);
  }
  Scale s = niceScale(values, 8);
  s.from = x0;
  s.to = x1;

  for (std::size_t i = 0; i < job.pairs.size(); ++i) {
    if (i % 2 == 1) {
      out += "<rect x=\"" + svg::num(x0) + "\" y=\"" + svg::num(y0 + static_cast<double>(i) * kPairRow) +
             "\" width=\"" + svg::num(kPairPlotWidth) + "\" height=\"" + svg::num(kPairRow) + "\" fill=\"#f4f6f8\"/>\n";
    }
  }
  out += xAxis(s, y0, y1);
  out += "<rect class=\"frame\" x=\"" + svg::num(x0) + "\" y=\"" + svg::num(y0) + "\" width=\"" +
         svg::num(kPairPlotWidth) + "\" height=\"" + svg::num(y1 - y0) + "\" fill=\"none\" stroke=\"" +
         std::string(kAxisColor) + "\" stroke-width=\"1\"/>\n";
  out += line(s.pixel(0), y0, s.pixel(0), y1, kAxisColor, 1.5, " class=\"zero\"");
  out += text(x0 + kPairPlotWidth / 2, y1 + 36, kLabelFont, "middle", kTextColor,
              "difference of makespan [s]  (left of 0: the first-named policy is shorter)", "x-label");

  for (std::size_t i = 0; i < job.pairs.size(); ++i) {
    const PairStats& pair = job.pairs[i];
    const double cy = y0 + (static_cast<double>(i) + 0.5) * kPairRow;
    const std::string c = color(i);
    out += "<g class=\"pair\" data-first=\"" + svg::escape(pair.first) + "\" data-second=\"" +
           svg::escape(pair.second) + "\">\n";
    out += text(x0 - 8, cy + kTickFont * 0.35, kTickFont, "end", kTextColor,
                svg::fitText(pairLabel(pair), kTickFont, label_width - 4), "pair-label");
    if (pair.n == 0) {
      out += text(x0 + 8, cy + kSmallFont * 0.35, kSmallFont, "start", kMutedColor, "no seed where both succeeded",
                  "no-pairs");
      out += "</g>\n";
      continue;
    }
    for (std::size_t k = 0; k < pair.differences.size(); ++k) {
      // a fixed spread inside the row (golden-ratio sequence) so that equal values stay visible
      const double jitter = std::fmod(static_cast<double>(k) * 0.6180339887498949, 1.0) - 0.5;
      const double d = pair.differences[k];
      out += "<circle class=\"difference\" data-value=\"" + svg::exact(d) + "\" cx=\"" + svg::num(s.pixel(d)) +
             "\" cy=\"" + svg::num(cy + jitter * kPairRow * 0.55) + "\" r=\"2.6\" fill=\"" + c +
             "\" fill-opacity=\"0.55\"/>\n";
    }
    const double lo = s.pixel(pair.ci.lo);
    const double hi = s.pixel(pair.ci.hi);
    out += "<rect class=\"ci\" data-lo=\"" + svg::exact(pair.ci.lo) + "\" data-hi=\"" + svg::exact(pair.ci.hi) +
           "\" x=\"" + svg::num(std::min(lo, hi) - 1) + "\" y=\"" + svg::num(cy - 3) + "\" width=\"" +
           svg::num(std::abs(hi - lo) + 2) + "\" height=\"6\" fill=\"" + std::string(kTextColor) +
           "\" fill-opacity=\"0.8\"><title>" + svg::escape(pairLabel(pair)) + ": mean " +
           svg::num(pair.mean_difference, 2) + " s, bootstrap 95% CI " + interval(pair.ci, 2) + "</title></rect>\n";
    const double pm = s.pixel(pair.mean_difference);
    out += line(pm, cy - 8, pm, cy + 8, kTextColor, 2.5,
                " class=\"mean\" data-value=\"" + svg::exact(pair.mean_difference) + "\"");
    out += text(x1 + 8, cy + kSmallFont * 0.35, kSmallFont, "start", kMutedColor,
                svg::fitText(pairNote(pair), kSmallFont, note_width - 8), "pair-note");
    out += "</g>\n";
  }
  out += "</g>\n";
  return out;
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
                                       row.solver, row.status, csvNumber(row.makespan),  csvNumber(row.optimum)};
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

std::string rowJsonLine(const episode::SweepRow& row) {
  Json j;
  j["job"] = row.job;
  j["policy"] = row.policy;
  j["seed"] = row.seed;
  j["executor"] = row.executor;
  j["solver"] = row.solver;
  j["status"] = row.status;
  j["makespan"] = jsonNumber(row.makespan);
  j["optimum"] = jsonNumber(row.optimum);
  Json idle = Json::object();
  for (const auto& [worker, seconds] : row.idle) idle[worker] = jsonNumber(seconds);
  j["idle"] = idle;
  j["human_wait"] = jsonNumber(row.human_wait);
  j["robot_utilisation"] = jsonNumber(row.robot_utilisation);
  j["solves"] = row.solves;
  j["wall_ms"] = jsonNumber(row.wall_ms);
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
  const bool ok = readText(j, "job", row.job) && readText(j, "policy", row.policy) &&
                  readText(j, "executor", row.executor) && readText(j, "solver", row.solver) &&
                  readText(j, "status", row.status) && readReal(j, "makespan", row.makespan) &&
                  readReal(j, "optimum", row.optimum) && readReal(j, "human_wait", row.human_wait) &&
                  readReal(j, "robot_utilisation", row.robot_utilisation) && readInt(j, "solves", row.solves) &&
                  readReal(j, "wall_ms", row.wall_ms);
  if (!ok) return std::nullopt;
  return row;
}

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
        if (row->status == "success") by_seed.emplace(row->seed, row->makespan);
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
  for (const auto& job : summary.jobs) {
    Json o;
    o["job"] = job.job;
    o["optimum"] = jsonNumber(job.optimum);
    o["seeds"] = job.seeds;
    Json policies = Json::array();
    for (const auto& ps : job.policies) {
      Json p;
      p["policy"] = ps.policy;
      p["episodes"] = ps.episodes;
      p["successes"] = ps.successes;
      p["failures"] = ps.failures;
      p["mean"] = jsonNumber(ps.mean);
      p["std"] = jsonNumber(ps.std_dev);
      p["ci95"] = {jsonNumber(ps.ci.lo), jsonNumber(ps.ci.hi)};
      p["min"] = jsonNumber(ps.min);
      p["max"] = jsonNumber(ps.max);
      p["mean_gap"] = jsonNumber(ps.mean_gap);
      policies.push_back(p);
    }
    o["policies"] = policies;
    Json pairs = Json::array();
    for (const auto& pair : job.pairs) {
      Json p;
      p["first"] = pair.first;
      p["second"] = pair.second;
      p["difference"] = "second - first";
      p["n"] = pair.n;
      p["mean_difference"] = jsonNumber(pair.mean_difference);
      p["ci95"] = {jsonNumber(pair.ci.lo), jsonNumber(pair.ci.hi)};
      p["wins"] = pair.wins;
      p["ties"] = pair.ties;
      p["losses"] = pair.losses;
      p["sign_test_p"] = jsonNumber(pair.sign_test_p);
      pairs.push_back(p);
    }
    o["pairs"] = pairs;
    o["sentence"] = job.sentence;
    o["warnings"] = job.warnings;
    jobs.push_back(o);
  }
  j["jobs"] = jobs;
  return j.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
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

std::string makespanSvg(const SweepSummary& summary) {
  if (summary.jobs.empty()) return emptyDocument("no episodes");
  // one panel size for all jobs: the widest tick labels and the most policies decide it
  double left = 0;
  std::size_t slots = 1;
  for (const auto& job : summary.jobs) {
    std::vector<double> values;
    for (const auto& ps : job.policies) values.insert(values.end(), ps.makespans.begin(), ps.makespans.end());
    if (std::isfinite(job.optimum)) values.push_back(job.optimum);
    left = std::max(left, widestTick(niceScale(values, 6), kTickFont));
    slots = std::max(slots, job.policies.size());
  }
  left += 28 + 12;
  const double plot_width = std::max(kMinBoxPlotWidth, static_cast<double>(slots) * kBoxSlot);
  const double panel_width = left + plot_width + 12;
  const double panel_height = 26 + kBoxPlotHeight + 40;
  const auto columns =
      static_cast<std::size_t>(std::clamp(std::floor((kMaxFigureWidth - 16 + kPanelGap) / (panel_width + kPanelGap)),
                                          1.0, static_cast<double>(summary.jobs.size())));
  const std::size_t rows_of_panels = (summary.jobs.size() + columns - 1) / columns;
  const double width = 16 + static_cast<double>(columns) * (panel_width + kPanelGap) - kPanelGap + 16;
  const double top = 44;

  std::string body;
  body +=
      text(width / 2, 26, kTitleFont, "middle", kTextColor, "Makespan per policy", "title", " font-weight=\"bold\"");
  for (std::size_t i = 0; i < summary.jobs.size(); ++i) {
    const double ox = 16 + static_cast<double>(i % columns) * (panel_width + kPanelGap);
    const double oy = top + static_cast<double>(i / columns) * (panel_height + kPanelGap);
    body += boxPanel(summary.jobs[i], ox, oy, left, plot_width);
  }
  const double legend_y = top + static_cast<double>(rows_of_panels) * (panel_height + kPanelGap) - 8;
  double legend_height = 0;
  body += legend({{Glyph::kBox, "quartiles and median"},
                  {Glyph::kWhisker, "whiskers: 1.5 IQR"},
                  {Glyph::kOutlier, "outlier"},
                  {Glyph::kMean, "mean"},
                  {Glyph::kOptimum, "optimum at nominal durations"}},
                 16, legend_y, width - 32, legend_height);
  const double height = legend_y + legend_height + 12;
  return svg::documentStart(width, height) + body + svg::documentEnd();
}

std::string pairedSvg(const SweepSummary& summary) {
  if (summary.jobs.empty()) return emptyDocument("no episodes");
  double label_width = 90;
  double note_width = 0;
  for (const auto& job : summary.jobs) {
    for (const auto& pair : job.pairs) {
      label_width = std::max(label_width, std::min(svg::textWidth(pairLabel(pair), kTickFont) + 12, 240.0));
      note_width = std::max(note_width, svg::textWidth(pairNote(pair), kSmallFont) + 14);
    }
  }
  const double width = 16 + label_width + kPairPlotWidth + note_width + 16;
  std::string body;
  body += text(width / 2, 26, kTitleFont, "middle", kTextColor, "Paired differences of makespan", "title",
               " font-weight=\"bold\"");
  double oy = 40;
  for (const auto& job : summary.jobs) {
    body += pairPanel(job, oy, label_width, note_width, width);
    const double rows = static_cast<double>(std::max<std::size_t>(job.pairs.size(), 1));
    oy += kPairPanelTop + rows * kPairRow + (job.pairs.empty() ? 0 : kPairAxisRoom) + 16;
  }
  double legend_height = 0;
  body += legend({{Glyph::kSeed, "one seed"},
                  {Glyph::kInterval, "bootstrap 95% CI of the mean"},
                  {Glyph::kTick, "mean"},
                  {Glyph::kZero, "no difference"}},
                 16, oy, width - 32, legend_height);
  const double height = oy + legend_height + 12;
  return svg::documentStart(width, height) + body + svg::documentEnd();
}

}  // namespace workcell::report
