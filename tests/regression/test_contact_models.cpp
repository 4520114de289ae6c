// The method on Hertz-Mindlin contacts with rolling resistance (examples/hertz_mindlin.toml's
// material on the tiny kill -9 case): the deposition settles and QVC at mu_c = 0 compacts it, as
// with the paper's law. Bands: a loose porosity of a deposited bed (0.36-0.50, the core's error
// about 0.009 here), and mu_c = 0 denser than the loose state by more than twice their combined
// error, every stage converged by the stop rule. The state file carries the law: the densest
// state's law is Hertz-Mindlin with the rolling friction asked for; and a deck of it is refused
// (the decks map the linear law only).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>

#include "drpack/io/checkpoint.hpp"
#include "drpack/io/results.hpp"

namespace drpack {
namespace {

namespace fs = std::filesystem;

TEST(ContactModels, HertzMindlinWithRollingResistanceDepositsAndCompacts) {
  const std::string dir = fs::temp_directory_path().string() + "/drpack-hertz-" + std::to_string(::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ifstream in(DRPACK_SOURCE_DIR "/tests/regression/data/resume.toml");
  std::string text((std::istreambuf_iterator<char>(in)), {});
  text = std::regex_replace(text, std::regex("\\.\\./\\.\\./\\.\\./data"), DRPACK_SOURCE_DIR "/data");
  text +=
      "\n[material]\ncontact_model = \"hertz_mindlin\"\n"
      "particle = { youngs_modulus_MPa = 70000.0, poisson_ratio = 0.25, restitution = 0.5, friction = 0.8, "
      "rolling_friction = 0.1, rolling_damping = 0.3 }\n"
      "wall = { youngs_modulus_MPa = 200000.0, poisson_ratio = 0.3, restitution = 0.5, friction = 0.8, "
      "rolling_friction = 0.1, rolling_damping = 0.3 }\n";
  std::ofstream(dir + "/case.toml") << text;
  const std::string cmd = std::string("OMP_NUM_THREADS=1 ") + DRPACK_BINARY + " compact " + dir +
                          "/case.toml --mu 0 -o " + dir + "/out > " + dir + "/run.log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << "see " << dir << "/run.log";
  const StageRecord loose = read_stage_record(dir + "/out/loose/result.json");
  const StageRecord dense = read_stage_record(dir + "/out/compact/mu_0.000000/result.json");
  EXPECT_TRUE(loose.converged);
  EXPECT_TRUE(dense.converged);
  const PorosityEstimate& nl = loose.porosity_for_dr;
  const PorosityEstimate& nd = dense.porosity_for_dr;
  EXPECT_GT(nl.value, 0.36);
  EXPECT_LT(nl.value, 0.50);
  EXPECT_GT(nl.value - nd.value, 2.0 * std::hypot(nl.standard_error, nd.standard_error));
  const ContactParams law =
      read_checkpoint(dir + "/out/compact/mu_0.000000/state.drpk").specimen.particle_law.params();
  EXPECT_EQ(law.model, ContactModel::hertz_mindlin);
  EXPECT_EQ(law.rolling_friction, 0.1);
  EXPECT_EQ(law.friction, 0.0);  // QVC's mu_c
  // The decks map the linear law only: a deck of this state is refused, naming why.
  const std::string deck = std::string(DRPACK_BINARY) + " export " + dir +
                           "/out/compact/mu_0.000000/state.drpk --format lammps-deck -o " + dir + "/deck > " +
                           dir + "/deck.log 2>&1";
  EXPECT_NE(std::system(deck.c_str()), 0);
  std::ifstream log(dir + "/deck.log");
  EXPECT_NE(std::string(std::istreambuf_iterator<char>(log), {}).find("Hertz-Mindlin"), std::string::npos);
  EXPECT_FALSE(fs::exists(dir + "/deck/in.lammps"));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace drpack
