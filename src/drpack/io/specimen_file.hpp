#pragma once
// A specimen read from any file drpack writes or imports, and what `drpack analyze` reports of it:
// one reader and one report for the CLI and the Python module alike.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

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

// What `drpack analyze` prints: core, measurement sphere, CN, REV and the profiles.
nlohmann::json analysis_report(const PackingAnalysis& p, const AnalysisSettings& settings, bool platen,
                               std::size_t particles);

}  // namespace drpack
