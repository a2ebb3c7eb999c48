#include "workcell/report/run_report.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <string>

#include "workcell/episode/run.hpp"

namespace workcell::report {
namespace {

episode::RunResult runPaper(const std::string& policy, double time_limit = 0) {
  static const job::Job job = job::loadJob(WORKCELL_JOBS_DIR "/paper-table2");
  episode::RunSpec spec;
  spec.job = &job;
  spec.executor = "nominal";
  spec.policy = policy;
  spec.time_limit = time_limit;
  return episode::run(spec);
}

// Tests that a real episode's panel carries each task's estimate and the waits for a busy worker.
TEST(GanttPanelFromResult, CarriesEstimatesAndWorkerWaits) {
  const auto r = runPaper("wait");
  ASSERT_TRUE(r.success) << r.failure();
  const GanttPanel panel = ganttPanel(r, "wait");
  ASSERT_EQ(panel.bars.size(), r.tasks.size());
  for (std::size_t i = 0; i < r.tasks.size(); ++i) {
    EXPECT_DOUBLE_EQ(panel.bars[i].estimate, r.tasks[i].estimated) << r.tasks[i].task;
    EXPECT_FALSE(panel.bars[i].failed);
  }
  int waits = 0;
  for (const auto& m : panel.marks) {
    ASSERT_EQ(m.kind, MarkKind::kWorkerWait);  // the nominal executor neither slows down nor shares zones
    ++waits;
    for (const auto& bar : panel.bars) {
      if (bar.task == m.task) {
        EXPECT_EQ(bar.worker, m.worker);
        EXPECT_DOUBLE_EQ(bar.start, m.end);
      }
    }
  }
  EXPECT_GE(waits, 1);

  // and the chart draws each of them, listed in the legend
  tinyxml2::XMLDocument doc;
  const std::string svg = ganttSvg({panel});
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_NE(svg.find("data-mark=\"worker_wait\" data-worker"), std::string::npos);
  EXPECT_NE(svg.find("class=\"legend-item\" data-mark=\"worker_wait\""), std::string::npos);
  EXPECT_NE(svg.find("class=\"legend-item\" data-mark=\"estimate\""), std::string::npos);
}

// Tests that tasks cut off by the time limit are drawn as timed out, not as plain failures.
TEST(GanttPanelFromResult, TimeLimitGivesTimedOutBars) {
  const auto r = runPaper("remaining", 12);
  ASSERT_FALSE(r.success);
  const GanttPanel panel = ganttPanel(r, "limit");
  int timed_out = 0;
  for (const auto& bar : panel.bars) {
    if (bar.failed) {
      EXPECT_EQ(bar.failure, BarFailure::kTimedOut) << bar.task;
      ++timed_out;
    }
  }
  EXPECT_GT(timed_out, 0);
  EXPECT_NE(ganttSvg({panel}).find("data-outcome=\"timed_out\""), std::string::npos);
}

}  // namespace
}  // namespace workcell::report
