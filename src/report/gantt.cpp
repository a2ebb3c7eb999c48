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
constexpr double kRowHeight = 26;
constexpr double kBarHeight = 18;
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
constexpr std::string_view kTextColor = "#1b1f24";
constexpr std::string_view kHatchId = "workcell-gantt-hatch";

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
    }
    for (const double g : panel.group_starts) {
      include(g);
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

void drawBar(std::string& out, const GanttBar& bar, double row_top, const TimeScale& scale) {
  const double x0 = scale.x(std::min(bar.start, bar.end));
  const double x1 = scale.x(std::max(bar.start, bar.end));
  // zero-length bars stay visible as a sliver
  const double width = std::max(x1 - x0, 1.0);
  const double y = row_top + (kRowHeight - kBarHeight) / 2;
  const std::uint32_t fill = taskColor(bar.task);
  const std::string geometry = "x=\"" + svg::num(x0) + "\" y=\"" + svg::num(y) + "\" width=\"" +
                               svg::num(width) + "\" height=\"" + svg::num(kBarHeight) + "\"";

  out += "<rect class=\"bar\" data-worker=\"" + svg::escape(bar.worker) + "\" data-task=\"" +
         svg::escape(bar.task) + "\" data-start=\"" + svg::exact(bar.start) + "\" data-end=\"" +
         svg::exact(bar.end) + "\"";
  if (bar.failed) {
    out += " data-failed=\"true\"";
  }
  out += " " + geometry + " rx=\"3\" fill=\"" + hexColor(fill) + "\"";
  if (bar.failed) {
    out += " stroke=\"" + std::string(kFailColor) + "\" stroke-width=\"2\"";
  } else {
    out += " stroke=\"" + hexColor(darken(fill, 0.65)) + "\" stroke-width=\"1\"";
  }
  out += "><title>" + svg::escape(bar.task) + " on " + svg::escape(bar.worker) + ": " +
         svg::num(bar.start) + "\xE2\x80\x93" + svg::num(bar.end) + " s" +
         (bar.failed ? " (failed)" : "") + "</title></rect>\n";

  if (bar.failed) {
    out += "<rect class=\"bar-hatch\" " + geometry + " rx=\"3\" fill=\"url(#" +
           std::string(kHatchId) + ")\" pointer-events=\"none\"/>\n";
  }

  // the label shrinks, then gets truncated, then disappears; the <title> always has the full text
  std::string label = bar.task;
  double font = kBarFont;
  const double room = width - 6;
  if (svg::textWidth(label, font) > room) {
    font = kSmallBarFont;
    label = svg::fitText(bar.task, font, room);
  }
  if (!label.empty()) {
    out += "<text class=\"bar-label\" x=\"" + svg::num(x0 + width / 2) + "\" y=\"" +
           svg::num(y + kBarHeight / 2 + font * 0.35) + "\" font-size=\"" + svg::num(font) +
           "\" text-anchor=\"middle\" fill=\"" + std::string(kTextColor) +
           "\" pointer-events=\"none\">" + svg::escape(label) + "</text>\n";
  }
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
    const double center = rows_top + (static_cast<double>(i) + 0.5) * kRowHeight;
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
  for (const auto& bar : panel.bars) {
    const double row_top = rows_top + static_cast<double>(row_of.at(bar.worker)) * kRowHeight;
    drawBar(out, bar, row_top, scale);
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

}  // namespace

std::string ganttSvg(const std::vector<GanttPanel>& panels) {
  std::vector<std::vector<std::string>> rows;
  rows.reserve(panels.size());
  double height = kMarginTop + kMarginBottom;
  for (const auto& panel : panels) {
    rows.push_back(rowOrder(panel));
    height += kTitleHeight + static_cast<double>(std::max<std::size_t>(rows.back().size(), 1)) * kRowHeight +
              kAxisHeight;
  }
  if (panels.empty()) {
    height += 30;
  } else {
    height += static_cast<double>(panels.size() - 1) * kPanelGap;
  }

  const double left = labelColumnWidth(rows);
  const TimeScale scale = makeScale(panels, left, kWidth - left - kMarginRight);

  std::string out = svg::documentStart(kWidth, height);
  out += "<defs>\n<pattern id=\"" + std::string(kHatchId) +
         "\" patternUnits=\"userSpaceOnUse\" width=\"6\" height=\"6\" patternTransform=\"rotate(45)\">"
         "<rect x=\"0\" y=\"0\" width=\"2\" height=\"6\" fill=\"" +
         std::string(kFailColor) + "\" fill-opacity=\"0.55\"/></pattern>\n</defs>\n";
  if (panels.empty()) {
    out += "<text x=\"" + svg::num(kWidth / 2) + "\" y=\"" + svg::num(kMarginTop + 18) +
           "\" font-size=\"" + svg::num(kTitleFont) + "\" text-anchor=\"middle\" fill=\"#555d69\">"
           "no episodes</text>\n";
  }
  double top = kMarginTop;
  for (std::size_t i = 0; i < panels.size(); ++i) {
    top += drawPanel(out, panels[i], rows[i], top, scale) + kPanelGap;
  }
  out += svg::documentEnd();
  return out;
}

}  // namespace workcell::report
