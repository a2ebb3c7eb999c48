// Gantt charts of workcell episodes as standalone SVG documents.
#pragma once

#include <string>
#include <vector>

namespace workcell::report {

/// One task executed by one worker, as drawn on a Gantt chart.
struct GanttBar {
  std::string worker;    ///< row the bar is drawn in
  std::string task;      ///< label inside the bar; also picks the bar colour
  double start = 0;      ///< seconds
  double end = 0;        ///< seconds
  bool failed = false;   ///< drawn hatched with a red outline
};

/// One Gantt panel: one row per worker, bars, and the times where a group of parallel tasks began.
struct GanttPanel {
  std::string title;                 ///< shown above the panel, followed by " — makespan X s" when makespan > 0
  std::vector<std::string> workers;  ///< row order, top to bottom; workers only seen in bars are appended
  std::vector<GanttBar> bars;        ///< bars in any order
  std::vector<double> group_starts;  ///< seconds; drawn as dashed vertical lines
  double makespan = 0;               ///< seconds; drawn as a solid vertical marker when > 0
};

/// Renders panels stacked one above the other on a common time axis (seconds); one panel for a single episode.
std::string ganttSvg(const std::vector<GanttPanel>& panels);

}  // namespace workcell::report
