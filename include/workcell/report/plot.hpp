// Line plots of benchmark curves as standalone SVG documents.
#pragma once

#include <string>
#include <vector>

namespace workcell::report {

/// One curve of a line plot.
struct Series {
  std::string label;      ///< legend entry
  std::vector<double> x;  ///< x values; only the first min(x.size(), y.size()) points are used
  std::vector<double> y;  ///< y values
};

/// Titles and axis scaling of a line plot.
struct PlotOptions {
  std::string title;    ///< centred above the plot
  std::string x_label;  ///< below the x axis
  std::string y_label;  ///< left of the y axis, rotated
  bool log_y = false;   ///< decade ticks on y; points with y <= 0 are skipped
  bool log_x = false;   ///< decade ticks on x; points with x <= 0 are skipped
};

/// Renders a line plot with markers, axes, ticks, grid and a legend.
std::string linePlotSvg(const std::vector<Series>& series, const PlotOptions& options);

}  // namespace workcell::report
