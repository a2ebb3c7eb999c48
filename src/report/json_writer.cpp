#include "workcell/report/json_writer.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>

namespace workcell::report {

void JsonWriter::separate() {
  if (comma_) out_ += ',';
}

void JsonWriter::beginObject() {
  separate();
  out_ += '{';
  comma_ = false;
}

void JsonWriter::endObject() {
  out_ += '}';
  comma_ = true;
}

void JsonWriter::beginArray() {
  separate();
  out_ += '[';
  comma_ = false;
}

void JsonWriter::endArray() {
  out_ += ']';
  comma_ = true;
}

void JsonWriter::key(std::string_view k) {
  value(k);
  out_ += ':';
  comma_ = false;
}

void JsonWriter::value(std::string_view s) {
  separate();
  out_ += '"';
  // copy runs of plain characters at once; escape the rest
  std::size_t run = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const auto c = static_cast<unsigned char>(s[k]);
    if (c >= 0x20 && c != '"' && c != '\\') continue;
    out_.append(s.data() + run, k - run);
    run = k + 1;
    switch (c) {
      case '"': out_ += "\\\""; break;
      case '\\': out_ += "\\\\"; break;
      case '\n': out_ += "\\n"; break;
      case '\t': out_ += "\\t"; break;
      case '\r': out_ += "\\r"; break;
      default: {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        out_ += buf;
      }
    }
  }
  out_.append(s.data() + run, s.size() - run);
  out_ += '"';
  comma_ = true;
}

void JsonWriter::value(double d) {
  separate();
  if (!std::isfinite(d)) {
    out_ += "null";
  } else {
    char buf[32];
    auto [end, ec] = std::to_chars(buf, buf + sizeof buf, d);
    std::string_view text(buf, static_cast<std::size_t>(end - buf));
    out_ += text;
    if (text.find_first_of(".e") == std::string_view::npos) out_ += ".0";
  }
  comma_ = true;
}

void JsonWriter::value(bool b) {
  separate();
  out_ += b ? "true" : "false";
  comma_ = true;
}

void JsonWriter::value(std::int64_t i) {
  separate();
  out_ += std::to_string(i);
  comma_ = true;
}

void JsonWriter::value(std::uint64_t i) {
  separate();
  out_ += std::to_string(i);
  comma_ = true;
}

void JsonWriter::value(const std::vector<std::string>& list) {
  beginArray();
  for (const auto& s : list) value(s);
  endArray();
}

void JsonWriter::raw(std::string_view json) {
  separate();
  out_ += json;
  comma_ = true;
}

}  // namespace workcell::report
