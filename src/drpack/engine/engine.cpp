#include "drpack/engine/engine.hpp"

#include "drpack/core/error.hpp"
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

std::unique_ptr<Engine> make_engine(EngineKind kind, const std::string& log_path) {
  if (kind == EngineKind::drpack) return std::make_unique<OwnEngine>();
#ifdef DRPACK_HAVE_LAMMPS
  return std::make_unique<LammpsEngine>(log_path);
#else
  (void)log_path;
  throw InputError("engine.backend",
                   "this drpack was built without LAMMPS: install liblammps-dev and mpi-default-dev "
                   "(Debian) and build again (CMake finds them)");
#endif
}

}  // namespace drpack
