#pragma once

#include <ostream>
#include <string>
#include <vector>

#include "workcell/episode/run.hpp"
#include "workcell/report/gantt.hpp"
#include "workcell/report/output_folder.hpp"

namespace workcell::report {

/// summary.json of one episode: its settings, status and failures, tasks, workers, groups, solves and
/// what the executor measured, with schema_version and workcell_version.
std::string summaryJson(const episode::RunResult& result);
/// events.jsonl: one JSON object per line, in time order.
std::string eventsJsonl(const episode::RunResult& result);
/// The Gantt panel of one episode: a row per worker in job order, a bar per task with its estimate and
/// outcome, and the slowdowns, stops and waits of episode::taskIntervals as marks.
GanttPanel ganttPanel(const episode::RunResult& result, const std::string& title);
/// Writes events.jsonl, summary.json and gantt.svg into the output folder (not yet committed).
void writeRunOutputs(const episode::RunResult& result, const OutputFolder& out);
/// The table `workcell run` prints: status, makespan, who did what and when, solves, parts.
void printRun(std::ostream& out, const episode::RunResult& result);

/// compare.csv: one row per episode with its policy, status, makespan, solves and idle time per worker.
std::string compareCsv(const std::vector<episode::RunResult>& results);
/// The table `workcell compare` prints.
void printCompare(std::ostream& out, const std::vector<episode::RunResult>& results);
/// Writes compare.csv, a stacked gantt.svg and summary-POLICY.json per episode.
void writeCompareOutputs(const std::vector<episode::RunResult>& results, const OutputFolder& out);

}  // namespace workcell::report
