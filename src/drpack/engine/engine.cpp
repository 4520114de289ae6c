#include "drpack/engine/engine.hpp"

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/engine/lammps_law.hpp"
#include "drpack/engine/own_engine.hpp"
#include "drpack/engine/rank_groups.hpp"
#ifdef DRPACK_HAVE_LAMMPS
#include "drpack/engine/lammps_engine.hpp"
#endif

namespace drpack {

bool lammps_engine_available() {
#ifdef DRPACK_HAVE_LAMMPS
  return true;
#else
  return false;
#endif
}

int first_rank_of_group(int group, int ranks, int groups) {
  return static_cast<int>(static_cast<long>(group) * ranks / groups);
}

int group_of_rank(int rank, int ranks, int groups) {
  int g = 0;
  while (g + 1 < groups && first_rank_of_group(g + 1, ranks, groups) <= rank) ++g;
  return g;
}

#ifndef DRPACK_HAVE_LAMMPS
// Without LAMMPS there is no MPI: one rank, one group (lammps_link.cpp has the real ones).
int world_ranks() { return 1; }

std::vector<std::string> run_in_rank_groups(int groups, const std::string& payload, const GroupWork& work) {
  if (groups != 1) throw InputError("calibration.parallel_runs", "one process holds one group of ranks");
  return {work(0, payload)};
}
#endif

EngineKind engine_kind(std::string_view name, const std::string& field) {
  if (name == "drpack") return EngineKind::drpack;
  if (name != "lammps")
    throw InputError(field, fmt::format("\"{}\" is not an engine: \"drpack\" or \"lammps\"", name));
  if (!lammps_engine_available())
    throw InputError(field,
                     "this drpack was built without LAMMPS: install liblammps-dev and mpi-default-dev "
                     "(Debian) and build again (CMake finds them)");
  return EngineKind::lammps;
}

const char* engine_name(EngineKind kind) { return kind == EngineKind::lammps ? "lammps" : "drpack"; }

DashpotTiming wall_dashpot_timing(EngineKind kind) {
  return kind == EngineKind::lammps ? DashpotTiming::lagged : DashpotTiming::centred;
}

void check_engine_runs(EngineKind kind, const ContactParams& law, const std::string& key) {
  if (kind != EngineKind::lammps) return;
  if (law.model != ContactModel::linear)
    throw InputError(
        "material.contact_model",
        "the LAMMPS engine runs the linear law only (engine.backend = \"drpack\" runs Hertz-Mindlin)");
  if (law.rolling_friction != 0.0)
    throw InputError(key + ".rolling_friction",
                     fmt::format("the LAMMPS engine has no rolling resistance, and this law has {} "
                                 "(engine.backend = \"drpack\" has it)",
                                 law.rolling_friction));
  lammps_granular_law(law, (key + ".damping_normal").c_str());  // a damping Tsuji's cannot give
}

std::shared_ptr<Engine> make_engine(EngineKind kind, const std::string& log_path) {
  if (kind == EngineKind::drpack) return std::make_shared<OwnEngine>();
#ifdef DRPACK_HAVE_LAMMPS
  return std::make_shared<LammpsEngine>(log_path);
#else
  (void)log_path;
  throw InputError("engine.backend",
                   "this drpack was built without LAMMPS");  // engine_kind() refused it first
#endif
}

}  // namespace drpack
