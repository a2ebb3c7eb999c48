#include "workcell/report/chart.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <system_error>

#include "workcell/hash.hpp"

namespace workcell::report::chart {

// ---------------------------------------------------------------------------------------------------
// text

std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default: {
        // control characters other than tab/newline are not allowed in XML 1.0 at all
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x20 && c != '\t' && c != '\n' && c != '\r') {
          out += ' ';
        } else {
          out += c;
        }
      }
    }
  }
  return out;
}

std::string num(double value, int max_decimals) {
  if (!std::isfinite(value)) {
    return "0";
  }
  // to_chars is locale-independent and exact, so output is byte-stable across machines
  std::array<char, 512> buf{};
  auto res = std::to_chars(buf.data(), buf.data() + buf.size(), value, std::chars_format::fixed, max_decimals);
  if (res.ec != std::errc{}) {
    res = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  }
  std::string out(buf.data(), res.ptr);
  if (out.find('.') != std::string::npos) {
    while (out.back() == '0') {
      out.pop_back();
    }
    if (out.back() == '.') {
      out.pop_back();
    }
  }
  if (out == "-0") {
    out = "0";
  }
  return out;
}

std::string exact(double value) {
  if (!std::isfinite(value)) {
    return std::isnan(value) ? "nan" : (value > 0 ? "inf" : "-inf");
  }
  std::array<char, 64> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), value);
  std::string out(buf.data(), res.ptr);
  if (out == "-0") {
    out = "0";
  }
  return out;
}

std::string joined(const std::vector<double>& values) {
  std::string out;
  for (const double v : values) {
    if (!out.empty()) {
      out += ' ';
    }
    out += exact(v);
  }
  return out;
}

std::size_t glyphCount(std::string_view text) {
  return static_cast<std::size_t>(
      std::count_if(text.begin(), text.end(), [](char c) { return (static_cast<unsigned char>(c) & 0xC0U) != 0x80U; }));
}

double textWidth(std::string_view text, double font_size) {
  return static_cast<double>(glyphCount(text)) * font_size * kGlyphWidth;
}

std::string fitText(std::string_view text, double font_size, double max_width) {
  if (textWidth(text, font_size) <= max_width) {
    return std::string(text);
  }
  const double glyph = font_size * kGlyphWidth;
  const auto keep = static_cast<long long>(std::floor(max_width / glyph)) - 1;  // one for the ellipsis
  if (keep < 1) {
    return {};
  }
  std::string out;
  long long kept = 0;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto u = static_cast<unsigned char>(text[i]);
    if ((u & 0xC0U) != 0x80U) {
      if (kept == keep) {
        break;
      }
      ++kept;
    }
    out += text[i];
  }
  return out + "\xE2\x80\xA6";  // U+2026 horizontal ellipsis
}

std::uint64_t stableHash(std::string_view text) { return fnv1a64(text); }

// ---------------------------------------------------------------------------------------------------
// colours

std::string lineColor(std::size_t i) { return std::string(kLineColors[i % kLineColors.size()]); }

std::string hexColor(std::uint32_t rgb) {
  constexpr std::string_view kDigits = "0123456789abcdef";
  std::string out = "#";
  for (int shift = 20; shift >= 0; shift -= 4) {
    out += kDigits[(rgb >> static_cast<unsigned>(shift)) & 0xFU];
  }
  return out;
}

std::uint32_t darken(std::uint32_t rgb, double factor) {
  std::uint32_t out = 0;
  for (unsigned shift : {16U, 8U, 0U}) {
    const auto channel = static_cast<double>((rgb >> shift) & 0xFFU);
    out |= static_cast<std::uint32_t>(std::lround(channel * factor)) << shift;
  }
  return out;
}

// ---------------------------------------------------------------------------------------------------
// scales

double niceStep(double span, int target) {
  if (!(span > 0) || !std::isfinite(span)) {
    return 1.0;
  }
  const double raw = span / std::max(target, 1);
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double norm = raw / magnitude;
  double factor = 10.0;
  if (norm <= 1.0) {
    factor = 1.0;
  } else if (norm <= 2.0) {
    factor = 2.0;
  } else if (norm <= 5.0) {
    factor = 5.0;
  }
  return factor * magnitude;
}

std::vector<double> ticks(double lo, double hi, double step) {
  std::vector<double> out;
  if (!(step > 0) || !(hi >= lo)) {
    return out;
  }
  // integer multiples instead of accumulation, so 0.1 steps do not drift
  const double eps = 1e-9;
  const auto first = static_cast<long long>(std::ceil(lo / step - eps));
  const auto last = static_cast<long long>(std::floor(hi / step + eps));
  for (long long i = first; i <= last && out.size() < 1000; ++i) {
    out.push_back(static_cast<double>(i) * step);
  }
  return out;
}

void Extent::include(double v) {
  lo = std::min(lo, v);
  hi = std::max(hi, v);
}

void Axis::place(double lo_pixel, double hi_pixel) {
  from = lo_pixel;
  extent = hi_pixel - lo_pixel;
}

bool Axis::accepts(double v) const { return std::isfinite(v) && (!log || v > 0); }

double Axis::pixel(double v) const {
  const double u = log ? std::log10(v) : v;
  return from + (u - lo) / (hi - lo) * extent;
}

std::string Axis::label(double v) const {
  if (!log) {
    return num(v, places);
  }
  const auto k = static_cast<int>(std::lround(std::log10(v)));
  if (k < -4 || k > 6) {
    return "1e" + std::to_string(k);
  }
  return num(v, std::max(0, -k));
}

Axis linearAxis(double lo, double hi, int target_ticks) {
  Axis axis;
  axis.step = niceStep(hi - lo, target_ticks);
  axis.lo = std::floor(lo / axis.step + 1e-9) * axis.step;
  axis.hi = std::ceil(hi / axis.step - 1e-9) * axis.step;
  // a range narrower than rounding can tell apart still gets one step
  if (axis.hi <= axis.lo) {
    axis.hi = axis.lo + axis.step;
  }
  axis.major = ticks(axis.lo, axis.hi, axis.step);
  axis.places = std::clamp(static_cast<int>(-std::floor(std::log10(axis.step) + 1e-9)), 0, 10);
  return axis;
}

Axis decadeAxis(double lo, double hi) {
  Axis axis;
  axis.log = true;
  // whole decades; the epsilon keeps exact powers of ten from growing an extra decade
  const double klo = std::floor(std::log10(lo) + 1e-12);
  double khi = std::ceil(std::log10(hi) - 1e-12);
  if (khi <= klo) {
    khi = klo + 1;
  }
  axis.lo = klo;
  axis.hi = khi;
  const auto first = static_cast<int>(klo);
  const auto last = static_cast<int>(khi);
  // thin out labelled decades on very wide ranges
  const int every = std::max(1, (last - first + 7) / 8);
  for (int k = first; k <= last; ++k) {
    const double decade = std::pow(10.0, k);
    if ((k - first) % every == 0) {
      axis.major.push_back(decade);
    } else {
      axis.minor.push_back(decade);
    }
    if (k < last && every == 1) {
      for (int m = 2; m <= 9; ++m) {
        axis.minor.push_back(m * decade);
      }
    }
  }
  return axis;
}

double widestLabel(const Axis& axis, double font_size) {
  double widest = 0;
  for (const double v : axis.major) {
    widest = std::max(widest, textWidth(axis.label(v), font_size));
  }
  return widest;
}

// ---------------------------------------------------------------------------------------------------
// legends

std::vector<LegendPlace> flowLayout(const std::vector<double>& widths, double left, double right) {
  std::vector<LegendPlace> places;
  double x = left;
  std::size_t row = 0;
  for (const double width : widths) {
    if (x > left && x + width > right) {
      x = left;
      ++row;
    }
    places.push_back({x, row});
    x += width;
  }
  return places;
}

// ---------------------------------------------------------------------------------------------------
// SVG elements

std::string documentStart(double width, double height) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + num(width) + "\" height=\"" +
         num(height) + "\" viewBox=\"0 0 " + num(width) + " " + num(height) + "\" font-family=\"" +
         escape(kFontFamily) + "\">\n";
  out += "<rect x=\"0\" y=\"0\" width=\"" + num(width) + "\" height=\"" + num(height) + "\" fill=\"#ffffff\"/>\n";
  return out;
}

std::string documentEnd() { return "</svg>\n"; }

std::string rectAttributes(double x, double y, double width, double height) {
  return "x=\"" + num(x) + "\" y=\"" + num(y) + "\" width=\"" + num(width) + "\" height=\"" + num(height) + "\"";
}

std::string text(double x, double y, double size, std::string_view anchor, std::string_view fill,
                 std::string_view content, std::string_view cls, std::string_view extra) {
  std::string out = "<text";
  if (!cls.empty()) out += " class=\"" + std::string(cls) + "\"";
  out += " x=\"" + num(x) + "\" y=\"" + num(y) + "\" font-size=\"" + num(size) + "\"";
  if (anchor != "start") out += " text-anchor=\"" + std::string(anchor) + "\"";
  out += " fill=\"" + std::string(fill) + "\"" + std::string(extra) + ">" + escape(content) + "</text>\n";
  return out;
}

std::string line(double x1, double y1, double x2, double y2, std::string_view stroke, double width,
                 std::string_view extra) {
  return "<line x1=\"" + num(x1) + "\" y1=\"" + num(y1) + "\" x2=\"" + num(x2) + "\" y2=\"" + num(y2) + "\" stroke=\"" +
         std::string(stroke) + "\" stroke-width=\"" + num(width) + "\"" + std::string(extra) + "/>\n";
}

std::string frame(double x, double y, double width, double height, std::string_view stroke) {
  return "<rect class=\"frame\" " + rectAttributes(x, y, width, height) + " fill=\"none\" stroke=\"" +
         std::string(stroke) + "\" stroke-width=\"1\"/>\n";
}

std::string yLabel(double cx, double cy, std::string_view content) {
  const std::string x = num(cx);
  const std::string y = num(cy);
  return "<text class=\"y-label\" x=\"" + x + "\" y=\"" + y + "\" transform=\"rotate(-90 " + x + " " + y +
         ")\" font-size=\"" + num(kLabelFont) + "\" text-anchor=\"middle\" fill=\"" + std::string(kTextColor) + "\">" +
         escape(content) + "</text>\n";
}

}  // namespace workcell::report::chart
