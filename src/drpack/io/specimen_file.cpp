#include "drpack/io/specimen_file.hpp"

#include <cmath>
#include <filesystem>
#include <string>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack {

SpecimenFile read_specimen_file(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".drpk") {
    Checkpoint c = read_checkpoint(path);
    SpecimenFile s;
    ParticleStore& p = c.specimen.particles;
    // The particle density, from the first sphere's mass and size. Inverting the mass formula
    // gives the case's density to within an ulp or two; 12 significant digits give back the
    // number the case file stated.
    if (!p.radius.empty())
      s.data.density = std::stod(fmt::format(
          "{:.12g}", p.mass[0] / (4.0 / 3.0 * units::pi * p.radius[0] * p.radius[0] * p.radius[0])));
    s.data.position = std::move(p.position);
    s.data.radius = std::move(p.radius);
    s.data.velocity = std::move(p.velocity);
    s.data.angular_velocity = std::move(p.angular_velocity);
    // The container from its walls: the box's, or the mould's (the platen or lid bounds it from
    // above); a periodic cell's from its periods.
    for (const Wall& w : c.specimen.walls) {
      if (w.name == "x+") s.data.box.lx = -w.offset;
      if (w.name == "y+") s.data.box.ly = -w.offset;
      if (w.shape == WallShape::cylinder) {
        s.data.box.shape = &cylinder_shape();
        s.data.box.lx = s.data.box.ly = 2.0 * w.radius;
      }
      if (w.name == lid_wall || w.name == platen_wall) s.data.box.lz = -w.offset;
      if (w.name == platen_wall) s.platen = -w.offset;
    }
    if (const PeriodicCell cell = c.specimen.cell; cell.active()) {
      s.data.box.shape = &periodic_shape();
      s.data.box.lx = cell.lx;
      s.data.box.ly = cell.ly;
    }
    validate_specimen(s.data, path);
    return s;
  }
  if (ext == ".csv") return {read_specimen(path, ExportFormat::csv), std::nullopt};
  if (ext == ".data") return {read_specimen(path, ExportFormat::lammps), std::nullopt};
  if (ext == ".txt") return {read_specimen(path, ExportFormat::yade), std::nullopt};
  if (ext == ".vtp") return {read_specimen(path, ExportFormat::vtp), std::nullopt};
  throw InputError(path, "unknown specimen type: use .drpk, .csv, .vtp, .data (LAMMPS) or .txt (YADE)");
}

}  // namespace drpack
