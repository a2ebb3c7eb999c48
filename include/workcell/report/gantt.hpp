// Gantt charts of workcell episodes as standalone SVG documents.
#pragma once

#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace workcell::report {

/// How a bar that did not succeed ended; each is drawn differently.
enum class BarFailure {
  kFailed,    ///< the task failed by itself: hatched red, red outline
  kHalted,    ///< the tree halted it: faded, dashed grey outline
  kTimedOut,  ///< a time limit ran out: hatched purple, purple outline
};

/// One task executed by one worker, as drawn on a Gantt chart.
struct GanttBar {
  std::string worker;    ///< row the bar is drawn in
  std::string task;      ///< label inside the bar; also picks the bar colour
  double start = 0;      ///< seconds
  double end = 0;        ///< seconds
  bool failed = false;   ///< it did not succeed; `failure` says how
  BarFailure failure = BarFailure::kFailed;  ///< read only when failed
  /// The duration the task was planned with (seconds), drawn as a tick at start + estimate; NaN for none.
  double estimate = std::numeric_limits<double>::quiet_NaN();
};

/// What a mark on a worker's row stands for.
enum class MarkKind {
  kSlowdown,    ///< an amber strip along the top of the bar
  kStop,        ///< a dark strip along the top of the bar
  kZoneWait,    ///< a grey hatch over the part of the bar spent waiting for a zone
  kWorkerWait,  ///< a grey hatched strip under the row, before the bar: the task waited for its worker
};

/// One stretch of a task's story drawn on its worker's row.
struct GanttMark {
  MarkKind kind = MarkKind::kSlowdown;
  std::string worker;  ///< row
  std::string task;    ///< the bar it belongs to
  double start = 0;    ///< seconds
  double end = 0;      ///< seconds
  double speed = 1;    ///< lowest speed scale (slowdown, stop)
  std::string zone;    ///< zone waited for (zone waits)
};

/// One Gantt panel: one row per worker, bars, and the times where a group of parallel tasks began.
struct GanttPanel {
  std::string title;                 ///< shown above the panel, followed by " — makespan X s" when makespan > 0
  std::vector<std::string> workers;  ///< row order, top to bottom; workers only seen in bars are appended
  std::vector<GanttBar> bars;        ///< bars in any order
  std::vector<double> group_starts;  ///< seconds; drawn as dashed vertical lines
  double makespan = 0;               ///< seconds; drawn as a solid vertical marker when > 0
  std::vector<GanttMark> marks;      ///< slowdowns, stops and waits, in any order
};

/// "slowdown", "stop", "zone_wait" or "worker_wait" (the marks' data-mark attribute).
std::string_view toString(MarkKind kind);

/// Renders panels stacked one above the other on a common time axis (seconds); one panel for a single
/// episode. A legend at the top explains every kind of mark the panels use.
std::string ganttSvg(const std::vector<GanttPanel>& panels);

}  // namespace workcell::report
