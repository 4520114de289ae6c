#pragma once
// The run's report: the paper's figures (gnuplot, when installed), renders of the specimens
// (POV-Ray, when installed) and report.md with the summary table beside the paper's numbers.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drpack/analysis/grading.hpp"
#include "drpack/core/particles.hpp"
#include "drpack/io/case_config.hpp"
#include "drpack/io/exports.hpp"
#include "drpack/io/results.hpp"

namespace drpack {

// Requested versus drawn grading: statistics, largest gap, and both curves as CSV beside it.
void write_grading_report(const std::string& json_path, const Grading& grading, const ParticleStore& drawn);

// A POV-Ray scene of the specimen in its box, spheres coloured by CN, rendered to PNG beside it
// when povray is installed (like the paper's Fig. 3). path: without extension.
void render_specimen(const std::string& path, const SpecimenData& specimen, const std::string& title);

// A state the report's figures show (profiles, REV, CN histogram, CN against size): its label, its
// folder under the run's, and its record as the run holds it (nothing is read back from disk).
struct ReportedState {
  std::string label;
  std::string dir;
  StageRecord record;
};

// `states`: the loose state first, then the densest. The compactions' time series are those of
// the summary's sweep and target iterations.
void write_report(const std::string& out_dir, const CaseConfig& config, const RunSummary& summary,
                  const std::vector<ReportedState>& states);

}  // namespace drpack
