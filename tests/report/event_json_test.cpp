#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "workcell/report/event_json.hpp"
#include "workcell/report/json_writer.hpp"

namespace workcell::report {
namespace {

// Tests that text written by the JSON writer parses back to the values written, escapes and numbers
// included.
TEST(JsonWriterTest, WrittenValuesParseBack) {
  JsonWriter w;
  w.beginObject();
  w.key("text");
  w.value(std::string("say \"hi\"\n\tto a\\b \x01"));
  w.key("count");
  w.value(3);
  w.key("ratio");
  w.value(0.1);
  w.key("whole");
  w.value(13.0);
  w.key("flag");
  w.value(true);
  w.key("names");
  w.value(std::vector<std::string>{"a", "b"});
  w.key("nested");
  w.raw(R"({"k":[1,2]})");
  w.endObject();
  const auto o = nlohmann::json::parse(w.str());
  EXPECT_EQ(o["text"], "say \"hi\"\n\tto a\\b \x01");
  EXPECT_EQ(o["count"], 3);
  EXPECT_EQ(o["ratio"].get<double>(), 0.1);
  EXPECT_TRUE(o["whole"].is_number_float());
  EXPECT_EQ(o["names"][1], "b");
  EXPECT_EQ(o["nested"]["k"][1], 2);
}

// Tests the lines of events.jsonl: t and type first, then the event's fields in their order, one line
// per event.
TEST(EventJsonTest, TypedEventsAreWrittenInTheirFormat) {
  exec::EventLog log;
  log.add(1.5, exec::TaskStarted{"weld", "r1", 5.0, "weld"});
  log.add(2, exec::TaskFailed{"weld", "r1", std::nullopt, "halted"});
  exec::Allocated a;
  a.allocator = "g1";
  a.status = "optimal";
  a.pairs.push_back({"weld", "r1", 5.0, 0.0, false});
  a.availability.emplace_back("r2", 1.5);
  a.objective = 5;
  log.add(3, std::move(a));
  log.add(4, exec::ZoneChanged{exec::ZoneChanged::Kind::kEnter, "r1", "", "tray", "", 0.25});
  std::ostringstream out;
  writeEventsJsonl(log, out);
  EXPECT_EQ(out.str(),
            "{\"t\":1.5,\"type\":\"start\",\"task\":\"weld\",\"worker\":\"r1\",\"estimated\":5.0,\"node\":\"weld\"}\n"
            "{\"t\":2.0,\"type\":\"fail\",\"task\":\"weld\",\"worker\":\"r1\",\"reason\":\"halted\"}\n"
            "{\"t\":3.0,\"type\":\"allocate\",\"allocator\":\"g1\",\"status\":\"optimal\",\"pairs\":[{\"task\":\"weld\","
            "\"worker\":\"r1\",\"c\":5.0,\"g\":0.0,\"busy\":false}],\"waiting\":[],\"unassigned\":0,\"availability\":"
            "{\"r2\":1.5},\"objective\":5.0}\n"
            "{\"t\":4.0,\"type\":\"enter_zone\",\"worker\":\"r1\",\"zone\":\"tray\",\"waited\":0.25}\n");
}

}  // namespace
}  // namespace workcell::report
