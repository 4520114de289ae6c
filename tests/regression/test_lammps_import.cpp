// The LAMMPS data file drpack writes loads into the real LAMMPS (Debian `lammps`) with the same
// number of spheres and the same total solid volume. Skipped where lmp is not installed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <regex>

#include "drpack/core/rng.hpp"
#include "drpack/core/units.hpp"
#include "drpack/io/exports.hpp"

namespace drpack {
namespace {

TEST(LammpsImport, RealLammpsReadsCountAndVolume) {
  if (std::system("command -v lmp >/dev/null 2>&1") != 0) GTEST_SKIP() << "lmp not installed";
  const std::string dir =
      std::filesystem::temp_directory_path().string() + "/drpack-lmp-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  SpecimenData s;
  Rng rng(2);
  double volume = 0.0, kinetic = 0.0;  // the velocities come through the Velocities section
  for (int i = 0; i < 500; ++i) {
    const double r = rng.uniform(1.5e-3, 3.25e-3);
    s.position.push_back({rng.uniform(r, 0.05 - r), rng.uniform(r, 0.05 - r), rng.uniform(r, 0.15 - r)});
    s.radius.push_back(r);
    volume += 4.0 / 3.0 * units::pi * r * r * r;
    s.velocity.push_back({0.0, 0.0, -0.1 * rng.uniform()});
    s.angular_velocity.push_back({});
    kinetic += 0.5 * s.density * 4.0 / 3.0 * units::pi * r * r * r * norm2(s.velocity.back());
  }
  s.box = {0.05, 0.05, 0.15};
  write_specimen(dir + "/specimen.data", s, ExportFormat::lammps);
  {
    std::ofstream in(dir + "/in.check");
    in << "units si\natom_style sphere\nboundary f f f\nread_data " << dir << "/specimen.data\n"
       << "compute r all property/atom radius\nvariable v atom 4.0/3.0*PI*c_r^3\ncompute total all reduce "
          "sum v_v\ncompute k all ke\n"
       << "thermo_style custom step atoms c_total c_k\nthermo_modify format float %.12e\nrun 0\n";
  }
  const std::string cmd = "cd " + dir +
                          " && OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 lmp -in in.check "
                          "-log none > out.txt 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::ifstream out(dir + "/out.txt");
  const std::string text((std::istreambuf_iterator<char>(out)), {});
  std::smatch m;
  ASSERT_TRUE(std::regex_search(text, m, std::regex(R"(\n\s+0\s+(\d+)\s+([0-9.eE+-]+)\s+([0-9.eE+-]+))")))
      << text;
  EXPECT_EQ(std::stol(m[1]), 500);
  EXPECT_NEAR(std::stod(m[2]), volume, 1e-9 * volume);
  EXPECT_NEAR(std::stod(m[3]), kinetic, 1e-9 * kinetic);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace drpack
