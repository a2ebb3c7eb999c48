#pragma once

#include <charconv>
#include <string>
#include <string_view>
#include <type_traits>
#include <typeindex>
#include <vector>

#include "workcell/bt/errors.hpp"

namespace workcell::bt {

/// Splits "a;b;c" on a delimiter, trimming blanks around each piece.
std::vector<std::string_view> splitString(std::string_view text, char delimiter);

/// The demangled C++ name of a type ("int", "double", "std::string", ...).
std::string demangle(const std::type_index& type);

namespace detail {
[[noreturn]] void throwConversion(std::string_view text, std::string_view type_name);
template <typename T>
T parseNumber(std::string_view text, std::string_view type_name) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  T value{};
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || ptr != text.data() + text.size() || text.empty()) throwConversion(text, type_name);
  return value;
}
}  // namespace detail

/// Converts a literal port value to T; specialise it for user types. Throws RuntimeError.
template <typename T>
T convertFromString(std::string_view text) {
  if constexpr (std::is_same_v<T, std::string>) {
    return std::string(text);
  } else if constexpr (std::is_same_v<T, bool>) {
    if (text == "true" || text == "True" || text == "TRUE" || text == "1") return true;
    if (text == "false" || text == "False" || text == "FALSE" || text == "0") return false;
    detail::throwConversion(text, "bool");
  } else if constexpr (std::is_arithmetic_v<T>) {
    return detail::parseNumber<T>(text, demangle(typeid(T)));
  } else if constexpr (std::is_enum_v<T>) {
    static_assert(!sizeof(T*), "specialise workcell::bt::convertFromString for this enum");
  } else {
    static_assert(!sizeof(T*), "specialise workcell::bt::convertFromString for this type");
  }
}

/// Vectors are written "1;2;3", as BehaviorTree.CPP does.
template <>
std::vector<int> convertFromString<std::vector<int>>(std::string_view text);
template <>
std::vector<double> convertFromString<std::vector<double>>(std::string_view text);
template <>
std::vector<std::string> convertFromString<std::vector<std::string>>(std::string_view text);

}  // namespace workcell::bt
