#include "workcell/episode/event_log.hpp"

namespace workcell::episode {

EventLog::Event& EventLog::add(double t, std::string_view type) {
  Event e;
  e["t"] = t;
  e["type"] = type;
  events_.push_back(std::move(e));
  return events_.back();
}

void EventLog::write(std::ostream& out) const {
  for (const auto& e : events_) out << e.dump() << '\n';
}

}  // namespace workcell::episode
