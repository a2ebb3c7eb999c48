#include "workcell/report/plot.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cstdlib>
#include <functional>
#include <sstream>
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

std::vector<const XMLElement*> byName(const XMLDocument& doc, const std::string& name) {
  return collect(doc.RootElement(), [&name](const XMLElement& e) { return name == e.Name(); });
}

std::vector<const XMLElement*> byClass(const XMLDocument& doc, const std::string& cls) {
  return collect(doc.RootElement(), [&cls](const XMLElement& e) {
    return e.Attribute("class") != nullptr && cls == e.Attribute("class");
  });
}

/// Pixel coordinates of a polyline's "x,y x,y ..." points attribute.
std::vector<std::pair<double, double>> points(const XMLElement& polyline) {
  std::vector<std::pair<double, double>> out;
  std::istringstream in(polyline.Attribute("points"));
  std::string token;
  while (in >> token) {
    const auto comma = token.find(',');
    out.emplace_back(std::strtod(token.substr(0, comma).c_str(), nullptr),
                     std::strtod(token.substr(comma + 1).c_str(), nullptr));
  }
  return out;
}

// Tests that the plot parses and has one polyline per series with one point per sample.
TEST(LinePlotSvg, OnePolylinePerSeries) {
  const std::vector<Series> series = {
      {"greedy", {1, 2, 3, 4}, {10, 12, 9, 15}},
      {"optimal", {1, 2, 3}, {8, 9, 7}},
      {"random", {0.5, 4.5}, {20, -3}},
  };
  const std::string svg = linePlotSvg(series, {"makespan", "tasks", "seconds", false, false});
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  EXPECT_STREQ(doc.RootElement()->Name(), "svg");
  const auto lines = byName(doc, "polyline");
  ASSERT_EQ(lines.size(), series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    EXPECT_EQ(std::string(lines[i]->Attribute("data-label")), series[i].label);
    EXPECT_EQ(points(*lines[i]).size(), series[i].x.size());
  }
  // distinct styles for the curves
  EXPECT_STRNE(lines[0]->Attribute("stroke"), lines[1]->Attribute("stroke"));
  EXPECT_EQ(lines[0]->Attribute("stroke-dasharray"), nullptr);
  EXPECT_NE(lines[1]->Attribute("stroke-dasharray"), nullptr);
  // one marker per point
  EXPECT_EQ(collect(doc.RootElement(),
                    [](const XMLElement& e) {
                      return std::string(e.Name()) == "circle" && e.Attribute("data-x") != nullptr;
                    })
                .size(),
            9U);
}

// Tests that a larger y is drawn higher and a larger x further right on linear axes.
TEST(LinePlotSvg, LinearAxesAreMonotonic) {
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(linePlotSvg({{"s", {0, 1, 2}, {0, 5, 10}}}, {}).c_str()), tinyxml2::XML_SUCCESS);
  const auto pts = points(*byName(doc, "polyline").at(0));
  ASSERT_EQ(pts.size(), 3U);
  EXPECT_LT(pts[0].first, pts[1].first);
  EXPECT_GT(pts[0].second, pts[1].second);
  // equal steps in data are equal steps in pixels
  EXPECT_NEAR(pts[1].first - pts[0].first, pts[2].first - pts[1].first, 0.01);
  EXPECT_NEAR(pts[1].second - pts[0].second, pts[2].second - pts[1].second, 0.01);
}

// Tests that a log y axis puts 10, 100 and 1000 one decade apart and skips non-positive values.
TEST(LinePlotSvg, LogAxisSpacesDecadesEvenly) {
  PlotOptions options;
  options.log_y = true;
  const std::vector<Series> series = {{"s", {1, 2, 3, 4, 5}, {0, 10, -5, 100, 1000}}};
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(linePlotSvg(series, options).c_str()), tinyxml2::XML_SUCCESS);
  const auto pts = points(*byName(doc, "polyline").at(0));
  ASSERT_EQ(pts.size(), 3U);
  const double decade = pts[0].second - pts[1].second;
  EXPECT_GT(decade, 0.0);
  EXPECT_NEAR(pts[1].second - pts[2].second, decade, 0.01);

  // the labelled ticks "10" and "100" are one decade apart too
  double y10 = 0;
  double y100 = 0;
  for (const auto* label : byClass(doc, "tick-label")) {
    const std::string text = label->GetText();
    if (text == "10") {
      y10 = label->DoubleAttribute("y");
    } else if (text == "100") {
      y100 = label->DoubleAttribute("y");
    }
  }
  EXPECT_NEAR(y10 - y100, decade, 0.01);
  // 10..1000 is two decades, each with minor ticks at 2..9
  EXPECT_EQ(byClass(doc, "minor-tick").size(), 16U);
}

// Tests that a log x axis with only non-positive values still renders.
TEST(LinePlotSvg, LogAxisWithoutPositiveValuesRenders) {
  PlotOptions options;
  options.log_x = true;
  options.log_y = true;
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(linePlotSvg({{"none", {0, -1}, {1, 2}}, {"empty", {}, {}}}, options).c_str()),
            tinyxml2::XML_SUCCESS);
  const auto lines = byName(doc, "polyline");
  ASSERT_EQ(lines.size(), 2U);
  EXPECT_TRUE(points(*lines[0]).empty());
  EXPECT_TRUE(points(*lines[1]).empty());
}

// Tests that the legend lists every label, escaped.
TEST(LinePlotSvg, LegendContainsLabels) {
  const std::vector<Series> series = {{"alpha", {1}, {1}}, {"b<&>\"", {2}, {2}}};
  const std::string svg = linePlotSvg(series, {"t", "x", "y", false, false});
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(svg.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const auto labels = byClass(doc, "legend-label");
  ASSERT_EQ(labels.size(), 2U);
  EXPECT_STREQ(labels[0]->GetText(), "alpha");
  EXPECT_STREQ(labels[1]->GetText(), "b<&>\"");
}

// Tests that no series at all still gives a valid, deterministic document.
TEST(LinePlotSvg, EmptyAndDeterministic) {
  XMLDocument doc;
  ASSERT_EQ(doc.Parse(linePlotSvg({}, {}).c_str()), tinyxml2::XML_SUCCESS);
  const std::vector<Series> series = {{"a", {1, 10, 100}, {0.001, 0.5, 3}}};
  const PlotOptions options{"title", "x", "y", true, true};
  EXPECT_EQ(linePlotSvg(series, options), linePlotSvg(series, options));
}

}  // namespace
}  // namespace workcell::report
