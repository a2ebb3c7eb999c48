#pragma once

#include <cassert>
#include <optional>
#include <string>
#include <utility>

namespace workcell::bt {

/// Either a value or the reason there is none; port reads return it instead of throwing.
template <typename T>
class Expected {
 public:
  Expected(T value) : value_(std::move(value)) {}  // NOLINT: implicit by design
  /// Builds the error state.
  static Expected failure(std::string error) {
    Expected e;
    e.error_ = std::move(error);
    return e;
  }
  /// True when a value is present.
  explicit operator bool() const { return value_.has_value(); }
  bool has_value() const { return value_.has_value(); }
  /// The value; asserts that there is one.
  const T& value() const& {
    assert(value_.has_value());
    return *value_;
  }
  T&& value() && {
    assert(value_.has_value());
    return std::move(*value_);
  }
  const T& operator*() const& { return value(); }
  const T* operator->() const { return &value(); }
  /// The value, or fallback when there is none.
  T value_or(T fallback) const { return value_ ? *value_ : std::move(fallback); }
  /// Why there is no value (empty when there is one).
  const std::string& error() const { return error_; }

 private:
  Expected() = default;
  std::optional<T> value_;
  std::string error_;
};

}  // namespace workcell::bt
