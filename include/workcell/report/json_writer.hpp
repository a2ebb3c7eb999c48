// JSON written straight into text: the event log and the text channel write many small objects.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace workcell::report {

/// Appends JSON text directly: an episode writes many events, and building objects for each costs more
/// than the allocation itself.
class JsonWriter {
 public:
  void beginObject();
  void endObject();
  void beginArray();
  void endArray();
  void key(std::string_view k);
  void value(std::string_view s);
  void value(const std::string& s) { value(std::string_view(s)); }
  void value(const char* s) { value(std::string_view(s)); }
  /// Shortest text that reads back to the same double; "13.0" for integral values; null when not finite.
  void value(double d);
  void value(bool b);
  void value(int i) { value(static_cast<std::int64_t>(i)); }
  void value(std::int64_t i);
  void value(std::uint64_t i);
  void value(const std::vector<std::string>& list);
  /// Inserts text that is already JSON.
  void raw(std::string_view json);
  const std::string& str() const { return out_; }
  void reserve(std::size_t n) { out_.reserve(n); }
  /// Hands over the text.
  std::string take() && { return std::move(out_); }

 private:
  void separate();
  std::string out_;
  bool comma_ = false;
};

}  // namespace workcell::report
