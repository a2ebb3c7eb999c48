#pragma once

// Where MuJoCo's warnings and errors go. MuJoCo 2.2.2 writes MUJOCO_LOG.TXT into the current folder
// when no handler is installed, and carries on after an error when the handler returns; here both
// handlers are installed once for the process, warnings go to the calling thread's MessageScope
// (stderr when there is none), and errors throw mujoco::Error, which unwinds through libmujoco's
// frames on this build (checked by tests/mujoco/messages_test.cpp).
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace workcell::mujoco {

/// A MuJoCo error (mju_error) turned into an exception; what() is "MuJoCo error: <message>".
/// The mjData it happened in is mid-computation: reset it (mj_resetData) or discard it.
class Error : public std::runtime_error {
 public:
  /// `message` is MuJoCo's text, without the prefix.
  explicit Error(const std::string& message);
  /// MuJoCo's text alone, e.g. "Stack overflow".
  const std::string& message() const noexcept { return message_; }

 private:
  std::string message_;
};

/// Installs the process-wide MuJoCo warning and error handlers; idempotent and thread-safe.
/// Reinstalls them if other code replaced them. MessageScope and compileModel call it.
void installMessageHandlers();

/// True while this module's handlers are the ones MuJoCo calls.
bool messageHandlersInstalled() noexcept;

/// Routes a warning as MuJoCo's handler does: to this thread's innermost scope, else to stderr
/// as "MuJoCo: <message>".
void reportWarning(const std::string& message);

/// Records the error in this thread's innermost scope and throws mujoco::Error; never returns.
[[noreturn]] void reportError(const std::string& message);

/// Collects the MuJoCo warnings raised on this thread while it lives. Scopes nest: the innermost
/// one of a thread receives the messages. Create and destroy it on the same thread, in LIFO order.
class MessageScope {
 public:
  /// Callback run for each warning as it arrives, on the thread that raised it.
  using Listener = std::function<void(const std::string&)>;

  /// Starts collecting this thread's warnings (installs the handlers if needed).
  MessageScope();
  /// Also calls `listener` for each warning; an exception it throws is swallowed.
  explicit MessageScope(Listener listener);
  /// Hands the thread back to the enclosing scope (or to stderr).
  ~MessageScope();
  MessageScope(const MessageScope&) = delete;
  MessageScope& operator=(const MessageScope&) = delete;

  /// The warnings received so far, oldest first.
  const std::vector<std::string>& warnings() const noexcept { return warnings_; }
  /// The errors raised (and thrown as mujoco::Error) so far on this thread, oldest first.
  const std::vector<std::string>& errors() const noexcept { return errors_; }
  /// Forgets the warnings and errors received so far.
  void clear() noexcept;

 private:
  friend void reportWarning(const std::string& message);
  friend void reportError(const std::string& message);
  MessageScope* previous_ = nullptr;
  Listener listener_;
  std::vector<std::string> warnings_;
  std::vector<std::string> errors_;
};

}  // namespace workcell::mujoco
