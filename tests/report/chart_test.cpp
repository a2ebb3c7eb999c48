#include "workcell/report/chart.hpp"

#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace workcell::report::chart {
namespace {

// Tests that escape() makes text safe in content and in either kind of quoted attribute.
TEST(Chart, EscapeReplacesMarkupAndControlCharacters) {
  EXPECT_EQ(escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&apos;");
  EXPECT_EQ(escape(std::string("x\x01y\tz\n", 6)), "x y\tz\n");
  EXPECT_EQ(escape("caf\xC3\xA9"), "caf\xC3\xA9");
}

// Tests that num() trims trailing zeros, rounds to its decimals and never writes "-0" or "nan".
TEST(Chart, NumTrimsAndRounds) {
  EXPECT_EQ(num(12.5), "12.5");
  EXPECT_EQ(num(3.0), "3");
  EXPECT_EQ(num(-0.125), "-0.125");
  EXPECT_EQ(num(1.23456), "1.235");
  EXPECT_EQ(num(1.23456, 1), "1.2");
  EXPECT_EQ(num(-0.0001), "0");
  EXPECT_EQ(num(std::numeric_limits<double>::quiet_NaN()), "0");
}

// Tests that exact() reads back to the same double and names the non-finite values.
TEST(Chart, ExactRoundTrips) {
  EXPECT_EQ(exact(0.1), "0.1");
  EXPECT_EQ(std::stod(exact(1.0 / 3.0)), 1.0 / 3.0);
  EXPECT_EQ(exact(-0.0), "0");
  EXPECT_EQ(exact(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(exact(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(joined({1, 2.5, -3}), "1 2.5 -3");
  EXPECT_EQ(joined({}), "");
}

// Tests that text metrics count code points and that fitText() cuts at one, with an ellipsis.
TEST(Chart, TextMetricsAndFitting) {
  EXPECT_EQ(glyphCount("caf\xC3\xA9"), 4U);
  EXPECT_DOUBLE_EQ(textWidth("abcd", 10), 4 * 10 * kGlyphWidth);
  EXPECT_EQ(fitText("short", 10, 100), "short");
  const std::string cut = fitText("a rather long label", 10, 40);  // room for 6 glyphs: 5 and the ellipsis
  EXPECT_EQ(cut, "a rat\xE2\x80\xA6");
  EXPECT_LE(textWidth(cut, 10), 40);
  EXPECT_EQ(fitText("\xC3\xA9\xC3\xA9\xC3\xA9\xC3\xA9", 10, 18), "\xC3\xA9\xC3\xA9\xE2\x80\xA6");
  EXPECT_EQ(fitText("anything", 10, 5), "");
}

// Tests that the colour helpers write #rrggbb and darken each channel on its own.
TEST(Chart, Colours) {
  EXPECT_EQ(hexColor(0x8ecae6), "#8ecae6");
  EXPECT_EQ(hexColor(0x000a0b), "#000a0b");
  EXPECT_EQ(darken(0x804020, 0.5), 0x402010U);
  EXPECT_EQ(lineColor(0), std::string(kLineColors[0]));
  EXPECT_EQ(lineColor(kLineColors.size() + 1), std::string(kLineColors[1]));
}

// Tests that nice steps are 1, 2 or 5 times a power of ten and that ticks are exact multiples.
TEST(Chart, NiceStepsAndTicks) {
  EXPECT_DOUBLE_EQ(niceStep(100, 10), 10);
  EXPECT_DOUBLE_EQ(niceStep(13, 6), 5);
  EXPECT_DOUBLE_EQ(niceStep(0.7, 6), 0.2);
  EXPECT_DOUBLE_EQ(niceStep(0, 6), 1);
  EXPECT_DOUBLE_EQ(niceStep(std::numeric_limits<double>::infinity(), 6), 1);
  const std::vector<double> t = ticks(0, 0.3, 0.1);
  ASSERT_EQ(t.size(), 4U);
  EXPECT_EQ(t[3], 3 * 0.1);  // a multiple, not an accumulated sum
  EXPECT_TRUE(ticks(1, 0, 1).empty());
  EXPECT_TRUE(ticks(0, 1, 0).empty());
}

// Tests that a linear axis covers its range with whole steps and maps its ends to the pixels given.
TEST(Chart, LinearAxisCoversRangeAndMapsPixels) {
  Axis axis = linearAxis(3, 97, 10);
  EXPECT_DOUBLE_EQ(axis.step, 10);
  EXPECT_DOUBLE_EQ(axis.lo, 0);
  EXPECT_DOUBLE_EQ(axis.hi, 100);
  ASSERT_EQ(axis.major.size(), 11U);
  EXPECT_TRUE(axis.minor.empty());
  EXPECT_EQ(axis.places, 0);
  EXPECT_EQ(axis.label(40), "40");
  axis.place(400, 100);  // an axis that grows upwards, as a y axis does
  EXPECT_DOUBLE_EQ(axis.pixel(0), 400);
  EXPECT_DOUBLE_EQ(axis.pixel(100), 100);
  EXPECT_DOUBLE_EQ(axis.pixel(50), 250);
  EXPECT_TRUE(axis.accepts(-5));
  EXPECT_FALSE(axis.accepts(std::numeric_limits<double>::quiet_NaN()));

  const Axis fine = linearAxis(0.12, 0.31, 6);
  EXPECT_EQ(fine.places, 2);
  EXPECT_EQ(fine.label(0.15000000000000002), "0.15");
  EXPECT_DOUBLE_EQ(widestLabel(fine, 10), 4 * 10 * kGlyphWidth);
}

// Tests that a decade axis spans whole decades, labels each and puts 2..9 between them.
TEST(Chart, DecadeAxisLabelsDecades) {
  Axis axis = decadeAxis(3, 4000);
  EXPECT_TRUE(axis.log);
  EXPECT_DOUBLE_EQ(axis.lo, 0);
  EXPECT_DOUBLE_EQ(axis.hi, 4);
  EXPECT_EQ(axis.major, (std::vector<double>{1, 10, 100, 1000, 10000}));
  EXPECT_EQ(axis.minor.size(), 4U * 8U);
  EXPECT_FALSE(axis.accepts(0));
  EXPECT_EQ(axis.label(0.01), "0.01");
  EXPECT_EQ(axis.label(1e7), "1e7");
  axis.place(0, 400);
  EXPECT_DOUBLE_EQ(axis.pixel(10), 100);
  EXPECT_DOUBLE_EQ(axis.pixel(1000), 300);
  // an exact power of ten grows no extra decade, and one value still gets one
  const Axis one = decadeAxis(100, 100);
  EXPECT_DOUBLE_EQ(one.lo, 2);
  EXPECT_DOUBLE_EQ(one.hi, 3);
  // a wide range labels every few decades and keeps the others as minor ticks
  const Axis wide = decadeAxis(1e-6, 1e12);
  EXPECT_LE(wide.major.size(), 9U);
  EXPECT_EQ(wide.major.size() + wide.minor.size(), 19U);
}

// Tests that Extent tracks the smallest and largest value and is empty before any.
TEST(Chart, ExtentOfValues) {
  Extent extent;
  EXPECT_TRUE(extent.empty());
  extent.include(4);
  extent.include(-2);
  EXPECT_FALSE(extent.empty());
  EXPECT_EQ(extent.lo, -2);
  EXPECT_EQ(extent.hi, 4);
}

// Tests that the flow layout wraps before the right edge and gives an over-wide entry its own row.
TEST(Chart, FlowLayoutWraps) {
  const std::vector<LegendPlace> places = flowLayout({40, 40, 40, 200, 10}, 10, 110);
  ASSERT_EQ(places.size(), 5U);
  EXPECT_DOUBLE_EQ(places[0].x, 10);
  EXPECT_DOUBLE_EQ(places[1].x, 50);
  EXPECT_EQ(places[1].row, 0U);
  EXPECT_DOUBLE_EQ(places[2].x, 10);
  EXPECT_EQ(places[2].row, 1U);
  EXPECT_EQ(places[3].row, 2U);  // too wide for a row with anything before it
  EXPECT_DOUBLE_EQ(places[3].x, 10);
  EXPECT_EQ(places[4].row, 3U);
  EXPECT_TRUE(flowLayout({}, 0, 100).empty());
}

// Tests that the elements are well-formed SVG with their content escaped.
TEST(Chart, ElementsAreWellFormed) {
  std::string body = text(10, 20, 11, "middle", kTextColor, "a < b", "label", " font-weight=\"bold\"");
  body += text(1, 2, 11, "start", kTextColor, "plain");
  body += line(0, 0, 10.5, 10, kAxisColor, 1.5, " class=\"zero\"");
  body += frame(5, 6, 100, 50, kAxisColor);
  body += yLabel(20, 100, "time [s]");
  body += "<rect " + rectAttributes(1, 2, 3, 4) + "/>\n";
  const std::string doc_text = documentStart(200, 100) + body + documentEnd();
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.Parse(doc_text.c_str()), tinyxml2::XML_SUCCESS) << doc.ErrorStr();
  const auto* svg = doc.RootElement();
  EXPECT_STREQ(svg->Attribute("width"), "200");
  EXPECT_STREQ(svg->Attribute("viewBox"), "0 0 200 100");

  const auto* label = svg->FirstChildElement("text");
  ASSERT_NE(label, nullptr);
  EXPECT_STREQ(label->GetText(), "a < b");
  EXPECT_STREQ(label->Attribute("class"), "label");
  EXPECT_STREQ(label->Attribute("text-anchor"), "middle");
  EXPECT_STREQ(label->Attribute("font-weight"), "bold");
  const auto* plain = label->NextSiblingElement("text");
  EXPECT_EQ(plain->Attribute("text-anchor"), nullptr);  // start is SVG's default
  EXPECT_EQ(plain->Attribute("class"), nullptr);

  const auto* l = svg->FirstChildElement("line");
  EXPECT_STREQ(l->Attribute("x2"), "10.5");
  EXPECT_STREQ(l->Attribute("stroke-width"), "1.5");
  EXPECT_STREQ(l->Attribute("class"), "zero");

  const auto* f = svg->FirstChildElement("rect")->NextSiblingElement("rect");  // after the background
  EXPECT_STREQ(f->Attribute("class"), "frame");
  EXPECT_STREQ(f->Attribute("fill"), "none");
  EXPECT_STREQ(f->Attribute("height"), "50");

  const auto* y = plain->NextSiblingElement("text");
  EXPECT_STREQ(y->Attribute("class"), "y-label");
  EXPECT_STREQ(y->Attribute("transform"), "rotate(-90 20 100)");
}

}  // namespace
}  // namespace workcell::report::chart
