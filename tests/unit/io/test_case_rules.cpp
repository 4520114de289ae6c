// The case file's rules across keys (io/case_rules.hpp): each is refused before any work, the
// error naming every key involved (regression/test_case_rules_cli: the CLI exits with 2).
#include <gtest/gtest.h>

#include <string>

#include "drpack/core/error.hpp"
#include "drpack/io/case_config.hpp"

namespace drpack {
namespace {

const std::string rule_grading = "[grading]\npoints = [[3.0, 0.0], [6.5, 100.0]]\n";

std::string rule_field_of(const std::string& text) {
  try {
    parse_case(rule_grading + text, "rules.toml", DRPACK_SOURCE_DIR);
  } catch (const InputError& e) {
    return e.field();
  }
  return "(accepted)";
}

TEST(CaseRules, TheSweepNeedsThreeDistinctFrictionsWithTheDensestState) {
  EXPECT_EQ(rule_field_of("[calibration]\nfrictions = [0.2]\n"), "calibration.frictions");  // with 0: two
  EXPECT_EQ(rule_field_of("[calibration]\nfrictions = [0.0, 0.0, 0.1, 0.1]\n"), "calibration.frictions");
  EXPECT_EQ(rule_field_of("[calibration]\nfrictions = [0.1, 0.4]\n"), "(accepted)");  // 0 is added
}

TEST(CaseRules, EachRepeatOfTheLooseStateHasASeedOfItsOwn) {
  EXPECT_EQ(rule_field_of("[placement]\nseed = 3\nrepeat_seeds = [3]\n"),
            "placement.repeat_seeds, placement.seed");
  EXPECT_EQ(rule_field_of("[placement]\nrepeat_seeds = [2, 2]\n"), "placement.repeat_seeds, placement.seed");
  EXPECT_EQ(rule_field_of("[placement]\nrepeat_seeds = [2, 3]\n"), "(accepted)");
}

TEST(CaseRules, TheRevDiametersDiffer) {
  EXPECT_EQ(rule_field_of("[measurement]\nrev_dmax = [1.0, 2.0, 1.0]\n"), "measurement.rev_dmax");
}

// The default load (14 kPa and the bed's weight, about 15.6 kPa at the floor of the default box)
// on the 6.5 mm spheres: a mean contact force of about 0.53 N, 8 times that at the strongest. A
// linear pair spring of 1e3 N/m would overlap them by more than a radius; 1e5 N/m by 0.04 of it.
TEST(CaseRules, ALoadThatOverlapsTheSpheresBeyondTheLimitIsRefused) {
  EXPECT_EQ(rule_field_of("[material]\nparticle = { kn = 1.0e3 }\n"),
            "compaction.stress, material.particle.kn, engine.max_overlap_fraction");
  EXPECT_EQ(rule_field_of("[material]\nwall = { kn = 1.0e3 }\n"),
            "compaction.stress, material.wall.kn, engine.max_overlap_fraction");
  EXPECT_EQ(rule_field_of("[material]\nparticle = { kn = 1.0e5 }\n"), "(accepted)");
  EXPECT_EQ(rule_field_of("[material]\nparticle = { kn = 1.0e5 }\n[engine]\nmax_overlap_fraction = 0.01\n"),
            "compaction.stress, material.particle.kn, engine.max_overlap_fraction");
  // Hertz-Mindlin: E = 1 MPa gives the strongest contact an overlap of about 0.3 R; 70 GPa of 1e-4.
  EXPECT_EQ(
      rule_field_of("[material]\ncontact_model = \"hertz_mindlin\"\nparticle = { youngs_modulus = 1.0e6 }\n"),
      "compaction.stress, material.particle.youngs_modulus, engine.max_overlap_fraction");
  EXPECT_EQ(rule_field_of(
                "[material]\ncontact_model = \"hertz_mindlin\"\nparticle = { youngs_modulus = 7.0e10 }\n"),
            "(accepted)");
}

// About 3e9 spheres (a 10 m cube of these sizes at porosity 0.8) need terabytes.
TEST(CaseRules, ACaseLargerThanTheMachinesMemoryIsRefused) {
  EXPECT_EQ(
      rule_field_of("[container]\nx = 10.0\ny = 10.0\nz = 10.0\n[placement]\nmax_spheres = 1000000000000\n"),
      "container, grading, calibration.parallel_runs");
}

TEST(CaseRules, TheVibrationTableNeedsFixedSideWalls) {
  EXPECT_EQ(rule_field_of("[container]\nshape = \"periodic\"\n[vibration]\nenabled = true\n"),
            "container.shape, vibration");
  EXPECT_EQ(rule_field_of("[container]\nshape = \"periodic\"\n"), "(accepted)");  // no table asked for
  EXPECT_EQ(rule_field_of("[vibration]\nenabled = true\n"), "(accepted)");
}

TEST(CaseRules, TheDensestStateByTheVibrationTableNeedsFixedSideWalls) {
  EXPECT_EQ(rule_field_of("[container]\nshape = \"periodic\"\n[densest]\nmethod = \"vibration\"\n"),
            "container.shape, densest.method");
  EXPECT_EQ(rule_field_of("[densest]\nmethod = \"vibration\"\n"), "(accepted)");
  EXPECT_EQ(rule_field_of("[container]\nshape = \"periodic\"\n[densest]\nmethod = \"qvc_smooth_walls\"\n"),
            "(accepted)");
  EXPECT_EQ(rule_field_of("[densest]\nmethod = \"tapping\"\n"), "densest.method");
}

}  // namespace
}  // namespace drpack
