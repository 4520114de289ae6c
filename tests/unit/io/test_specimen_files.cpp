// Every specimen reader refuses a specimen that cannot be: no spheres, a radius that is not
// finite and > 0, a coordinate that is not finite. Each names the file and the sphere.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>

#include "drpack/core/error.hpp"
#include "drpack/io/exports.hpp"

#include "support/scratch.hpp"

namespace drpack {
namespace {

namespace fs = std::filesystem;

constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

SpecimenData three_spheres() {
  SpecimenData s;
  s.position = {{0.01, 0.01, 0.01}, {0.02, 0.01, 0.01}, {0.03, 0.01, 0.01}};
  s.radius = {2e-3, 2e-3, 2e-3};
  s.coordination = {1, 2, 1};
  s.box = {0.05, 0.05, 0.05};
  return s;
}

struct Format {
  const char* name;
  const char* second_sphere;  // how the field names the second sphere: its line or its index
};

class SpecimenReader : public ::testing::TestWithParam<Format> {
 protected:
  ExportFormat format() const { return parse_export_format(GetParam().name); }
  std::string path(const std::string& stem) const {
    return test::scratch_path("specimen-test", stem + extension(format()));
  }

  // Writes `s` in this format and expects the reader to refuse it, naming the second sphere.
  void expect_refused_second(const SpecimenData& s, const std::string& stem,
                             const std::string& reason) const {
    const std::string p = path(stem);
    write_specimen(p, s, format());
    try {
      read_specimen(p, format());
      ADD_FAILURE() << stem << ": read without complaint";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), p + GetParam().second_sphere) << e.what();
      EXPECT_NE(std::string(e.what()).find(reason), std::string::npos) << e.what();
    }
  }
};

TEST_P(SpecimenReader, GoodSpecimenStillReads) {
  const std::string p = path("good");
  write_specimen(p, three_spheres(), format());
  EXPECT_EQ(read_specimen(p, format()).radius, three_spheres().radius);
}

TEST_P(SpecimenReader, NoSpheresIsRefused) {
  const std::string p = path("none");
  write_specimen(p, SpecimenData{}, format());
  try {
    read_specimen(p, format());
    ADD_FAILURE() << "an empty specimen was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), p);
    EXPECT_NE(std::string(e.what()).find("the file holds no spheres"), std::string::npos) << e.what();
  }
}

TEST_P(SpecimenReader, EmptyFileIsRefused) {
  const std::string p = path("empty");
  { std::ofstream out(p); }
  EXPECT_THROW(read_specimen(p, format()), InputError);
}

TEST_P(SpecimenReader, NanCoordinateIsRefused) {
  SpecimenData s = three_spheres();
  s.position[1].y = nan;
  expect_refused_second(s, "nan-coordinate", "position must be finite");
}

TEST_P(SpecimenReader, InfiniteCoordinateIsRefused) {
  SpecimenData s = three_spheres();
  s.position[1].z = -inf;
  expect_refused_second(s, "inf-coordinate", "position must be finite");
}

TEST_P(SpecimenReader, ZeroRadiusIsRefused) {
  SpecimenData s = three_spheres();
  s.radius[1] = 0.0;
  expect_refused_second(s, "zero-radius", "radius must be finite and > 0");
}

TEST_P(SpecimenReader, NegativeRadiusIsRefused) {
  SpecimenData s = three_spheres();
  s.radius[1] = -2e-3;
  expect_refused_second(s, "negative-radius", "radius must be finite and > 0");
}

TEST_P(SpecimenReader, InfiniteRadiusIsRefused) {
  SpecimenData s = three_spheres();
  s.radius[1] = inf;
  expect_refused_second(s, "inf-radius", "radius must be finite and > 0");
}

TEST_P(SpecimenReader, NanRadiusIsRefused) {
  SpecimenData s = three_spheres();
  s.radius[1] = nan;
  expect_refused_second(s, "nan-radius", "radius must be finite and > 0");
}

// CSV: three comment lines and the column names, then one sphere per line; YADE: three comment
// lines; LAMMPS: the atoms start on line 12 of the file drpack writes; VTP: arrays, so the index.
INSTANTIATE_TEST_SUITE_P(Formats, SpecimenReader,
                         ::testing::Values(Format{"csv", ":6"}, Format{"yade", ":5"}, Format{"lammps", ":13"},
                                           Format{"vtp", " (particle 1)"}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(SpecimenFile, OverflowingNumberIsRefusedAsNotFinite) {
  const std::string p = test::scratch_path("specimen-test", "overflow.csv");
  std::ofstream(p) << "x,y,z,r,cn\n0.01,0.01,0.01,0.002,0\n0.01,0.01,0.01,1e999,0\n";
  try {
    read_specimen(p, ExportFormat::csv);
    ADD_FAILURE() << "an overflowing radius was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), p + ":3");
    EXPECT_NE(std::string(e.what()).find("radius must be finite"), std::string::npos) << e.what();
  }
}

// A state file's specimen (the CLI's load_specimen) goes through the same check, by index.
TEST(SpecimenFile, ValidateNamesTheParticleIndexWithoutLines) {
  SpecimenData s = three_spheres();
  s.radius[2] = -1e-3;
  try {
    validate_specimen(s, "state.drpk");
    ADD_FAILURE() << "a negative radius passed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "state.drpk (particle 2)");
  }
  EXPECT_THROW(validate_specimen(SpecimenData{}, "state.drpk"), InputError);
  EXPECT_NO_THROW(validate_specimen(three_spheres(), "state.drpk"));
}

}  // namespace
}  // namespace drpack
