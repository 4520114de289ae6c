#pragma once
// Specimen exports in the formats the next tools read: CSV (x y z r cn), VTK XML PolyData for
// ParaView glyphs, a LAMMPS data file (atom_style sphere; LIGGGHTS reads it too) and YADE's
// text (x y z r). SI units throughout; numbers written with 17 significant digits so that a
// file read back gives the identical doubles.
#include <span>
#include <string>
#include <vector>

#include "drpack/analysis/porosity.hpp"
#include "drpack/core/vec3.hpp"

namespace drpack {

struct SpecimenData {
  std::vector<Vec3> position;     // m
  std::vector<double> radius;     // m
  std::vector<int> coordination;  // may be empty
  double density = 2650.0;        // kg/m3 (LAMMPS data needs it)
  Container box;                  // the container (LAMMPS needs a box)
};

enum class ExportFormat { csv, vtp, lammps, yade };
ExportFormat parse_export_format(const std::string& name);  // throws InputError("format")
const char* extension(ExportFormat f);

void write_specimen(const std::string& path, const SpecimenData& s, ExportFormat format);
// Reads back any of them, validated as below.
SpecimenData read_specimen(const std::string& path, ExportFormat format);

// Refuses a specimen that no tool downstream can use, before it loops, crashes or gives zeros:
// no spheres, a radius that is not finite and > 0, a coordinate that is not finite. Throws
// InputError naming `source` and the sphere: its line when `lines` (one per sphere) is given,
// else its index.
void validate_specimen(const SpecimenData& s, const std::string& source, std::span<const int> lines = {});

}  // namespace drpack
