// The shipped quick case end to end (reduced box, about 1 800 spheres): generate, deposit,
// sweep, fit, Dr = 0.8 closed loop, re-equilibration; checked against tolerance bands.
//
// Bands and why:
// - loose porosity (measurement sphere) 0.39-0.42: the paper's 0.406-0.408 for the full box;
//   the half-size box and our reconstructed grading move it by about 0.01.
// - densest 0.33-0.36: the paper's 0.338, the reference's "0.33-0.35" plus the smaller sphere.
// - the sweep's porosity rises with mu_c (monotonic, 0.002 of slack for the sampling noise of a
//   few hundred spheres in the measurement sphere), the fit R2 > 0.9.
// - the closed loop reaches |Dr - 0.8| within the case's tolerance (0.05: one compaction of this
//   small box scatters by about that much, examples/quick.toml) and says so.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

namespace drpack {
namespace {

TEST(QuickPipeline, ReachesTheRequestedRelativeDensity) {
  const std::string out = std::filesystem::temp_directory_path().string() + "/drpack-quick-regression";
  const std::string cmd = std::string(DRPACK_BINARY) + " run " DRPACK_SOURCE_DIR "/examples/quick.toml -o " + out +
                          " > " + out + ".log 2>&1";
  std::filesystem::create_directories(out);
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << out << ".log";
  std::ifstream in(out + "/summary.json");
  const auto s = nlohmann::json::parse(in);

  EXPECT_GT(s["particles"].get<int>(), 1700);
  EXPECT_LT(s["particles"].get<int>(), 1950);
  const double loose = s["loose"]["porosity"], dense = s["dense"]["porosity"];
  EXPECT_GT(loose, 0.39);
  EXPECT_LT(loose, 0.42);
  EXPECT_GT(dense, 0.33);
  EXPECT_LT(dense, 0.36);
  EXPECT_GT(s["dense"]["cn"].get<double>(), s["loose"]["cn"].get<double>());

  double previous = 0.0;
  for (const auto& p : s["sweep"]) {
    EXPECT_GT(p["porosity"].get<double>(), previous - 0.002) << "mu_c = " << p["mu_c"];
    previous = p["porosity"];
    EXPECT_TRUE(p["converged"].get<bool>()) << "mu_c = " << p["mu_c"];
  }
  EXPECT_GT(s["fit"]["r2"].get<double>(), 0.9);
  EXPECT_GT(s["fit"]["b"].get<double>(), 0.0);
  EXPECT_GT(s["fit"]["c"].get<double>(), 0.0);

  const auto& t = s["target"];
  EXPECT_DOUBLE_EQ(t["dr_requested"].get<double>(), 0.8);
  EXPECT_DOUBLE_EQ(t["tolerance"].get<double>(), 0.05);
  EXPECT_LE(std::fabs(t["dr_achieved"].get<double>() - 0.8), 0.05);
  EXPECT_TRUE(t["within_tolerance"].get<bool>());
  EXPECT_TRUE(std::filesystem::exists(out + "/exports/target.data"));
  EXPECT_TRUE(std::filesystem::exists(out + "/report.md"));

  // A rerun reuses every stage: it must be fast and give the same summary.
  const std::string again = std::string(DRPACK_BINARY) + " run " DRPACK_SOURCE_DIR "/examples/quick.toml -o " + out +
                            " > " + out + ".rerun.log 2>&1";
  ASSERT_EQ(std::system(again.c_str()), 0);
  std::ifstream in2(out + "/summary.json");
  const auto s2 = nlohmann::json::parse(in2);
  EXPECT_EQ(s2["target"]["porosity"], s["target"]["porosity"]);
  EXPECT_EQ(s2["loose"]["porosity"], s["loose"]["porosity"]);
}

}  // namespace
}  // namespace drpack
