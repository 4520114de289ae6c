#include <gtest/gtest.h>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"
#include "drpack/io/case_config.hpp"

namespace drpack {
namespace {

const std::string grading = "[grading]\npoints = [[3.0, 0.0], [6.5, 100.0]]\n";

CaseConfig parse(const std::string& text) { return parse_case(text, "test.toml", DRPACK_SOURCE_DIR); }

std::string field_of(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.field();
  }
  return "(accepted)";
}

TEST(CaseConfig, UnitsConvertAtTheEdge) {
  const CaseConfig c =
      parse(grading + "[container]\nx_mm = 50\ny = 0.05\nz_mm = 150\n[compaction]\nstress_kPa = 14\n");
  EXPECT_DOUBLE_EQ(c.box.lx, 0.05);
  EXPECT_DOUBLE_EQ(c.box.ly, 0.05);
  EXPECT_DOUBLE_EQ(c.box.lz, 0.15);
  EXPECT_DOUBLE_EQ(c.compaction.servo.target_stress, 14e3);
  EXPECT_DOUBLE_EQ(c.grading_points[1].size, 6.5e-3);
  EXPECT_DOUBLE_EQ(c.resolved["container"]["x"].get<double>(), 0.05);
}

TEST(CaseConfig, ShippedExamplesParse) {
  for (const auto& entry : std::filesystem::directory_iterator(DRPACK_SOURCE_DIR "/examples"))
    if (entry.path().extension() == ".toml") {
      // A case for the LAMMPS engine is refused, by name, in a build without it.
      if (!lammps_engine_available() &&
          entry.path().filename().string().find("lammps") != std::string::npos) {
        EXPECT_THROW(read_case_file(entry.path().string()), InputError) << entry.path();
        continue;
      }
      EXPECT_NO_THROW(read_case_file(entry.path().string())) << entry.path();
    }
  const CaseConfig paper = read_case_file(DRPACK_SOURCE_DIR "/examples/paper.toml");
  EXPECT_DOUBLE_EQ(*paper.target.dr, 0.8);
  EXPECT_TRUE(paper.repeat_seeds.empty());  // the method only; the repeat seeds are commented in
  EXPECT_FALSE(paper.vibration_enabled);
}

// A command-line value (--engine) is the case file's key: checked as it is, in the resolved
// configuration the stages hash, and creating its table where the file has none.
TEST(CaseConfig, ACommandLineOverrideIsReadAsTheCasesOwnKey) {
  const std::string text = grading + "[engine]\nbackend = \"lammps\"\n";
  const CaseConfig own = parse_case(text, "test.toml", DRPACK_SOURCE_DIR, {{"engine.backend", "drpack"}});
  EXPECT_EQ(own.engine.backend, EngineKind::drpack);
  EXPECT_EQ(own.resolved["engine"]["backend"], "drpack");
  const CaseConfig fresh = parse_case(grading, "test.toml", DRPACK_SOURCE_DIR, {{"case.name", "overridden"}});
  EXPECT_EQ(fresh.name, "overridden");
  EXPECT_THROW(parse_case(grading, "test.toml", DRPACK_SOURCE_DIR, {{"engine.backend", "pfc"}}), InputError);
  try {
    parse_case(grading, "test.toml", DRPACK_SOURCE_DIR, {{"grading.points.x", "1"}});
    ADD_FAILURE() << "an override below a value was taken";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "grading.points.x");
  }
}

// Another MPI rank reads the case again from what it was read from, overrides included.
TEST(CaseConfig, ItsSourceReadsAgainAsTheSameCase) {
  const std::string text = grading + "[engine]\nbackend = \"lammps\"\n";
  const CaseConfig c = parse_case(text, "test.toml", DRPACK_SOURCE_DIR, {{"engine.backend", "drpack"}});
  const CaseConfig again = parse_case(c.source);
  EXPECT_EQ(again.resolved, c.resolved);
  EXPECT_EQ(again.engine.backend, EngineKind::drpack);
  EXPECT_EQ(again.source.name, "test.toml");
}

TEST(CaseConfig, TheLammpsEngineTakesTheLinearLawOnly) {
  if (!lammps_engine_available()) {
    EXPECT_EQ(field_of(grading + "[engine]\nbackend = \"lammps\"\n"), "engine.backend");
    return;
  }
  EXPECT_EQ(parse(grading + "[engine]\nbackend = \"lammps\"\n").engine.backend, EngineKind::lammps);
  EXPECT_EQ(
      field_of(grading + "[engine]\nbackend = \"lammps\"\n[material]\ncontact_model = \"hertz_mindlin\"\n"
                         "particle = { youngs_modulus_MPa = 7e4, poisson_ratio = 0.25, restitution = 0.5 }\n"
                         "wall = { youngs_modulus_MPa = 2e5, poisson_ratio = 0.3, restitution = 0.5 }\n"),
      "material.contact_model");
  EXPECT_EQ(
      field_of(grading + "[engine]\nbackend = \"lammps\"\n[material.particle]\nrolling_friction = 0.1\n"),
      "material.particle.rolling_friction");
  EXPECT_EQ(field_of(grading + "[engine]\nbackend = \"lammps\"\n[material.wall]\ndamping_normal = 0.9\n"),
            "material.wall.damping_normal");
  EXPECT_EQ(field_of(grading + "[engine]\nbackend = \"pfc\"\n"), "engine.backend");
}

TEST(CaseConfig, ErrorsNameTheKey) {
  EXPECT_EQ(field_of(grading + "[container]\nwidth = 3\n"), "container.width");        // unknown key
  EXPECT_EQ(field_of(grading + "[container]\nx_mm = \"wide\"\n"), "container.x_mm");   // wrong type
  EXPECT_EQ(field_of(grading + "[container]\nx_mm = -5\n"), "container.x_mm");         // negative
  EXPECT_EQ(field_of(grading + "[container]\nx_mm = 5\n"), "container.x");             // smaller than d_max
  EXPECT_EQ(field_of(grading + "[target]\ndr = 1.5\n"), "target.dr");                  // Dr outside [0, 1]
  EXPECT_EQ(field_of(grading + "[container]\nx = 0.1\nx_mm = 100\n"), "container.x");  // given twice
  EXPECT_EQ(field_of("[grading]\npoints = [[3.0, 0.0], [4.0, 70.0], [5.0, 50.0], [6.5, 100.0]]\n"),
            "grading[2]");
  EXPECT_EQ(field_of(""), "grading");  // missing
  EXPECT_EQ(field_of(grading + "[material.particle]\nfriction = -0.1\n"), "material.particle.friction");
  EXPECT_EQ(field_of(grading + "[output]\nformats = [\"pdf\"]\n"), "output.formats[0]");
}

TEST(CaseConfig, ACylinderTakesADiameterAndHoldsItsSpheresInside) {
  const std::string mould = grading + "[container]\nshape = \"cylinder\"\ndiameter_mm = 39.1\nz_mm = 240\n";
  const CaseConfig c = parse(mould +
                             "[measurement]\ncentre_mm = [19.55, 19.55, 30]\ndiameter_dmax = 4.5\n"
                             "rev_dmax = [1.0]\nblock_dmax = 0.6\n");
  EXPECT_TRUE(c.box.shape->round());
  EXPECT_DOUBLE_EQ(c.box.lx, 39.1e-3);
  EXPECT_DOUBLE_EQ(c.box.ly, 39.1e-3);
  EXPECT_NEAR(c.box.cross_section(), units::pi * 0.25 * 39.1e-3 * 39.1e-3, 1e-18);
  EXPECT_EQ(field_of(mould + "x_mm = 40\n"), "container.x");  // a cylinder has no sides
  EXPECT_EQ(field_of(grading + "[container]\ndiameter_mm = 40\n"),
            "container.diameter");  // a box no diameter
  EXPECT_EQ(field_of(grading + "[container]\nshape = \"sphere\"\n"), "container.shape");
  EXPECT_EQ(field_of(grading + "[container]\nshape = \"cylinder\"\ndiameter_mm = 6\nz_mm = 240\n"),
            "container.diameter");  // narrower than d_max
  // Inside the bounding box but through the curved wall: a 29 mm sphere off the axis.
  EXPECT_EQ(field_of(mould + "[measurement]\ncentre_mm = [16, 16, 30]\ndiameter_dmax = 4.5\nrev_dmax = "
                             "[1.0]\nblock_dmax = 0.6\n"),
            "measurement.diameter_dmax");
}

TEST(CaseConfig, APeriodicCellTakesItsPeriodsAndRefusesShortOnes) {
  const std::string cell = grading + "[container]\nshape = \"periodic\"\nx_mm = 30\ny_mm = 20\nz_mm = 150\n";
  const std::string sphere =
      "[measurement]\ncentre_mm = [15, 10, 30]\ndiameter_dmax = 2.0\nrev_dmax = [1.0]\n";
  const CaseConfig c = parse(cell + sphere);
  EXPECT_TRUE(c.box.periodic_cell().active());
  EXPECT_EQ(c.box.periodic_cell(), (PeriodicCell{30e-3, 20e-3}));
  EXPECT_DOUBLE_EQ(c.box.cross_section(), 30e-3 * 20e-3);
  EXPECT_EQ(field_of(cell + "diameter_mm = 30\n"), "container.diameter");
  // 2.5 d_max = 16.25 mm: a 16 mm period would let a sphere touch two images of another.
  EXPECT_EQ(
      field_of(grading + "[container]\nshape = \"periodic\"\nx_mm = 30\ny_mm = 16\nz_mm = 150\n" + sphere),
      "container.y");
  // The images reach one d_max beyond the faces: the measurement sphere stays in the cell.
  EXPECT_EQ(
      field_of(cell + "[measurement]\ncentre_mm = [3, 10, 30]\ndiameter_dmax = 2.0\nrev_dmax = [1.0]\n"),
      "measurement.diameter_dmax");
}

TEST(CaseConfig, EveryNumberIsFiniteAndTheGeometryHoldsBeforeAnyWork) {
  EXPECT_EQ(field_of(grading + "[container]\nx_mm = inf\n"), "container.x_mm");
  EXPECT_EQ(field_of(grading + "[compaction]\nmax_time = inf\n"), "compaction.max_time");
  EXPECT_EQ(field_of(grading + "[measurement]\ncentre_mm = [50.0, nan, 42.5]\n"), "measurement.centre_mm[1]");
  // The paper's 4.5 d_max sphere (29.25 mm) centred 10 mm from a wall reaches outside the box.
  EXPECT_EQ(field_of(grading + "[measurement]\ncentre_mm = [10.0, 50.0, 42.5]\n"),
            "measurement.diameter_dmax");
  EXPECT_EQ(field_of(grading + "[measurement]\nrev_dmax = [1.0, 20.0]\n"), "measurement.rev_dmax[1]");
  EXPECT_EQ(field_of(grading + "[measurement]\ncore_margin_dmax = 8.0\n"), "measurement.core_margin_dmax");
  // In a 50 mm box the densest core is about 37 mm wide: blocks of 3 d_max (19.5 mm) leave one
  // across it, too few for an error to trust; blocks of 1.5 d_max leave at least 3 x 3.
  const std::string narrow =
      grading + "[container]\nx_mm = 50\ny_mm = 50\n[measurement]\ncentre_mm = [25, 25, 20]\n";
  EXPECT_EQ(field_of(narrow + "block_dmax = 3.0\n"), "measurement.block_dmax");
  EXPECT_NO_THROW(parse(narrow + "block_dmax = 1.5\n"));
  // A 30 mm tall box leaves a bed of about 12 mm: no room for a core one d_max (6.5 mm) in.
  EXPECT_EQ(field_of(grading +
                     "[container]\nz_mm = 30\n[measurement]\ncentre_mm = [50, 50, 10]\ndiameter_dmax = 2\n"),
            "container.z");
  // A 10 m box of this grading would need about 1e10 spheres: refused up front.
  EXPECT_EQ(field_of(grading + "[container]\nx = 10.0\ny = 10.0\nz = 10.0\n"), "placement.max_spheres");
  EXPECT_EQ(field_of("[grading]\ncsv = \"" DRPACK_SOURCE_DIR "/data\"\n"),
            DRPACK_SOURCE_DIR "/data");                                  // a folder
  EXPECT_EQ(field_of("[grading]\ncsv = \"/dev/zero\"\n"), "/dev/zero");  // endless
  // Left to their defaults, the REV spheres are the paper's list cut to those the box holds.
  const CaseConfig small = parse(grading + "[container]\nx_mm = 50\ny_mm = 50\n");
  ASSERT_FALSE(small.analysis.rev_diameters_dmax.empty());
  EXPECT_LT(small.analysis.rev_diameters_dmax.back(), 7.5);
}

TEST(CaseConfig, HertzMindlinTakesModuliFromBothMaterials) {
  EXPECT_EQ(field_of(grading + "[material]\ncontact_model = \"hertz_mindlin\"\n"),
            "material.particle.youngs_modulus");
  const CaseConfig c =
      parse(grading +
            "[material]\ncontact_model = \"hertz_mindlin\"\n"
            "particle = { youngs_modulus_MPa = 100.0, poisson_ratio = 0.3, restitution = 0.4 }\n");
  const ContactParams& pp = c.material.particle_particle;
  EXPECT_EQ(pp.model, ContactModel::hertz_mindlin);
  EXPECT_NEAR(pp.effective_youngs_modulus, 1e8 / (2.0 * (1.0 - 0.09)), 1e-3);  // two equal spheres
  EXPECT_NEAR(pp.effective_shear_modulus, 1e8 / (4.0 * 1.7 * 1.3), 1e-3);
  EXPECT_NEAR(c.material.particle_wall.effective_youngs_modulus, 1e8 / 0.91, 1e-3);  // a rigid wall
  EXPECT_EQ(pp.restitution, 0.4);
  EXPECT_EQ(parse(grading).material.particle_particle.model, ContactModel::linear);
}

TEST(CaseConfig, MessageSaysValueAndReason) {
  try {
    parse(grading + "[placement]\ninitial_porosity = 1.2\n");
    FAIL();
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("placement.initial_porosity"), std::string::npos);
    EXPECT_NE(m.find("1.2"), std::string::npos);
    EXPECT_NE(m.find("out of range"), std::string::npos);
  }
}

TEST(CaseConfig, SyntaxErrorsPointAtTheLine) {
  try {
    parse("[container\nx = 1\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.field().find("test.toml:1"), std::string::npos);
  }
}

TEST(CaseConfig, VibrationPlatenCanFollowTheTable) {
  const CaseConfig c = parse(grading + "[vibration]\namplitude_mm = 0.64\nfrequency = 60\n");
  EXPECT_GE(c.vibration.servo.max_speed, 2.0 * 2.0 * M_PI * 60.0 * 0.64e-3);
  EXPECT_DOUBLE_EQ(c.vibration.limits.check_interval, 1.0 / 60.0);  // averages over whole periods
}

// QVC's state on the table shakes with the material's friction unless the case says otherwise.
TEST(CaseConfig, TheShakeAfterQvcTakesTheMaterialsFrictionUnlessGiven) {
  const std::string shaken = "[densest]\nmethod = \"qvc_then_vibration\"\n";
  const std::string rough = "[material]\nparticle = { friction = 0.3 }\n";
  EXPECT_EQ(parse(grading + rough + shaken).densest_shake_friction, 0.3);
  EXPECT_EQ(parse(grading + rough + shaken + "shake_friction = 0.0\n").densest_shake_friction, 0.0);
  EXPECT_EQ(field_of(grading + shaken + "shake_friction = -0.1\n"), "densest.shake_friction");
}

TEST(CaseConfig, DensestFrictionIsAlwaysSwept) {
  const CaseConfig c = parse(grading + "[calibration]\nfrictions = [0.4, 0.1, 0.1]\n");
  EXPECT_EQ(c.calibration.frictions, (std::vector<double>{0.0, 0.1, 0.4}));
}

TEST(CaseConfig, ReferenceListsEveryKey) {
  const std::string ref = case_config_reference();
  for (const char* key :
       {"container.x", "compaction.stress", "target.dr", "measurement.rev_dmax", "grading.csv"})
    EXPECT_NE(ref.find(key), std::string::npos) << key;
}

}  // namespace
}  // namespace drpack

namespace drpack {
namespace {

TEST(CaseConfigReference, DocsConfigMdIsTheGeneratedReference) {
  std::ifstream in(DRPACK_SOURCE_DIR "/docs/config.md");
  const std::string doc((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(doc.find(case_config_reference()), std::string::npos)
      << "docs/config.md is stale: regenerate its table with `drpack config-reference`";
}

}  // namespace
}  // namespace drpack
