// The paper's section 3.5 gradings (examples/grading_{A,B,C}.toml) at a size CI can afford: a bed
// of 2-3 d_max square (tests/regression/data/band_X.toml, 230-370 spheres) deposited and compacted at
// mu_c = 0 through the CLI, with the example's own grading file, on one thread: the bands were
// measured on one, and beds of a few hundred spheres ran slower on two in CI (A 44 s against 19 s,
// B 45 against 15, C 91 against 74).
//
// What it checks, and the bands:
// - the sample follows its grading at the fine end: d10 within 5 % of the curve's. Not Cu: a bed
//   of 2-3 d_max holds only a few of the largest grains, and one 11 mm grain of C is a tenth of
//   the bed's mass, so d60 and Cu of so small a sample scatter by tens of percent (C: Cu 4.8 for
//   3.14); the examples' full-size samples are within a few percent (docs/RESULTS.md);
// - both stages stop on their steady-state rule, the compaction with its platen at 14 kPa (the
//   rule's 2 %): on grading C the servo once chattered there and never stopped;
// - the loose and the densest core porosity lie within 3 of their standard errors (and at least
//   0.01) of the values this commit measured, and the densest is the denser one.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>

#include <nlohmann/json.hpp>

#include "drpack/io/results.hpp"

namespace drpack {
namespace {

struct Band {
  const char* grading;
  double loose, dense;  // core porosity measured at commit 57edba5 (one thread)
};

void PrintTo(const Band& band, std::ostream* os) { *os << "grading " << band.grading; }  // names the test

class GradingBand : public ::testing::TestWithParam<Band> {};

TEST_P(GradingBand, DepositsAndCompactsWithinItsBand) {
  const Band& band = GetParam();
  const std::string out = std::filesystem::temp_directory_path().string() + "/drpack-band-" + band.grading;
  std::filesystem::remove_all(out);
  const std::string cmd = std::string(DRPACK_BINARY) +
                          " compact " DRPACK_SOURCE_DIR "/tests/regression/data/band_" + band.grading +
                          ".toml --mu 0 --threads 1 -o " + out + " > " + out + ".log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out << ".log";

  std::ifstream grading_file(out + "/loose/grading.json");
  const nlohmann::json grading = nlohmann::json::parse(grading_file);
  const double d10 = grading["curve"]["d10_mm"], sample_d10 = grading["sample"]["d10_mm"];
  EXPECT_NEAR(sample_d10, d10, 0.05 * d10);

  const StageRecord loose = read_stage_record(out + "/loose/result.json");
  const StageRecord dense = read_stage_record(out + "/compact/mu_0.000000/result.json");
  EXPECT_TRUE(loose.converged);
  EXPECT_TRUE(dense.converged) << "the compaction did not reach its steady state";
  for (const auto& [state, want] : {std::pair{&loose, band.loose}, {&dense, band.dense}}) {
    const PorosityEstimate& n = state->porosity_for_dr;
    ASSERT_TRUE(std::isfinite(n.standard_error)) << state->stage;
    EXPECT_NEAR(n.value, want, std::max(0.01, 3.0 * n.standard_error)) << state->stage;
  }
  EXPECT_LT(dense.porosity_for_dr.value, loose.porosity_for_dr.value);
}

INSTANTIATE_TEST_SUITE_P(Section35, GradingBand,
                         ::testing::Values(Band{"A", 0.3836, 0.3234}, Band{"B", 0.3417, 0.2928},
                                           Band{"C", 0.3342, 0.2220}),
                         [](const auto& info) { return std::string(info.param.grading); });

}  // namespace
}  // namespace drpack
