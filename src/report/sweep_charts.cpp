// The sweep's two charts: box plots of the makespans (makespan.svg) and the paired differences of every
// pair of policies (paired.svg).
#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "sweep_format.hpp"
#include "workcell/report/chart.hpp"
#include "workcell/report/sweep_report.hpp"

namespace workcell::report {
namespace {

using sweep_format::interval;
using sweep_format::pValue;

constexpr std::string_view kMutedColor = "#5f6b78";
constexpr std::string_view kOptimumColor = "#c9302c";
constexpr std::string_view kLightGridColor = "#e3e6ea";
constexpr double kPanelTitleFont = 13;
constexpr double kSmallFont = 10;

// makespan chart layout, pixels
constexpr double kBoxSlot = 78;
constexpr double kMinBoxPlotWidth = 220;
constexpr double kBoxPlotHeight = 280;
constexpr double kPanelGap = 28;
constexpr double kMaxFigureWidth = 1240;

// paired chart layout, pixels
constexpr double kPairRow = 30;
constexpr double kPairPlotWidth = 520;
constexpr double kPairPanelTop = 28;
constexpr double kPairAxisRoom = 48;

// a linear axis with "nice" ticks covering the finite values and a little room on each side
chart::Axis niceScale(const std::vector<double>& values, int target_ticks) {
  chart::Extent extent;
  for (const double v : values) {
    if (std::isfinite(v)) extent.include(v);
  }
  double lo = extent.empty() ? 0 : extent.lo;
  double hi = extent.empty() ? 1 : extent.hi;
  const double pad = hi > lo ? (hi - lo) * 0.06 : (lo != 0 ? std::abs(lo) * 0.05 : 1.0);
  return chart::linearAxis(lo - pad, hi + pad, target_ticks);
}

std::string diamond(double cx, double cy, double r, std::string_view stroke, std::string_view extra = "") {
  return "<polygon" + std::string(extra) + " points=\"" + chart::num(cx) + "," + chart::num(cy - r) + " " +
         chart::num(cx + r) + "," + chart::num(cy) + " " + chart::num(cx) + "," + chart::num(cy + r) + " " +
         chart::num(cx - r) + "," + chart::num(cy) + "\" fill=\"#ffffff\" stroke=\"" + std::string(stroke) +
         "\" stroke-width=\"1.5\"/>\n";
}

// the legend's glyphs, each drawn in a 26 x 16 px cell
enum class Glyph { kBox, kWhisker, kOutlier, kMean, kOptimum, kSeed, kInterval, kTick, kZero };

struct LegendItem {
  Glyph glyph;
  std::string label;
};

constexpr double kGlyphCell = 26;

std::string glyph(Glyph g, double x, double cy) {
  const std::string sample(chart::kLineColors[0]);
  switch (g) {
    case Glyph::kBox:
      return "<rect x=\"" + chart::num(x + 5) + "\" y=\"" + chart::num(cy - 7) +
             "\" width=\"16\" height=\"14\" fill=\"" + sample + "\" fill-opacity=\"0.25\" stroke=\"" + sample +
             "\" stroke-width=\"1.5\"/>\n" + chart::line(x + 5, cy, x + 21, cy, chart::kTextColor, 2.5);
    case Glyph::kWhisker:
      return chart::line(x + 13, cy - 7, x + 13, cy + 7, sample, 1.5) +
             chart::line(x + 9, cy - 7, x + 17, cy - 7, sample, 1.5) +
             chart::line(x + 9, cy + 7, x + 17, cy + 7, sample, 1.5);
    case Glyph::kOutlier:
      return "<circle cx=\"" + chart::num(x + 13) + "\" cy=\"" + chart::num(cy) + "\" r=\"2.8\" fill=\"" + sample +
             "\"/>\n";
    case Glyph::kMean:
      return diamond(x + 13, cy, 4.5, chart::kTextColor);
    case Glyph::kOptimum:
      return chart::line(x + 1, cy, x + 25, cy, kOptimumColor, 1.5, " stroke-dasharray=\"6 4\"");
    case Glyph::kSeed:
      return "<circle cx=\"" + chart::num(x + 13) + "\" cy=\"" + chart::num(cy) + "\" r=\"2.8\" fill=\"" + sample +
             "\" fill-opacity=\"0.6\"/>\n";
    case Glyph::kInterval:
      return "<rect x=\"" + chart::num(x + 2) + "\" y=\"" + chart::num(cy - 3) +
             "\" width=\"22\" height=\"6\" fill=\"" + std::string(chart::kTextColor) + "\" fill-opacity=\"0.8\"/>\n";
    case Glyph::kTick:
      return chart::line(x + 13, cy - 8, x + 13, cy + 8, chart::kTextColor, 2.5);
    case Glyph::kZero:
      return chart::line(x + 13, cy - 8, x + 13, cy + 8, chart::kAxisColor, 1.5);
  }
  return {};
}

// legend items laid out in rows no wider than max_width; returns the markup, adds the height used
std::string legend(const std::vector<LegendItem>& items, double x, double y, double max_width, double& height) {
  std::vector<double> widths;
  for (const auto& item : items) {
    widths.push_back(kGlyphCell + 4 + chart::textWidth(item.label, chart::kLegendFont) + 18);
  }
  const std::vector<chart::LegendPlace> places = chart::flowLayout(widths, x, x + max_width);
  std::string out = "<g class=\"legend\">\n";
  double cy = y + chart::kLegendRow / 2;
  for (std::size_t i = 0; i < items.size(); ++i) {
    cy = y + chart::kLegendRow / 2 + static_cast<double>(places[i].row) * chart::kLegendRow;
    out += glyph(items[i].glyph, places[i].x, cy);
    out += chart::text(places[i].x + kGlyphCell + 4, cy + chart::kLegendFont * 0.35, chart::kLegendFont, "start",
                       chart::kTextColor, items[i].label, "legend-label");
  }
  out += "</g>\n";
  height = cy + chart::kLegendRow / 2 - y;
  return out;
}

// the whole document: the body, then the legend below it from legend_y, across the figure's width
std::string figure(std::string body, double width, double legend_y, const std::vector<LegendItem>& items) {
  double legend_height = 0;
  body += legend(items, 16, legend_y, width - 32, legend_height);
  const double height = legend_y + legend_height + 12;
  return chart::documentStart(width, height) + body + chart::documentEnd();
}

std::string emptyDocument(std::string_view message) {
  std::string out = chart::documentStart(360, 60);
  out += chart::text(180, 34, chart::kLabelFont, "middle", kMutedColor, message, "no-data");
  return out + chart::documentEnd();
}

std::string tickLabel(const chart::Axis& s, double v, double x, double y, std::string_view anchor) {
  return chart::text(x, y, chart::kTickFont, anchor, chart::kTickTextColor, s.label(v), "tick-label",
                     " data-value=\"" + chart::exact(v) + "\"");
}

std::string yAxis(const chart::Axis& s, double left, double right, double top, double bottom) {
  std::string out = "<g class=\"y-axis\">\n";
  for (const double v : s.major) {
    const double py = s.pixel(v);
    out += chart::line(left, py, right, py, kLightGridColor, 1);
    out += chart::line(left - 5, py, left, py, chart::kAxisColor, 1);
    out += tickLabel(s, v, left - 8, py + chart::kTickFont * 0.35, "end");
  }
  out += "</g>\n";
  out += chart::frame(left, top, right - left, bottom - top, chart::kAxisColor);
  return out;
}

std::string xAxis(const chart::Axis& s, double top, double bottom) {
  std::string out = "<g class=\"x-axis\">\n";
  for (const double v : s.major) {
    const double px = s.pixel(v);
    out += chart::line(px, top, px, bottom, kLightGridColor, 1);
    out += chart::line(px, bottom, px, bottom + 5, chart::kAxisColor, 1);
    out += tickLabel(s, v, px, bottom + 17, "middle");
  }
  out += "</g>\n";
  return out;
}

std::string panelStart(const JobSummary& job) {
  return "<g class=\"panel\" data-job=\"" + chart::escape(job.job) + "\">\n";
}

// ---------------------------------------------------------------------------------------------------
// makespan.svg

// what the makespan axis of a job must show: every successful makespan and the optimum
std::vector<double> makespanValues(const JobSummary& job) {
  std::vector<double> values;
  for (const auto& ps : job.policies) values.insert(values.end(), ps.makespans.begin(), ps.makespans.end());
  if (std::isfinite(job.optimum)) values.push_back(job.optimum);
  return values;
}

// one policy's box at x = px: whiskers, quartiles, median, outliers and the mean
std::string box(const PolicyStats& ps, double px, double half, const chart::Axis& s, const std::string& c) {
  const stats::BoxSummary box = stats::boxSummary(ps.makespans);
  std::string out = "<g class=\"box\" data-policy=\"" + chart::escape(ps.policy) + "\" data-q1=\"" +
                    chart::exact(box.q1) + "\" data-median=\"" + chart::exact(box.median) + "\" data-q3=\"" +
                    chart::exact(box.q3) + "\" data-whisker-lo=\"" + chart::exact(box.whisker_lo) +
                    "\" data-whisker-hi=\"" + chart::exact(box.whisker_hi) + "\" data-mean=\"" + chart::exact(ps.mean) +
                    "\">\n";
  out += "<title>" + chart::escape(ps.policy) + ": median " + chart::num(box.median, 2) + " s, quartiles " +
         chart::num(box.q1, 2) + " to " + chart::num(box.q3, 2) + " s, mean " + chart::num(ps.mean, 2) + " s</title>\n";
  const std::string whisker = " class=\"whisker\"";
  out += chart::line(px, s.pixel(box.whisker_hi), px, s.pixel(box.q3), c, 1.5, whisker);
  out += chart::line(px, s.pixel(box.q1), px, s.pixel(box.whisker_lo), c, 1.5, whisker);
  out += chart::line(px - half / 2, s.pixel(box.whisker_hi), px + half / 2, s.pixel(box.whisker_hi), c, 1.5, whisker);
  out += chart::line(px - half / 2, s.pixel(box.whisker_lo), px + half / 2, s.pixel(box.whisker_lo), c, 1.5, whisker);
  const double top = s.pixel(box.q3);
  out += "<rect class=\"quartiles\" " +
         chart::rectAttributes(px - half, top, 2 * half, std::max(s.pixel(box.q1) - top, 0.0)) + " fill=\"" + c +
         "\" fill-opacity=\"0.25\" stroke=\"" + c + "\" stroke-width=\"1.5\"/>\n";
  out += chart::line(px - half, s.pixel(box.median), px + half, s.pixel(box.median), chart::kTextColor, 2.5,
                     " class=\"median\"");
  for (const double v : box.outliers) {
    out += "<circle class=\"outlier\" data-value=\"" + chart::exact(v) + "\" cx=\"" + chart::num(px) + "\" cy=\"" +
           chart::num(s.pixel(v)) + "\" r=\"2.8\" fill=\"" + c + "\"/>\n";
  }
  out += diamond(px, s.pixel(ps.mean), 4.5, chart::kTextColor, " class=\"mean\"");
  out += "</g>\n";
  return out;
}

// one policy's slot below the axis: its name, its count of episodes, and its box or why there is none
std::string policySlot(const PolicyStats& ps, double px, double slot, double y0, double y1, const chart::Axis& s,
                       std::size_t index) {
  std::string out = chart::text(px, y1 + 17, chart::kTickFont, "middle", chart::kTextColor,
                                chart::fitText(ps.policy, chart::kTickFont, slot - 6), "policy-label");
  const std::string count = ps.failures == 0
                                ? "n = " + std::to_string(ps.episodes)
                                : std::to_string(ps.successes) + " of " + std::to_string(ps.episodes) + " ok";
  out += chart::text(px, y1 + 31, kSmallFont, "middle", kMutedColor, chart::fitText(count, kSmallFont, slot - 4),
                     "count-label");
  if (ps.makespans.empty()) {
    return out + chart::text(px, (y0 + y1) / 2, kSmallFont, "middle", kMutedColor,
                             chart::fitText(ps.episodes == 0 ? "no runs" : "all failed", kSmallFont, slot - 4),
                             "no-box");
  }
  return out + box(ps, px, std::min(20.0, slot * 0.28), s, chart::lineColor(index));
}

std::string boxPanel(const JobSummary& job, double ox, double oy, double left, double plot_width) {
  std::string out = panelStart(job);
  const double x0 = ox + left;
  const double x1 = x0 + plot_width;
  const double y0 = oy + 26;
  const double y1 = y0 + kBoxPlotHeight;
  chart::Axis s = niceScale(makespanValues(job), 6);
  s.place(y1, y0);

  out += chart::text(x0 + plot_width / 2, oy + 15, kPanelTitleFont, "middle", chart::kTextColor,
                     chart::fitText("job " + job.job, kPanelTitleFont, plot_width + left - 10), "panel-title",
                     " font-weight=\"bold\"");
  out += yAxis(s, x0, x1, y0, y1);
  out += chart::yLabel(ox + 14, (y0 + y1) / 2, "makespan [s]");

  const double slot = plot_width / static_cast<double>(std::max<std::size_t>(job.policies.size(), 1));
  for (std::size_t i = 0; i < job.policies.size(); ++i) {
    out += policySlot(job.policies[i], x0 + (static_cast<double>(i) + 0.5) * slot, slot, y0, y1, s, i);
  }
  if (std::isfinite(job.optimum)) {
    const double py = s.pixel(job.optimum);
    out += "<line class=\"optimum\" data-value=\"" + chart::exact(job.optimum) + "\" x1=\"" + chart::num(x0) +
           "\" y1=\"" + chart::num(py) + "\" x2=\"" + chart::num(x1) + "\" y2=\"" + chart::num(py) + "\" stroke=\"" +
           std::string(kOptimumColor) + "\" stroke-width=\"1.5\" stroke-dasharray=\"6 4\"><title>optimum " +
           chart::num(job.optimum, 2) + " s</title></line>\n";
  }
  out += "</g>\n";
  return out;
}

// ---------------------------------------------------------------------------------------------------
// paired.svg

std::string pairLabel(const PairStats& pair) { return pair.second + " \xE2\x88\x92 " + pair.first; }  // U+2212

std::string pairNote(const PairStats& pair) {
  if (pair.n == 0) return "";
  return "n = " + std::to_string(pair.n) + ", " + pValue(pair.sign_test_p);
}

/// Where a pair panel's plot area is.
struct PairArea {
  chart::Area plot;
  double label_width = 0;
  double note_width = 0;
};

// one pair's row centred on cy: a dot per seed, the interval of the mean as a bar, the mean as a tick
std::string pairRow(const PairStats& pair, double cy, const PairArea& area, const chart::Axis& s,
                    const std::string& c) {
  std::string out = "<g class=\"pair\" data-first=\"" + chart::escape(pair.first) + "\" data-second=\"" +
                    chart::escape(pair.second) + "\">\n";
  out += chart::text(area.plot.left - 8, cy + chart::kTickFont * 0.35, chart::kTickFont, "end", chart::kTextColor,
                     chart::fitText(pairLabel(pair), chart::kTickFont, area.label_width - 4), "pair-label");
  if (pair.n == 0) {
    out += chart::text(area.plot.left + 8, cy + kSmallFont * 0.35, kSmallFont, "start", kMutedColor,
                       "no seed where both succeeded", "no-pairs");
    return out + "</g>\n";
  }
  for (std::size_t k = 0; k < pair.differences.size(); ++k) {
    // a fixed spread inside the row (golden-ratio sequence) so that equal values stay visible
    const double jitter = std::fmod(static_cast<double>(k) * 0.6180339887498949, 1.0) - 0.5;
    const double d = pair.differences[k];
    out += "<circle class=\"difference\" data-value=\"" + chart::exact(d) + "\" cx=\"" + chart::num(s.pixel(d)) +
           "\" cy=\"" + chart::num(cy + jitter * kPairRow * 0.55) + "\" r=\"2.6\" fill=\"" + c +
           "\" fill-opacity=\"0.55\"/>\n";
  }
  const double lo = s.pixel(pair.ci.lo);
  const double hi = s.pixel(pair.ci.hi);
  out += "<rect class=\"ci\" data-lo=\"" + chart::exact(pair.ci.lo) + "\" data-hi=\"" + chart::exact(pair.ci.hi) +
         "\" " + chart::rectAttributes(std::min(lo, hi) - 1, cy - 3, std::abs(hi - lo) + 2, 6) + " fill=\"" +
         std::string(chart::kTextColor) + "\" fill-opacity=\"0.8\"><title>" + chart::escape(pairLabel(pair)) +
         ": mean " + chart::num(pair.mean_difference, 2) + " s, bootstrap 95% CI " + interval(pair.ci, 2) +
         "</title></rect>\n";
  const double pm = s.pixel(pair.mean_difference);
  out += chart::line(pm, cy - 8, pm, cy + 8, chart::kTextColor, 2.5,
                     " class=\"mean\" data-value=\"" + chart::exact(pair.mean_difference) + "\"");
  out += chart::text(area.plot.right + 8, cy + kSmallFont * 0.35, kSmallFont, "start", kMutedColor,
                     chart::fitText(pairNote(pair), kSmallFont, area.note_width - 8), "pair-note");
  out += "</g>\n";
  return out;
}

// the differences axis of a job's pairs, over every difference, every interval and zero
chart::Axis differenceScale(const JobSummary& job, const PairArea& area) {
  std::vector<double> values = {0};
  for (const auto& pair : job.pairs) {
    values.insert(values.end(), pair.differences.begin(), pair.differences.end());
    values.push_back(pair.ci.lo);
    values.push_back(pair.ci.hi);
  }
  chart::Axis s = niceScale(values, 8);
  s.place(area.plot.left, area.plot.right);
  return s;
}

std::string pairPanel(const JobSummary& job, double oy, double label_width, double note_width, double width) {
  std::string out = panelStart(job);
  PairArea area;
  area.plot.left = 16 + label_width;
  area.plot.right = area.plot.left + kPairPlotWidth;
  area.plot.top = oy + kPairPanelTop;
  area.plot.bottom = area.plot.top + static_cast<double>(std::max<std::size_t>(job.pairs.size(), 1)) * kPairRow;
  area.label_width = label_width;
  area.note_width = note_width;
  out += chart::text(16, oy + 16, kPanelTitleFont, "start", chart::kTextColor,
                     chart::fitText("job " + job.job + ": makespan of the first-named minus the second, per seed",
                                    kPanelTitleFont, width - 32),
                     "panel-title", " font-weight=\"bold\"");
  if (job.pairs.empty()) {
    out += chart::text(area.plot.left, area.plot.top + kPairRow * 0.6, chart::kLabelFont, "start", kMutedColor,
                       "one policy: nothing to compare", "no-pairs");
    return out + "</g>\n";
  }
  const chart::Axis s = differenceScale(job, area);
  for (std::size_t i = 1; i < job.pairs.size(); i += 2) {
    out += "<rect " +
           chart::rectAttributes(area.plot.left, area.plot.top + static_cast<double>(i) * kPairRow, kPairPlotWidth,
                                 kPairRow) +
           " fill=\"" + std::string(chart::kBandColor) + "\"/>\n";
  }
  out += xAxis(s, area.plot.top, area.plot.bottom);
  out +=
      chart::frame(area.plot.left, area.plot.top, kPairPlotWidth, area.plot.bottom - area.plot.top, chart::kAxisColor);
  out +=
      chart::line(s.pixel(0), area.plot.top, s.pixel(0), area.plot.bottom, chart::kAxisColor, 1.5, " class=\"zero\"");
  out += chart::text(area.plot.left + kPairPlotWidth / 2, area.plot.bottom + 36, chart::kLabelFont, "middle",
                     chart::kTextColor, "difference of makespan [s]  (left of 0: the first-named policy is shorter)",
                     "x-label");
  for (std::size_t i = 0; i < job.pairs.size(); ++i) {
    out +=
        pairRow(job.pairs[i], area.plot.top + (static_cast<double>(i) + 0.5) * kPairRow, area, s, chart::lineColor(i));
  }
  out += "</g>\n";
  return out;
}

}  // namespace

std::string makespanSvg(const SweepSummary& summary) {
  if (summary.jobs.empty()) return emptyDocument("no episodes");
  // one panel size for all jobs: the widest tick labels and the most policies decide it
  double left = 0;
  std::size_t slots = 1;
  for (const auto& job : summary.jobs) {
    left = std::max(left, chart::widestLabel(niceScale(makespanValues(job), 6), chart::kTickFont));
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
  body += chart::text(width / 2, 26, chart::kTitleFont, "middle", chart::kTextColor, "Makespan per policy", "title",
                      " font-weight=\"bold\"");
  for (std::size_t i = 0; i < summary.jobs.size(); ++i) {
    const double ox = 16 + static_cast<double>(i % columns) * (panel_width + kPanelGap);
    const double oy = top + static_cast<double>(i / columns) * (panel_height + kPanelGap);
    body += boxPanel(summary.jobs[i], ox, oy, left, plot_width);
  }
  const double legend_y = top + static_cast<double>(rows_of_panels) * (panel_height + kPanelGap) - 8;
  return figure(body, width, legend_y,
                {{Glyph::kBox, "quartiles and median"},
                 {Glyph::kWhisker, "whiskers: 1.5 IQR"},
                 {Glyph::kOutlier, "outlier"},
                 {Glyph::kMean, "mean"},
                 {Glyph::kOptimum, "optimum at nominal durations"}});
}

std::string pairedSvg(const SweepSummary& summary) {
  if (summary.jobs.empty()) return emptyDocument("no episodes");
  double label_width = 90;
  double note_width = 0;
  for (const auto& job : summary.jobs) {
    for (const auto& pair : job.pairs) {
      label_width = std::max(label_width, std::min(chart::textWidth(pairLabel(pair), chart::kTickFont) + 12, 240.0));
      note_width = std::max(note_width, chart::textWidth(pairNote(pair), kSmallFont) + 14);
    }
  }
  const double width = 16 + label_width + kPairPlotWidth + note_width + 16;
  std::string body;
  body += chart::text(width / 2, 26, chart::kTitleFont, "middle", chart::kTextColor, "Paired differences of makespan",
                      "title", " font-weight=\"bold\"");
  double oy = 40;
  for (const auto& job : summary.jobs) {
    body += pairPanel(job, oy, label_width, note_width, width);
    const double rows = static_cast<double>(std::max<std::size_t>(job.pairs.size(), 1));
    oy += kPairPanelTop + rows * kPairRow + (job.pairs.empty() ? 0 : kPairAxisRoom) + 16;
  }
  return figure(body, width, oy,
                {{Glyph::kSeed, "one seed"},
                 {Glyph::kInterval, "bootstrap 95% CI of the mean"},
                 {Glyph::kTick, "mean"},
                 {Glyph::kZero, "no difference"}});
}

}  // namespace workcell::report
