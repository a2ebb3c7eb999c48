#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "workcell/episode/event_log.hpp"

namespace workcell::episode {
namespace {

// Tests that events written as text parse back to the values written, escapes and numbers included.
TEST(EventLogTest, WrittenEventsParseBack) {
  EventLog log;
  {
    auto e = log.add(1.5, "message");
    e["text"] = std::string("say \"hi\"\n\tto a\\b \x01");
    e["count"] = 3;
    e["ratio"] = 0.1;
    e["whole"] = 13.0;
    e["flag"] = true;
    e["names"] = std::vector<std::string>{"a", "b"};
    e["nested"] = RawJson{R"({"k":[1,2]})"};
  }
  log.add(2, "end");
  const auto events = log.parsed();
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0]["t"], 1.5);
  EXPECT_EQ(events[0]["type"], "message");
  EXPECT_EQ(events[0]["text"], "say \"hi\"\n\tto a\\b \x01");
  EXPECT_EQ(events[0]["count"], 3);
  EXPECT_EQ(events[0]["ratio"].get<double>(), 0.1);
  EXPECT_TRUE(events[0]["whole"].is_number_float());
  EXPECT_EQ(events[0]["names"][1], "b");
  EXPECT_EQ(events[0]["nested"]["k"][1], 2);
  EXPECT_EQ(events[1]["type"], "end");
  // one line per event, t and type first
  std::ostringstream out;
  log.write(out);
  const std::string text = out.str();
  EXPECT_EQ(text.substr(0, 26), "{\"t\":1.5,\"type\":\"message\",");
  EXPECT_EQ(std::count(text.begin(), text.end(), '\n'), 2);
}

}  // namespace
}  // namespace workcell::episode
