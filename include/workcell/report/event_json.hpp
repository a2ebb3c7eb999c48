// The episode's typed events as the lines of events.jsonl.
#pragma once

#include <ostream>
#include <string>

#include "workcell/exec/event.hpp"

namespace workcell::report {

/// One event as one JSON object: {"t":...,"type":"...", then the event's fields in a fixed order}.
std::string eventJson(const exec::Event& event);

/// Writes the log as events.jsonl: one line per event.
void writeEventsJsonl(const exec::EventLog& log, std::ostream& out);

}  // namespace workcell::report
