// Internal helpers shared by the SVG writers: escaping, number formatting,
// tick generation and rough text metrics. Not part of the public API.
#pragma once

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "workcell/hash.hpp"

namespace workcell::report::svg {

/// Width estimate of one glyph, as a fraction of the font size (sans-serif, slightly generous).
inline constexpr double kGlyphWidth = 0.6;

/// Fonts requested by every chart; DejaVu Sans is what headless Linux renderers have.
inline constexpr std::string_view kFontFamily = "DejaVu Sans, Helvetica, Arial, sans-serif";

/// Escapes text for use in XML content and in double- or single-quoted attributes.
inline std::string escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&apos;"; break;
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

/// Formats a number with at most `max_decimals` decimals, trailing zeros trimmed ("12.5", "3", "-0.125").
inline std::string num(double value, int max_decimals = 3) {
  if (!std::isfinite(value)) {
    return "0";
  }
  // to_chars is locale-independent and exact, so output is byte-stable across machines
  std::array<char, 512> buf{};
  auto res = std::to_chars(buf.data(), buf.data() + buf.size(), value, std::chars_format::fixed,
                           max_decimals);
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

/// Formats a number in the shortest form that reads back to the same double (for data attributes).
inline std::string exact(double value) {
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

/// Returns a "nice" tick step (1, 2 or 5 times a power of ten) giving about `target` steps over `span`.
inline double niceStep(double span, int target) {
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

/// Multiples of `step` inside [lo, hi] (inclusive, with a little tolerance for rounding).
inline std::vector<double> ticks(double lo, double hi, double step) {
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

/// Number of code points in UTF-8 text (continuation bytes are not counted).
inline std::size_t glyphCount(std::string_view text) {
  return static_cast<std::size_t>(std::count_if(text.begin(), text.end(), [](char c) {
    return (static_cast<unsigned char>(c) & 0xC0U) != 0x80U;
  }));
}

/// Estimated rendered width of text in pixels.
inline double textWidth(std::string_view text, double font_size) {
  return static_cast<double>(glyphCount(text)) * font_size * kGlyphWidth;
}

/// Shortens text (at code point boundaries) with an ellipsis so that it fits `max_width`; empty if nothing fits.
inline std::string fitText(std::string_view text, double font_size, double max_width) {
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

/// 64-bit FNV-1a hash: stable across platforms and runs, unlike std::hash.
inline std::uint64_t stableHash(std::string_view text) { return fnv1a64(text); }

/// Opening tag of a standalone SVG 1.1 document of the given pixel size (with XML declaration).
inline std::string documentStart(double width, double height) {
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\" standalone=\"no\"?>\n";
  out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + num(width) +
         "\" height=\"" + num(height) + "\" viewBox=\"0 0 " + num(width) + " " + num(height) +
         "\" font-family=\"" + escape(kFontFamily) + "\">\n";
  out += "<rect x=\"0\" y=\"0\" width=\"" + num(width) + "\" height=\"" + num(height) +
         "\" fill=\"#ffffff\"/>\n";
  return out;
}

/// Closing tag matching documentStart().
inline std::string documentEnd() { return "</svg>\n"; }

}  // namespace workcell::report::svg
