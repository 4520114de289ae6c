#pragma once
// The run's report: the paper's figures (gnuplot, when installed), renders of the specimens
// (POV-Ray, when installed) and report.md with the summary table beside the paper's numbers.
#include <string>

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

void write_report(const std::string& out_dir, const CaseConfig& config, const RunSummary& summary);

}  // namespace drpack
