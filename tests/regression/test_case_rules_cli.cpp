// The case file's rules across keys through the CLI (io/case_rules.hpp; each rule's own test is
// unit/io/test_case_rules.cpp): exit code 2, the keys named in the log, no output folder.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "support/scratch.hpp"

namespace drpack {
namespace {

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
