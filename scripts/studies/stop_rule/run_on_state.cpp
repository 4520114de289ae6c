// Continues a finished compaction (its state.drpk) under the same servo platen and friction past
// its stop, and prints the core porosity with its error every 10 ms: what the porosity does after
// the stop rule held, in the full box where no run-on case is affordable in CI.
// scripts/build.sh builds it (scripts/CMakeLists.txt):
//   OMP_NUM_THREADS=2 build/run_on_state examples/paper.toml runs/paper/compact/mu_0.000000/state.drpk 0 0.4
#include <cstdio>
#include <cstdlib>

#include "drpack/engine/own_engine.hpp"
#include "drpack/io/case_config.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/protocol/compact.hpp"

using namespace drpack;

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s CASE.toml STATE.drpk MU EXTRA_SECONDS\n", argv[0]);
    return 2;
  }
  const CaseConfig c = read_case_file(argv[1]);
  Checkpoint ck = read_checkpoint(argv[2]);
  SpecimenState& s = ck.specimen;
  OwnEngine engine;
  set_particle_friction(s, std::atof(argv[3]));
  Wall* platen = find_wall(s, platen_wall);
  if (!platen) return std::fprintf(stderr, "%s has no platen\n", argv[2]), 2;
  platen->motion = make_servo(s, c.compaction.servo);
  const double end = s.time + std::atof(argv[4]);
  std::printf("time,core_porosity,core_porosity_se,platen_stress\n");
  while (s.time < end) {
    const auto core = measure_core_porosity(s.particles.position, s.particles.radius, c.analysis,
                                            {c.box, platen_height(s)});
    std::printf("%.4f,%.6f,%.6f,%.1f\n", s.time, core.porosity.value, core.porosity.standard_error,
                platen->normal_stress());
    std::fflush(stdout);
    engine.advance(s, static_cast<std::uint64_t>(0.01 / s.time_step));
  }
}
