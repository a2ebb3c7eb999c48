// The episode's events as events.jsonl writes them, parsed back: tests check the written format.
#pragma once

#include <vector>

#include <nlohmann/json.hpp>

#include "workcell/exec/event.hpp"
#include "workcell/report/event_json.hpp"

namespace workcell::test {

inline std::vector<nlohmann::ordered_json> parsedEvents(const exec::EventLog& log) {
  std::vector<nlohmann::ordered_json> out;
  out.reserve(log.size());
  for (const auto& e : log) out.push_back(nlohmann::ordered_json::parse(report::eventJson(e)));
  return out;
}

}  // namespace workcell::test
