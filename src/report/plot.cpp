#include "workcell/report/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "workcell/report/chart.hpp"

namespace workcell::report {
namespace {

// layout in pixels
constexpr double kPlotWidth = 600;
constexpr double kPlotHeight = 380;
constexpr double kInset = 10;  // keeps markers off the frame
constexpr double kLegendFont = 12;
constexpr double kLegendSample = 28;
constexpr double kMarkerRadius = 3.5;
constexpr int kTargetTicksX = 8;
constexpr int kTargetTicksY = 6;

// dash patterns cycle at a different period from the colours so that series sharing a colour still differ
constexpr std::array<std::string_view, 5> kDashes = {"", "7 3", "2 3", "9 3 2 3", "4 4"};
constexpr std::string_view kMinorGridColor = "#f0f2f4";

/// An axis over the values it can show: decades on a log axis, else nice steps.
chart::Axis makeAxis(const std::vector<double>& values, bool log, int target_ticks) {
  chart::Axis probe;
  probe.log = log;
  chart::Extent extent;
  for (const double v : values) {
    if (probe.accepts(v)) {
      extent.include(v);
    }
  }
  if (log) {
    return extent.empty() ? chart::decadeAxis(1, 10) : chart::decadeAxis(extent.lo, extent.hi);
  }
  double lo = extent.empty() ? 0 : extent.lo;
  double hi = extent.empty() ? 1 : extent.hi;
  if (hi - lo <= 0) {
    const double pad = lo != 0 ? std::abs(lo) * 0.1 : 1.0;
    lo -= pad;
    hi += pad;
  }
  return chart::linearAxis(lo, hi, target_ticks);
}

std::string dashAttribute(std::size_t index) {
  const std::string_view dash = kDashes[index % kDashes.size()];
  return dash.empty() ? std::string() : " stroke-dasharray=\"" + std::string(dash) + "\"";
}

/// Where everything goes: the plot area, the legend beside it and the document around both.
struct Layout {
  chart::Axis x;
  chart::Axis y;
  chart::Area plot;  ///< inside the frame
  double legend_width = 0;
  double width = 0;
  double height = 0;
};

// axes over every point of every series, margins that grow with the text around the plot area
Layout layout(const std::vector<Series>& series, const PlotOptions& options) {
  std::vector<double> xs;
  std::vector<double> ys;
  for (const auto& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    xs.insert(xs.end(), s.x.begin(), s.x.begin() + static_cast<std::ptrdiff_t>(n));
    ys.insert(ys.end(), s.y.begin(), s.y.begin() + static_cast<std::ptrdiff_t>(n));
  }
  Layout l;
  l.x = makeAxis(xs, options.log_x, kTargetTicksX);
  l.y = makeAxis(ys, options.log_y, kTargetTicksY);

  l.plot.left = 12 + (options.y_label.empty() ? 0 : 24) + chart::widestLabel(l.y, chart::kTickFont) + 10;
  l.plot.top = options.title.empty() ? 16 : 44;
  const double bottom_margin = 30 + (options.x_label.empty() ? 0 : 22) + 8;
  for (const auto& s : series) {
    l.legend_width = std::max(l.legend_width, chart::textWidth(s.label, kLegendFont));
  }
  l.legend_width = series.empty() ? 0 : l.legend_width + kLegendSample + 28;
  l.plot.right = l.plot.left + kPlotWidth;
  l.plot.bottom = l.plot.top + kPlotHeight;
  l.width = l.plot.right + (series.empty() ? 16 : 16 + l.legend_width + 12);
  l.height = std::max(l.plot.bottom + bottom_margin,
                      l.plot.top + 12 + static_cast<double>(series.size()) * chart::kLegendRow + 12);

  l.x.place(l.plot.left + kInset, l.plot.right - kInset);
  l.y.place(l.plot.bottom - kInset, l.plot.top + kInset);
  return l;
}

// vertical grid lines at x values, then horizontal ones at y values, in one colour
void drawGridLines(std::string& out, const Layout& l, const std::vector<double>& xs, const std::vector<double>& ys,
                   std::string_view color) {
  const std::string stroke = "\" stroke=\"" + std::string(color) + "\"/>\n";
  for (const double v : xs) {
    const std::string px = chart::num(l.x.pixel(v));
    out += "<line x1=\"" + px + "\" y1=\"" + chart::num(l.plot.top) + "\" x2=\"" + px + "\" y2=\"" +
           chart::num(l.plot.bottom) + stroke;
  }
  for (const double v : ys) {
    const std::string py = chart::num(l.y.pixel(v));
    out += "<line x1=\"" + chart::num(l.plot.left) + "\" y1=\"" + py + "\" x2=\"" + chart::num(l.plot.right) +
           "\" y2=\"" + py + stroke;
  }
}

// the grid (minor lines under major ones) and the frame; drawn first so that curves draw over them
void drawGrid(std::string& out, const Layout& l) {
  out += "<g class=\"grid\" stroke-width=\"1\">\n";
  drawGridLines(out, l, l.x.minor, l.y.minor, kMinorGridColor);
  drawGridLines(out, l, l.x.major, l.y.major, chart::kGridColor);
  out += "</g>\n";
  out += chart::frame(l.plot.left, l.plot.top, kPlotWidth, kPlotHeight, chart::kAxisColor);
}

std::string tickLabel(const chart::Axis& axis, double v, double x, double y, std::string_view anchor) {
  return "<text class=\"tick-label\" data-value=\"" + chart::exact(v) + "\" x=\"" + chart::num(x) + "\" y=\"" +
         chart::num(y) + "\" font-size=\"" + chart::num(chart::kTickFont) + "\" text-anchor=\"" + std::string(anchor) +
         "\" stroke=\"none\" fill=\"" + std::string(chart::kTickTextColor) + "\">" + axis.label(v) + "</text>\n";
}

// ticks outside the frame, long for majors and short for log minors, and the major ticks' labels
void drawTicks(std::string& out, const Layout& l) {
  const std::string group = "\" stroke=\"" + std::string(chart::kAxisColor) + "\" stroke-width=\"1\">\n";
  out += "<g class=\"x-axis" + group;
  for (const double v : l.x.minor) {
    const std::string px = chart::num(l.x.pixel(v));
    out += "<line class=\"minor-tick\" x1=\"" + px + "\" y1=\"" + chart::num(l.plot.bottom) + "\" x2=\"" + px +
           "\" y2=\"" + chart::num(l.plot.bottom + 3) + "\"/>\n";
  }
  for (const double v : l.x.major) {
    const double px = l.x.pixel(v);
    out += "<line x1=\"" + chart::num(px) + "\" y1=\"" + chart::num(l.plot.bottom) + "\" x2=\"" + chart::num(px) +
           "\" y2=\"" + chart::num(l.plot.bottom + 6) + "\"/>\n";
    out += tickLabel(l.x, v, px, l.plot.bottom + 19, "middle");
  }
  out += "</g>\n";
  out += "<g class=\"y-axis" + group;
  for (const double v : l.y.minor) {
    const std::string py = chart::num(l.y.pixel(v));
    out += "<line class=\"minor-tick\" x1=\"" + chart::num(l.plot.left - 3) + "\" y1=\"" + py + "\" x2=\"" +
           chart::num(l.plot.left) + "\" y2=\"" + py + "\"/>\n";
  }
  for (const double v : l.y.major) {
    const double py = l.y.pixel(v);
    out += "<line x1=\"" + chart::num(l.plot.left - 6) + "\" y1=\"" + chart::num(py) + "\" x2=\"" +
           chart::num(l.plot.left) + "\" y2=\"" + chart::num(py) + "\"/>\n";
    out += tickLabel(l.y, v, l.plot.left - 9, py + chart::kTickFont * 0.35, "end");
  }
  out += "</g>\n";
}

// the title, centred above the plot area
void drawTitle(std::string& out, const Layout& l, const PlotOptions& options) {
  if (!options.title.empty()) {
    out += "<text class=\"title\" x=\"" + chart::num(l.plot.left + kPlotWidth / 2) + "\" y=\"28\" font-size=\"" +
           chart::num(chart::kTitleFont) + "\" font-weight=\"bold\" text-anchor=\"middle\" fill=\"" +
           std::string(chart::kTextColor) + "\">" + chart::escape(options.title) + "</text>\n";
  }
}

// the axis labels, below and left of the plot area
void drawAxisLabels(std::string& out, const Layout& l, const PlotOptions& options) {
  if (!options.x_label.empty()) {
    out += chart::text(l.plot.left + kPlotWidth / 2, l.plot.bottom + 44, chart::kLabelFont, "middle", chart::kTextColor,
                       options.x_label, "x-label");
  }
  if (!options.y_label.empty()) {
    out += chart::yLabel(20, l.plot.top + kPlotHeight / 2, options.y_label);
  }
}

// one curve: a polyline through the points both axes can show, and a marker at each
void drawSeries(std::string& out, const Layout& l, const Series& s, std::size_t index) {
  const std::string color = chart::lineColor(index);
  const std::size_t n = std::min(s.x.size(), s.y.size());
  std::vector<double> kept_x;
  std::vector<double> kept_y;
  for (std::size_t j = 0; j < n; ++j) {
    // points a log axis cannot show are dropped, the line joins their neighbours
    if (l.x.accepts(s.x[j]) && l.y.accepts(s.y[j])) {
      kept_x.push_back(s.x[j]);
      kept_y.push_back(s.y[j]);
    }
  }
  std::string points;
  for (std::size_t j = 0; j < kept_x.size(); ++j) {
    if (!points.empty()) {
      points += ' ';
    }
    points += chart::num(l.x.pixel(kept_x[j])) + "," + chart::num(l.y.pixel(kept_y[j]));
  }
  const std::string label = chart::escape(s.label);
  out += "<g class=\"series\" data-label=\"" + label + "\">\n";
  out += "<polyline data-label=\"" + label + "\" data-x=\"" + chart::joined(kept_x) + "\" data-y=\"" +
         chart::joined(kept_y) + "\" points=\"" + points + "\" fill=\"none\" stroke=\"" + color +
         "\" stroke-width=\"2\"" + dashAttribute(index) + " stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
  for (std::size_t j = 0; j < kept_x.size(); ++j) {
    const std::string x = chart::exact(kept_x[j]);
    const std::string y = chart::exact(kept_y[j]);
    out += "<circle data-x=\"" + x + "\" data-y=\"" + y + "\" cx=\"" + chart::num(l.x.pixel(kept_x[j])) + "\" cy=\"" +
           chart::num(l.y.pixel(kept_y[j])) + "\" r=\"" + chart::num(kMarkerRadius) + "\" fill=\"" + color +
           "\" stroke=\"#ffffff\" stroke-width=\"1\"><title>" + label + ": (" + x + ", " + y + ")</title></circle>\n";
  }
  out += "</g>\n";
}

// the legend in a box right of the plot area, so it never hides data
void drawLegend(std::string& out, const Layout& l, const std::vector<Series>& series) {
  if (series.empty()) {
    return;
  }
  const double lx = l.plot.right + 16;
  const double ly = l.plot.top;
  out += "<g class=\"legend\">\n";
  out += "<rect " +
         chart::rectAttributes(lx, ly, l.legend_width, static_cast<double>(series.size()) * chart::kLegendRow + 12) +
         " fill=\"#ffffff\" stroke=\"" + std::string(chart::kFrameColor) + "\" stroke-width=\"1\"/>\n";
  for (std::size_t i = 0; i < series.size(); ++i) {
    const std::string color = chart::lineColor(i);
    const double cy = ly + 6 + (static_cast<double>(i) + 0.5) * chart::kLegendRow;
    const double sx = lx + 10;
    out += chart::line(sx, cy, sx + kLegendSample, cy, color, 2, dashAttribute(i));
    out += "<circle cx=\"" + chart::num(sx + kLegendSample / 2) + "\" cy=\"" + chart::num(cy) + "\" r=\"" +
           chart::num(kMarkerRadius) + "\" fill=\"" + color + "\" stroke=\"#ffffff\" stroke-width=\"1\"/>\n";
    out += chart::text(sx + kLegendSample + 8, cy + kLegendFont * 0.35, kLegendFont, "start", chart::kTextColor,
                       series[i].label, "legend-label");
  }
  out += "</g>\n";
}

}  // namespace

std::string linePlotSvg(const std::vector<Series>& series, const PlotOptions& options) {
  const Layout l = layout(series, options);
  std::string out = chart::documentStart(l.width, l.height);
  drawTitle(out, l, options);
  drawGrid(out, l);
  drawTicks(out, l);
  drawAxisLabels(out, l, options);
  for (std::size_t i = 0; i < series.size(); ++i) {
    drawSeries(out, l, series[i], i);
  }
  drawLegend(out, l, series);
  out += chart::documentEnd();
  return out;
}

}  // namespace workcell::report
