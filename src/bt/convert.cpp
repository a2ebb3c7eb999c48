#include "workcell/bt/convert.hpp"

#include <cxxabi.h>

#include <cstdlib>
#include <memory>

namespace workcell::bt {

std::vector<std::string_view> splitString(std::string_view text, char delimiter) {
  std::vector<std::string_view> parts;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    std::size_t end = text.find(delimiter, begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view part = text.substr(begin, end - begin);
    while (!part.empty() && part.front() == ' ') part.remove_prefix(1);
    while (!part.empty() && part.back() == ' ') part.remove_suffix(1);
    parts.push_back(part);
    begin = end + 1;
  }
  return parts;
}

std::string demangle(const std::type_index& type) {
  if (type == typeid(std::string)) return "std::string";
  int status = 0;
  std::unique_ptr<char, void (*)(void*)> name(abi::__cxa_demangle(type.name(), nullptr, nullptr, &status), std::free);
  return status == 0 && name ? std::string(name.get()) : std::string(type.name());
}

namespace detail {
void throwConversion(std::string_view text, std::string_view type_name) {
  throw RuntimeError("cannot convert '" + std::string(text) + "' to " + std::string(type_name));
}
}  // namespace detail

namespace {
template <typename T>
std::vector<T> convertVector(std::string_view text) {
  std::vector<T> out;
  if (text.empty()) return out;
  for (std::string_view part : splitString(text, ';')) out.push_back(convertFromString<T>(part));
  return out;
}
}  // namespace

template <>
std::vector<int> convertFromString<std::vector<int>>(std::string_view text) {
  return convertVector<int>(text);
}
template <>
std::vector<double> convertFromString<std::vector<double>>(std::string_view text) {
  return convertVector<double>(text);
}
template <>
std::vector<std::string> convertFromString<std::vector<std::string>>(std::string_view text) {
  return convertVector<std::string>(text);
}

}  // namespace workcell::bt
