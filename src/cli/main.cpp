// workcell: plan and allocate work in mixed human-robot teams, from the command line.
#include <CLI/CLI.hpp>

#include <iostream>

#include "bench_commands.hpp"
#include "episode_commands.hpp"
#include "tree_commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"workcell: Behavior Trees that allocate tasks to human and robot workers", "workcell"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "workcell 0.1.0");
  workcell::cli::addTreeCommands(app);
  workcell::cli::addEpisodeCommands(app);
  workcell::cli::addBenchCommands(app);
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
