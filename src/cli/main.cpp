// workcell: plan and allocate work in mixed human-robot teams, from the command line.
#include <CLI/CLI.hpp>

#include <iostream>

#include "bench_commands.hpp"
#include "episode_commands.hpp"
#include "optimum_command.hpp"
#include "sweep_commands.hpp"
#include "guard.hpp"
#include "tree_commands.hpp"
#include "physics_commands.hpp"
#ifdef WORKCELL_HAS_SERVE
#include "serve_command.hpp"
#endif
#include "workcell/version.hpp"

namespace {

// names a mistyped command, which CLI11 only reports as "A subcommand is required"
bool unknownCommand(CLI::App& app, int argc, char** argv) {
  CLI::App* level = &app;
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-' || level->get_subcommands({}).empty()) return false;
    CLI::App* next = nullptr;
    std::string names;
    for (CLI::App* sub : level->get_subcommands({})) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      if (sub->get_name() == word) next = sub;
    }
    // a command with arguments of its own (sweep JOB... beside sweep merge) takes the word as one
    const auto positional = level->get_options([](const CLI::Option* o) { return o->get_positional(); });
    if (next == nullptr && !positional.empty()) return false;
    if (next == nullptr) {
      std::cerr << "workcell: unknown command '" << word << "'; expected one of: " << names << "\n";
      return true;
    }
    level = next;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  workcell::cli::installSignalHandlers();
  workcell::cli::setCommandLine(argc, argv);
  CLI::App app{"workcell: Behavior Trees that allocate tasks to human and robot workers", "workcell"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("workcell ") + workcell::kVersion);
  workcell::cli::addTreeCommands(app);
  workcell::cli::addEpisodeCommands(app);
  workcell::cli::addOptimumCommand(app);
  workcell::cli::addSweepCommands(app);
  workcell::cli::addBenchCommands(app);
#ifdef WORKCELL_HAS_SERVE
  workcell::cli::addServeCommand(app);
#endif
#ifdef WORKCELL_HAS_SIM
  // the physics executor, the frame recorder, and the benchmarks that need them
  workcell::cli::addPhysics(app);
#endif
  if (unknownCommand(app, argc, argv)) return 2;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a command's own result
  } catch (const CLI::ParseError& e) {
    // bad arguments: CLI11's message, and the usage exit code 2
    app.exit(e);
    return 2;
  }
  return 0;
}
