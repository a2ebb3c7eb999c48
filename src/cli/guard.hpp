#pragma once

#include <CLI/CLI.hpp>

#include <atomic>
#include <exception>
#include <functional>
#include <string>

namespace workcell::cli {

/// Installs the handlers of SIGINT and SIGTERM (they ask the running episode to stop, so its unfinished
/// output is removed), and ignores SIGPIPE and SIGXFSZ (a closed pipe or a file-size limit then shows
/// as a failed write, reported like any other).
void installSignalHandlers();
/// A file descriptor the run blocks reading (the text channel's reports): on SIGINT or SIGTERM it is
/// switched to /dev/null, so the blocked read ends (the C++ streams retry a read a signal interrupts).
void setInterruptibleInput(int fd);
/// True once SIGINT or SIGTERM arrived.
const std::atomic<bool>& cancelFlag();
/// What the message of an interruption says is left behind (default: the unfinished output was removed
/// and earlier outputs are as they were); a command that keeps its partial work says so here.
void setInterruptedNote(std::string note);

/// Forgets an interrupt: for a command whose work is done and that waits for Ctrl-C to end (serve).
void clearCancel();

/// Remembers the command line, for the manifest of every output folder; a --token's value is written
/// as *** (a manifest is no place for a secret).
void setCommandLine(int argc, char** argv);
const std::string& commandLine();

/// Bad input to a command: a job, tree, argument or output destination found wrong (exit code 2).
bool isInputError(const std::exception& e);

/// Runs a command and turns its outcome into the process's exit code (thrown as CLI::RuntimeError):
/// its own code; 2 with one message for bad input (job, tree, arguments, output destination); 1 for a
/// failed write or any other error of the run; 130 or 143 after SIGINT or SIGTERM.
void guarded(const std::function<int()>& command);

}  // namespace workcell::cli
