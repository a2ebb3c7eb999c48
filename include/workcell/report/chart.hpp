// The pieces every chart of the report is drawn with: escaped text and its rough metrics, numbers as
// the SVG writes them, linear and decade scales with "nice" ticks, the shared palette, the flow layout
// of a legend and a few SVG elements. The Gantt chart, the sweep's charts and the benchmark plots all
// use them, so that they look alike and a fix to one is a fix to all.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace workcell::report::chart {

// ---------------------------------------------------------------------------------------------------
// text

/// Width estimate of one glyph, as a fraction of the font size (sans-serif, slightly generous).
inline constexpr double kGlyphWidth = 0.6;
/// Fonts requested by every chart; DejaVu Sans is what headless Linux renderers have.
inline constexpr std::string_view kFontFamily = "DejaVu Sans, Helvetica, Arial, sans-serif";

/// Escapes text for use in XML content and in double- or single-quoted attributes; control characters
/// XML 1.0 does not allow become spaces.
std::string escape(std::string_view text);
/// Formats a number with at most `max_decimals` decimals, trailing zeros trimmed ("12.5", "3", "-0.125");
/// "0" for a non-finite number and for a negative zero.
std::string num(double value, int max_decimals = 3);
/// Formats a number in the shortest form that reads back to the same double (for data attributes).
std::string exact(double value);
/// The values in exact(), separated by single spaces.
std::string joined(const std::vector<double>& values);
/// Number of code points in UTF-8 text (continuation bytes are not counted).
std::size_t glyphCount(std::string_view text);
/// Estimated rendered width of text in pixels.
double textWidth(std::string_view text, double font_size);
/// Shortens text (at code point boundaries) with an ellipsis so that it fits `max_width`; empty if nothing fits.
std::string fitText(std::string_view text, double font_size, double max_width);
/// 64-bit FNV-1a hash: stable across platforms and runs, unlike std::hash.
std::uint64_t stableHash(std::string_view text);

// ---------------------------------------------------------------------------------------------------
// fonts and colours the charts share

inline constexpr double kTitleFont = 15;   ///< a figure's title
inline constexpr double kLabelFont = 12;   ///< axis labels
inline constexpr double kTickFont = 11;    ///< tick labels
inline constexpr double kLegendFont = 11;  ///< legend entries of the flowing legends
inline constexpr double kLegendRow = 20;   ///< height of one legend row

/// Strong, distinguishable line colours, in the order series and policies take them.
inline constexpr std::array<std::string_view, 8> kLineColors = {
    "#1f6fb4", "#e8731a", "#2b9a3e", "#c9302c", "#7b52ab", "#8a5a44", "#d6549e", "#5f6b78",
};
/// Soft, mutually distinct fills that keep dark text readable (0xRRGGBB); no red, which marks failures.
inline constexpr std::array<std::uint32_t, 10> kSoftFills = {
    0x8ecae6, 0xffb703, 0x90be6d, 0xf4a261, 0xb8a1d9, 0x5fb3a8, 0xf7a8b8, 0xd4a373, 0xc9e4a6, 0x9fb4c7,
};
inline constexpr std::string_view kTextColor = "#1b1f24";      ///< titles, labels, legend text
inline constexpr std::string_view kTickTextColor = "#333a44";  ///< tick labels
inline constexpr std::string_view kAxisColor = "#4a5260";      ///< axes, ticks and frames of plot areas
inline constexpr std::string_view kGridColor = "#dde1e6";      ///< grid lines at major ticks
inline constexpr std::string_view kBandColor = "#f4f6f8";      ///< every other row of a chart with rows
inline constexpr std::string_view kFrameColor = "#9aa3ae";     ///< frames of legends and of the Gantt rows

/// The i-th line colour, cycling.
std::string lineColor(std::size_t i);
/// "#rrggbb" of 0xRRGGBB.
std::string hexColor(std::uint32_t rgb);
/// Each channel of 0xRRGGBB times `factor`, rounded.
std::uint32_t darken(std::uint32_t rgb, double factor);

// ---------------------------------------------------------------------------------------------------
// scales

/// Returns a "nice" tick step (1, 2 or 5 times a power of ten) giving about `target` steps over `span`;
/// 1 for a span that is not positive and finite.
double niceStep(double span, int target);
/// Multiples of `step` inside [lo, hi] (inclusive, with a little tolerance for rounding), at most 1000.
std::vector<double> ticks(double lo, double hi, double step);

/// A rectangle on the page in pixels, y growing downwards: a plot area, the rows of a panel.
struct Area {
  double left = 0;
  double top = 0;
  double right = 0;
  double bottom = 0;
};

/// The smallest and largest of the values given to include(); empty while none was.
struct Extent {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void include(double v);
  [[nodiscard]] bool empty() const { return !(lo <= hi); }
};

/// One axis: its data range, its ticks and the mapping to pixels.
struct Axis {
  bool log = false;  ///< decades; lo and hi are then in log10 units
  double lo = 0;     ///< data units (log10 units on a log axis)
  double hi = 1;
  double step = 1;            ///< tick step of a linear axis
  double from = 0;            ///< pixel of lo
  double extent = 1;          ///< pixels from lo to hi; negative for an axis that grows upwards
  int places = 0;             ///< tick label decimals of a linear axis
  std::vector<double> major;  ///< labelled ticks, data units
  std::vector<double> minor;  ///< unlabelled ticks of a log axis, data units

  /// Puts lo at pixel `lo_pixel` and hi at pixel `hi_pixel`.
  void place(double lo_pixel, double hi_pixel);
  /// Whether v can be drawn: finite, and positive on a log axis.
  [[nodiscard]] bool accepts(double v) const;
  /// The pixel of data value v.
  [[nodiscard]] double pixel(double v) const;
  /// The tick label of v: `places` decimals on a linear axis; 0.01 ... 1000000, else 1eK, on a log axis.
  [[nodiscard]] std::string label(double v) const;
};

/// A linear axis from the multiple of a nice step at or below lo to the one at or above hi (lo < hi),
/// with a major tick at every multiple; about `target_ticks` of them.
Axis linearAxis(double lo, double hi, int target_ticks);
/// A log axis over the whole decades around [lo, hi] (0 < lo <= hi; at least one decade), labelled at
/// every decade (every few on a range of more than eight) with the 2..9 multiples as minor ticks.
Axis decadeAxis(double lo, double hi);
/// Width of the widest major tick label in pixels.
double widestLabel(const Axis& axis, double font_size);

// ---------------------------------------------------------------------------------------------------
// legends

/// Where a legend entry goes: its left edge and the row (from 0) it is in.
struct LegendPlace {
  double x = 0;
  std::size_t row = 0;
};

/// Lays out entries of the given widths left to right from `left`, starting a new row before an entry
/// that would cross `right` (an entry wider than the whole row gets a row of its own).
std::vector<LegendPlace> flowLayout(const std::vector<double>& widths, double left, double right);

// ---------------------------------------------------------------------------------------------------
// SVG elements

/// Opening tag of a standalone SVG 1.1 document of the given pixel size (with XML declaration) and a
/// white background.
std::string documentStart(double width, double height);
/// Closing tag matching documentStart().
std::string documentEnd();
/// `x=".." y=".." width=".." height=".."`.
std::string rectAttributes(double x, double y, double width, double height);
/// A text element; `anchor` "start" is left out, `extra` goes in after the fill, content is escaped.
std::string text(double x, double y, double size, std::string_view anchor, std::string_view fill,
                 std::string_view content, std::string_view cls = "", std::string_view extra = "");
/// A line element; `extra` goes in after the stroke width.
std::string line(double x1, double y1, double x2, double y2, std::string_view stroke, double width,
                 std::string_view extra = "");
/// An unfilled rectangle of class "frame" around a plot area.
std::string frame(double x, double y, double width, double height, std::string_view stroke);
/// A y-axis label centred on (cx, cy), turned to read upwards.
std::string yLabel(double cx, double cy, std::string_view content);

}  // namespace workcell::report::chart
