// drpack: the command line. Parses, calls the library, maps errors to exit codes:
// 0 done, 2 bad input (names the field), 3 the simulation could not go on, 1 anything else.
#include <CLI/CLI.hpp>
#include <spdlog/spdlog.h>

#include <cstdio>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "drpack/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"drpack: granular specimens at any relative density (Huang et al. 2015, QVC)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", DRPACK_VERSION);
  drpack::cli::register_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  try {
    drpack::cli::dispatch(app);
  } catch (const drpack::InputError& e) {
    spdlog::error("invalid input: {}", e.what());
    return 2;
  } catch (const drpack::SimulationError& e) {
    spdlog::error("simulation stopped: {}", e.what());
    return 3;
  } catch (const std::exception& e) {
    spdlog::error("{}", e.what());
    return 1;
  }
  return 0;
}
