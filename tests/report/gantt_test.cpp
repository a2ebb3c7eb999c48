#include "workcell/report/gantt.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace workcell::report {
namespace {

using tinyxml2::XMLDocument;
using tinyxml2::XMLElement;

/// All elements below `root` (depth first, document order) that satisfy `pred`.
std::vector<const XMLElement*> collect(const XMLElement* root,
                                       const std::function<bool(const XMLElement&)>& pred) {
  std::vector<const XMLElement*> out;
  std::function<void(const XMLElement*)> walk = [&](const XMLElement* e) {
    for (; e != nullptr; e = e->NextSiblingElement()) {
      if (pred(*e)) {
        out.push_back(e);
      }
      walk(e->FirstChildElement());
    }
  };
  walk(root);
  return out;
}

bool hasAttribute(const XMLElement& e, const char* name) { return e.Attribute(name) != nullptr; }

double number(const XMLElement& e, const char* name) {
  const char* v = e.Attribute(name);
  EXPECT_NE(v, nullptr) << name;
  return v == nullptr ? 0.0 : std::strtod(v, nullptr);
}

std::vector<const XMLElement*> barRects(const XMLDocument& doc) {
  return collect(doc.RootElement(), [](const XMLElement& e) {
    return std::string(e.Name()) == "rect" && hasAttribute(e, "data-task");
  });
}

const XMLElement* barFor(const XMLDocument& doc, const std::string& task) {
  for (const auto* e : barRects(doc)) {
    if (task == e->Attribute("data-task")) {
      return e;
    }
  }
  ADD_FAILURE() << "no bar for " << task;
  return nullptr;
}

GanttPanel samplePanel() {
  GanttPanel panel;
  panel.title = "policy: remaining";
  panel.workers = {"robot", "human"};
  panel.bars = {
      {"robot", "pick", 0.0, 10.0, false},
      {"robot", "place", 10.0, 30.0, false},
      {"human", "screw", 2.5, 12.25, false},
      {"human", "inspect", 12.25, 40.0, true},
  };
  panel.group_starts = {0.0, 10.0, 30.0};
  panel.makespan = 40.0;
  return panel;
}

std::vector<const XMLElement*> withClass(const XMLDocument& doc, const std::string& cls) {
  return collect(doc.RootElement(), [&cls](const XMLElement& e) {
    const char* c = e.Attribute("class");
    if (c == nullptr) {
      return false;
    }
    const std::string classes = std::string(" ") + c + " ";
    return classes.find(" " + cls + " ") != std::string::npos;
  });
}

std::vector<std::string> legendMarks(const XMLDocument& doc) {
  std::vector<std::string> out;
  for (const auto* e : withClass(doc, "legend-item")) {
    out.emplace_back(e->Attribute("data-mark"));
  }
  return out;
}

// the pixels per second and the x of t = 0, from two bars of the sample panel
std::pair<double, double> scaleOf(const XMLDocument& doc) {
  const XMLElement* pick = barFor(doc, "pick");  // 0..10
  const double px_per_s = number(*pick, "width") / 10.0;
  return {px_per_s, number(*pick, "x")};
}

// Tests that an estimate is drawn as a ruler from the bar's start to start + estimate, wherever the bar ends.
TEST(GanttSvg, EstimateRulerEndsAtStartPlusEstimate) {
  GanttPanel panel = samplePanel();
  panel.bars[1].estimate = 12.5;  // place: 10..30, planned 12.5 s (an overrun)
  panel.bars[2].estimate = 14.0;  // screw: 2.5..12.25, planned 14 s (ahead of plan)
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({panel}).c_str()), tinyxml2::XML_SUCCESS);
  const auto [px_per_s, x0] = scaleOf(doc);
  EXPECT_DOUBLE_EQ(number(*barFor(doc, "place"), "data-estimate"), 12.5);
  EXPECT_EQ(barFor(doc, "pick")->Attribute("data-estimate"), nullptr);
  const auto rulers = withClass(doc, "estimate");
  ASSERT_EQ(rulers.size(), 2U);
  for (const auto* ruler : rulers) {
    const std::string task = ruler->Attribute("data-bar");
    const double at = task == "place" ? 22.5 : 16.5;
    EXPECT_DOUBLE_EQ(number(*ruler, "data-at"), at) << task;
    // d = "M<x0> <y> H<x> V<y>": the horizontal run ends at the estimate's x
    const std::string d = ruler->Attribute("d");
    const double h = std::strtod(d.c_str() + d.find('H') + 1, nullptr);
    EXPECT_NEAR(h, x0 + at * px_per_s, 0.01) << task;
    const double m = std::strtod(d.c_str() + 1, nullptr);
    EXPECT_NEAR(m, number(*barFor(doc, task), "x"), 0.01) << task;
  }
}

// Tests that slowdown and stop marks are strips along the top of their bar, over the interval they are given.
TEST(GanttSvg, SpeedMarksLieWithinTheirBar) {
  GanttPanel panel = samplePanel();
  panel.marks = {{MarkKind::kSlowdown, "robot", "place", 12.0, 18.0, 0.4, ""},
                 {MarkKind::kStop, "robot", "place", 18.0, 20.0, 0.0, ""}};
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({panel}).c_str()), tinyxml2::XML_SUCCESS);
  const auto [px_per_s, x0] = scaleOf(doc);
  const XMLElement* place = barFor(doc, "place");
  const auto slow = withClass(doc, "slowdown");
  const auto stop = withClass(doc, "stop");
  ASSERT_EQ(slow.size(), 1U);
  ASSERT_EQ(stop.size(), 1U);
  EXPECT_STREQ(slow[0]->Attribute("data-mark"), "slowdown");
  EXPECT_STREQ(slow[0]->Attribute("data-bar"), "place");
  EXPECT_DOUBLE_EQ(number(*slow[0], "data-speed"), 0.4);
  EXPECT_NEAR(number(*slow[0], "x"), x0 + 12.0 * px_per_s, 0.01);
  EXPECT_NEAR(number(*slow[0], "width"), 6.0 * px_per_s, 0.01);
  EXPECT_NEAR(number(*stop[0], "x"), x0 + 18.0 * px_per_s, 0.01);
  for (const auto* m : {slow[0], stop[0]}) {
    EXPECT_GE(number(*m, "x"), number(*place, "x"));
    EXPECT_LE(number(*m, "x") + number(*m, "width"), number(*place, "x") + number(*place, "width") + 0.01);
    // a thin strip just above the bar, clear of the bar's own colour
    EXPECT_LE(number(*m, "y") + number(*m, "height"), number(*place, "y"));
    EXPECT_GE(number(*m, "y") + number(*m, "height"), number(*place, "y") - 2);
    EXPECT_LT(number(*m, "height"), number(*place, "height"));
  }
  EXPECT_STRNE(slow[0]->Attribute("fill"), stop[0]->Attribute("fill"));
}

// Tests that a wait for a worker is drawn under the row, ending where its bar starts, and a zone wait over
// its part of the bar.
TEST(GanttSvg, WaitsAreTheirOwnSegments) {
  GanttPanel panel = samplePanel();
  panel.marks = {{MarkKind::kWorkerWait, "robot", "place", 4.0, 10.0, 1.0, ""},
                 {MarkKind::kZoneWait, "human", "screw", 3.0, 5.0, 1.0, "tray"}};
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({panel}).c_str()), tinyxml2::XML_SUCCESS);
  const auto [px_per_s, x0] = scaleOf(doc);
  const auto worker_wait = withClass(doc, "worker_wait");
  ASSERT_EQ(worker_wait.size(), 1U);
  const XMLElement* place = barFor(doc, "place");
  EXPECT_NEAR(number(*worker_wait[0], "x"), x0 + 4.0 * px_per_s, 0.01);
  EXPECT_NEAR(number(*worker_wait[0], "x") + number(*worker_wait[0], "width"), number(*place, "x"), 0.01);
  // in the lane under the bars, so it does not hide the task the worker was busy with
  EXPECT_GE(number(*worker_wait[0], "y"), number(*place, "y") + number(*place, "height"));
  const auto zone_wait = withClass(doc, "zone_wait");
  ASSERT_EQ(zone_wait.size(), 1U);
  EXPECT_STREQ(zone_wait[0]->Attribute("data-zone"), "tray");
  const XMLElement* screw = barFor(doc, "screw");
  EXPECT_NEAR(number(*zone_wait[0], "x"), x0 + 3.0 * px_per_s, 0.01);
  EXPECT_DOUBLE_EQ(number(*zone_wait[0], "y"), number(*screw, "y"));
  EXPECT_DOUBLE_EQ(number(*zone_wait[0], "height"), number(*screw, "height"));
  // marks carry no data-task, so that readers looking for bars by data-task find bars only
  EXPECT_EQ(zone_wait[0]->Attribute("data-task"), nullptr);
}

// Tests that failed, halted and timed-out bars each get their own outcome and look.
TEST(GanttSvg, FailedHaltedAndTimedOutAreDistinct) {
  GanttPanel panel = samplePanel();
  panel.bars[0].failed = true;
  panel.bars[0].failure = BarFailure::kHalted;
  panel.bars[1].failed = true;
  panel.bars[1].failure = BarFailure::kTimedOut;
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({panel}).c_str()), tinyxml2::XML_SUCCESS);
  const XMLElement* halted = barFor(doc, "pick");
  const XMLElement* timed_out = barFor(doc, "place");
  const XMLElement* failed = barFor(doc, "inspect");
  const XMLElement* ok = barFor(doc, "screw");
  EXPECT_STREQ(halted->Attribute("data-outcome"), "halted");
  EXPECT_STREQ(timed_out->Attribute("data-outcome"), "timed_out");
  EXPECT_STREQ(failed->Attribute("data-outcome"), "failed");
  EXPECT_STREQ(ok->Attribute("data-outcome"), "succeeded");
  for (const auto* bar : {halted, timed_out, failed}) EXPECT_TRUE(bar->BoolAttribute("data-failed"));
  EXPECT_STRNE(halted->Attribute("stroke"), failed->Attribute("stroke"));
  EXPECT_STRNE(timed_out->Attribute("stroke"), failed->Attribute("stroke"));
  EXPECT_STRNE(timed_out->Attribute("stroke"), halted->Attribute("stroke"));
  EXPECT_NE(halted->Attribute("stroke-dasharray"), nullptr);
  // failed and timed out are hatched, each in its own pattern; halted is faded instead
  std::map<std::string, std::string> hatch_of;
  for (const auto* h : withClass(doc, "bar-hatch")) hatch_of[h->Attribute("data-outcome")] = h->Attribute("fill");
  EXPECT_EQ(hatch_of.size(), 2U);
  EXPECT_NE(hatch_of.at("failed"), hatch_of.at("timed_out"));
  EXPECT_EQ(hatch_of.count("halted"), 0U);
  const XMLElement* title = halted->FirstChildElement("title");
  ASSERT_NE(title, nullptr);
  EXPECT_NE(std::string(title->GetText()).find("(halted)"), std::string::npos);
}

// Tests that the legend lists exactly the marks the panels use, over all stacked panels.
TEST(GanttSvg, LegendListsTheMarksUsed) {
  GanttPanel plain;
  plain.bars = {{"a", "t", 0, 1, false}};
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({plain}).c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_EQ(legendMarks(doc), std::vector<std::string>({"task"}));

  GanttPanel busy = samplePanel();  // one failed bar, group starts, a makespan
  busy.bars[0].estimate = 9;
  busy.marks = {{MarkKind::kSlowdown, "robot", "pick", 1, 2, 0.5, ""},
                {MarkKind::kWorkerWait, "robot", "place", 5, 10, 1, ""}};
  GanttPanel other;
  other.bars = {{"a", "t", 0, 1, true, BarFailure::kTimedOut}};
  other.marks = {{MarkKind::kStop, "a", "t", 0.2, 0.4, 0, ""}};
  XMLDocument stacked;
  ASSERT_EQ(stacked.Parse(ganttSvg({busy, other}).c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_EQ(legendMarks(stacked), std::vector<std::string>({"task", "estimate", "failed", "timed_out", "slowdown",
                                                            "stop", "worker_wait", "group_start", "makespan"}));
  // one legend for the stacked chart, above the first panel
  EXPECT_EQ(withClass(stacked, "legend").size(), 1U);
  const auto titles = withClass(stacked, "panel-title");
  ASSERT_FALSE(titles.empty());
  for (const auto* item : withClass(stacked, "legend-item")) {
    const XMLElement* text = item->FirstChildElement("text");
    ASSERT_NE(text, nullptr);
    EXPECT_LT(number(*text, "y"), number(*titles.front(), "y"));
    EXPECT_LE(number(*text, "x"), 1000.0);
  }
}

// Tests that the output is well-formed XML with an <svg> root.
TEST(GanttSvg, ParsesAsXml) {
  const std::string svg = ganttSvg({samplePanel()});
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  ASSERT_NE(doc.RootElement(), nullptr);
  EXPECT_STREQ(doc.RootElement()->Name(), "svg");
  EXPECT_STREQ(doc.RootElement()->Attribute("xmlns"), "http://www.w3.org/2000/svg");
}

// Tests that every bar becomes exactly one rect carrying its worker, task, start and end.
TEST(GanttSvg, OneRectPerBarWithDataAttributes) {
  const GanttPanel panel = samplePanel();
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({panel}).c_str()), tinyxml2::XML_SUCCESS);
  const auto rects = barRects(doc);
  ASSERT_EQ(rects.size(), panel.bars.size());
  for (std::size_t i = 0; i < rects.size(); ++i) {
    const GanttBar& bar = panel.bars[i];
    EXPECT_EQ(std::string(rects[i]->Attribute("data-worker")), bar.worker);
    EXPECT_EQ(std::string(rects[i]->Attribute("data-task")), bar.task);
    EXPECT_DOUBLE_EQ(number(*rects[i], "data-start"), bar.start);
    EXPECT_DOUBLE_EQ(number(*rects[i], "data-end"), bar.end);
    const XMLElement* title = rects[i]->FirstChildElement("title");
    ASSERT_NE(title, nullptr);
    EXPECT_NE(std::string(title->GetText()).find(bar.task + " on " + bar.worker), std::string::npos);
  }
  EXPECT_TRUE(rects[3]->BoolAttribute("data-failed"));
  EXPECT_FALSE(rects[0]->BoolAttribute("data-failed"));
}

// Tests that bar positions and widths are proportional to their times.
TEST(GanttSvg, BarGeometryIsProportionalToTime) {
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({samplePanel()}).c_str()), tinyxml2::XML_SUCCESS);
  const XMLElement* pick = barFor(doc, "pick");    // 0..10
  const XMLElement* place = barFor(doc, "place");  // 10..30
  const XMLElement* screw = barFor(doc, "screw");  // 2.5..12.25
  ASSERT_TRUE(pick && place && screw);
  const double px_per_s = number(*pick, "width") / 10.0;
  EXPECT_GT(px_per_s, 0.0);
  EXPECT_NEAR(number(*place, "width"), 20.0 * px_per_s, 0.01);
  EXPECT_NEAR(number(*place, "x"), number(*pick, "x") + 10.0 * px_per_s, 0.01);
  EXPECT_NEAR(number(*screw, "x"), number(*pick, "x") + 2.5 * px_per_s, 0.01);
  EXPECT_NEAR(number(*screw, "width"), 9.75 * px_per_s, 0.01);
}

// Tests that rows follow the given worker order, with unknown workers appended in first-seen order.
TEST(GanttSvg, RowsFollowGivenOrder) {
  GanttPanel panel;
  panel.workers = {"zeta", "alpha", "mid"};
  panel.bars = {
      {"stranger", "t0", 0, 1, false}, {"mid", "t1", 0, 1, false},   {"alpha", "t2", 0, 1, false},
      {"zeta", "t3", 0, 1, false},     {"late", "t4", 0, 1, false},  {"stranger", "t5", 1, 2, false},
  };
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({panel}).c_str()), tinyxml2::XML_SUCCESS);
  const auto labels = collect(doc.RootElement(), [](const XMLElement& e) {
    return e.Attribute("class") != nullptr && std::string(e.Attribute("class")) == "worker-label";
  });
  const std::vector<std::string> expected = {"zeta", "alpha", "mid", "stranger", "late"};
  ASSERT_EQ(labels.size(), expected.size());
  for (std::size_t i = 0; i < labels.size(); ++i) {
    EXPECT_EQ(std::string(labels[i]->GetText()), expected[i]);
    if (i > 0) {
      EXPECT_GT(number(*labels[i], "y"), number(*labels[i - 1], "y"));
    }
  }
  // bars sit in their worker's row, so their y follows the same order
  EXPECT_LT(number(*barFor(doc, "t3"), "y"), number(*barFor(doc, "t2"), "y"));
  EXPECT_LT(number(*barFor(doc, "t2"), "y"), number(*barFor(doc, "t1"), "y"));
  EXPECT_LT(number(*barFor(doc, "t1"), "y"), number(*barFor(doc, "t0"), "y"));
  EXPECT_LT(number(*barFor(doc, "t0"), "y"), number(*barFor(doc, "t4"), "y"));
  EXPECT_DOUBLE_EQ(number(*barFor(doc, "t0"), "y"), number(*barFor(doc, "t5"), "y"));
}

// Tests that stacked panels share one time scale: equal times map to equal x in every panel.
TEST(GanttSvg, StackedPanelsShareTimeScale) {
  GanttPanel fast;
  fast.title = "fast";
  fast.workers = {"a"};
  fast.bars = {{"a", "first", 5, 15, false}};
  fast.makespan = 15;
  GanttPanel slow;
  slow.title = "slow";
  slow.workers = {"b", "c"};
  slow.bars = {{"c", "second", 5, 15, false}, {"b", "third", 15, 120, false}};
  slow.makespan = 120;
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({fast, slow}).c_str()), tinyxml2::XML_SUCCESS);
  const XMLElement* first = barFor(doc, "first");
  const XMLElement* second = barFor(doc, "second");
  ASSERT_TRUE(first && second);
  EXPECT_DOUBLE_EQ(number(*first, "x"), number(*second, "x"));
  EXPECT_DOUBLE_EQ(number(*first, "width"), number(*second, "width"));
  EXPECT_LT(number(*first, "y"), number(*second, "y"));

  // each panel has its own axis, and the axes cover the longest makespan
  const auto panels = collect(doc.RootElement(), [](const XMLElement& e) {
    return e.Attribute("class") != nullptr && std::string(e.Attribute("class")) == "panel";
  });
  EXPECT_EQ(panels.size(), 2U);
  const auto tick_labels = collect(doc.RootElement(), [](const XMLElement& e) {
    return e.Attribute("class") != nullptr && std::string(e.Attribute("class")) == "tick-label";
  });
  ASSERT_FALSE(tick_labels.empty());
  EXPECT_EQ(tick_labels.size() % 2, 0U);
  EXPECT_GE(std::strtod(tick_labels[tick_labels.size() / 2 - 1]->GetText(), nullptr), 120.0);
}

// Tests that each group start is drawn as one dashed vertical line.
TEST(GanttSvg, GroupBoundariesAreDashedLines) {
  GanttPanel second = samplePanel();
  second.group_starts = {0.0, 20.0};
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({samplePanel(), second}).c_str()), tinyxml2::XML_SUCCESS);
  const auto dashed = collect(doc.RootElement(), [](const XMLElement& e) {
    return std::string(e.Name()) == "line" && hasAttribute(e, "stroke-dasharray");
  });
  ASSERT_EQ(dashed.size(), 5U);
  for (const auto* line : dashed) {
    EXPECT_DOUBLE_EQ(number(*line, "x1"), number(*line, "x2"));
    EXPECT_LT(number(*line, "y1"), number(*line, "y2"));
  }
  // the 10 s boundary lines up with the bar starting at 10 s
  EXPECT_DOUBLE_EQ(number(*dashed[1], "x1"), number(*barFor(doc, "place"), "x"));
}

// Tests that the time axis starts at zero for non-negative times and covers the makespan.
TEST(GanttSvg, AxisCoversZeroToMakespan) {
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({samplePanel()}).c_str()), tinyxml2::XML_SUCCESS);
  const auto tick_labels = collect(doc.RootElement(), [](const XMLElement& e) {
    return e.Attribute("class") != nullptr && std::string(e.Attribute("class")) == "tick-label";
  });
  ASSERT_GE(tick_labels.size(), 3U);
  EXPECT_STREQ(tick_labels.front()->GetText(), "0");
  EXPECT_GE(std::strtod(tick_labels.back()->GetText(), nullptr), 40.0);
  EXPECT_DOUBLE_EQ(number(*tick_labels.front(), "x"), number(*barFor(doc, "pick"), "x"));
  // nice steps: 1, 2 or 5 times a power of ten
  const double step = std::strtod(tick_labels[1]->GetText(), nullptr);
  EXPECT_TRUE(step == 5.0 || step == 2.0 || step == 10.0) << step;
}

// Tests that XML special characters in names are escaped and read back intact.
TEST(GanttSvg, EscapesNames) {
  GanttPanel panel;
  panel.title = "t<1> & \"q\"";
  panel.workers = {"a<b&c"};
  panel.bars = {{"a<b&c", "it's \"x>y\"", 0, 3, false}};
  const std::string svg = ganttSvg({panel});
  EXPECT_NE(svg.find("a&lt;b&amp;c"), std::string::npos);
  EXPECT_EQ(svg.find("a<b&c"), std::string::npos);
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const auto rects = barRects(doc);
  ASSERT_EQ(rects.size(), 1U);
  EXPECT_STREQ(rects[0]->Attribute("data-worker"), "a<b&c");
  EXPECT_STREQ(rects[0]->Attribute("data-task"), "it's \"x>y\"");
}

// Tests that the same input always produces the same bytes.
TEST(GanttSvg, IsDeterministic) {
  const std::vector<GanttPanel> panels = {samplePanel(), samplePanel()};
  EXPECT_EQ(ganttSvg(panels), ganttSvg(panels));
}

// Tests that bar colours depend only on the task name.
TEST(GanttSvg, ColourIsStablePerTask) {
  GanttPanel panel;
  panel.bars = {{"w1", "pick", 0, 1, false}, {"w2", "pick", 3, 4, false}, {"w1", "place", 1, 2, false}};
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({panel}).c_str()), tinyxml2::XML_SUCCESS);
  const auto rects = barRects(doc);
  ASSERT_EQ(rects.size(), 3U);
  EXPECT_STREQ(rects[0]->Attribute("fill"), rects[1]->Attribute("fill"));

  GanttPanel other;
  other.bars = {{"someone", "pick", 7, 9, false}};
  XMLDocument doc2;
  ASSERT_EQ(doc2.Parse(ganttSvg({other}).c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_STREQ(barRects(doc2)[0]->Attribute("fill"), rects[0]->Attribute("fill"));
}

// Tests that panels without bars, and no panels at all, still give valid documents.
TEST(GanttSvg, EmptyInputsRender) {
  GanttPanel empty;
  empty.title = "idle";
  for (const auto& panels : {std::vector<GanttPanel>{}, std::vector<GanttPanel>{empty},
                             std::vector<GanttPanel>{GanttPanel{}, samplePanel()}}) {
    XMLDocument doc;
    ASSERT_EQ(doc.Parse(ganttSvg(panels).c_str()), tinyxml2::XML_SUCCESS);
    EXPECT_STREQ(doc.RootElement()->Name(), "svg");
  }
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(ganttSvg({empty}).c_str()), tinyxml2::XML_SUCCESS);
  EXPECT_TRUE(barRects(doc).empty());
}

// Tests that the panel title shows the makespan.
TEST(GanttSvg, TitleShowsMakespan) {
  GanttPanel panel = samplePanel();
  panel.makespan = 123.4;
  const std::string svg = ganttSvg({panel});
  EXPECT_NE(svg.find("policy: remaining \xE2\x80\x94 makespan 123.4 s"), std::string::npos);
}

}  // namespace
}  // namespace workcell::report
