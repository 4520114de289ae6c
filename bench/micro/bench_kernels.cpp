// Kernels in isolation: the contact law and the neighbour-list build.
#include <benchmark/benchmark.h>

#include "drpack/core/rng.hpp"
#include "drpack/neighbor/verlet_list.hpp"
#include "drpack/physics/linear_spring_dashpot.hpp"

namespace drpack {
namespace {

void BM_ContactLaw(benchmark::State& state) {
  const LinearSpringDashpot law(ContactParams{});
  const ContactGeometry g = sphere_sphere({0, 0, 0}, 2e-3, {3.99e-3, 1e-5, 0}, 2e-3);
  Vec3 spring{1e-7, 2e-7, 0};
  for (auto _ : state) {
    const ContactResult r = law.evaluate(g, {1e-3, 2e-3, -1e-3}, 0.006, spring, 1e-6);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ContactLaw);

void BM_NeighborListBuild(benchmark::State& state) {
  Rng rng(1);
  std::vector<Vec3> x;
  std::vector<double> r;
  for (int i = 0; i < state.range(0); ++i) {
    x.push_back({rng.uniform(0, 0.1), rng.uniform(0, 0.1), rng.uniform(0, 0.1)});
    r.push_back(rng.uniform(1.5e-3, 3.25e-3));
  }
  NeighborList list;
  for (auto _ : state) {
    build_half_list(x, r, 3e-4, list);
    benchmark::DoNotOptimize(list.index.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_NeighborListBuild)->Arg(2000)->Arg(14000);

}  // namespace
}  // namespace drpack
