// Continues a settled state at a fraction of the stability limit and prints the mean unbalanced
// force and the worst sphere: the table "why the automatic time step is 0.5" in
// docs/verification.md. Build and run (after scripts/build.sh):
//   g++ -O2 -std=c++20 -fopenmp -Isrc scripts/timestep_ringing.cpp -Lbuild -ldrpack_lib -lfmt -o
//   build/timestep_ringing OMP_NUM_THREADS=1 build/timestep_ringing runs/quick/loose/checkpoint.drpk 0.7
#include <cstdio>
#include <cstdlib>

#include "drpack/io/checkpoint.hpp"

using namespace drpack;

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s STATE.drpk FRACTION\n", argv[0]);
    return 2;
  }
  Checkpoint c = read_checkpoint(argv[1]);
  System& s = c.system;
  s.set_time_step(std::atof(argv[2]) * s.critical_time_step());
  for (int block = 0; block < 6; ++block) {
    s.run(5000);
    double worst = 0.0;
    std::size_t worst_i = 0;
    for (std::size_t i = 0; i < s.particles.size(); ++i) {
      const double u = norm(s.particles.force[i] + s.gravity * s.particles.mass[i]) /
                       (s.particles.mass[i] * norm(s.gravity));
      if (u > worst) worst = u, worst_i = i;
    }
    std::printf("fraction %s t %.4f unbalanced/weight %.4f worst sphere r %.3g mm: %.3g x its weight\n",
                argv[2], s.time(), s.unbalanced_force_ratio(), 1e3 * s.particles.radius[worst_i], worst);
  }
}
