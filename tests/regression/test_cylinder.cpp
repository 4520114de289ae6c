// A cylindrical mould end to end through the CLI (tests/regression/data/cylinder_tiny.toml: the
// paper's grading in a 30 mm cylinder): deposition, then QVC at mu_c = 0.3 under the platen.
//
// What it checks, and the bands:
// - every sphere lies inside the mould: its centre at most r + the largest overlap a wall contact
//   may reach (the engine's 25 % of r) from the axis, and most far less;
// - both stages stop on their steady-state rule, so the platen holds 14 kPa (the rule's 2 %) on
//   the mould's cross-section pi R^2;
// - the curved wall carries a lateral stress: K0 = sigma_h / sigma_v between 0.2 and 1, as in the
//   box (a granular bed at rest);
// - the core is the square inscribed in the inset circle, and its porosity has a finite error;
//   loose 0.38-0.44 and QVC at 0.3 denser than loose by less than 0.03 (one compaction of this
//   size moves porosity by 0.01-0.02; the core's error here is about 0.01).
#include <gtest/gtest.h>

#include <cmath>

#include "drpack/io/checkpoint.hpp"
#include "drpack/io/results.hpp"
#include "drpack/protocol/specimen.hpp"
#include "drpack/protocol/specimen_stresses.hpp"
#include "support/tiny_compaction.hpp"

namespace drpack {
namespace {

TEST(CylinderMould, DepositsAndCompactsInsideItsWallUnderThePlaten) {
  const test::TinyCompaction run =
      test::compact_tiny_case("cylinder_tiny", "drpack-cylinder", /*fresh=*/true);
  ASSERT_EQ(run.status, 0) << "see " << run.out << ".log";
  const StageRecord loose = read_stage_record(run.result("loose"));
  const StageRecord dense = read_stage_record(run.result("compact/mu_0.300000"));
  EXPECT_TRUE(loose.converged);
  EXPECT_TRUE(dense.converged);

  const Checkpoint state = read_checkpoint(run.state());
  const SpecimenState& s = state.specimen;
  Container mould;
  mould.shape = &cylinder_shape();
  mould.lx = mould.ly = 0.03;
  mould.lz = 0.075;
  double deepest = 0.0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const double r = s.particles.radius[i];
    deepest = std::max(deepest, (r - mould.side_gap(s.particles.position[i])) / r);
  }
  EXPECT_LT(deepest, 0.01);  // 14 kPa on Table 1's walls: overlaps of a few 1e-4 r

  const Wall* platen = nullptr;
  for (const Wall& w : s.walls)
    if (w.name == platen_wall) platen = &w;
  ASSERT_NE(platen, nullptr);
  EXPECT_NEAR(platen->area, units::pi * 0.015 * 0.015, 1e-15);
  const SpecimenStresses st = measure_specimen_stresses(s, mould, -platen->offset);
  EXPECT_NEAR(st.vertical_wall_stress, 14e3, 0.05 * 14e3);  // one instant: the 2 % is the rule's mean
  EXPECT_GT(st.k0, 0.2);
  EXPECT_LT(st.k0, 1.0);

  const CoreMeasurement& core = dense.analysis.core;
  const double half = (0.015 - 0.5 * 2.0 * s.particles.max_radius()) / std::sqrt(2.0);
  EXPECT_NEAR(core.region.hi.x - core.region.lo.x, 2.0 * half, 1e-12);
  EXPECT_TRUE(std::isfinite(core.porosity.standard_error));
  EXPECT_GT(loose.porosity_for_dr.value, 0.38);
  EXPECT_LT(loose.porosity_for_dr.value, 0.44);
  EXPECT_LT(dense.porosity_for_dr.value, loose.porosity_for_dr.value + 0.005);
  EXPECT_GT(dense.porosity_for_dr.value, loose.porosity_for_dr.value - 0.03);
}

}  // namespace
}  // namespace drpack
