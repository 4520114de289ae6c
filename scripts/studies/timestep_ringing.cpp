// Continues a state at a fraction of the single-contact stability limit and prints, every 4 000
// steps, the mean unbalanced force and how many spheres ring: a sphere ringing at the Nyquist
// frequency flips its net force from one step to the next, so the largest step-to-step change of
// each sphere's net force over 8 steps, in its weight, is the measure (a rearrangement moves it
// too, but on other spheres each time; ringing keeps to the same one). The table "why the
// automatic time step is 0.8" in docs/verification.md. scripts/build.sh builds it
// (scripts/CMakeLists.txt):
//   OMP_NUM_THREADS=1 build/timestep_ringing LOOSE/state.drpk 0.8 100000 [lagged]
// The state is first continued for SETTLE steps at 0.5 (the wall dashpots as asked), then at
// FRACTION; `lagged` evaluates the wall dashpots at the half step, as the peers do.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "drpack/engine/own_engine.hpp"
#include "drpack/io/checkpoint.hpp"

using namespace drpack;

int main(int argc, char** argv) {
  if (argc != 4 && argc != 5) {
    std::fprintf(stderr, "usage: %s STATE.drpk FRACTION SETTLE_STEPS [lagged]\n", argv[0]);
    return 2;
  }
  Checkpoint c = read_checkpoint(argv[1]);
  SpecimenState& s = c.specimen;
  const DashpotTiming timing =
      argc == 5 && std::strcmp(argv[4], "lagged") == 0 ? DashpotTiming::lagged : DashpotTiming::centred;
  OwnEngine engine(timing);
  const double limit = critical_time_step(s);
  set_time_step(s, 0.5 * limit, timing);
  engine.advance(s, std::strtoull(argv[3], nullptr, 10));
  set_time_step(s, std::atof(argv[2]) * limit, timing);
  std::printf("limit %.4g s, dt %.4g s\n", limit, s.time_step);
  for (int block = 0; block < 10; ++block) {
    engine.advance(s, 4000);
    std::vector<Vec3> before(s.particles.force.begin(), s.particles.force.end());
    std::vector<double> change(s.particles.size(), 0.0);
    for (int k = 0; k < 8; ++k) {
      engine.advance(s, 1);
      for (std::size_t i = 0; i < s.particles.size(); ++i) {
        const double weight = s.particles.mass[i] * norm(s.gravity);
        change[i] = std::max(change[i], norm(s.particles.force[i] - before[i]) / weight);
        before[i] = s.particles.force[i];
      }
    }
    const auto worst = std::max_element(change.begin(), change.end()) - change.begin();
    const auto ringing = std::count_if(change.begin(), change.end(), [](double u) { return u > 1.0; });
    std::printf(
        "fraction %s t %.4f unbalanced/weight %.3g; step-to-step force change: worst sphere #%td (r %.3g mm) "
        "%.3g "
        "x its weight, spheres above 1 x: %td\n",
        argv[2], s.time, unbalanced_force_ratio(s), worst, 1e3 * s.particles.radius[worst], change[worst],
        ringing);
  }
}
