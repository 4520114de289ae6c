// The ready-to-run decks in the real peers (Debian `lammps`, `liggghts`, `yade`): a tiny
// specimen compacted by drpack under its 14 kPa platen is taken into each code with the deck as
// it is written and held for 5 000 steps. It must stay put: the core porosity unchanged to 1e-4
// (or 0.05 of the specimen's own error, where more) beyond what drpack's own engine moves it over
// the same steps,
// the platen's stress held (its mean over the last fifth of the hold within 2 %), the grains'
// kinetic energy below 1e-4 J/kg. The peers start without drpack's tangential springs, so the
// specimen first resettles by a micrometre or so; that is what the tolerances allow. A test skips
// where its code is not installed. scripts/studies/decks_hold.sh runs the same tests on another state
// (DRPACK_DECK_STATE) for longer (DRPACK_DECK_STEPS): docs/decks.md.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "drpack/analysis/core_porosity.hpp"
#include "drpack/analysis/periodic_images.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/io/deck.hpp"
#include "drpack/io/specimen_file.hpp"
#include "support/tiny_compaction.hpp"

namespace drpack {
namespace {

namespace fs = std::filesystem;

bool installed(const char* program) {
  return std::system(fmt::format("command -v {} >/dev/null 2>&1", program).c_str()) == 0;
}

// step time ke stress z, as the thermo lines print them
const std::regex thermo_row(R"(^\s*(\d+\s+[-0-9.eE+]+\s+[-0-9.eE+]+\s+[-0-9.eE+]+\s+[-0-9.eE+]+)\s*$)");

class PeerDecks : public ::testing::Test {
 protected:
  // CTest runs each test in a process of its own: the compacted specimen is made once per CTest
  // run (a folder marked with the parent's pid; the stage cache reuses it) instead of per test.
  static void SetUpTestSuite() {
    root_ = (fs::path(DRPACK_BINARY).parent_path() / "test-fixtures" / "peer-decks").string();
    const std::string run = std::to_string(::getppid());
    std::ifstream marker_in(root_ + "/run");
    std::string marked;
    std::getline(marker_in, marked);
    if (marked != run) {
      fs::remove_all(root_);
      fs::create_directories(root_);
      std::ofstream(root_ + "/run") << run << "\n";
    }
    if (const char* given = std::getenv("DRPACK_DECK_STATE")) {
      state_ = given;
      return;
    }
    std::ifstream in(DRPACK_SOURCE_DIR "/tests/regression/data/resume.toml");
    std::string text((std::istreambuf_iterator<char>(in)), {});
    text = std::regex_replace(text, std::regex("\\.\\./\\.\\./\\.\\./data"), DRPACK_SOURCE_DIR "/data");
    std::ofstream(root_ + "/case.toml") << text;
    const std::string cmd = std::string("OMP_NUM_THREADS=1 ") + DRPACK_BINARY + " compact " + root_ +
                            "/case.toml --mu 0.5 -o " + root_ + "/out >> " + root_ + "/run.log 2>&1";
    ASSERT_EQ(std::system(cmd.c_str()), 0);
    state_ = root_ + "/out/compact/mu_0.500000/state.drpk";
  }

  // A tiny case compacted as its own regression test compacts it (support/tiny_compaction.hpp):
  // after that test, the stage cache reuses its stages.
  static std::string compacted(const std::string& name, const std::string& folder) {
    const test::TinyCompaction run = test::compact_tiny_case(name, folder, /*fresh=*/false);
    EXPECT_EQ(run.status, 0) << "see " << run.out << ".log";
    return run.state();
  }

  // The LAMMPS and LIGGGHTS decks of a state in a container only those two rebuild.
  void hold_in_lammps_and_liggghts(const std::string& state, const std::string& what) {
    if (!installed("lmp") && !installed("liggghts")) GTEST_SKIP() << "neither lmp nor liggghts installed";
    if (installed("lmp"))
      expect_static(run(DeckFormat::lammps, "lmp -in in.lammps -log none", thermo_row, "after.dump", state),
                    ("LAMMPS, " + what).c_str());
    if (installed("liggghts"))
      expect_static(
          run(DeckFormat::liggghts, "liggghts -in in.liggghts -log none", thermo_row, "after.dump", state),
          ("LIGGGHTS, " + what).c_str());
  }

  struct Hold {
    std::vector<std::vector<double>> rows;  // step, time, kinetic energy (J), platen stress (Pa), platen z
    std::vector<Vec3> after;
  };

  // Writes the deck, runs `command` in its folder, and reads what it printed and left.
  Hold run(DeckFormat format, const std::string& command, const std::regex& row, const std::string& after,
           const std::string& state = state_) {
    // Each state its own folders: the resume case's, or that of the case it was compacted from.
    const std::string label =
        state == state_ ? ""
                        : "-" + fs::path(state).parent_path().parent_path().parent_path().filename().string();
    const std::string dir = root_ + "/" + deck_format_name(format) + label;
    const SpecimenFile f = read_specimen_file(state);
    held_ = read_checkpoint(state).specimen;
    resolution_ = 0.0;
    if (std::ifstream result(fs::path(state).parent_path() / "result.json"); result)
      resolution_ = nlohmann::json::parse(result).value("porosity_for_dr_standard_error", 0.0);
    deck_ = deck_of_state(held_, f.data.box, f.data.density, state);
    if (const char* steps = std::getenv("DRPACK_DECK_STEPS")) deck_.hold_steps = std::stoi(steps);
    write_deck(dir, deck_, format);
    const std::string cmd = "cd " + dir + " && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
                            command + " > out.txt 2>&1";
    EXPECT_EQ(std::system(cmd.c_str()), 0) << "see " << dir << "/out.txt";
    Hold h;
    std::ifstream out(dir + "/out.txt");
    for (std::string line; std::getline(out, line);) {
      std::smatch m;
      if (!std::regex_search(line, m, row)) continue;
      std::istringstream words(m[1].str());
      std::vector<double> v;
      for (double x; words >> x;) v.push_back(x);
      if (v.size() == 5) h.rows.push_back(v);
    }
    std::ifstream a(dir + "/" + after);
    bool atoms = after.ends_with(".txt");  // YADE's x y z r, after a comment line
    for (std::string line; std::getline(a, line);) {
      if (line.starts_with("ITEM: ATOMS")) {
        atoms = true;
        continue;
      }
      if (!atoms || line.starts_with("#")) continue;
      std::istringstream words(line);
      std::vector<double> v;
      for (double x; words >> x;) v.push_back(x);
      if (v.size() == 5) h.after.push_back({v[1], v[2], v[3]});  // id x y z r
      if (v.size() == 4) h.after.push_back({v[0], v[1], v[2]});  // x y z r
    }
    return h;
  }

  void expect_static(const Hold& h, const char* code) const {
    ASSERT_GE(h.rows.size(), 40u);
    ASSERT_EQ(h.after.size(), deck_.specimen.radius.size());
    // The case's core: 0.5 d_max in from the walls, the floor and the platen.
    const double r_max = *std::max_element(deck_.specimen.radius.begin(), deck_.specimen.radius.end());
    const Box3 core = core_region(deck_.specimen.box, deck_.platen->height, r_max);
    const BlockLayout one{1, 1, 1};
    const auto core_porosity = [&](const std::vector<Vec3>& x) {  // a periodic cell's through its images
      const ImagedPacking p =
          with_lateral_images(x, deck_.specimen.radius, deck_.specimen.box.periodic_cell(), 2 * r_max);
      return measure_core(p.positions, p.radii, {}, core, one).porosity.value;
    };
    const double before = core_porosity(deck_.specimen.position);
    const double now = core_porosity(h.after);
    // Beyond what drpack's own engine moves the state over the same steps (a state its stop rule
    // called resolved may still creep), the peers' resettling: 1e-4, or a twentieth of what the
    // specimen resolves (its core porosity's error) where that is more. The periodic cell carries
    // its load through fewer, frictional contacts, and resettled there by 2e-4, a thirtieth of its
    // error of 0.006.
    SpecimenState own = held_;
    set_time_step(own, deck_.time_step, DashpotTiming::centred);
    OwnEngine engine;
    engine.advance(own, static_cast<std::uint64_t>(deck_.hold_steps));
    const double own_drift = core_porosity(own.particles.position) - before;
    EXPECT_NEAR(now, before, std::max(1e-4, 0.05 * resolution_) + std::fabs(own_drift))
        << "drpack's own drift " << own_drift << ", the specimen's error " << resolution_;
    double stress = 0.0;
    const std::size_t from = h.rows.size() - h.rows.size() / 5;
    for (std::size_t k = from; k < h.rows.size(); ++k) stress += h.rows[k][3];
    stress /= static_cast<double>(h.rows.size() - from);
    EXPECT_NEAR(stress, deck_.platen->stress, 0.02 * deck_.platen->stress);
    double mass = 0.0;
    for (double r : deck_.specimen.radius) mass += deck_.specimen.density * 4.0 / 3.0 * M_PI * r * r * r;
    EXPECT_LT(h.rows.back()[2] / mass, 1e-4);
    std::cout << fmt::format(
        "deck hold, {}: {} spheres, {} steps: core porosity {:.6f} -> {:.6f} ({:+.2e}); platen stress {:.1f} "
        "Pa "
        "(last fifth) against {:.1f} ({:+.2f} %); platen moved {:+.3g} m; kinetic energy {:.3g} J/kg\n",
        code, deck_.specimen.radius.size(), deck_.hold_steps, before, now, now - before, stress,
        deck_.platen->stress, 100.0 * (stress / deck_.platen->stress - 1.0),
        h.rows.back()[4] - h.rows.front()[4], h.rows.back()[2] / mass);
  }

  static std::string root_, state_;
  SpecimenState held_;
  double resolution_ = 0.0;  // the held state's core porosity error, when its result.json is there
  Deck deck_;
};

std::string PeerDecks::root_, PeerDecks::state_;

TEST_F(PeerDecks, LammpsHoldsTheSpecimenUnderItsPlaten) {
  if (!installed("lmp")) GTEST_SKIP() << "lmp not installed";
  const Hold h = run(DeckFormat::lammps, "lmp -in in.lammps -log none", thermo_row, "after.dump");
  ASSERT_TRUE(deck_.platen);
  expect_static(h, "LAMMPS");
}

TEST_F(PeerDecks, LiggghtsHoldsTheSpecimenUnderItsPlaten) {
  if (!installed("liggghts")) GTEST_SKIP() << "liggghts not installed";
  const Hold h = run(DeckFormat::liggghts, "liggghts -in in.liggghts -log none", thermo_row, "after.dump");
  expect_static(h, "LIGGGHTS");
}

// A laterally periodic cell (tests/regression/data/periodic_tiny.toml at mu_c = 0.3): the decks
// set periodic boundaries in x and y and no side walls.
TEST_F(PeerDecks, LammpsAndLiggghtsHoldAPeriodicCellUnderItsPlaten) {
  const std::string state = compacted("periodic_tiny", "drpack-periodic");
  hold_in_lammps_and_liggghts(state, "periodic");
  if (!IsSkipped()) {
    EXPECT_TRUE(deck_.specimen.box.periodic_cell().active());
  }
}

// A cylindrical mould (tests/regression/data/cylinder_tiny.toml at mu_c = 0.3): LAMMPS's curved
// wall is a wall/gran/region on a cylinder region, LIGGGHTS's a zcylinder primitive.
TEST_F(PeerDecks, LammpsAndLiggghtsHoldAMouldUnderItsPlaten) {
  const std::string state = compacted("cylinder_tiny", "drpack-cylinder");
  hold_in_lammps_and_liggghts(state, "mould");
  if (!IsSkipped()) {
    EXPECT_TRUE(deck_.specimen.box.shape->round());
  }
}

TEST_F(PeerDecks, YadeHoldsTheSpecimenUnderItsPlaten) {
  if (!installed("yade")) GTEST_SKIP() << "yade not installed";
  const Hold h =
      run(DeckFormat::yade, "yade -n -x specimen.py", std::regex(R"(^drpack-hold\s+(.*)$)"), "after.txt");
  expect_static(h, "YADE");
}

}  // namespace
}  // namespace drpack
