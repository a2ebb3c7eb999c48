// How a sweep's statistics read in its sentences, its printed tables and its charts: numbers with fixed
// decimals, intervals, p-values and counts. Private to the sweep's writers.
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

#include "workcell/report/statistics.hpp"

namespace workcell::report::sweep_format {

inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The confidence level of every interval a sweep reports.
inline constexpr double kLevel = 0.95;

/// Fixed decimals through to_chars, so the same whatever the locale; "-" for NaN, and "-0.0" becomes
/// "0.0" so that a rounded zero carries no sign.
inline std::string decimals(double v, int places) {
  if (std::isnan(v)) return "-";
  std::array<char, 512> buf{};
  auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, places);
  if (res.ec != std::errc{}) res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  std::string out(buf.data(), res.ptr);
  if (out.front() == '-' && out.find_first_not_of("-0.") == std::string::npos) out.erase(0, 1);
  return out;
}

/// "[lo, hi]" with the given decimals.
inline std::string interval(const stats::Interval& ci, int places) {
  // appended, not concatenated: GCC 12 warns (-Wrestrict, wrongly) about "[" + std::string once inlined
  std::string out = "[";
  out += decimals(ci.lo, places);
  out += ", ";
  out += decimals(ci.hi, places);
  out += ']';
  return out;
}

/// "p = 0.012", or "p < 0.001".
inline std::string pValue(double p) { return p < 0.001 ? "p < 0.001" : "p = " + decimals(p, 3); }

/// "1 seed", "3 seeds".
inline std::string plural(std::size_t n, std::string_view one, std::string_view many) {
  return std::to_string(n) + " " + std::string(n == 1 ? one : many);
}

}  // namespace workcell::report::sweep_format
