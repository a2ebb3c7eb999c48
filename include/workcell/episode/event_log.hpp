#pragma once

#include <nlohmann/json.hpp>

#include <ostream>
#include <string>
#include <vector>

namespace workcell::episode {

/// The events of one episode in time order; written as events.jsonl, one JSON object per line.
class EventLog {
 public:
  using Event = nlohmann::ordered_json;
  /// Starts an event of a type at simulation time t; add fields to the returned object.
  Event& add(double t, std::string_view type);
  const std::vector<Event>& events() const { return events_; }
  /// Writes one line per event.
  void write(std::ostream& out) const;

 private:
  std::vector<Event> events_;
};

}  // namespace workcell::episode
