#include "drpack/io/specimen_file.hpp"

#include <cmath>
#include <filesystem>

#include "drpack/core/error.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack {

SpecimenFile read_specimen_file(const std::string& path) {
  const std::string ext = std::filesystem::path(path).extension().string();
  if (ext == ".drpk") {
    Checkpoint c = read_checkpoint(path);
    SpecimenFile s;
    s.data.position = std::move(c.system.particles.position);
    s.data.radius = std::move(c.system.particles.radius);
    // The container from the box walls (the platen or lid bounds it from above).
    for (const Wall& w : c.system.walls) {
      if (w.name == "x+") s.data.box.lx = -w.offset;
      if (w.name == "y+") s.data.box.ly = -w.offset;
      if (w.name == lid_wall || w.name == platen_wall) s.data.box.lz = -w.offset;
      if (w.name == platen_wall) s.platen = -w.offset;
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
