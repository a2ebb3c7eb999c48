#include "workcell/mujoco/messages.hpp"

#include <cstdio>
#include <mutex>
#include <utility>

#include <dlfcn.h>
#include <mujoco/mujoco.h>

namespace workcell::mujoco {
namespace {

// each thread has its own innermost scope, so parallel episodes keep their messages apart
thread_local MessageScope* t_current = nullptr;

std::mutex& installMutex() {
  static std::mutex m;
  return m;
}

// called by libmujoco from C: must not throw
void onWarning(const char* message) noexcept {
  try {
    reportWarning(message != nullptr ? message : "");
  } catch (...) {
    // out of memory while recording a warning: drop it rather than unwind into C
  }
}

// MuJoCo 2.2.2 continues after its error handler returns, so this one never returns; the C++
// exception unwinds through libmujoco's frames (built with unwind tables)
void onError(const char* message) { reportError(message != nullptr ? message : ""); }

}  // namespace

Error::Error(const std::string& message) : std::runtime_error("MuJoCo error: " + message), message_(message) {}

bool messageHandlersInstalled() noexcept {
  return mju_user_warning == &onWarning && mju_user_error == &onError;
}

void installMessageHandlers() {
  // the pointers are plain globals libmujoco reads without locking: write them only when they differ
  if (messageHandlersInstalled()) return;
  const std::lock_guard lock(installMutex());
  if (mju_user_warning != &onWarning) mju_user_warning = &onWarning;
  if (mju_user_error != &onError) mju_user_error = &onError;
}

void reportWarning(const std::string& message) {
  MessageScope* scope = t_current;
  if (scope == nullptr) {
    std::fprintf(stderr, "MuJoCo: %s\n", message.c_str());
    return;
  }
  scope->warnings_.push_back(message);
  if (scope->listener_) {
    try {
      scope->listener_(message);
    } catch (...) {
      // a listener must not break MuJoCo's computation; the warning is kept in the scope
    }
  }
}

void reportError(const std::string& message) {
  if (t_current != nullptr) t_current->errors_.push_back(message);
  throw Error(message);
}

MessageScope::MessageScope() : MessageScope(Listener{}) {}

MessageScope::MessageScope(Listener listener) : previous_(t_current), listener_(std::move(listener)) {
  installMessageHandlers();
  t_current = this;
}

MessageScope::~MessageScope() { t_current = previous_; }

// installed when the program starts, so that even a MuJoCo call before the first scope or compile
// never writes MUJOCO_LOG.TXT (this file is linked whenever the layer is used)
[[maybe_unused]] const bool kInstalledAtStartup = (installMessageHandlers(), true);

void MessageScope::clear() noexcept {
  warnings_.clear();
  errors_.clear();
}

}  // namespace workcell::mujoco

// MuJoCo 2.2.2's mju_warningText formats into a single static buffer of the library, which mj_warning
// then reads back: two episodes warning at once on two threads would mangle or swap each other's text.
// This definition interposes on the library's (libmujoco calls it through its PLT, and the dynamic linker
// binds that to the executable's definition first): it calls the library's under a lock and hands each
// thread its own copy. messages_test.cpp checks that it is the one the process uses.
extern "C" const char* mju_warningText(int warning, int info) {
  using Fn = const char* (*)(int, int);
  static const Fn library = [] {
    void* next = dlsym(RTLD_NEXT, "mju_warningText");
    return next != nullptr && next != reinterpret_cast<void*>(&mju_warningText) ? reinterpret_cast<Fn>(next) : nullptr;
  }();
  thread_local char text[1000];
  if (library == nullptr) {
    std::snprintf(text, sizeof(text), "MuJoCo warning %d (info %d)", warning, info);
    return text;
  }
  static std::mutex mutex;
  const std::lock_guard lock(mutex);
  std::snprintf(text, sizeof(text), "%s", library(warning, info));
  return text;
}
