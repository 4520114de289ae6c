// Times one measurement of a state's core porosity (what the stop rule takes at every check):
// the best of 20, one thread, and the porosity it gives to 17 digits, so that two builds can be
// compared on the same bed (docs/PERFORMANCE.md). scripts/build.sh builds it (scripts/CMakeLists.txt):
//   OMP_NUM_THREADS=1 build/time_core_measurement RUN/loose/state.drpk
// The core is the default one (margin one d_max, blocks of at least 1.5 d_max) under a free surface.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>

#include "drpack/analysis/packing.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/io/specimen_file.hpp"

using namespace drpack;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s STATE.drpk\n", argv[0]);
    return 2;
  }
  const SpecimenFile f = read_specimen_file(argv[1]);
  const Checkpoint c = read_checkpoint(argv[1]);
  const auto& p = c.specimen.particles;
  const AnalysisSettings settings;
  double best = 1e9, porosity = 0.0;
  for (int k = 0; k < 20; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    porosity =
        measure_core_porosity(p.position, p.radius, settings, {f.data.box, std::nullopt}).porosity.value;
    best = std::min(best, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::printf("best of 20: %.3f ms, core porosity %.17g\n", 1e3 * best, porosity);
}
