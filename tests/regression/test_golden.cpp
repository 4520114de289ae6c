// Golden values: a small deposition and compaction, one thread, compared quantity by quantity
// with tests/regression/data/golden.json. With one thread and the engine's flags (no FMA
// contraction, no fast-math) the run is bitwise the same on every x86-64 machine, so the band of
// each quantity is set by what a run reproduces, not by physics: any change of a law, the
// integrator, a protocol or the analysis moves them. After a reviewed change that is meant to
// move them, regenerate: DRPACK_REGENERATE_GOLDEN=1 build/tests/drpack_regression_tests
// --gtest_filter='Golden*', and bump physics_version (pipeline.hpp) if states changed.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "drpack/analysis/packing.hpp"
#include "drpack/protocol/compact.hpp"
#include "drpack/protocol/deposit.hpp"
#include "drpack/protocol/specimen.hpp"
#include "support/small_box.hpp"

namespace drpack {
namespace {

const char* golden_path = DRPACK_SOURCE_DIR "/tests/regression/data/golden.json";

nlohmann::json run_small_case() {
  const test::OneThread one_thread;
  const Container& box = test::small_box;
  SpecimenState s = test::small_box_specimen();
  DepositionSettings ds;
  ds.limits.max_time = 0.15;
  const AnalysisSettings as = test::small_box_analysis();
  StageState st;
  prepare_deposition(s, ds);
  run_deposition(s, box, ds, as, {}, st);
  const double loose_height = bed_height(s.particles.position, s.particles.radius);
  place_platen(s, box);
  set_particle_friction(s, 0.1);
  CompactionSettings cs;
  cs.limits.max_time = 0.05;
  StageState cst;
  run_compaction(s, box, cs, as, {}, cst);
  const Wall* platen = find_wall(s, platen_wall);
  const PackingAnalysis a =
      analyze_packing(s.particles.position, s.particles.radius, as, {box, -platen->offset});
  double sum_z = 0.0;
  for (const Vec3& p : s.particles.position) sum_z += p.z;
  return {{"particles", s.particles.size()},
          {"steps", s.steps},
          {"loose_bed_height_m", loose_height},
          {"platen_height_m", -platen->offset},
          {"platen_stress_pa", platen->normal_stress()},
          {"kinetic_energy_j", kinetic_energy(s)},
          {"mean_height_m", sum_z / s.particles.size()},
          {"core_porosity", a.core.porosity.value},
          {"core_porosity_standard_error", a.core.porosity.standard_error},
          {"sphere_porosity", a.primary.porosity},
          {"mean_cn", a.coordination_all.mean}};
}

TEST(Golden, SmallDepositionAndCompactionReproduceTheirValues) {
  const nlohmann::json now = run_small_case();
  if (std::getenv("DRPACK_REGENERATE_GOLDEN")) {
    nlohmann::json golden;
    for (const auto& [key, value] : now.items())
      golden[key] = {{"value", value}, {"relative_tolerance", value.is_number_integer() ? 0.0 : 1e-9}};
    std::ofstream(golden_path) << golden.dump(2) << "\n";
    GTEST_SKIP() << "regenerated " << golden_path;
  }
  std::ifstream in(golden_path);
  ASSERT_TRUE(in) << golden_path;
  const nlohmann::json golden = nlohmann::json::parse(in);
  ASSERT_EQ(golden.size(), now.size());
  for (const auto& [key, g] : golden.items()) {
    const double want = g["value"], got = now[key];
    EXPECT_NEAR(got, want, g["relative_tolerance"].get<double>() * std::fabs(want)) << key;
  }
}

}  // namespace
}  // namespace drpack
