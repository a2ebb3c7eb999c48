#include "guard.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <csignal>
#include <cstring>
#include <iostream>
#include <stdexcept>

#include "workcell/bt/errors.hpp"
#include "workcell/episode/run.hpp"
#include "workcell/report/text_channel.hpp"
#include "workcell/job/job.hpp"
#include "workcell/report/output_folder.hpp"

namespace workcell::cli {

namespace {

std::atomic<bool> g_cancel{false};
volatile std::sig_atomic_t g_signal = 0;
std::string g_command;
std::atomic<int> g_input_fd{-1};

extern "C" void onSignal(int sig) {
  g_signal = sig;
  g_cancel.store(true);
  // only async-signal-safe calls here: the blocked reader then sees the end of its input
  const int fd = g_input_fd.load();
  if (fd >= 0) {
    const int null = open("/dev/null", O_RDONLY);
    if (null >= 0) {
      dup2(null, fd);
      close(null);
    }
  }
}

std::string& interruptedNote() {
  static std::string note = "the unfinished output was removed and earlier outputs are as they were";
  return note;
}

int interruptedExit() {
  const int sig = g_signal == 0 ? SIGINT : static_cast<int>(g_signal);
  std::cerr << "workcell: stopped by " << (sig == SIGTERM ? "SIGTERM" : "SIGINT") << "; " << interruptedNote() << "\n";
  return 128 + sig;
}

}  // namespace

void installSignalHandlers() {
  struct sigaction sa {};
  sa.sa_handler = onSignal;
  sigemptyset(&sa.sa_mask);
  // no SA_RESTART: a blocking read (the text channel) returns, so the run can stop
  sa.sa_flags = 0;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  std::signal(SIGPIPE, SIG_IGN);
  std::signal(SIGXFSZ, SIG_IGN);
}

const std::atomic<bool>& cancelFlag() { return g_cancel; }

void setInterruptedNote(std::string note) { interruptedNote() = std::move(note); }

void setInterruptibleInput(int fd) { g_input_fd.store(fd); }

void clearCancel() { g_cancel.store(false); }

void setCommandLine(int argc, char** argv) {
  g_command.clear();
  for (int i = 0; i < argc; ++i) {
    if (i > 0) g_command += ' ';
    const std::string arg = argv[i];
    if (i > 1 && std::string(argv[i - 1]) == "--token") {
      g_command += "***";
    } else if (arg.rfind("--token=", 0) == 0) {
      g_command += "--token=***";
    } else {
      g_command += arg;
    }
  }
}

const std::string& commandLine() { return g_command; }

bool isInputError(const std::exception& e) {
  return dynamic_cast<const job::JobError*>(&e) != nullptr || dynamic_cast<const bt::RuntimeError*>(&e) != nullptr ||
         dynamic_cast<const report::OutputRefused*>(&e) != nullptr ||
         dynamic_cast<const report::TextChannelError*>(&e) != nullptr ||
         // a bad argument or setting found by a library (an unknown camera, say)
         dynamic_cast<const std::invalid_argument*>(&e) != nullptr;
}

void guarded(const std::function<int()>& command) {
  int code = 0;
  try {
    code = command();
    if (g_cancel.load()) code = interruptedExit();
  } catch (const episode::Interrupted&) {
    code = interruptedExit();
  } catch (const std::exception& e) {
    // a failed write or anything else (frames that cannot be written, say) is a failed run, reported,
    // never an abort; the unfinished outputs are gone with the stack
    const bool input = isInputError(e);
    const bool write = dynamic_cast<const report::WriteError*>(&e) != nullptr;
    std::cerr << (input || write ? "" : "workcell: ") << e.what() << "\n";
    code = input ? 2 : 1;
  }
  throw CLI::RuntimeError(code);
}

}  // namespace workcell::cli
