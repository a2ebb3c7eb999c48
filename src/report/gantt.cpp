#include "workcell/report/gantt.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "svg.hpp"

namespace workcell::report {
namespace {

// layout in pixels; the chart has a fixed width so that stacked panels and separate files line up
constexpr double kWidth = 1000;
constexpr double kMarginTop = 12;
constexpr double kMarginRight = 28;
constexpr double kMarginBottom = 8;
constexpr double kTitleHeight = 28;
// a row holds, top to bottom: the strip where slowdowns and stops are drawn (kept off the bar so that
// its colours never fight the bar's), the bar, the estimate's ruler, and the lane where a task's wait
// for its worker is drawn
constexpr double kRowHeight = 34;
constexpr double kSpeedStripTop = 1;
constexpr double kSpeedStrip = 4;
constexpr double kBarTop = 6;
constexpr double kBarHeight = 18;
constexpr double kRulerGap = 2;
constexpr double kWaitLaneTop = 28;
constexpr double kWaitLaneHeight = 5;
constexpr double kLegendRow = 20;
constexpr double kLegendFont = 11;
constexpr double kLegendSwatch = 22;
constexpr double kAxisHeight = 44;
constexpr double kPanelGap = 18;
constexpr double kMinLabelColumn = 72;
constexpr double kMaxLabelColumn = 240;
constexpr double kWorkerFont = 12;
constexpr double kTitleFont = 14;
constexpr double kBarFont = 11;
constexpr double kSmallBarFont = 9;
constexpr double kTickFont = 11;
constexpr int kTargetTicks = 10;

// soft, mutually distinct fills that keep dark label text readable; red is reserved for failures
constexpr std::array<std::uint32_t, 10> kPalette = {
    0x8ecae6, 0xffb703, 0x90be6d, 0xf4a261, 0xb8a1d9,
    0x5fb3a8, 0xf7a8b8, 0xd4a373, 0xc9e4a6, 0x9fb4c7,
};
constexpr std::string_view kFailColor = "#c62828";
constexpr std::string_view kTimeoutColor = "#6a1b9a";
constexpr std::string_view kHaltColor = "#555d69";
constexpr std::string_view kSlowColor = "#e08a00";
constexpr std::string_view kStopColor = "#263238";
constexpr std::string_view kWaitColor = "#6b7480";
constexpr std::string_view kEstimateColor = "#1b1f24";
constexpr std::string_view kTextColor = "#1b1f24";
constexpr std::string_view kHatchId = "workcell-gantt-hatch";
constexpr std::string_view kTimeoutHatchId = "workcell-gantt-timeout-hatch";
constexpr std::string_view kWaitHatchId = "workcell-gantt-wait-hatch";

std::string hexColor(std::uint32_t rgb) {
  constexpr std::string_view kDigits = "0123456789abcdef";
  std::string out = "#";
  for (int shift = 20; shift >= 0; shift -= 4) {
    out += kDigits[(rgb >> static_cast<unsigned>(shift)) & 0xFU];
  }
  return out;
}

std::uint32_t darken(std::uint32_t rgb, double factor) {
  std::uint32_t out = 0;
  for (unsigned shift : {16U, 8U, 0U}) {
    const auto channel = static_cast<double>((rgb >> shift) & 0xFFU);
    out |= static_cast<std::uint32_t>(std::lround(channel * factor)) << shift;
  }
  return out;
}

std::uint32_t taskColor(std::string_view task) {
  return kPalette[svg::stableHash(task) % kPalette.size()];
}

/// Row order of a panel: the given workers (duplicates dropped), then workers first seen in bars.
std::vector<std::string> rowOrder(const GanttPanel& panel) {
  std::vector<std::string> rows;
  auto add = [&rows](const std::string& name) {
    if (std::find(rows.begin(), rows.end(), name) == rows.end()) {
      rows.push_back(name);
    }
  };
  for (const auto& w : panel.workers) {
    add(w);
  }
  for (const auto& bar : panel.bars) {
    add(bar.worker);
  }
  return rows;
}

/// Maps seconds to pixels; shared by all panels.
struct TimeScale {
  double lo_ = 0;
  double hi_ = 1;
  double step_ = 1;
  double left_ = 0;
  double width_ = 1;

  [[nodiscard]] double x(double t) const { return left_ + (t - lo_) / (hi_ - lo_) * width_; }
};

TimeScale makeScale(const std::vector<GanttPanel>& panels, double left, double width) {
  double lo = 0;
  double hi = 0;
  auto include = [&lo, &hi](double t) {
    if (std::isfinite(t)) {
      lo = std::min(lo, t);
      hi = std::max(hi, t);
    }
  };
  for (const auto& panel : panels) {
    include(panel.makespan);
    for (const auto& bar : panel.bars) {
      include(bar.start);
      include(bar.end);
      // an estimate longer than the task took must still fit on the axis
      include(bar.start + bar.estimate);
    }
    for (const double g : panel.group_starts) {
      include(g);
    }
    for (const auto& mark : panel.marks) {
      include(mark.start);
      include(mark.end);
    }
  }
  if (hi <= lo) {
    hi = lo + 1;
  }
  TimeScale scale;
  scale.step_ = svg::niceStep(hi - lo, kTargetTicks);
  scale.lo_ = std::floor(lo / scale.step_ + 1e-9) * scale.step_;
  scale.hi_ = std::ceil(hi / scale.step_ - 1e-9) * scale.step_;
  if (scale.hi_ <= scale.lo_) {
    scale.hi_ = scale.lo_ + scale.step_;
  }
  scale.left_ = left;
  scale.width_ = width;
  return scale;
}

double labelColumnWidth(const std::vector<std::vector<std::string>>& rows) {
  double widest = 0;
  for (const auto& panel_rows : rows) {
    for (const auto& name : panel_rows) {
      widest = std::max(widest, svg::textWidth(name, kWorkerFont));
    }
  }
  return std::clamp(widest + 20, kMinLabelColumn, kMaxLabelColumn);
}

std::string panelTitle(const GanttPanel& panel) {
  std::string title = panel.title;
  if (panel.makespan > 0) {
    if (!title.empty()) {
      title += " \xE2\x80\x94 ";  // em dash
    }
    title += "makespan " + svg::num(panel.makespan) + " s";
  }
  return title;
}

std::string_view outcomeName(const GanttBar& bar) {
  if (!bar.failed) {
    return "succeeded";
  }
  switch (bar.failure) {
    case BarFailure::kFailed:
      return "failed";
    case BarFailure::kHalted:
      return "halted";
    case BarFailure::kTimedOut:
      return "timed_out";
  }
  return "failed";
}

// the outcome as a tooltip says it: " (timed out)"; nothing for a success
std::string outcomeText(const GanttBar& bar) {
  if (!bar.failed) {
    return "";
  }
  std::string name(outcomeName(bar));
  std::replace(name.begin(), name.end(), '_', ' ');
  return " (" + name + ")";
}

std::string rectAttributes(double x, double y, double width, double height) {
  return "x=\"" + svg::num(x) + "\" y=\"" + svg::num(y) + "\" width=\"" + svg::num(width) + "\" height=\"" +
         svg::num(height) + "\"";
}

std::string hatchFill(std::string_view id) { return "url(#" + std::string(id) + ")"; }

/// Where a bar is on screen.
struct BarBox {
  double x0 = 0;
  double width = 0;
  double y = 0;
};

BarBox barBox(const GanttBar& bar, double row_top, const TimeScale& scale) {
  const double x0 = scale.x(std::min(bar.start, bar.end));
  const double x1 = scale.x(std::max(bar.start, bar.end));
  // zero-length bars stay visible as a sliver
  return {x0, std::max(x1 - x0, 1.0), row_top + kBarTop};
}

// the bar itself, its outline telling how it ended; labels come later, above the marks
void drawBarBody(std::string& out, const GanttBar& bar, const BarBox& box) {
  const std::uint32_t fill = taskColor(bar.task);
  const std::string geometry = rectAttributes(box.x0, box.y, box.width, kBarHeight);
  const std::string_view outcome = outcomeName(bar);

  out += "<rect class=\"bar\" data-worker=\"" + svg::escape(bar.worker) + "\" data-task=\"" +
         svg::escape(bar.task) + "\" data-start=\"" + svg::exact(bar.start) + "\" data-end=\"" +
         svg::exact(bar.end) + "\"";
  if (bar.failed) {
    out += " data-failed=\"true\"";
  }
  out += " data-outcome=\"" + std::string(outcome) + "\"";
  if (std::isfinite(bar.estimate)) {
    out += " data-estimate=\"" + svg::exact(bar.estimate) + "\"";
  }
  out += " " + geometry + " rx=\"3\" fill=\"" + hexColor(fill) + "\"";
  if (!bar.failed) {
    out += " stroke=\"" + hexColor(darken(fill, 0.65)) + "\" stroke-width=\"1\"";
  } else if (bar.failure == BarFailure::kHalted) {
    out += " fill-opacity=\"0.45\" stroke=\"" + std::string(kHaltColor) +
           "\" stroke-width=\"1.5\" stroke-dasharray=\"4 2\"";
  } else {
    const std::string_view color = bar.failure == BarFailure::kTimedOut ? kTimeoutColor : kFailColor;
    out += " stroke=\"" + std::string(color) + "\" stroke-width=\"2\"";
  }
  out += "><title>" + svg::escape(bar.task) + " on " + svg::escape(bar.worker) + ": " + svg::num(bar.start) +
         "\xE2\x80\x93" + svg::num(bar.end) + " s" +
         (std::isfinite(bar.estimate) ? ", estimated " + svg::num(bar.estimate) + " s" : std::string()) +
         outcomeText(bar) + "</title></rect>\n";

  if (bar.failed && bar.failure != BarFailure::kHalted) {
    const std::string_view hatch = bar.failure == BarFailure::kTimedOut ? kTimeoutHatchId : kHatchId;
    out += "<rect class=\"bar-hatch\" data-outcome=\"" + std::string(outcome) + "\" " + geometry + " rx=\"3\" fill=\"" +
           hatchFill(hatch) + "\" pointer-events=\"none\"/>\n";
  }
}

// the estimate as a ruler under the bar from its start to start + estimate, ending in a tick up into
// the bar's lower half: a bar that overruns its tick took longer than planned, a ruler that outruns its
// bar less; the tick stays short so that it does not cut through the next bar's label
void drawEstimate(std::string& out, const GanttBar& bar, const BarBox& box, const TimeScale& scale) {
  if (!std::isfinite(bar.estimate)) {
    return;
  }
  const double at = bar.start + bar.estimate;
  const double x = scale.x(at);
  const double ruler = box.y + kBarHeight + kRulerGap;
  out += "<path class=\"estimate\" data-bar=\"" + svg::escape(bar.task) + "\" data-worker=\"" +
         svg::escape(bar.worker) + "\" data-at=\"" + svg::exact(at) + "\" d=\"M" + svg::num(box.x0) + " " +
         svg::num(ruler) + " H" + svg::num(x) + " V" + svg::num(box.y + kBarHeight * 0.35) +
         "\" fill=\"none\" stroke=\"" + std::string(kEstimateColor) +
         "\" stroke-width=\"1.5\" pointer-events=\"none\"><title>" + svg::escape(bar.task) + " estimated " +
         svg::num(bar.estimate) + " s, took " + svg::num(bar.end - bar.start) + " s</title></path>\n";
}

void drawBarLabel(std::string& out, const GanttBar& bar, const BarBox& box) {
  // the label shrinks, then gets truncated, then disappears; the <title> always has the full text
  std::string label = bar.task;
  double font = kBarFont;
  const double room = box.width - 6;
  if (svg::textWidth(label, font) > room) {
    font = kSmallBarFont;
    label = svg::fitText(bar.task, font, room);
  }
  if (!label.empty()) {
    // a light halo keeps the label readable over stripes and hatches
    out += "<text class=\"bar-label\" x=\"" + svg::num(box.x0 + box.width / 2) + "\" y=\"" +
           svg::num(box.y + kBarHeight / 2 + font * 0.35 + 1) + "\" font-size=\"" + svg::num(font) +
           "\" text-anchor=\"middle\" fill=\"" + std::string(kTextColor) +
           "\" stroke=\"#ffffff\" stroke-opacity=\"0.6\" stroke-width=\"2.5\" paint-order=\"stroke\""
           " pointer-events=\"none\">" +
           svg::escape(label) + "</text>\n";
  }
}

std::string markTitle(const GanttMark& mark) {
  const std::string span = svg::num(mark.start) + "\xE2\x80\x93" + svg::num(mark.end) + " s";
  const std::string who = svg::escape(mark.task) + " on " + svg::escape(mark.worker);
  switch (mark.kind) {
    case MarkKind::kSlowdown:
      return "slowed down near a person, " + who + ": " + span + ", speed down to " + svg::num(mark.speed * 100, 0) +
             "%";
    case MarkKind::kStop:
      return "stopped by a person, " + who + ": " + span;
    case MarkKind::kZoneWait:
      return "waiting for zone '" + svg::escape(mark.zone) + "', " + who + ": " + span;
    case MarkKind::kWorkerWait:
      return who + " waiting for its worker: " + span;
  }
  return span;
}

void drawMark(std::string& out, const GanttMark& mark, double row_top, const TimeScale& scale) {
  const double x0 = scale.x(std::min(mark.start, mark.end));
  const double width = std::max(scale.x(std::max(mark.start, mark.end)) - x0, 1.0);
  const double bar_y = row_top + kBarTop;
  std::string geometry;
  std::string paint;
  switch (mark.kind) {
    case MarkKind::kSlowdown:
      geometry = rectAttributes(x0, row_top + kSpeedStripTop, width, kSpeedStrip);
      paint = "fill=\"" + std::string(kSlowColor) + "\"";
      break;
    case MarkKind::kStop:
      geometry = rectAttributes(x0, row_top + kSpeedStripTop, width, kSpeedStrip);
      paint = "fill=\"" + std::string(kStopColor) + "\"";
      break;
    case MarkKind::kZoneWait:
      geometry = rectAttributes(x0, bar_y, width, kBarHeight);
      paint = "fill=\"" + hatchFill(kWaitHatchId) + "\"";
      break;
    case MarkKind::kWorkerWait:
      geometry = rectAttributes(x0, row_top + kWaitLaneTop, width, kWaitLaneHeight);
      paint =
          "fill=\"" + hatchFill(kWaitHatchId) + "\" stroke=\"" + std::string(kWaitColor) + "\" stroke-width=\"0.8\"";
      break;
  }
  const std::string kind(toString(mark.kind));
  out += "<rect class=\"mark " + kind + "\" data-mark=\"" + kind + "\" data-worker=\"" + svg::escape(mark.worker) +
         "\" data-bar=\"" + svg::escape(mark.task) + "\" data-from=\"" + svg::exact(mark.start) + "\" data-to=\"" +
         svg::exact(mark.end) + "\"";
  if (mark.kind == MarkKind::kSlowdown || mark.kind == MarkKind::kStop) {
    out += " data-speed=\"" + svg::exact(mark.speed) + "\"";
  }
  if (!mark.zone.empty()) {
    out += " data-zone=\"" + svg::escape(mark.zone) + "\"";
  }
  out += " " + geometry + " " + paint + "><title>" + markTitle(mark) + "</title></rect>\n";
}

/// Draws one panel starting at `top` and returns its height.
double drawPanel(std::string& out, const GanttPanel& panel, const std::vector<std::string>& rows,
                 double top, const TimeScale& scale) {
  const double left = scale.left_;
  const double right = scale.left_ + scale.width_;
  const double rows_top = top + kTitleHeight;
  const auto row_count = std::max<std::size_t>(rows.size(), 1);
  const double rows_bottom = rows_top + static_cast<double>(row_count) * kRowHeight;
  const std::vector<double> tick_values = svg::ticks(scale.lo_, scale.hi_, scale.step_);

  out += "<g class=\"panel\" data-title=\"" + svg::escape(panel.title) + "\">\n";
  out += "<text class=\"panel-title\" x=\"" + svg::num(left) + "\" y=\"" + svg::num(top + 18) +
         "\" font-size=\"" + svg::num(kTitleFont) + "\" font-weight=\"bold\" fill=\"" +
         std::string(kTextColor) + "\">" + svg::escape(panelTitle(panel)) + "</text>\n";

  // alternating row bands make long rows easy to follow
  for (std::size_t i = 0; i < row_count; ++i) {
    const double row_top = rows_top + static_cast<double>(i) * kRowHeight;
    out += "<rect class=\"row-band\" x=\"" + svg::num(left) + "\" y=\"" + svg::num(row_top) +
           "\" width=\"" + svg::num(scale.width_) + "\" height=\"" + svg::num(kRowHeight) +
           "\" fill=\"" + (i % 2 == 0 ? "#f4f6f8" : "#ffffff") + "\"/>\n";
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double center = rows_top + static_cast<double>(i) * kRowHeight + kBarTop + kBarHeight / 2;
    const std::string name = svg::fitText(rows[i], kWorkerFont, left - 16);
    out += "<text class=\"worker-label\" data-worker=\"" + svg::escape(rows[i]) + "\" x=\"" +
           svg::num(left - 8) + "\" y=\"" + svg::num(center + kWorkerFont * 0.35) +
           "\" font-size=\"" + svg::num(kWorkerFont) + "\" text-anchor=\"end\" fill=\"" +
           std::string(kTextColor) + "\">" + svg::escape(name) + "</text>\n";
  }
  for (const double t : tick_values) {
    out += "<line class=\"grid\" x1=\"" + svg::num(scale.x(t)) + "\" y1=\"" + svg::num(rows_top) +
           "\" x2=\"" + svg::num(scale.x(t)) + "\" y2=\"" + svg::num(rows_bottom) +
           "\" stroke=\"#dde1e6\" stroke-width=\"1\"/>\n";
  }

  std::unordered_map<std::string, std::size_t> row_of;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    row_of.emplace(rows[i], i);
  }
  auto rowTop = [&](const std::string& worker) {
    return rows_top + static_cast<double>(row_of.at(worker)) * kRowHeight;
  };
  // bars, then the marks over them, then the estimates, then the labels on top of everything
  std::vector<BarBox> boxes;
  boxes.reserve(panel.bars.size());
  for (const auto& bar : panel.bars) {
    boxes.push_back(barBox(bar, rowTop(bar.worker), scale));
    drawBarBody(out, bar, boxes.back());
  }
  for (const auto& mark : panel.marks) {
    if (row_of.count(mark.worker) != 0) {
      drawMark(out, mark, rowTop(mark.worker), scale);
    }
  }
  for (std::size_t i = 0; i < panel.bars.size(); ++i) {
    drawEstimate(out, panel.bars[i], boxes[i], scale);
  }
  for (std::size_t i = 0; i < panel.bars.size(); ++i) {
    drawBarLabel(out, panel.bars[i], boxes[i]);
  }

  for (const double g : panel.group_starts) {
    if (!std::isfinite(g)) {
      continue;
    }
    out += "<line class=\"group-start\" data-time=\"" + svg::exact(g) + "\" x1=\"" +
           svg::num(scale.x(g)) + "\" y1=\"" + svg::num(rows_top - 3) + "\" x2=\"" +
           svg::num(scale.x(g)) + "\" y2=\"" + svg::num(rows_bottom) +
           "\" stroke=\"#4a5260\" stroke-width=\"1.2\" stroke-dasharray=\"5 3\"><title>group starts at " +
           svg::num(g) + " s</title></line>\n";
  }
  if (panel.makespan > 0 && std::isfinite(panel.makespan)) {
    const double x = scale.x(panel.makespan);
    out += "<line class=\"makespan\" x1=\"" + svg::num(x) + "\" y1=\"" + svg::num(rows_top - 3) +
           "\" x2=\"" + svg::num(x) + "\" y2=\"" + svg::num(rows_bottom) +
           "\" stroke=\"" + std::string(kTextColor) + "\" stroke-width=\"1.5\"><title>makespan " +
           svg::num(panel.makespan) + " s</title></line>\n";
  }

  out += "<rect class=\"frame\" x=\"" + svg::num(left) + "\" y=\"" + svg::num(rows_top) +
         "\" width=\"" + svg::num(scale.width_) + "\" height=\"" + svg::num(rows_bottom - rows_top) +
         "\" fill=\"none\" stroke=\"#9aa3ae\" stroke-width=\"1\"/>\n";

  // time axis under every panel so each one reads on its own
  out += "<g class=\"axis\">\n";
  out += "<line x1=\"" + svg::num(left) + "\" y1=\"" + svg::num(rows_bottom) + "\" x2=\"" +
         svg::num(right) + "\" y2=\"" + svg::num(rows_bottom) +
         "\" stroke=\"#4a5260\" stroke-width=\"1\"/>\n";
  for (const double t : tick_values) {
    const double x = scale.x(t);
    out += "<line x1=\"" + svg::num(x) + "\" y1=\"" + svg::num(rows_bottom) + "\" x2=\"" +
           svg::num(x) + "\" y2=\"" + svg::num(rows_bottom + 5) +
           "\" stroke=\"#4a5260\" stroke-width=\"1\"/>\n";
    out += "<text class=\"tick-label\" x=\"" + svg::num(x) + "\" y=\"" + svg::num(rows_bottom + 18) +
           "\" font-size=\"" + svg::num(kTickFont) + "\" text-anchor=\"middle\" fill=\"#333a44\">" +
           svg::num(t) + "</text>\n";
  }
  out += "<text class=\"axis-label\" x=\"" + svg::num(left + scale.width_ / 2) + "\" y=\"" +
         svg::num(rows_bottom + 36) + "\" font-size=\"" + svg::num(kTickFont) +
         "\" text-anchor=\"middle\" fill=\"#555d69\">time [s]</text>\n";
  out += "</g>\n</g>\n";
  return kTitleHeight + (rows_bottom - rows_top) + kAxisHeight;
}

/// One entry of the legend: what it is called in data-mark, what it says, how its swatch is drawn.
struct LegendItem {
  std::string mark;
  std::string text;
  std::string swatch;  // SVG drawn in a kLegendSwatch x 12 box at the origin
};

// only what the panels use, in the order a reader meets it: the bar, how it went, then what is around it
std::vector<LegendItem> legendItems(const std::vector<GanttPanel>& panels) {
  bool bars = false, estimate = false, failed = false, halted = false, timed_out = false, groups = false,
       makespan = false;
  std::array<bool, 4> marks{};
  for (const auto& panel : panels) {
    groups = groups || !panel.group_starts.empty();
    makespan = makespan || panel.makespan > 0;
    for (const auto& bar : panel.bars) {
      bars = true;
      estimate = estimate || std::isfinite(bar.estimate);
      failed = failed || (bar.failed && bar.failure == BarFailure::kFailed);
      halted = halted || (bar.failed && bar.failure == BarFailure::kHalted);
      timed_out = timed_out || (bar.failed && bar.failure == BarFailure::kTimedOut);
    }
    for (const auto& mark : panel.marks) {
      marks[static_cast<std::size_t>(mark.kind)] = true;
    }
  }
  const std::string box = rectAttributes(0, 0, kLegendSwatch, 12);
  const std::string strip = rectAttributes(0, -2, kLegendSwatch, kSpeedStrip);
  // the speed strips sit just above their bar, as in the chart
  const std::string raised =
      "<rect " + rectAttributes(0, 3, kLegendSwatch, 9) + " rx=\"2\" fill=\"#c5d3e0\" stroke=\"#6f8090\"/>";
  const std::string plain = "<rect " + box + " rx=\"2\" fill=\"#c5d3e0\" stroke=\"#6f8090\"/>";
  std::vector<LegendItem> items;
  if (bars) {
    items.push_back({"task", "task, as it ran", plain});
  }
  if (estimate) {
    items.push_back({"estimate", "estimated duration",
                     plain + "<path d=\"M0 14 H16 V4\" fill=\"none\" stroke=\"" + std::string(kEstimateColor) +
                         "\" stroke-width=\"1.5\"/>"});
  }
  if (failed) {
    items.push_back({"failed", "failed",
                     "<rect " + box + " rx=\"2\" fill=\"#c5d3e0\" stroke=\"" + std::string(kFailColor) +
                         "\" stroke-width=\"2\"/><rect " + box + " fill=\"" + hatchFill(kHatchId) + "\"/>"});
  }
  if (halted) {
    items.push_back({"halted", "halted",
                     "<rect " + box + " rx=\"2\" fill=\"#c5d3e0\" fill-opacity=\"0.45\" stroke=\"" +
                         std::string(kHaltColor) + "\" stroke-width=\"1.5\" stroke-dasharray=\"4 2\"/>"});
  }
  if (timed_out) {
    items.push_back({"timed_out", "timed out",
                     "<rect " + box + " rx=\"2\" fill=\"#c5d3e0\" stroke=\"" + std::string(kTimeoutColor) +
                         "\" stroke-width=\"2\"/><rect " + box + " fill=\"" + hatchFill(kTimeoutHatchId) + "\"/>"});
  }
  if (marks[static_cast<std::size_t>(MarkKind::kSlowdown)]) {
    items.push_back({"slowdown", "slowed near a person",
                     raised + "<rect " + strip + " fill=\"" + std::string(kSlowColor) + "\"/>"});
  }
  if (marks[static_cast<std::size_t>(MarkKind::kStop)]) {
    items.push_back(
        {"stop", "stopped by a person", raised + "<rect " + strip + " fill=\"" + std::string(kStopColor) + "\"/>"});
  }
  if (marks[static_cast<std::size_t>(MarkKind::kZoneWait)]) {
    items.push_back(
        {"zone_wait", "waiting for a zone", plain + "<rect " + box + " fill=\"" + hatchFill(kWaitHatchId) + "\"/>"});
  }
  if (marks[static_cast<std::size_t>(MarkKind::kWorkerWait)]) {
    items.push_back({"worker_wait", "waiting for its worker",
                     "<rect " + rectAttributes(0, 4, kLegendSwatch, kWaitLaneHeight) + " fill=\"" +
                         hatchFill(kWaitHatchId) + "\" stroke=\"" + std::string(kWaitColor) +
                         "\" stroke-width=\"0.8\"/>"});
  }
  if (groups) {
    items.push_back({"group_start", "group starts",
                     "<path d=\"M11 -2 V14\" stroke=\"#4a5260\" stroke-width=\"1.2\" stroke-dasharray=\"5 3\"/>"});
  }
  if (makespan) {
    items.push_back({"makespan", "makespan",
                     "<path d=\"M11 -2 V14\" stroke=\"" + std::string(kTextColor) + "\" stroke-width=\"1.5\"/>"});
  }
  return items;
}

/// Where each legend item goes: left to right from `left`, wrapping before `right`.
std::vector<std::pair<double, double>> legendPlaces(const std::vector<LegendItem>& items, double left, double right) {
  std::vector<std::pair<double, double>> places;
  double x = left;
  double line = 0;
  for (const auto& item : items) {
    const double width = kLegendSwatch + 6 + svg::textWidth(item.text, kLegendFont) + 18;
    if (x > left && x + width > right) {
      x = left;
      line += 1;
    }
    places.emplace_back(x, line * kLegendRow);
    x += width;
  }
  return places;
}

double legendHeight(const std::vector<std::pair<double, double>>& places) {
  return places.empty() ? 0 : places.back().second + kLegendRow + 4;
}

void drawLegend(std::string& out, const std::vector<LegendItem>& items,
                const std::vector<std::pair<double, double>>& places, double top) {
  if (items.empty()) {
    return;
  }
  out += "<g class=\"legend\">\n";
  for (std::size_t i = 0; i < items.size(); ++i) {
    const auto [x, dy] = places[i];
    const double y = top + dy;
    out += "<g class=\"legend-item\" data-mark=\"" + items[i].mark + "\">";
    out += "<g transform=\"translate(" + svg::num(x) + " " + svg::num(y + 2) + ")\">" + items[i].swatch + "</g>";
    out += "<text x=\"" + svg::num(x + kLegendSwatch + 6) + "\" y=\"" + svg::num(y + 12) + "\" font-size=\"" +
           svg::num(kLegendFont) + "\" fill=\"#333a44\">" + svg::escape(items[i].text) + "</text></g>\n";
  }
  out += "</g>\n";
}

std::string hatchPattern(std::string_view id, std::string_view color, double opacity, std::string_view background) {
  std::string out = "<pattern id=\"" + std::string(id) +
                    "\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\" patternTransform=\"rotate(45)\">";
  if (!background.empty()) {
    out += "<rect x=\"0\" y=\"0\" width=\"6\" height=\"6\" fill=\"" + std::string(background) +
           "\" fill-opacity=\"0.55\"/>";
  }
  out += "<rect x=\"0\" y=\"0\" width=\"2\" height=\"6\" fill=\"" + std::string(color) + "\" fill-opacity=\"" +
         svg::num(opacity) + "\"/></pattern>\n";
  return out;
}

}  // namespace

std::string_view toString(MarkKind kind) {
  switch (kind) {
    case MarkKind::kSlowdown:
      return "slowdown";
    case MarkKind::kStop:
      return "stop";
    case MarkKind::kZoneWait:
      return "zone_wait";
    case MarkKind::kWorkerWait:
      return "worker_wait";
  }
  return "slowdown";
}

std::string ganttSvg(const std::vector<GanttPanel>& panels) {
  std::vector<std::vector<std::string>> rows;
  rows.reserve(panels.size());
  for (const auto& panel : panels) {
    rows.push_back(rowOrder(panel));
  }
  const double left = labelColumnWidth(rows);
  const TimeScale scale = makeScale(panels, left, kWidth - left - kMarginRight);
  const std::vector<LegendItem> legend = legendItems(panels);
  const auto legend_places = legendPlaces(legend, left, kWidth - kMarginRight);

  double height = kMarginTop + kMarginBottom + legendHeight(legend_places);
  for (const auto& panel_rows : rows) {
    height +=
        kTitleHeight + static_cast<double>(std::max<std::size_t>(panel_rows.size(), 1)) * kRowHeight + kAxisHeight;
  }
  if (panels.empty()) {
    height += 30;
  } else {
    height += static_cast<double>(panels.size() - 1) * kPanelGap;
  }

  std::string out = svg::documentStart(kWidth, height);
  out += "<defs>\n" + hatchPattern(kHatchId, kFailColor, 0.55, "") +
         hatchPattern(kTimeoutHatchId, kTimeoutColor, 0.55, "") +
         hatchPattern(kWaitHatchId, kWaitColor, 0.6, "#ffffff") + "</defs>\n";
  if (panels.empty()) {
    out += "<text x=\"" + svg::num(kWidth / 2) + "\" y=\"" + svg::num(kMarginTop + 18) +
           "\" font-size=\"" + svg::num(kTitleFont) + "\" text-anchor=\"middle\" fill=\"#555d69\">"
           "no episodes</text>\n";
  }
  drawLegend(out, legend, legend_places, kMarginTop);
  double top = kMarginTop + legendHeight(legend_places);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    top += drawPanel(out, panels[i], rows[i], top, scale) + kPanelGap;
  }
  out += svg::documentEnd();
  return out;
}

}  // namespace workcell::report
