// densest.method = "vibration" end to end through `drpack run` (issue #30;
// tests/regression/data/densest_vibration_tiny.toml): n_min is the vibration table's state, the
// summary says so, and QVC at mu_c = 0 is then a point of the sweep like the others, not Dr = 1 by
// definition. The table runs 0.25 s here, far from its stop rule: this checks the plumbing, not
// the densest state (docs/RESULTS.md, "The densest state").
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "drpack/io/checkpoint.hpp"
#include "drpack/io/results.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack {
namespace {

TEST(DensestByVibration, TheTablesStateIsNMinAndQvcAtZeroAPointOfTheSweep) {
  const std::string out = (std::filesystem::temp_directory_path() / "drpack-densest-vibration").string();
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(DRPACK_BINARY) +
                          " run " DRPACK_SOURCE_DIR "/tests/regression/data/densest_vibration_tiny.toml -o " +
                          out + " > " + out + ".log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out << ".log";
  const RunSummary s = read_summary(out + "/summary.json");
  EXPECT_EQ(s.densest_method, "vibration");
  const StageRecord table = read_stage_record(out + "/vibration/result.json");
  ASSERT_TRUE(s.dense);
  EXPECT_EQ(s.dense->porosity.value, table.porosity_for_dr.value);
  EXPECT_NEAR(s.dense->simulated_time, 0.25, 0.01);
  ASSERT_TRUE(s.loose);
  EXPECT_LT(s.dense->porosity.value, s.loose->porosity.value);
  ASSERT_EQ(s.sweep.size(), 3u);
  EXPECT_EQ(s.sweep.front().mu_c, 0.0);
  EXPECT_TRUE(std::isfinite(s.sweep.front().dr.value));
  EXPECT_NE(s.sweep.front().dr.value, 1.0);  // measured against the table's n_min
}

// densest.method = "qvc_then_vibration" through `drpack densest`: the table starts from QVC mu_c =
// 0's end state, with the friction back at the material's 0.8 (QVC had it at 0), and runs to its
// max_time (0.1 s here: the plumbing again).
TEST(DensestByVibration, TheTableAfterQvcStartsFromQvcsStateWithTheMaterialsFriction) {
  const std::string out = (std::filesystem::temp_directory_path() / "drpack-densest-shaken").string();
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(DRPACK_BINARY) +
                          " densest " DRPACK_SOURCE_DIR
                          "/tests/regression/data/densest_shaken_tiny.toml -o " +
                          out + " > " + out + ".log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out << ".log";
  const Checkpoint qvc = read_checkpoint(out + "/compact/mu_0.000000/state.drpk");
  const Checkpoint shaken = read_checkpoint(out + "/densest/qvc_then_vibration/state.drpk");
  EXPECT_EQ(qvc.specimen.particle_law.params().friction, 0.0);
  EXPECT_EQ(shaken.specimen.particle_law.params().friction, Material{}.particle_particle.friction);
  EXPECT_EQ(shaken.stage, "vibrate after QVC mu_c=0");
  EXPECT_NEAR(read_stage_record(out + "/densest/qvc_then_vibration/result.json").simulated_time, 0.1, 0.01);
  // From QVC's state, not the loose one: the bed's first sample is QVC's end, far below the loose.
  const Checkpoint loose = read_checkpoint(out + "/loose/state.drpk");
  const auto bed = [](const Checkpoint& c) {
    return bed_height(c.specimen.particles.position, c.specimen.particles.radius);
  };
  EXPECT_LT(std::abs(bed(shaken) - bed(qvc)), 0.25 * std::abs(bed(loose) - bed(qvc)));
}

}  // namespace
}  // namespace drpack
