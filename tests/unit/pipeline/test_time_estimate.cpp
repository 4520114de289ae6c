#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "drpack/io/case_config.hpp"
#include "drpack/pipeline/time_estimate.hpp"

namespace drpack {
namespace {

CaseConfig shipped(const char* name) {
  return read_case_file(std::string(DRPACK_SOURCE_DIR "/examples/") + name);
}

// The placement at porosity 0.8 fills the box: a fifth of it is solid, the highest sphere at its top.
TimeRange deposition_of(const CaseConfig& c) {
  return deposition_time(c, 0.2 * c.box.cross_section() * c.box.lz, c.box.lz);
}

TEST(TimeEstimate, DepositionIsTheFallOntoTheBedThenTheSettling) {
  const CaseConfig c = shipped("paper.toml");
  const double bed = 0.2 * c.box.lz / (1.0 - 0.42), drop = c.box.lz - bed, v0 = 0.8, g = 9.81;
  const double fall = (std::sqrt(v0 * v0 + 2 * g * drop) - v0) / g;  // 0.135 s
  const TimeRange t = deposition_of(c);
  EXPECT_NEAR(t.low, fall + 0.12, 1e-12);
  EXPECT_NEAR(t.high, fall + 0.20, 1e-12);
}

TEST(TimeEstimate, RangesHoldTheStopsMeasuredOnTheReferenceCases) {
  // Deposition stops (docs/RESULTS.md): the reduced box 0.212 and 0.239 s, the 6 cm periodic cell
  // 0.212-0.229 s, the full box 0.286 s.
  for (double t : {0.212, 0.239}) {
    EXPECT_GE(t, deposition_of(shipped("reduced_box.toml")).low);
    EXPECT_LE(t, deposition_of(shipped("reduced_box.toml")).high);
  }
  for (double t : {0.212, 0.226, 0.229}) {
    EXPECT_GE(t, deposition_of(shipped("quick.toml")).low);
    EXPECT_LE(t, deposition_of(shipped("quick.toml")).high);
  }
  // The full box: the paper's grading 0.286 s; grading C's 0.326 s (docs/data/paper/runs/
  // full-C_stages/loose.json).
  for (double t : {0.286, 0.326}) {
    EXPECT_GE(t, deposition_of(shipped("paper.toml")).low);
    EXPECT_LE(t, deposition_of(shipped("paper.toml")).high);
  }
  // Compactions, by the bed's spheres (docs/data/paper/runs/{u153,full-A,full-B}.json and
  // full-C_stages/, the reduced box and the periodic cell in docs/RESULTS.md): with friction, then
  // frictionless.
  struct Stops {
    std::size_t spheres;
    std::vector<double> with_friction, frictionless;
  };
  const Stops measured[] = {
      {1827, {0.09, 0.13, 0.21, 0.221}, {0.281}},                                  // the reduced box
      {2635, {}, {0.388, 0.417, 0.505, 0.664}},                                    // the periodic cell
      {14334, {0.142, 0.143, 0.159, 0.187, 0.201, 0.245}, {0.673, 0.768, 0.794}},  // the paper's
      {21546, {0.257, 0.286, 0.293, 0.308, 0.32}, {0.859}},                        // grading B
      {25623, {0.163, 0.185, 0.222, 0.278, 0.322}, {0.711}},                       // grading A
      {37252, {0.295, 0.306, 0.333, 0.359, 0.378, 0.404}, {0.622}}};               // grading C
  for (const Stops& m : measured) {
    for (double t : m.with_friction) {
      EXPECT_GE(t, compaction_time(0.2, m.spheres).low) << m.spheres;
      EXPECT_LE(t, compaction_time(0.2, m.spheres).high) << m.spheres;
    }
    for (double t : m.frictionless) {
      EXPECT_GE(t, compaction_time(0.0, m.spheres).low) << m.spheres;
      EXPECT_LE(t, compaction_time(0.0, m.spheres).high) << m.spheres;
    }
  }
  // A range that says something: the stops of one bed with friction span 2.5 times at most.
  EXPECT_LT(compaction_time(0.2, 37252).high, 2.6 * compaction_time(0.2, 37252).low);
}

TEST(TimeEstimate, WallTimeOfTheQuickCaseHoldsItsMeasuredRun) {
  // The quick case on 2 threads took 390 s (docs/RESULTS.md); its 2 635 spheres at dt 7.1e-7 s.
  const CaseConfig c = shipped("quick.toml");
  const RunEstimate e = estimate_run(c, 2635, 0.2 * c.box.cross_section() * c.box.lz, c.box.lz, 7.1e-7);
  const TimeRange wall = wall_time(e, reference_rate_per_thread(e.spheres), 2);
  EXPECT_LT(wall.low, 390.0);
  EXPECT_GT(wall.high, 390.0);
  EXPECT_LT(wall.high, 3.0 * wall.low);  // a range that says something
}

TEST(TimeEstimate, TheSweepCannotBeFasterThanItsLongestCompactionOnOneThread) {
  const CaseConfig c = shipped("paper.toml");
  RunEstimate e = estimate_run(c, 14334, 0.2 * c.box.cross_section() * c.box.lz, c.box.lz, 7.1e-7);
  e.deposition = e.target = {};
  e.parallel_runs = 64;  // every compaction side by side, one thread each
  const double rate = 1e7;
  const TimeRange on_64 = wall_time(e, rate, 64);
  EXPECT_NEAR(on_64.high, e.sweep_longest.high / e.time_step * 14334 / rate, 1e-6 * on_64.high);
  EXPECT_LT(on_64.high, wall_time(e, rate, 1).high);
  EXPECT_NE(describe(e, 2).find("14334 spheres"), std::string::npos);
}

TEST(TimeEstimate, TheSweepRunsAtMostOneCompactionPerLaneAndPerFriction) {
  CaseConfig c = shipped("quick.toml");
  c.calibration.parallel_runs = 2;
  EXPECT_EQ(sweep_side_by_side(c, 1), 1);
  EXPECT_EQ(sweep_side_by_side(c, 8), 2);
  EXPECT_EQ(estimate_run(c, 2635, 1e-5, 0.15, 7.1e-7).parallel_runs, 2);
  c.calibration.parallel_runs = 64;
  EXPECT_EQ(sweep_side_by_side(c, 64), static_cast<int>(c.calibration.frictions.size()));
  // On LAMMPS a lane is an MPI rank: outside mpirun (this test) there is one.
  c.engine.backend = EngineKind::lammps;
  EXPECT_EQ(estimate_run(c, 2635, 1e-5, 0.15, 7.1e-7).parallel_runs, 1);
}

// The LAMMPS engine's lanes are its ranks, not its threads: outside mpirun one, and the estimate
// names them.
TEST(TimeEstimate, TheLanesAreThreadsOnDrpacksEngineAndRanksOnLammps) {
  CaseConfig c = shipped("quick.toml");
  EXPECT_EQ(run_lanes(c), omp_get_max_threads());
  RunEstimate e = estimate_run(c, 2635, 1e-5, 0.15, 7.1e-7);
  EXPECT_NE(describe(e, 2).find("per thread on 2 thread(s)"), std::string::npos);
  c.engine.backend = EngineKind::lammps;
  EXPECT_EQ(run_lanes(c), 1);
  e = estimate_run(c, 2635, 1e-5, 0.15, 7.1e-7);
  EXPECT_NE(describe(e, 4).find("per MPI rank on 4 MPI rank(s)"), std::string::npos);
  // 4 ranks in 2 groups: the stages on all 4, the sweep 2 at a time (its longest a floor).
  e.parallel_runs = 2;
  EXPECT_LT(wall_time(e, 1e7, 4).high, wall_time(e, 1e7, 1).high / 2.0);
}

// mu_c = 0 runs about three times as long as a compaction with friction: on two equal groups it
// runs alone while the other group runs the rest; on a group of one rank beside one of two, it
// goes to the two.
TEST(TimeEstimate, TheSweepsGroupsTakeTheLongestCompactionFirst) {
  using Plan = std::vector<std::vector<std::size_t>>;
  EXPECT_EQ(plan_sweep_groups({0.0, 0.1, 0.3, 0.5}, 2, 2), (Plan{{0}, {1, 2, 3}}));
  EXPECT_EQ(plan_sweep_groups({0.0, 0.3, 0.5}, 2, 3), (Plan{{1, 2}, {0}}));
  EXPECT_EQ(plan_sweep_groups({0.0, 0.3}, 1, 4), (Plan{{0, 1}}));
  // Every friction once, whatever the groups.
  const Plan four = plan_sweep_groups({0.0, 0.02, 0.05, 0.1, 0.2, 0.3, 0.5}, 4, 7);
  std::vector<std::size_t> all;
  for (const auto& g : four) all.insert(all.end(), g.begin(), g.end());
  std::sort(all.begin(), all.end());
  EXPECT_EQ(all, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6}));
}

}  // namespace
}  // namespace drpack
