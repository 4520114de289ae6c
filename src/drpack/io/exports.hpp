#pragma once
// Specimen exports in the formats the next tools read: CSV (x y z r cn), VTK XML PolyData for
// ParaView (one vertex cell per sphere, so the default view shows the points before a glyph is
// added), a LAMMPS data file (atom_style sphere, units si, velocities, a second atom type for the
// walls' material as LIGGGHTS needs it) and YADE's text (x y z r). Every file states its units, and
// the CSV and YADE files the density and what cn counts in a header comment. SI units throughout;
// numbers written with 17 significant digits so that a file read back gives the identical doubles.
#include <span>
#include <string>
#include <vector>

#include "drpack/analysis/porosity.hpp"
#include "drpack/core/vec3.hpp"

namespace drpack {

struct SpecimenData {
  std::vector<Vec3> position;          // m
  std::vector<double> radius;          // m
  std::vector<int> coordination;       // particle-particle contacts within the gap tolerance; may be empty
  double density = 2650.0;             // kg/m3 (LAMMPS data needs it)
  Container box;                       // the container (LAMMPS needs a box)
  std::vector<Vec3> velocity;          // m/s; may be empty (LAMMPS data writes them when given)
  std::vector<Vec3> angular_velocity;  // rad/s; empty, or one per sphere with `velocity`
  double cn_gap = 0.0;                 // m: the gap within which `coordination` counts a contact
};

enum class ExportFormat { csv, vtp, lammps, yade };
ExportFormat parse_export_format(const std::string& name);  // throws InputError("format")
const char* extension(ExportFormat f);

// A periodic cell's spheres are written wrapped into the cell.
void write_specimen(const std::string& path, const SpecimenData& s, ExportFormat format);
// The LAMMPS data file with more atom types declared (the spheres are type 1, the walls' material
// type 2): a deck's driver atom needs a type of its own, and LIGGGHTS cannot add one on reading.
void write_lammps_data(const std::string& path, const SpecimenData& s, int atom_types);
// Reads back any of them, validated as below.
SpecimenData read_specimen(const std::string& path, ExportFormat format);

// Refuses a specimen that no tool downstream can use, before it loops, crashes or gives zeros:
// no spheres, a radius that is not finite and > 0, a coordinate that is not finite. Throws
// InputError naming `source` and the sphere: its line when `lines` (one per sphere) is given,
// else its index.
void validate_specimen(const SpecimenData& s, const std::string& source, std::span<const int> lines = {});

}  // namespace drpack
