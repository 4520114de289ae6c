// A laterally periodic cell end to end through the CLI (tests/regression/data/periodic_tiny.toml:
// the paper's grading in a 25 x 25 mm cell, periodic in x and y): deposition, then QVC at
// mu_c = 0.3 under the platen.
//
// What it checks, and the bands:
// - the cell keeps its spheres: every centre in the cell laterally (within the skin: positions
//   wrap at each list rebuild) and above the floor, and the contacts across its faces exist (more
//   than the same spheres have with the faces as walls);
// - both stages stop on their rule, so the platen holds 14 kPa (5 % at one instant);
// - K0 comes from the stress tensor, there being no side walls: between 0.2 and 1 (a bed at rest);
// - the core spans the whole cell laterally, and its porosity has a finite error; loose
//   0.37-0.44 and QVC at 0.3 denser than loose by less than 0.03 (one compaction of this size
//   moves porosity by 0.01-0.02; the core's error here is about 0.007).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>

#include <nlohmann/json.hpp>

#include "drpack/analysis/coordination.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/io/results.hpp"
#include "drpack/protocol/specimen.hpp"
#include "drpack/protocol/specimen_stresses.hpp"
#include "support/tiny_compaction.hpp"

namespace drpack::test_periodic_cell {
namespace {

TEST(PeriodicCellCase, DepositsAndCompactsAcrossItsFacesUnderThePlaten) {
  const test::TinyCompaction run =
      test::compact_tiny_case("periodic_tiny", "drpack-periodic", /*fresh=*/true);
  ASSERT_EQ(run.status, 0) << "see " << run.out << ".log";
  const StageRecord loose = read_stage_record(run.result("loose"));
  const StageRecord dense = read_stage_record(run.result("compact/mu_0.300000"));
  EXPECT_TRUE(loose.converged);
  EXPECT_TRUE(dense.converged);

  const Checkpoint state = read_checkpoint(run.state());
  const SpecimenState& s = state.specimen;
  const double period = 0.025;
  ASSERT_EQ(s.cell, (PeriodicCell{period, period}));
  for (const Vec3& x : s.particles.position) {
    EXPECT_GT(x.x, -s.skin);
    EXPECT_LT(x.x, period + s.skin);
    EXPECT_GT(x.y, -s.skin);
    EXPECT_LT(x.y, period + s.skin);
    EXPECT_GT(x.z, 0.0);
  }
  for (const Wall& w : s.walls) EXPECT_NE(w.normal.z, 0.0) << w.name;  // floor and platen only
  const double gap = 0.02 * 2.0 * s.particles.min_radius();
  long across = 0, walled = 0;
  for (int c : contact_counts(s.particles.position, s.particles.radius, gap, s.cell)) across += c;
  for (int c : contact_counts(s.particles.position, s.particles.radius, gap)) walled += c;
  EXPECT_GT(across, walled + 50);

  const Wall* platen = nullptr;
  for (const Wall& w : s.walls)
    if (w.name == platen_wall) platen = &w;
  ASSERT_NE(platen, nullptr);
  EXPECT_NEAR(platen->area, period * period, 1e-15);
  Container cell;
  cell.shape = &periodic_shape();
  cell.lx = cell.ly = period;
  cell.lz = 0.075;
  const SpecimenStresses st = measure_specimen_stresses(s, cell, -platen->offset);
  EXPECT_NEAR(st.vertical_wall_stress, 14e3, 0.05 * 14e3);
  EXPECT_GT(st.k0, 0.2);
  EXPECT_LT(st.k0, 1.0);

  const CoreMeasurement& core = dense.analysis.core;
  EXPECT_EQ(core.region.lo.x, 0.0);
  EXPECT_EQ(core.region.hi.x, period);
  EXPECT_TRUE(dense.analysis.wall_profile.empty());  // no side walls to keep from
  EXPECT_TRUE(std::isfinite(core.porosity.standard_error));
  // The bulk porosity below the platen counts each sphere once (not its images), and the walls'
  // looser layers lie only at the floor and the platen: it is a little above the core's.
  EXPECT_GT(dense.analysis.bulk_porosity, core.porosity.value);
  EXPECT_LT(dense.analysis.bulk_porosity, core.porosity.value + 0.05);
  EXPECT_GT(loose.porosity_for_dr.value, 0.37);
  EXPECT_LT(loose.porosity_for_dr.value, 0.44);
  EXPECT_LT(dense.porosity_for_dr.value, loose.porosity_for_dr.value + 0.005);
  EXPECT_GT(dense.porosity_for_dr.value, loose.porosity_for_dr.value - 0.03);
}

// `drpack bench` on the cell's loose bed keeps it periodic: 2 x 2 copies join across the faces,
// so the bed holds its contacts (walls at the spheres' extent cut through the spheres that wrap,
// and the run stopped at its first step on their overlap).
TEST(PeriodicCellCase, BenchTilesTheCellAndItsBedHoldsItsContacts) {
  const test::TinyCompaction run =
      test::compact_tiny_case("periodic_tiny", "drpack-periodic", /*fresh=*/false);
  ASSERT_EQ(run.status, 0) << "see " << run.out << ".log";
  const std::string out = run.out + "-bench.json", bed = run.out + "/loose/state.drpk";
  const std::string cmd = std::string(DRPACK_BINARY) + " bench --packing " + bed +
                          " --tile 2 --steps 500 --time-step 5e-7 --json > " + out + " 2> " + out + ".log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out << ".log";
  std::ifstream in(out);
  const nlohmann::json j = nlohmann::json::parse(in);
  const Checkpoint state = read_checkpoint(bed);
  EXPECT_EQ(j["particles"].get<std::size_t>(), 4 * state.specimen.particles.size());
  EXPECT_TRUE(j["periodic"].get<bool>());
  EXPECT_NEAR(j["box_m"][0].get<double>(), 0.05, 1e-12);
  // The bed's mean contacts per sphere (gap 0, across the faces), which the copies keep under
  // gravity: within 15 % after 2 500 steps (its springs are rebuilt from none).
  const double cn_state =
      coordination_stats(contact_counts(state.specimen.particles.position, state.specimen.particles.radius,
                                        0.0, state.specimen.cell))
          .mean;
  EXPECT_NEAR(j["coordination_number"].get<double>(), cn_state, 0.15 * cn_state);
}

}  // namespace
}  // namespace drpack::test_periodic_cell
