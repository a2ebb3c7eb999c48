#include "workcell/report/gantt.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "workcell/report/chart.hpp"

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
constexpr double kLegendSwatch = 22;
constexpr double kAxisHeight = 44;
constexpr double kPanelGap = 18;
constexpr double kMinLabelColumn = 72;
constexpr double kMaxLabelColumn = 240;
constexpr double kWorkerFont = 12;
constexpr double kPanelTitleFont = 14;
constexpr double kBarFont = 11;
constexpr double kSmallBarFont = 9;
constexpr int kTargetTicks = 10;

// red is reserved for failures, which is why tasks take their fills from the soft palette
constexpr std::string_view kMutedColor = "#555d69";
constexpr std::string_view kFailColor = "#c62828";
constexpr std::string_view kTimeoutColor = "#6a1b9a";
constexpr std::string_view kHaltColor = kMutedColor;
constexpr std::string_view kSlowColor = "#e08a00";
constexpr std::string_view kStopColor = "#263238";
constexpr std::string_view kWaitColor = "#6b7480";
constexpr std::string_view kEstimateColor = "#1b1f24";
constexpr std::string_view kHatchId = "workcell-gantt-hatch";
constexpr std::string_view kTimeoutHatchId = "workcell-gantt-timeout-hatch";
constexpr std::string_view kWaitHatchId = "workcell-gantt-wait-hatch";

std::uint32_t taskColor(std::string_view task) {
  return chart::kSoftFills[chart::stableHash(task) % chart::kSoftFills.size()];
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

/// The time axis shared by all panels: seconds to pixels, from 0 (or the earliest time) to the latest.
chart::Axis makeScale(const std::vector<GanttPanel>& panels, double left, double width) {
  chart::Extent extent;
  extent.include(0);
  auto include = [&extent](double t) {
    if (std::isfinite(t)) {
      extent.include(t);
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
  chart::Axis scale = chart::linearAxis(extent.lo, extent.hi > extent.lo ? extent.hi : extent.lo + 1, kTargetTicks);
  // the width as given, not as the difference of two pixels, so that stacked panels line up exactly
  scale.from = left;
  scale.extent = width;
  return scale;
}

double labelColumnWidth(const std::vector<std::vector<std::string>>& rows) {
  double widest = 0;
  for (const auto& panel_rows : rows) {
    for (const auto& name : panel_rows) {
      widest = std::max(widest, chart::textWidth(name, kWorkerFont));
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
    title += "makespan " + chart::num(panel.makespan) + " s";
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

std::string hatchFill(std::string_view id) { return "url(#" + std::string(id) + ")"; }

/// Where a bar is on screen.
struct BarBox {
  double x0 = 0;
  double width = 0;
  double y = 0;
};

BarBox barBox(const GanttBar& bar, double row_top, const chart::Axis& scale) {
  const double x0 = scale.pixel(std::min(bar.start, bar.end));
  const double x1 = scale.pixel(std::max(bar.start, bar.end));
  // zero-length bars stay visible as a sliver
  return {x0, std::max(x1 - x0, 1.0), row_top + kBarTop};
}

// the bar itself, its outline telling how it ended; labels come later, above the marks
void drawBarBody(std::string& out, const GanttBar& bar, const BarBox& box) {
  const std::uint32_t fill = taskColor(bar.task);
  const std::string geometry = chart::rectAttributes(box.x0, box.y, box.width, kBarHeight);
  const std::string_view outcome = outcomeName(bar);

  out += "<rect class=\"bar\" data-worker=\"" + chart::escape(bar.worker) + "\" data-task=\"" +
         chart::escape(bar.task) + "\" data-start=\"" + chart::exact(bar.start) + "\" data-end=\"" +
         chart::exact(bar.end) + "\"";
  if (bar.failed) {
    out += " data-failed=\"true\"";
  }
  out += " data-outcome=\"" + std::string(outcome) + "\"";
  if (std::isfinite(bar.estimate)) {
    out += " data-estimate=\"" + chart::exact(bar.estimate) + "\"";
  }
  out += " " + geometry + " rx=\"3\" fill=\"" + chart::hexColor(fill) + "\"";
  if (!bar.failed) {
    out += " stroke=\"" + chart::hexColor(chart::darken(fill, 0.65)) + "\" stroke-width=\"1\"";
  } else if (bar.failure == BarFailure::kHalted) {
    out += " fill-opacity=\"0.45\" stroke=\"" + std::string(kHaltColor) +
           "\" stroke-width=\"1.5\" stroke-dasharray=\"4 2\"";
  } else {
    const std::string_view color = bar.failure == BarFailure::kTimedOut ? kTimeoutColor : kFailColor;
    out += " stroke=\"" + std::string(color) + "\" stroke-width=\"2\"";
  }
  out += "><title>" + chart::escape(bar.task) + " on " + chart::escape(bar.worker) + ": " + chart::num(bar.start) +
         "\xE2\x80\x93" + chart::num(bar.end) + " s" +
         (std::isfinite(bar.estimate) ? ", estimated " + chart::num(bar.estimate) + " s" : std::string()) +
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
void drawEstimate(std::string& out, const GanttBar& bar, const BarBox& box, const chart::Axis& scale) {
  if (!std::isfinite(bar.estimate)) {
    return;
  }
  const double at = bar.start + bar.estimate;
  const double x = scale.pixel(at);
  const double ruler = box.y + kBarHeight + kRulerGap;
  out += "<path class=\"estimate\" data-bar=\"" + chart::escape(bar.task) + "\" data-worker=\"" +
         chart::escape(bar.worker) + "\" data-at=\"" + chart::exact(at) + "\" d=\"M" + chart::num(box.x0) + " " +
         chart::num(ruler) + " H" + chart::num(x) + " V" + chart::num(box.y + kBarHeight * 0.35) +
         "\" fill=\"none\" stroke=\"" + std::string(kEstimateColor) +
         "\" stroke-width=\"1.5\" pointer-events=\"none\"><title>" + chart::escape(bar.task) + " estimated " +
         chart::num(bar.estimate) + " s, took " + chart::num(bar.end - bar.start) + " s</title></path>\n";
}

void drawBarLabel(std::string& out, const GanttBar& bar, const BarBox& box) {
  // the label shrinks, then gets truncated, then disappears; the <title> always has the full text
  std::string label = bar.task;
  double font = kBarFont;
  const double room = box.width - 6;
  if (chart::textWidth(label, font) > room) {
    font = kSmallBarFont;
    label = chart::fitText(bar.task, font, room);
  }
  if (!label.empty()) {
    // a light halo keeps the label readable over stripes and hatches
    out += "<text class=\"bar-label\" x=\"" + chart::num(box.x0 + box.width / 2) + "\" y=\"" +
           chart::num(box.y + kBarHeight / 2 + font * 0.35 + 1) + "\" font-size=\"" + chart::num(font) +
           "\" text-anchor=\"middle\" fill=\"" + std::string(chart::kTextColor) +
           "\" stroke=\"#ffffff\" stroke-opacity=\"0.6\" stroke-width=\"2.5\" paint-order=\"stroke\""
           " pointer-events=\"none\">" +
           chart::escape(label) + "</text>\n";
  }
}

std::string markTitle(const GanttMark& mark) {
  const std::string span = chart::num(mark.start) + "\xE2\x80\x93" + chart::num(mark.end) + " s";
  const std::string who = chart::escape(mark.task) + " on " + chart::escape(mark.worker);
  switch (mark.kind) {
    case MarkKind::kSlowdown:
      return "slowed down near a person, " + who + ": " + span + ", speed down to " + chart::num(mark.speed * 100, 0) +
             "%";
    case MarkKind::kStop:
      return "stopped by a person, " + who + ": " + span;
    case MarkKind::kZoneWait:
      return "waiting for zone '" + chart::escape(mark.zone) + "', " + who + ": " + span;
    case MarkKind::kWorkerWait:
      return who + " waiting for its worker: " + span;
  }
  return span;
}

void drawMark(std::string& out, const GanttMark& mark, double row_top, const chart::Axis& scale) {
  const double x0 = scale.pixel(std::min(mark.start, mark.end));
  const double width = std::max(scale.pixel(std::max(mark.start, mark.end)) - x0, 1.0);
  const double bar_y = row_top + kBarTop;
  std::string geometry;
  std::string paint;
  switch (mark.kind) {
    case MarkKind::kSlowdown:
      geometry = chart::rectAttributes(x0, row_top + kSpeedStripTop, width, kSpeedStrip);
      paint = "fill=\"" + std::string(kSlowColor) + "\"";
      break;
    case MarkKind::kStop:
      geometry = chart::rectAttributes(x0, row_top + kSpeedStripTop, width, kSpeedStrip);
      paint = "fill=\"" + std::string(kStopColor) + "\"";
      break;
    case MarkKind::kZoneWait:
      geometry = chart::rectAttributes(x0, bar_y, width, kBarHeight);
      paint = "fill=\"" + hatchFill(kWaitHatchId) + "\"";
      break;
    case MarkKind::kWorkerWait:
      geometry = chart::rectAttributes(x0, row_top + kWaitLaneTop, width, kWaitLaneHeight);
      paint =
          "fill=\"" + hatchFill(kWaitHatchId) + "\" stroke=\"" + std::string(kWaitColor) + "\" stroke-width=\"0.8\"";
      break;
  }
  const std::string kind(toString(mark.kind));
  out += "<rect class=\"mark " + kind + "\" data-mark=\"" + kind + "\" data-worker=\"" + chart::escape(mark.worker) +
         "\" data-bar=\"" + chart::escape(mark.task) + "\" data-from=\"" + chart::exact(mark.start) + "\" data-to=\"" +
         chart::exact(mark.end) + "\"";
  if (mark.kind == MarkKind::kSlowdown || mark.kind == MarkKind::kStop) {
    out += " data-speed=\"" + chart::exact(mark.speed) + "\"";
  }
  if (!mark.zone.empty()) {
    out += " data-zone=\"" + chart::escape(mark.zone) + "\"";
  }
  out += " " + geometry + " " + paint + "><title>" + markTitle(mark) + "</title></rect>\n";
}

/// Where a panel's rows are; their width is the time axis's, as it was given.
struct PanelBox {
  chart::Area rows;
  double width = 0;
};

// alternating row bands make long rows easy to follow; the worker's name left of its row, the time
// grid over all rows
void drawRows(std::string& out, const std::vector<std::string>& rows, const PanelBox& box, const chart::Axis& scale) {
  const auto row_count = std::max<std::size_t>(rows.size(), 1);
  for (std::size_t i = 0; i < row_count; ++i) {
    const double row_top = box.rows.top + static_cast<double>(i) * kRowHeight;
    out += "<rect class=\"row-band\" " + chart::rectAttributes(box.rows.left, row_top, box.width, kRowHeight) +
           " fill=\"" + std::string(i % 2 == 0 ? chart::kBandColor : "#ffffff") + "\"/>\n";
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const double center = box.rows.top + static_cast<double>(i) * kRowHeight + kBarTop + kBarHeight / 2;
    const std::string name = chart::fitText(rows[i], kWorkerFont, box.rows.left - 16);
    out += "<text class=\"worker-label\" data-worker=\"" + chart::escape(rows[i]) + "\" x=\"" +
           chart::num(box.rows.left - 8) + "\" y=\"" + chart::num(center + kWorkerFont * 0.35) + "\" font-size=\"" +
           chart::num(kWorkerFont) + "\" text-anchor=\"end\" fill=\"" + std::string(chart::kTextColor) + "\">" +
           chart::escape(name) + "</text>\n";
  }
  for (const double t : scale.major) {
    out += "<line class=\"grid\" x1=\"" + chart::num(scale.pixel(t)) + "\" y1=\"" + chart::num(box.rows.top) +
           "\" x2=\"" + chart::num(scale.pixel(t)) + "\" y2=\"" + chart::num(box.rows.bottom) + "\" stroke=\"" +
           std::string(chart::kGridColor) + "\" stroke-width=\"1\"/>\n";
  }
}

// bars, then the marks over them, then the estimates, then the labels on top of everything
void drawBars(std::string& out, const GanttPanel& panel, const std::vector<std::string>& rows, const PanelBox& box,
              const chart::Axis& scale) {
  std::unordered_map<std::string, std::size_t> row_of;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    row_of.emplace(rows[i], i);
  }
  auto rowTop = [&](const std::string& worker) {
    return box.rows.top + static_cast<double>(row_of.at(worker)) * kRowHeight;
  };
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
}

// a vertical line across all rows at x, rising a little above them, with a tooltip
std::string timeMarker(std::string_view attributes, double x, const PanelBox& box, std::string_view paint,
                       std::string_view title) {
  return "<line " + std::string(attributes) + " x1=\"" + chart::num(x) + "\" y1=\"" + chart::num(box.rows.top - 3) +
         "\" x2=\"" + chart::num(x) + "\" y2=\"" + chart::num(box.rows.bottom) + "\" " + std::string(paint) +
         "><title>" + std::string(title) + "</title></line>\n";
}

// where each group began, dashed, and the makespan, solid
void drawTimeMarkers(std::string& out, const GanttPanel& panel, const PanelBox& box, const chart::Axis& scale) {
  for (const double g : panel.group_starts) {
    if (std::isfinite(g)) {
      out +=
          timeMarker("class=\"group-start\" data-time=\"" + chart::exact(g) + "\"", scale.pixel(g), box,
                     "stroke=\"" + std::string(chart::kAxisColor) + "\" stroke-width=\"1.2\" stroke-dasharray=\"5 3\"",
                     "group starts at " + chart::num(g) + " s");
    }
  }
  if (panel.makespan > 0 && std::isfinite(panel.makespan)) {
    out += timeMarker("class=\"makespan\"", scale.pixel(panel.makespan), box,
                      "stroke=\"" + std::string(chart::kTextColor) + "\" stroke-width=\"1.5\"",
                      "makespan " + chart::num(panel.makespan) + " s");
  }
}

// the time axis under every panel, so that each one reads on its own
void drawTimeAxis(std::string& out, const PanelBox& box, const chart::Axis& scale) {
  out += "<g class=\"axis\">\n";
  out += chart::line(box.rows.left, box.rows.bottom, box.rows.right, box.rows.bottom, chart::kAxisColor, 1);
  for (const double t : scale.major) {
    const double x = scale.pixel(t);
    out += chart::line(x, box.rows.bottom, x, box.rows.bottom + 5, chart::kAxisColor, 1);
    out += chart::text(x, box.rows.bottom + 18, chart::kTickFont, "middle", chart::kTickTextColor, chart::num(t),
                       "tick-label");
  }
  out += chart::text(box.rows.left + box.width / 2, box.rows.bottom + 36, chart::kTickFont, "middle", kMutedColor,
                     "time [s]", "axis-label");
  out += "</g>\n";
}

/// Draws one panel starting at `top` and returns its height.
double drawPanel(std::string& out, const GanttPanel& panel, const std::vector<std::string>& rows, double top,
                 const chart::Axis& scale) {
  PanelBox box;
  box.rows.left = scale.from;
  box.width = scale.extent;
  box.rows.right = scale.from + scale.extent;
  box.rows.top = top + kTitleHeight;
  box.rows.bottom = box.rows.top + static_cast<double>(std::max<std::size_t>(rows.size(), 1)) * kRowHeight;

  out += "<g class=\"panel\" data-title=\"" + chart::escape(panel.title) + "\">\n";
  out += "<text class=\"panel-title\" x=\"" + chart::num(box.rows.left) + "\" y=\"" + chart::num(top + 18) +
         "\" font-size=\"" + chart::num(kPanelTitleFont) + "\" font-weight=\"bold\" fill=\"" +
         std::string(chart::kTextColor) + "\">" + chart::escape(panelTitle(panel)) + "</text>\n";
  drawRows(out, rows, box, scale);
  drawBars(out, panel, rows, box, scale);
  drawTimeMarkers(out, panel, box, scale);
  out += chart::frame(box.rows.left, box.rows.top, box.width, box.rows.bottom - box.rows.top, chart::kFrameColor);
  drawTimeAxis(out, box, scale);
  out += "</g>\n";
  return kTitleHeight + (box.rows.bottom - box.rows.top) + kAxisHeight;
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
  const std::string box = chart::rectAttributes(0, 0, kLegendSwatch, 12);
  const std::string strip = chart::rectAttributes(0, -2, kLegendSwatch, kSpeedStrip);
  // the speed strips sit just above their bar, as in the chart
  const std::string raised =
      "<rect " + chart::rectAttributes(0, 3, kLegendSwatch, 9) + " rx=\"2\" fill=\"#c5d3e0\" stroke=\"#6f8090\"/>";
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
                     "<rect " + chart::rectAttributes(0, 4, kLegendSwatch, kWaitLaneHeight) + " fill=\"" +
                         hatchFill(kWaitHatchId) + "\" stroke=\"" + std::string(kWaitColor) +
                         "\" stroke-width=\"0.8\"/>"});
  }
  if (groups) {
    items.push_back({"group_start", "group starts",
                     "<path d=\"M11 -2 V14\" stroke=\"" + std::string(chart::kAxisColor) +
                         "\" stroke-width=\"1.2\" stroke-dasharray=\"5 3\"/>"});
  }
  if (makespan) {
    items.push_back(
        {"makespan", "makespan",
         "<path d=\"M11 -2 V14\" stroke=\"" + std::string(chart::kTextColor) + "\" stroke-width=\"1.5\"/>"});
  }
  return items;
}

/// Where each legend item goes: left to right from `left`, wrapping before `right`.
std::vector<chart::LegendPlace> legendPlaces(const std::vector<LegendItem>& items, double left, double right) {
  std::vector<double> widths;
  for (const auto& item : items) {
    widths.push_back(kLegendSwatch + 6 + chart::textWidth(item.text, chart::kLegendFont) + 18);
  }
  return chart::flowLayout(widths, left, right);
}

double rowOffset(const chart::LegendPlace& place) { return static_cast<double>(place.row) * chart::kLegendRow; }

double legendHeight(const std::vector<chart::LegendPlace>& places) {
  return places.empty() ? 0 : rowOffset(places.back()) + chart::kLegendRow + 4;
}

void drawLegend(std::string& out, const std::vector<LegendItem>& items, const std::vector<chart::LegendPlace>& places,
                double top) {
  if (items.empty()) {
    return;
  }
  out += "<g class=\"legend\">\n";
  for (std::size_t i = 0; i < items.size(); ++i) {
    const double x = places[i].x;
    const double y = top + rowOffset(places[i]);
    out += "<g class=\"legend-item\" data-mark=\"" + items[i].mark + "\">";
    out += "<g transform=\"translate(" + chart::num(x) + " " + chart::num(y + 2) + ")\">" + items[i].swatch + "</g>";
    out += "<text x=\"" + chart::num(x + kLegendSwatch + 6) + "\" y=\"" + chart::num(y + 12) + "\" font-size=\"" +
           chart::num(chart::kLegendFont) + "\" fill=\"" + std::string(chart::kTickTextColor) + "\">" +
           chart::escape(items[i].text) + "</text></g>\n";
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
         chart::num(opacity) + "\"/></pattern>\n";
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
  const chart::Axis scale = makeScale(panels, left, kWidth - left - kMarginRight);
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

  std::string out = chart::documentStart(kWidth, height);
  out += "<defs>\n" + hatchPattern(kHatchId, kFailColor, 0.55, "") +
         hatchPattern(kTimeoutHatchId, kTimeoutColor, 0.55, "") +
         hatchPattern(kWaitHatchId, kWaitColor, 0.6, "#ffffff") + "</defs>\n";
  if (panels.empty()) {
    out += chart::text(kWidth / 2, kMarginTop + 18, kPanelTitleFont, "middle", kMutedColor, "no episodes");
  }
  drawLegend(out, legend, legend_places, kMarginTop);
  double top = kMarginTop + legendHeight(legend_places);
  for (std::size_t i = 0; i < panels.size(); ++i) {
    top += drawPanel(out, panels[i], rows[i], top, scale) + kPanelGap;
  }
  out += chart::documentEnd();
  return out;
}

}  // namespace workcell::report
