#pragma once
// The run's report: the paper's figures (gnuplot, when installed), renders of the specimens
// (POV-Ray, when installed) and report.md with the summary table beside the paper's numbers.
#include <string>

#include <nlohmann/json.hpp>

#include "drpack/analysis/grading.hpp"
#include "drpack/core/particles.hpp"
#include "drpack/io/case_config.hpp"

namespace drpack {

// Requested versus drawn grading: statistics, largest gap, and both curves as CSV beside it.
void write_grading_report(const std::string& json_path, const Grading& grading, const ParticleStore& drawn);

void write_report(const std::string& out_dir, const CaseConfig& config, const nlohmann::json& summary);

}  // namespace drpack
