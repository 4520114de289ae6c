#pragma once
// A specimen read from any file drpack writes or imports: one reader for the CLI and the Python
// module alike (what `drpack analyze` prints of it is io/results.hpp's analysis_json).
#include <optional>
#include <string>

#include "drpack/analysis/packing.hpp"
#include "drpack/io/exports.hpp"

namespace drpack {

struct SpecimenFile {
  SpecimenData data;
  std::optional<double> platen;  // m: the platen's height, for a state file that has one
};

// A drpack state file (.drpk: the box and the platen from its walls), or .csv, .vtp, .data
// (LAMMPS) and .txt (YADE) by extension. Throws InputError naming the file.
SpecimenFile read_specimen_file(const std::string& path);

}  // namespace drpack
