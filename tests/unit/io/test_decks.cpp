// The ready-to-run decks' contents: the law mapped as PEERS.md measured it, the platen at the
// stress the state carries, every sphere written back exactly (PFC3D, which cannot be run here,
// is checked this way only; the other three are run in regression/test_peer_decks).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <regex>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/io/deck.hpp"
#include "drpack/protocol/specimen.hpp"
#include "support/builders.hpp"

namespace drpack {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), {}};
}

// A column of 3 spheres pressed between the floor and a platen by springs of known force.
struct Column {
  double r = 1.0e-3, kw = 1.0e7, force = 2.0;
  SpecimenState s;
  Container box;
  Column() {
    s.gravity = {};
    s.particle_law = ContactLaw(test::contact(1.0e6, 4.0e5, 0.5, 0.5));
    const double overlap = force / 1.0e6, wall_overlap = force / kw;
    double z = r - wall_overlap;
    for (int k = 0; k < 3; ++k, z += 2 * r - overlap) s.particles.add({r, r, z}, r, test::density);
    const double top = z - (2 * r - overlap) + r - wall_overlap;
    box = {2 * r, 2 * r, top};
    test::add_box(s, box.lx, box.ly, box.lz, test::contact(kw, 4.0e6, 0.8, 0.5));
    for (Wall& w : s.walls)
      if (w.normal.z < 0) w.name = platen_wall;
  }
};

TEST(Decks, StateGivesThePlatenAndItsStress) {
  Column c;
  const Deck d = deck_of_state(c.s, c.box, test::density, "a column");
  ASSERT_TRUE(d.platen);
  EXPECT_DOUBLE_EQ(d.platen->height, c.box.lz);
  EXPECT_NEAR(d.platen->stress, c.force / (c.box.lx * c.box.ly), 1e-9 * c.force / (c.box.lx * c.box.ly));
  EXPECT_EQ(d.particle.friction, 0.5);
  EXPECT_EQ(d.wall.normal_stiffness, c.kw);
  EXPECT_GT(d.specimen.box.lz, d.platen->height);  // room for the platen to move
  EXPECT_EQ(d.specimen.radius.size(), 3u);
}

class DeckFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path().string() + "/drpack-deck-unit-" + std::to_string(::getpid());
    fs::remove_all(dir_);
    deck_ = deck_of_state(column_.s, column_.box, test::density, "a column");
  }
  void TearDown() override { fs::remove_all(dir_); }
  Column column_;
  Deck deck_;
  std::string dir_;
};

TEST_F(DeckFiles, LammpsUsesTsujiDampingAndCarriesTheLoad) {
  const std::string text = slurp(write_deck(dir_, deck_, DeckFormat::lammps));
  EXPECT_NE(
      text.find("pair_coeff * * hooke 1000000 0.0769386997 tangential linear_history 400000 0.632455532 0.5 "
                "damping tsuji"),
      std::string::npos)
      << text;
  EXPECT_NE(
      text.find("granular hooke 10000000 0.0769386997 tangential linear_history 4000000 0.632455532 0.8"),
      std::string::npos);
  const double load = deck_.platen->stress * column_.box.lx * column_.box.ly;
  EXPECT_NE(text.find(fmt::format("variable platen_force equal -c_on_grains-{:.9g}", load)),
            std::string::npos);
  EXPECT_TRUE(fs::exists(dir_ + "/specimen.data"));
}

// A periodic cell: LAMMPS and LIGGGHTS get periodic boundaries in x and y and no side walls, the
// spheres wrapped into the cell; YADE and PFC (walled boxes only, so far) are refused by name.
TEST_F(DeckFiles, APeriodicCellGetsPeriodicBoundariesOrARefusal) {
  Container cell = column_.box;
  cell.shape = &periodic_shape();
  cell.lx = cell.ly = 10.0 * column_.r;
  SpecimenState& s = column_.s;
  std::erase_if(s.walls, [](const Wall& w) { return w.normal.z == 0.0; });  // floor and platen only
  s.cell = cell.periodic_cell();
  s.particles.position[0].x -= cell.lx;  // strayed out through a face since the last wrap
  const Deck d = deck_of_state(s, cell, test::density, "a periodic column");
  for (DeckFormat f : {DeckFormat::lammps, DeckFormat::liggghts}) {
    const std::string text = slurp(write_deck(dir_ + "/" + deck_format_name(f), d, f));
    const SpecimenData data =
        read_specimen(dir_ + "/" + deck_format_name(f) + "/specimen.data", ExportFormat::lammps);
    EXPECT_NEAR(data.position[0].x, column_.r, 1e-15) << deck_format_name(f);  // wrapped into the cell
    EXPECT_NE(text.find("boundary p p f"), std::string::npos) << deck_format_name(f);
    EXPECT_EQ(text.find("xplane"), std::string::npos) << deck_format_name(f);
    EXPECT_NE(text.find("zplane 0.0"), std::string::npos) << deck_format_name(f);
  }
  for (DeckFormat f : {DeckFormat::yade, DeckFormat::pfc}) {
    EXPECT_NE(deck_unsupported(d, f).find("periodic"), std::string::npos);
    EXPECT_THROW(write_deck(dir_, d, f), InputError);
  }
}

// A cylindrical mould: LAMMPS's wall is a wall/gran/region on a cylinder region about the axis,
// LIGGGHTS's a zcylinder primitive; the platen's load is the stress on pi R^2. YADE and PFC refuse.
TEST_F(DeckFiles, AMouldGetsItsCurvedWallOrARefusal) {
  Container mould = column_.box;
  mould.shape = &cylinder_shape();
  Deck d = deck_;
  d.specimen.box = mould;
  const std::string lammps = slurp(write_deck(dir_ + "/lammps", d, DeckFormat::lammps));
  EXPECT_NE(lammps.find(fmt::format("region mould cylinder z {:.17g} {:.17g} {:.17g} EDGE EDGE side in",
                                    mould.axis().x, mould.axis().y, mould.radius())),
            std::string::npos)
      << lammps;
  EXPECT_EQ(lammps.find("xplane"), std::string::npos);
  EXPECT_NE(lammps.find(fmt::format("-c_on_grains-{:.9g}", d.platen->stress * mould.cross_section())),
            std::string::npos);
  const std::string liggghts = slurp(write_deck(dir_ + "/liggghts", d, DeckFormat::liggghts));
  EXPECT_NE(liggghts.find(fmt::format("zcylinder {:.17g} {:.17g} {:.17g}", mould.radius(), mould.axis().x,
                                      mould.axis().y)),
            std::string::npos);
  for (DeckFormat f : {DeckFormat::yade, DeckFormat::pfc})
    EXPECT_NE(deck_unsupported(d, f).find("cylindrical mould"), std::string::npos);
}

TEST_F(DeckFiles, PfcCreatesEverySphereAndTheLinearModel) {
  const std::string text = slurp(write_deck(dir_, deck_, DeckFormat::pfc));
  EXPECT_NE(
      text.find("contact cmat default type ball-ball model linear property kn 1000000 ks 400000 fric 0.5 "
                "dp_nratio 0.5 dp_sratio 0.5"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("contact cmat default type ball-facet model linear property kn 10000000"),
            std::string::npos);
  EXPECT_NE(text.find("wall servo activate true force 0 0 -"), std::string::npos);
  const std::regex ball(R"(ball create id (\d+) radius (\S+) position (\S+) (\S+) (\S+))");
  std::size_t n = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), ball); it != std::sregex_iterator();
       ++it, ++n) {
    const std::size_t i = std::stoul((*it)[1]) - 1;
    ASSERT_LT(i, deck_.specimen.radius.size());
    EXPECT_EQ(std::stod((*it)[2]), deck_.specimen.radius[i]);  // 17 digits: the same double
    EXPECT_EQ(std::stod((*it)[5]), deck_.specimen.position[i].z);
  }
  EXPECT_EQ(n, deck_.specimen.radius.size());
  EXPECT_NE(text.find(fmt::format("ball attribute density {}", test::density)), std::string::npos);
}

TEST_F(DeckFiles, EveryScriptStatesUnitsAndSource) {
  for (DeckFormat f : {DeckFormat::lammps, DeckFormat::liggghts, DeckFormat::yade, DeckFormat::pfc}) {
    const std::string text = slurp(write_deck(dir_ + "/" + deck_format_name(f), deck_, f));
    EXPECT_NE(text.find("SI units"), std::string::npos) << deck_format_name(f);
    EXPECT_NE(text.find("from a column"), std::string::npos) << deck_format_name(f);
    EXPECT_NE(text.find("held at that stress"), std::string::npos) << deck_format_name(f);
  }
}

TEST(Decks, FormatNamesRoundTrip) {
  for (DeckFormat f : {DeckFormat::lammps, DeckFormat::liggghts, DeckFormat::yade, DeckFormat::pfc})
    EXPECT_EQ(parse_deck_format(deck_format_name(f)), f);
  EXPECT_FALSE(parse_deck_format("csv"));
}

}  // namespace
}  // namespace drpack
