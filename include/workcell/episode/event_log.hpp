#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

namespace workcell::episode {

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

/// JSON text to insert as a field's value.
struct RawJson {
  std::string text;
};

/// The events of one episode in time order; written as events.jsonl, one JSON object per line.
class EventLog {
 public:
  /// One event being written: e["key"] = value appends a field; the line is added when it goes out of scope.
  class Builder {
   public:
    Builder(EventLog& log, double t, std::string_view type);
    ~Builder();
    Builder(const Builder&) = delete;
    Builder& operator=(const Builder&) = delete;
    struct Field {
      Builder& builder;
      std::string_view key;
      template <typename T>
      Field& operator=(const T& v) {
        builder.writer_.key(key);
        builder.writer_.value(v);
        return *this;
      }
      Field& operator=(const RawJson& v) {
        builder.writer_.key(key);
        builder.writer_.raw(v.text);
        return *this;
      }
    };
    Field operator[](std::string_view key) { return Field{*this, key}; }

   private:
    EventLog& log_;
    JsonWriter writer_;
  };

  /// Starts an event of a type at simulation time t.
  Builder add(double t, std::string_view type) { return Builder(*this, t, type); }
  /// Adds an event line written elsewhere (a copy of a live log), as it is.
  void append(std::string line) { lines_.push_back(std::move(line)); }
  /// The events as written, one JSON text each.
  const std::vector<std::string>& lines() const { return lines_; }
  /// The events parsed back (for tests and tools).
  std::vector<nlohmann::ordered_json> parsed() const;
  /// Writes one line per event.
  void write(std::ostream& out) const;

 private:
  std::vector<std::string> lines_;
};

}  // namespace workcell::episode
