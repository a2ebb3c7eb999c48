#pragma once

#include <stdexcept>
#include <string>

namespace workcell::bt {

/// The code is wrong: a node or a host used the engine against its contract.
class LogicError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// The data is wrong: a tree file, a port value, a blackboard entry.
class RuntimeError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A tree file is wrong at a known place; what() reads "FILE:LINE: message".
class ParseError : public RuntimeError {
 public:
  ParseError(std::string file, int line, std::string message)
      : RuntimeError(file + ":" + std::to_string(line) + ": " + message),
        file_(std::move(file)), line_(line), message_(std::move(message)) {}
  /// The file the error is in.
  const std::string& file() const { return file_; }
  /// The 1-based line of the offending element, 0 when unknown.
  int line() const { return line_; }
  /// What is wrong, without the location.
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

}  // namespace workcell::bt
