// workcell: plan and allocate work in mixed human-robot teams, from the command line.
#include <CLI/CLI.hpp>

#include <iostream>

#include "bench_commands.hpp"
#include "episode_commands.hpp"
#include "guard.hpp"
#include "tree_commands.hpp"
#include "physics_commands.hpp"
#include "workcell/version.hpp"

int main(int argc, char** argv) {
  workcell::cli::installSignalHandlers();
  workcell::cli::setCommandLine(argc, argv);
  CLI::App app{"workcell: Behavior Trees that allocate tasks to human and robot workers", "workcell"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("workcell ") + workcell::kVersion);
  workcell::cli::addTreeCommands(app);
  workcell::cli::addEpisodeCommands(app);
  workcell::cli::addBenchCommands(app);
#ifdef WORKCELL_HAS_SIM
  // the physics executor, the frame recorder, and the benchmarks that need them
  workcell::cli::addPhysics(app);
#endif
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
