#include "workcell/report/plot.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "svg.hpp"

namespace workcell::report {
namespace {

// layout in pixels
constexpr double kPlotWidth = 600;
constexpr double kPlotHeight = 380;
constexpr double kInset = 10;  // keeps markers off the frame
constexpr double kTitleFont = 15;
constexpr double kLabelFont = 12;
constexpr double kTickFont = 11;
constexpr double kLegendFont = 12;
constexpr double kLegendRow = 20;
constexpr double kLegendSample = 28;
constexpr double kMarkerRadius = 3.5;
constexpr int kTargetTicksX = 8;
constexpr int kTargetTicksY = 6;

// strong, distinguishable line colours; dash patterns cycle at a different period so that
// series sharing a colour still differ
constexpr std::array<std::string_view, 8> kColors = {
    "#1f6fb4", "#e8731a", "#2b9a3e", "#c9302c", "#7b52ab", "#8a5a44", "#d6549e", "#5f6b78",
};
constexpr std::array<std::string_view, 5> kDashes = {"", "7 3", "2 3", "9 3 2 3", "4 4"};
constexpr std::string_view kTextColor = "#1b1f24";
constexpr std::string_view kAxisColor = "#4a5260";

/// One axis: data range, ticks and the mapping to pixels.
struct Axis {
  bool log_ = false;
  double lo_ = 0;  ///< data units, or log10 units on a log axis
  double hi_ = 1;
  double pixel_from_ = 0;  ///< pixel of lo_
  double pixel_to_ = 1;    ///< pixel of hi_
  int decimals_ = 0;       ///< tick label precision of a linear axis
  std::vector<double> major_;  ///< data units
  std::vector<double> minor_;  ///< data units

  [[nodiscard]] bool accepts(double v) const { return std::isfinite(v) && (!log_ || v > 0); }

  [[nodiscard]] double pixel(double v) const {
    const double u = log_ ? std::log10(v) : v;
    return pixel_from_ + (u - lo_) / (hi_ - lo_) * (pixel_to_ - pixel_from_);
  }

  [[nodiscard]] std::string label(double v) const {
    if (!log_) {
      return svg::num(v, decimals_);
    }
    const auto k = static_cast<int>(std::lround(std::log10(v)));
    if (k < -4 || k > 6) {
      return "1e" + std::to_string(k);
    }
    return svg::num(v, std::max(0, -k));
  }
};

Axis makeAxis(const std::vector<double>& values, bool log, int target_ticks) {
  Axis axis;
  axis.log_ = log;
  double lo = INFINITY;
  double hi = -INFINITY;
  for (const double v : values) {
    if (axis.accepts(v)) {
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  }

  if (log) {
    if (!(lo <= hi)) {
      lo = 1;
      hi = 10;
    }
    // whole decades; the epsilon keeps exact powers of ten from growing an extra decade
    const double klo = std::floor(std::log10(lo) + 1e-12);
    double khi = std::ceil(std::log10(hi) - 1e-12);
    if (khi <= klo) {
      khi = klo + 1;
    }
    axis.lo_ = klo;
    axis.hi_ = khi;
    const auto first = static_cast<int>(klo);
    const auto last = static_cast<int>(khi);
    // thin out labelled decades on very wide ranges
    const int every = std::max(1, (last - first + 7) / 8);
    for (int k = first; k <= last; ++k) {
      const double decade = std::pow(10.0, k);
      if ((k - first) % every == 0) {
        axis.major_.push_back(decade);
      } else {
        axis.minor_.push_back(decade);
      }
      if (k < last && every == 1) {
        for (int m = 2; m <= 9; ++m) {
          axis.minor_.push_back(m * decade);
        }
      }
    }
    return axis;
  }

  if (!(lo <= hi)) {
    lo = 0;
    hi = 1;
  }
  if (hi - lo <= 0) {
    const double pad = lo != 0 ? std::abs(lo) * 0.1 : 1.0;
    lo -= pad;
    hi += pad;
  }
  const double step = svg::niceStep(hi - lo, target_ticks);
  axis.lo_ = std::floor(lo / step + 1e-9) * step;
  axis.hi_ = std::ceil(hi / step - 1e-9) * step;
  axis.major_ = svg::ticks(axis.lo_, axis.hi_, step);
  axis.decimals_ = std::clamp(static_cast<int>(-std::floor(std::log10(step) + 1e-9)), 0, 10);
  return axis;
}

double widestLabel(const Axis& axis, double font) {
  double widest = 0;
  for (const double v : axis.major_) {
    widest = std::max(widest, svg::textWidth(axis.label(v), font));
  }
  return widest;
}

std::string joined(const std::vector<double>& values) {
  std::string out;
  for (const double v : values) {
    if (!out.empty()) {
      out += ' ';
    }
    out += svg::exact(v);
  }
  return out;
}

std::string dashAttribute(std::size_t index) {
  const std::string_view dash = kDashes[index % kDashes.size()];
  return dash.empty() ? std::string() : " stroke-dasharray=\"" + std::string(dash) + "\"";
}

}  // namespace

std::string linePlotSvg(const std::vector<Series>& series, const PlotOptions& options) {
  std::vector<double> xs;
  std::vector<double> ys;
  for (const auto& s : series) {
    const std::size_t n = std::min(s.x.size(), s.y.size());
    xs.insert(xs.end(), s.x.begin(), s.x.begin() + static_cast<std::ptrdiff_t>(n));
    ys.insert(ys.end(), s.y.begin(), s.y.begin() + static_cast<std::ptrdiff_t>(n));
  }
  Axis x_axis = makeAxis(xs, options.log_x, kTargetTicksX);
  Axis y_axis = makeAxis(ys, options.log_y, kTargetTicksY);

  // margins grow with the text around the plot area
  const double left = 12 + (options.y_label.empty() ? 0 : 24) + widestLabel(y_axis, kTickFont) + 10;
  const double top = options.title.empty() ? 16 : 44;
  const double bottom_margin = 30 + (options.x_label.empty() ? 0 : 22) + 8;
  double legend_width = 0;
  for (const auto& s : series) {
    legend_width = std::max(legend_width, svg::textWidth(s.label, kLegendFont));
  }
  legend_width = series.empty() ? 0 : legend_width + kLegendSample + 28;
  const double right = left + kPlotWidth;
  const double bottom = top + kPlotHeight;
  const double width = right + (series.empty() ? 16 : 16 + legend_width + 12);
  const double height = std::max(bottom + bottom_margin,
                                 top + 12 + static_cast<double>(series.size()) * kLegendRow + 12);

  x_axis.pixel_from_ = left + kInset;
  x_axis.pixel_to_ = right - kInset;
  y_axis.pixel_from_ = bottom - kInset;
  y_axis.pixel_to_ = top + kInset;

  std::string out = svg::documentStart(width, height);
  if (!options.title.empty()) {
    out += "<text class=\"title\" x=\"" + svg::num(left + kPlotWidth / 2) + "\" y=\"28\" font-size=\"" +
           svg::num(kTitleFont) + "\" font-weight=\"bold\" text-anchor=\"middle\" fill=\"" +
           std::string(kTextColor) + "\">" + svg::escape(options.title) + "</text>\n";
  }

  // grid first so that curves draw over it
  out += "<g class=\"grid\" stroke-width=\"1\">\n";
  for (const double v : x_axis.minor_) {
    const std::string px = svg::num(x_axis.pixel(v));
    out += "<line x1=\"" + px + "\" y1=\"" + svg::num(top) + "\" x2=\"" + px + "\" y2=\"" +
           svg::num(bottom) + "\" stroke=\"#f0f2f4\"/>\n";
  }
  for (const double v : y_axis.minor_) {
    const std::string py = svg::num(y_axis.pixel(v));
    out += "<line x1=\"" + svg::num(left) + "\" y1=\"" + py + "\" x2=\"" + svg::num(right) +
           "\" y2=\"" + py + "\" stroke=\"#f0f2f4\"/>\n";
  }
  for (const double v : x_axis.major_) {
    const std::string px = svg::num(x_axis.pixel(v));
    out += "<line x1=\"" + px + "\" y1=\"" + svg::num(top) + "\" x2=\"" + px + "\" y2=\"" +
           svg::num(bottom) + "\" stroke=\"#dde1e6\"/>\n";
  }
  for (const double v : y_axis.major_) {
    const std::string py = svg::num(y_axis.pixel(v));
    out += "<line x1=\"" + svg::num(left) + "\" y1=\"" + py + "\" x2=\"" + svg::num(right) +
           "\" y2=\"" + py + "\" stroke=\"#dde1e6\"/>\n";
  }
  out += "</g>\n";

  out += "<rect class=\"frame\" x=\"" + svg::num(left) + "\" y=\"" + svg::num(top) + "\" width=\"" +
         svg::num(kPlotWidth) + "\" height=\"" + svg::num(kPlotHeight) + "\" fill=\"none\" stroke=\"" +
         std::string(kAxisColor) + "\" stroke-width=\"1\"/>\n";

  // ticks outside the frame: long for majors, short for log minors
  out += "<g class=\"x-axis\" stroke=\"" + std::string(kAxisColor) + "\" stroke-width=\"1\">\n";
  for (const double v : x_axis.minor_) {
    const std::string px = svg::num(x_axis.pixel(v));
    out += "<line class=\"minor-tick\" x1=\"" + px + "\" y1=\"" + svg::num(bottom) + "\" x2=\"" + px +
           "\" y2=\"" + svg::num(bottom + 3) + "\"/>\n";
  }
  for (const double v : x_axis.major_) {
    const double px = x_axis.pixel(v);
    out += "<line x1=\"" + svg::num(px) + "\" y1=\"" + svg::num(bottom) + "\" x2=\"" + svg::num(px) +
           "\" y2=\"" + svg::num(bottom + 6) + "\"/>\n";
    out += "<text class=\"tick-label\" data-value=\"" + svg::exact(v) + "\" x=\"" + svg::num(px) +
           "\" y=\"" + svg::num(bottom + 19) + "\" font-size=\"" + svg::num(kTickFont) +
           "\" text-anchor=\"middle\" stroke=\"none\" fill=\"#333a44\">" + x_axis.label(v) + "</text>\n";
  }
  out += "</g>\n";
  out += "<g class=\"y-axis\" stroke=\"" + std::string(kAxisColor) + "\" stroke-width=\"1\">\n";
  for (const double v : y_axis.minor_) {
    const std::string py = svg::num(y_axis.pixel(v));
    out += "<line class=\"minor-tick\" x1=\"" + svg::num(left - 3) + "\" y1=\"" + py + "\" x2=\"" +
           svg::num(left) + "\" y2=\"" + py + "\"/>\n";
  }
  for (const double v : y_axis.major_) {
    const double py = y_axis.pixel(v);
    out += "<line x1=\"" + svg::num(left - 6) + "\" y1=\"" + svg::num(py) + "\" x2=\"" +
           svg::num(left) + "\" y2=\"" + svg::num(py) + "\"/>\n";
    out += "<text class=\"tick-label\" data-value=\"" + svg::exact(v) + "\" x=\"" +
           svg::num(left - 9) + "\" y=\"" + svg::num(py + kTickFont * 0.35) + "\" font-size=\"" +
           svg::num(kTickFont) + "\" text-anchor=\"end\" stroke=\"none\" fill=\"#333a44\">" +
           y_axis.label(v) + "</text>\n";
  }
  out += "</g>\n";

  if (!options.x_label.empty()) {
    out += "<text class=\"x-label\" x=\"" + svg::num(left + kPlotWidth / 2) + "\" y=\"" +
           svg::num(bottom + 44) + "\" font-size=\"" + svg::num(kLabelFont) +
           "\" text-anchor=\"middle\" fill=\"" + std::string(kTextColor) + "\">" +
           svg::escape(options.x_label) + "</text>\n";
  }
  if (!options.y_label.empty()) {
    const std::string cx = svg::num(20);
    const std::string cy = svg::num(top + kPlotHeight / 2);
    out += "<text class=\"y-label\" x=\"" + cx + "\" y=\"" + cy + "\" transform=\"rotate(-90 " + cx +
           " " + cy + ")\" font-size=\"" + svg::num(kLabelFont) + "\" text-anchor=\"middle\" fill=\"" +
           std::string(kTextColor) + "\">" + svg::escape(options.y_label) + "</text>\n";
  }

  for (std::size_t i = 0; i < series.size(); ++i) {
    const Series& s = series[i];
    const std::string color(kColors[i % kColors.size()]);
    const std::size_t n = std::min(s.x.size(), s.y.size());
    std::vector<double> kept_x;
    std::vector<double> kept_y;
    for (std::size_t j = 0; j < n; ++j) {
      // points a log axis cannot show are dropped, the line joins their neighbours
      if (x_axis.accepts(s.x[j]) && y_axis.accepts(s.y[j])) {
        kept_x.push_back(s.x[j]);
        kept_y.push_back(s.y[j]);
      }
    }
    std::string points;
    for (std::size_t j = 0; j < kept_x.size(); ++j) {
      if (!points.empty()) {
        points += ' ';
      }
      points += svg::num(x_axis.pixel(kept_x[j])) + "," + svg::num(y_axis.pixel(kept_y[j]));
    }
    const std::string label = svg::escape(s.label);
    out += "<g class=\"series\" data-label=\"" + label + "\">\n";
    out += "<polyline data-label=\"" + label + "\" data-x=\"" + joined(kept_x) + "\" data-y=\"" +
           joined(kept_y) + "\" points=\"" + points + "\" fill=\"none\" stroke=\"" + color +
           "\" stroke-width=\"2\"" + dashAttribute(i) +
           " stroke-linejoin=\"round\" stroke-linecap=\"round\"/>\n";
    for (std::size_t j = 0; j < kept_x.size(); ++j) {
      out += "<circle data-x=\"" + svg::exact(kept_x[j]) + "\" data-y=\"" + svg::exact(kept_y[j]) +
             "\" cx=\"" + svg::num(x_axis.pixel(kept_x[j])) + "\" cy=\"" +
             svg::num(y_axis.pixel(kept_y[j])) + "\" r=\"" + svg::num(kMarkerRadius) + "\" fill=\"" +
             color + "\" stroke=\"#ffffff\" stroke-width=\"1\"><title>" + label + ": (" +
             svg::exact(kept_x[j]) + ", " + svg::exact(kept_y[j]) + ")</title></circle>\n";
    }
    out += "</g>\n";
  }

  // legend outside the plot area so it never hides data
  if (!series.empty()) {
    const double lx = right + 16;
    const double ly = top;
    out += "<g class=\"legend\">\n";
    out += "<rect x=\"" + svg::num(lx) + "\" y=\"" + svg::num(ly) + "\" width=\"" +
           svg::num(legend_width) + "\" height=\"" +
           svg::num(static_cast<double>(series.size()) * kLegendRow + 12) +
           "\" fill=\"#ffffff\" stroke=\"#9aa3ae\" stroke-width=\"1\"/>\n";
    for (std::size_t i = 0; i < series.size(); ++i) {
      const std::string color(kColors[i % kColors.size()]);
      const double cy = ly + 6 + (static_cast<double>(i) + 0.5) * kLegendRow;
      const double sx = lx + 10;
      out += "<line x1=\"" + svg::num(sx) + "\" y1=\"" + svg::num(cy) + "\" x2=\"" +
             svg::num(sx + kLegendSample) + "\" y2=\"" + svg::num(cy) + "\" stroke=\"" + color +
             "\" stroke-width=\"2\"" + dashAttribute(i) + "/>\n";
      out += "<circle cx=\"" + svg::num(sx + kLegendSample / 2) + "\" cy=\"" + svg::num(cy) + "\" r=\"" +
             svg::num(kMarkerRadius) + "\" fill=\"" + color + "\" stroke=\"#ffffff\" stroke-width=\"1\"/>\n";
      out += "<text class=\"legend-label\" x=\"" + svg::num(sx + kLegendSample + 8) + "\" y=\"" +
             svg::num(cy + kLegendFont * 0.35) + "\" font-size=\"" + svg::num(kLegendFont) + "\" fill=\"" +
             std::string(kTextColor) + "\">" + svg::escape(series[i].label) + "</text>\n";
    }
    out += "</g>\n";
  }
  out += svg::documentEnd();
  return out;
}

}  // namespace workcell::report
