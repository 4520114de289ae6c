// drpack: the command line. Parses, calls the library, maps errors to exit codes:
// 0 done, 2 bad input (names the field), 3 the simulation could not go on, 130 stopped by SIGINT or
// SIGTERM after a checkpoint, 1 anything else.
#include <fmt/format.h>
#include <spdlog/spdlog.h>
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "commands.hpp"
#include "drpack/core/error.hpp"
#include "drpack/core/version.hpp"
#include "drpack/protocol/stage.hpp"
#ifdef DRPACK_HAVE_LAMMPS
#include "drpack/engine/lammps_link.hpp"
#include "drpack/pipeline/pipeline.hpp"
#endif

namespace {
// The first SIGINT or SIGTERM asks the running stage to checkpoint and stop; a second one, for a
// user who does not want to wait, ends the process at once (the last checkpoint still resumes).
void on_stop_signal(int sig) {
  if (drpack::stop_requested()) {
    std::signal(sig, SIG_DFL);
    std::raise(sig);
  }
  drpack::request_stop();
}
// OpenMP threads that spin while they wait at a barrier take the core their partner needs when
// other work shares the machine: beside busy processes 2 threads ran far slower than 1, while a
// short spin (GOMP_SPINCOUNT=1000) costs an idle machine about its run-to-run noise (measured:
// docs/PERFORMANCE.md, "On a machine shared with other work: a short OpenMP spin by default").
// libgomp reads its settings when it loads, before main, so drpack sets the short spin and starts
// itself again, once; a user's own OMP_WAIT_POLICY or GOMP_SPINCOUNT is left as it is.
void prefer_short_openmp_spin(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") || std::getenv("GOMP_SPINCOUNT")) return;
  ::setenv("GOMP_SPINCOUNT", "1000", 1);
  ::execv("/proc/self/exe", argv);  // returns only on failure: go on with libgomp's defaults
}

#ifdef DRPACK_HAVE_LAMMPS
// A rank other than 0 that runs its group's share of the sweep under mpirun: it takes a stop
// request as rank 0 does (its compactions checkpoint and stop), and serves again after.
std::string share_of_sweep(int group, const std::string& payload) {
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::string reply = drpack::sweep_share(group, payload);
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  return reply;
}
#endif
}  // namespace

int main(int argc, char** argv) {
  prefer_short_openmp_spin(argv);
#ifdef DRPACK_HAVE_LAMMPS
  // Under mpirun the ranks other than 0 only serve the LAMMPS engine's calls (lammps_link.hpp).
  if (drpack::serve_lammps_ranks(share_of_sweep)) return 0;
  struct Release {
    ~Release() { drpack::release_lammps_ranks(); }
  } release;
#endif
  CLI::App app{"drpack: granular specimens at any relative density (Huang et al. 2015, QVC)"};
  app.require_subcommand(1);
  app.set_version_flag("--version",
                       fmt::format("drpack {} (commit {})", DRPACK_VERSION, drpack::build_commit()));
  drpack::cli::register_commands(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  try {
    drpack::cli::dispatch(app);
  } catch (const drpack::Interrupted& e) {
    spdlog::warn("interrupted: {}. Run the same command again to resume.", e.what());
    return 130;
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
