// The case file's rules across keys (io/case_rules.hpp): each is refused before any work, the
// error naming every key involved, and the CLI exits with 2 without writing its output folder.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "drpack/core/error.hpp"
#include "drpack/io/case_config.hpp"
#include "support/scratch.hpp"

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

// Through the CLI: exit code 2, the keys in its log, no output folder.
TEST(CaseRules, TheCliRefusesEachRuleUpFrontWithExitCode2) {
  const std::filesystem::path dir = std::filesystem::path(test::scratch_path("case-rules", "cli"));
  std::filesystem::create_directories(dir);
  const struct {
    const char* text;
    const char* keys;
  } cases[] = {
      {"[calibration]\nfrictions = [0.2]\n", "calibration.frictions"},
      {"[placement]\nrepeat_seeds = [1]\n", "placement.repeat_seeds, placement.seed"},
      {"[measurement]\nrev_dmax = [1.0, 1.0]\n", "measurement.rev_dmax"},
      {"[material]\nparticle = { kn = 1.0e3 }\n", "compaction.stress, material.particle.kn"},
      {"[container]\nshape = \"periodic\"\n[vibration]\nenabled = true\n", "container.shape, vibration"},
      {"[container]\nx = 10.0\ny = 10.0\nz = 10.0\n[placement]\nmax_spheres = 1000000000000\n",
       "container, grading, calibration.parallel_runs"},
  };
  int k = 0;
  for (const auto& c : cases) {
    const auto file = dir / ("case" + std::to_string(k) + ".toml");
    const auto out = dir / ("out" + std::to_string(k++));
    std::ofstream(file) << "[grading]\ncsv = \"" DRPACK_SOURCE_DIR "/data/grading-U153.csv\"\n" << c.text;
    const auto err = dir / "log.txt";
    const std::string cmd = std::string(DRPACK_BINARY) + " run " + file.string() + " -o " + out.string() +
                            " >" + err.string() + " 2>&1";
    const int status = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(status)) << c.keys;
    EXPECT_EQ(WEXITSTATUS(status), 2) << c.keys;
    std::ifstream in(err);
    const std::string text((std::istreambuf_iterator<char>(in)), {});
    EXPECT_NE(text.find(c.keys), std::string::npos) << text;
    EXPECT_FALSE(std::filesystem::exists(out)) << c.keys;
  }
}

}  // namespace
}  // namespace drpack
