#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "drpack/core/error.hpp"

#include "drpack/core/rng.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/io/exports.hpp"
#include "support/builders.hpp"

namespace drpack {
namespace {

namespace fs = std::filesystem;

std::string temp_dir() {
  const auto d = fs::temp_directory_path() / ("drpack-test-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d.string();
}

SpecimenData sample_specimen() {
  SpecimenData s;
  Rng rng(9);
  for (int i = 0; i < 200; ++i) {
    s.position.push_back({rng.uniform(0, 0.05), rng.uniform(0, 0.05), rng.uniform(0, 0.05)});
    s.radius.push_back(rng.uniform(1.5e-3, 3.25e-3));
    s.coordination.push_back(i % 9);
  }
  s.box = {0.05, 0.05, 0.15};
  return s;
}

class ExportRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(ExportRoundTrip, WriteReadBackIdentical) {
  const ExportFormat f = parse_export_format(GetParam());
  const SpecimenData s = sample_specimen();
  const std::string path = temp_dir() + "/specimen" + extension(f);
  write_specimen(path, s, f);
  const SpecimenData back = read_specimen(path, f);
  EXPECT_EQ(back.position, s.position);
  EXPECT_EQ(back.radius, s.radius);
  if (f == ExportFormat::csv || f == ExportFormat::vtp) {
    EXPECT_EQ(back.coordination, s.coordination);
  }
  if (f == ExportFormat::lammps) {
    EXPECT_DOUBLE_EQ(back.box.lz, s.box.lz);
  }
  EXPECT_FALSE(fs::exists(path + ".tmp." + std::to_string(::getpid())));
}

INSTANTIATE_TEST_SUITE_P(Formats, ExportRoundTrip, ::testing::Values("csv", "vtp", "lammps", "yade"));

TEST(Exports, VtpHasRadiusAndCnArrays) {
  const std::string path = temp_dir() + "/specimen.vtp";
  write_specimen(path, sample_specimen(), ExportFormat::vtp);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("Name=\"radius\""), std::string::npos);
  EXPECT_NE(text.find("Name=\"cn\""), std::string::npos);
  EXPECT_NE(text.find("NumberOfPoints=\"200\""), std::string::npos);
}

TEST(Exports, VtpHasOneVertexCellPerSphereSoParaViewShowsThem) {
  const std::string path = temp_dir() + "/verts.vtp";
  write_specimen(path, sample_specimen(), ExportFormat::vtp);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("NumberOfVerts=\"200\""), std::string::npos);
  const std::size_t offsets = text.find("Name=\"offsets\"");
  ASSERT_NE(offsets, std::string::npos);
  EXPECT_NE(text.find("\n200\n</DataArray>", offsets), std::string::npos);  // the last vertex ends at 200
}

TEST(Exports, TextFilesStateUnitsDensityAndWhatCnCounts) {
  SpecimenData s = sample_specimen();
  s.density = 2500.0;
  s.cn_gap = 6e-5;
  const auto text_of = [&](ExportFormat f, const char* name) {
    const std::string path = temp_dir() + "/" + name;
    write_specimen(path, s, f);
    std::ifstream in(path);
    return std::string((std::istreambuf_iterator<char>(in)), {});
  };
  const std::string csv = text_of(ExportFormat::csv, "header.csv");
  EXPECT_NE(csv.find("SI units (m)"), std::string::npos);
  EXPECT_NE(csv.find("gap is at most 6e-05 m"), std::string::npos);
  EXPECT_NE(csv.find("wall contacts are not counted"), std::string::npos);
  EXPECT_NE(text_of(ExportFormat::yade, "header.txt").find("density=2500"), std::string::npos);
  const std::string data = text_of(ExportFormat::lammps, "header.data");
  EXPECT_NE(data.find("units si"), std::string::npos);
  EXPECT_NE(data.find("2 atom types"), std::string::npos);
  EXPECT_EQ(data.find("Velocities"), std::string::npos);  // none given, none written
  s.velocity.assign(s.radius.size(), {0.0, 0.0, -0.25});
  const std::string moving = text_of(ExportFormat::lammps, "moving.data");
  EXPECT_NE(moving.find("Velocities"), std::string::npos);
  EXPECT_EQ(read_specimen(temp_dir() + "/moving.data", ExportFormat::lammps).radius, s.radius);
}

TEST(Exports, UnknownFormatIsRefused) { EXPECT_THROW(parse_export_format("pdf"), InputError); }

SpecimenState small_pile() {
  SpecimenState s = test::table1_box(0.02, 0.02, 0.1, 0.8);
  Rng rng(4);
  for (int i = 0; i < 150; ++i)
    s.particles.add({0.003 + 0.0035 * (i % 4), 0.003 + 0.0035 * ((i / 4) % 4), 0.003 + 0.0035 * (i / 16)},
                    1.5e-3, test::density, {rng.uniform(-0.1, 0.1), 0, -0.5});
  set_time_step(s, 1e-6, DashpotTiming::centred);
  return s;
}

TEST(Checkpoint, ResumedRunIsBitwiseTheUninterruptedOne) {
  omp_set_num_threads(2);
  SpecimenState a = small_pile();
  OwnEngine engine;
  engine.advance(a, 30000);  // land and build contact history
  engine.store_history(a);
  const std::string path = temp_dir() + "/state.drpk";
  Checkpoint c{"test", "hash", false, 1.5, a, {{1.0, 2.0}, {{"t"}, {{0.5}}}}};
  write_checkpoint(path, c);
  engine.advance(a, 5000);
  Checkpoint back = read_checkpoint(path);
  EXPECT_EQ(back.stage, "test");
  EXPECT_EQ(back.inputs_hash, "hash");
  EXPECT_DOUBLE_EQ(back.wall_seconds, 1.5);
  EXPECT_EQ(back.stage_state.criterion, (std::vector<double>{1.0, 2.0}));
  EXPECT_EQ(back.stage_state.series.rows.size(), 1u);
  // The pile is still landing (chaotic): ask for some history of both kinds, not a count.
  EXPECT_GT(back.specimen.contacts.pairs.size(), 0u);
  EXPECT_GT(back.specimen.contacts.pairs.size() + back.specimen.contacts.walls.size(), 5u);
  OwnEngine resumed;
  resumed.advance(back.specimen, 5000);
  for (std::size_t i = 0; i < a.particles.size(); ++i)
    ASSERT_EQ(back.specimen.particles.position[i], a.particles.position[i]) << i;
  EXPECT_EQ(back.specimen.time, a.time);
}

TEST(Checkpoint, GarbageIsRefusedClearly) {
  const std::string path = temp_dir() + "/bad.drpk";
  { std::ofstream(path) << "not a checkpoint"; }
  EXPECT_THROW(read_checkpoint(path), InputError);
}

}  // namespace
}  // namespace drpack
