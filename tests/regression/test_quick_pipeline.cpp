// The shipped quick case end to end (a laterally periodic cell 6 x 6 cm, about 2 600 spheres):
// generate, deposit, sweep, fit, Dr = 0.8 closed loop, re-equilibration; checked against
// tolerance bands.
//
// Bands and why (porosities are the core's, the default Dr measure):
// - loose 0.39-0.42: the paper's 0.406-0.408 for the full box; the core leaves out the looser
//   layers at the floor and the surface, and our reconstructed grading moves it by about 0.01.
//   Its standard error is about 0.002 here (docs/RESULTS.md); finite and below 0.006 is asked.
// - densest 0.34-0.37: the paper's 0.338 in its sphere; this cell's core is 0.347-0.350.
// - the sweep's porosity rises with mu_c (0.003 of slack: about one standard error), the
//   weighted fit has R2 > 0.98 (the paper: 0.997; ours 0.998) and reports finite errors.
// - Dr's standard error below 0.04: issue #11 asks 0.03 of the quick case, and two seeds gave
//   0.021 and 0.028; one run's error scatters with the specimen, so the band leaves room.
// - the closed loop ends within max(tolerance, 2 standard errors of Dr) of 0.8: the tolerance
//   is 0.02, but one compaction of this cell resolves Dr to about 0.025, so stopping inside
//   0.02 is partly luck (the run says so, and the test asks it to).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "drpack/io/results.hpp"

namespace drpack {
namespace {

TEST(QuickPipeline, ReachesTheRequestedRelativeDensity) {
  const std::string out = std::filesystem::temp_directory_path().string() + "/drpack-quick-regression";
  const std::string cmd = std::string(DRPACK_BINARY) + " run " DRPACK_SOURCE_DIR "/examples/quick.toml -o " +
                          out + " > " + out + ".log 2>&1";
  std::filesystem::remove_all(out);  // a fresh run: results left by an older binary must not pass
  std::filesystem::create_directories(out);
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out << ".log";
  const RunSummary s = read_summary(out + "/summary.json");

  EXPECT_GT(s.particles, 2500u);
  EXPECT_LT(s.particles, 2800u);
  ASSERT_TRUE(s.loose && s.dense && s.fit && s.target);
  const double loose = s.loose->porosity.value, dense = s.dense->porosity.value;
  EXPECT_GT(loose, 0.39);
  EXPECT_LT(loose, 0.42);
  EXPECT_GT(dense, 0.34);
  EXPECT_LT(dense, 0.37);
  for (const StateSummary* state : {&*s.loose, &*s.dense}) {
    EXPECT_GT(state->porosity.standard_error, 0.0);
    EXPECT_LT(state->porosity.standard_error, 0.006);
    EXPECT_GT(state->core_particles, 500u);
  }
  EXPECT_GT(s.dense->cn, s.loose->cn);
  // The specimen's state: the platen holds its 14 kPa (the stop rule's 2 %), the horizontal
  // stress is a fraction of the vertical (K0 from the stress tensor: 0.91-0.92 in the
  // frictionless densest state of two seeds; 0.2-1.2 is asked), and the fabric's trace is 1.
  const SpecimenState& st = s.dense->stresses;
  EXPECT_NEAR(st.vertical_wall_stress, 14e3, 0.02 * 14e3);
  EXPECT_GT(st.k0, 0.2);
  EXPECT_LT(st.k0, 1.2);
  EXPECT_NEAR(st.fabric.xx + st.fabric.yy + st.fabric.zz, 1.0, 1e-12);
  EXPECT_GT(st.stress.zz, 0.0);

  double previous = 0.0;
  for (const SweepRow& p : s.sweep) {
    EXPECT_GT(p.porosity.value, previous - 0.003) << "mu_c = " << p.mu_c;
    previous = p.porosity.value;
    EXPECT_TRUE(p.converged) << "mu_c = " << p.mu_c;
  }
  const FitSummary& fit = *s.fit;
  EXPECT_GT(fit.r2, 0.98);
  EXPECT_GT(fit.b, 0.0);
  EXPECT_GT(fit.c, 0.0);
  for (double e : {fit.a_standard_error, fit.b_standard_error, fit.c_standard_error}) EXPECT_GT(e, 0.0);

  const TargetSummary& t = *s.target;
  EXPECT_DOUBLE_EQ(t.dr_requested, 0.8);
  EXPECT_DOUBLE_EQ(t.tolerance, 0.02);
  const double dr_se = t.dr_achieved.standard_error;
  EXPECT_GT(dr_se, 0.0);
  EXPECT_LT(dr_se, 0.04);
  EXPECT_LE(std::fabs(t.dr_achieved.value - 0.8), std::max(0.02, 2.0 * dr_se));
  EXPECT_EQ(t.within_tolerance, std::fabs(t.dr_achieved.value - 0.8) <= 0.02);
  EXPECT_FALSE(t.tolerance_resolvable);  // this cell resolves about 0.025: it must say so
  EXPECT_TRUE(std::filesystem::exists(out + "/loose/profile_height.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/loose/profile_wall.csv"));
  EXPECT_TRUE(std::filesystem::exists(out + "/exports/target.data"));
  EXPECT_TRUE(std::filesystem::exists(out + "/exports/target_lammps-deck/in.lammps"));  // a default export
  EXPECT_TRUE(std::filesystem::exists(out + "/report.md"));

  // A rerun reuses every stage: it must be fast and give the same summary.
  const std::string again = std::string(DRPACK_BINARY) +
                            " run " DRPACK_SOURCE_DIR "/examples/quick.toml -o " + out + " > " + out +
                            ".rerun.log 2>&1";
  ASSERT_EQ(std::system(again.c_str()), 0);
  const RunSummary s2 = read_summary(out + "/summary.json");
  EXPECT_EQ(s2.target->porosity.value, t.porosity.value);
  EXPECT_EQ(s2.loose->porosity.value, loose);
}

}  // namespace
}  // namespace drpack
