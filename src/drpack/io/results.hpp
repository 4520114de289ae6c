#pragma once
// What the pipeline measures, as types: a stage's record (its result.json) and the run's summary
// (summary.json). Stages, the report, the CLI and the Python module pass these structs; JSON is
// written and read here only, so a renamed or missing field is a compile error, not a silent
// null.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drpack/analysis/packing.hpp"
#include "drpack/analysis/relative_density.hpp"
#include "drpack/io/record_fields.hpp"
#include "drpack/protocol/specimen_stresses.hpp"

namespace drpack {

// What a specimen's analysis is written with: the settings it was made under and the particle
// density (for the dry densities).
struct AnalysisContext {
  AnalysisSettings settings;
  double particle_density = 2650.0;
};

// `drpack analyze` and every stage's result.json: core, measurement sphere, REV, bulk, CN and the
// profiles. The reader restores everything the writer takes from the analysis.
nlohmann::json analysis_json(const PackingAnalysis& a, const AnalysisContext& context, std::size_t particles);
PackingAnalysis analysis_of_json(const nlohmann::json& j);

// One stage's outcome and analysis: result.json.
struct StageRecord {
  std::string stage;
  std::string inputs_hash;
  std::string analysis_key;  // the analysis version and settings it was made with
  bool converged = false;
  double simulated_time = 0.0;  // s
  std::uint64_t steps = 0;
  double time_step = 0.0;  // s
  double wall_seconds = 0.0;
  int threads = 1;
  std::size_t particles = 0;
  PackingAnalysis analysis;
  PorosityEstimate porosity_for_dr;  // on the measure Dr is taken from
  std::string engine = "drpack";     // who ran it: "drpack", or "lammps, N MPI ranks"
};

nlohmann::json stage_record_json(const StageRecord& r, const AnalysisContext& context);
// Throws InputError(path) when the file does not parse or lacks a field.
StageRecord read_stage_record(const std::string& path);
// The same from JSON in memory (a record sent by another process); `source` names it in errors.
StageRecord stage_record_of(const nlohmann::json& j, const std::string& source);
void write_stage_record(const std::string& path, const StageRecord& r, const AnalysisContext& context);

// A specimen state as the summary reports it.
struct StateSummary {
  PorosityEstimate porosity;  // on the Dr measure
  double cn = 0.0;
  PorosityEstimate core_porosity;
  double core_cn = 0.0;
  std::size_t core_particles = 0;
  PorosityEstimate sphere_porosity;  // standard error: the reading's spread over positions
  double sphere_cn = 0.0;
  double bulk_porosity = 1.0;
  double mechanical_cn = 0.0;
  double dry_density_g_cm3 = 0.0;  // of the core
  double sphere_dry_density_g_cm3 = 0.0;
  bool converged = false;
  double simulated_time = 0.0;
  std::optional<DrEstimate> dr;  // for states after the limits are known
  SpecimenStresses stresses;     // the contacts' stress tensor, the fabric, the walls and K0
};

struct SweepRow {
  double mu_c = 0.0;
  PorosityEstimate porosity;
  double cn = 0.0;
  double sphere_porosity = 1.0;
  bool converged = false;
  double simulated_time = 0.0;
  double wall_seconds = 0.0;
  DrEstimate dr;
  std::string engine = "drpack";  // as StageRecord::engine: in the sweep's groups, its group's ranks
};

// A fit in the paper's form (n = a - b exp(-c mu_c), CN = a + b exp(-c mu_c)) with its errors.
struct FitSummary {
  std::string form;
  double a = 0, b = 0, c = 0, r2 = 0;
  double a_standard_error = 0, b_standard_error = 0, c_standard_error = 0;
  double chi2 = 0;
  int dof = 0;
  double operator()(double mu) const;  // the fitted curve
};

struct TargetIterationRow {
  int iteration = 0;
  double mu_c = 0.0;
  PorosityEstimate porosity;
  double cn = 0.0;
  DrEstimate dr;
};

struct TargetSummary {
  double dr_requested = 0.0;
  double porosity_requested = 0.0;
  DrEstimate dr_achieved;
  PorosityEstimate porosity;
  double cn = 0.0;
  double cn_predicted_by_fit = 0.0;
  double mu_c = 0.0;
  double mu_c_from_fit = 0.0;
  bool within_tolerance = false;
  double tolerance = 0.0;
  double dr_resolution = 0.0;
  bool tolerance_resolvable = true;
  std::string stop_reason;
  std::vector<TargetIterationRow> iterations;
  StateSummary specimen;
  std::optional<StateSummary> reequilibrated;
};

struct RepeatRun {
  std::uint64_t seed = 0;
  PorosityEstimate porosity;
  double cn = 0.0;
  double dry_density_g_cm3 = 0.0;
  std::size_t particles = 0;
  double wall_seconds = 0.0;
};

struct Repeatability {
  std::vector<RepeatRun> runs;
  double max_dry_density_difference_g_cm3 = 0.0;
  double limit_g_cm3 = 0.03;  // GB/T 50123: two parallel determinations
  bool within_limit = true;
};

// summary.json: what a run needs to be reproduced (version, case hash, threads) and every result.
struct RunSummary {
  std::string drpack_version;
  std::string drpack_commit;  // the build's commit (core/version.hpp)
  int physics_version = 0;
  std::string case_name;
  std::string case_file_hash;
  int threads = 1;
  std::string engine = "drpack";  // as StageRecord::engine
  std::string porosity_measure;   // in words
  std::string densest_method;     // the state n_min is measured on (densest.method)
  std::size_t particles = 0;
  double core_margin_mm = 0.0;
  std::optional<StateSummary> loose, dense, vibration;
  std::vector<SweepRow> sweep;
  std::optional<FitSummary> fit, cn_fit;
  std::optional<double> loose_dense_correlation;
  std::optional<TargetSummary> target;
  std::optional<Repeatability> repeatability;
  std::map<std::string, double> wall_seconds;  // by stage
};

nlohmann::json summary_json(const RunSummary& s);
RunSummary summary_of_json(const nlohmann::json& j);
// Throws InputError(path) when the file does not parse or lacks a field.
RunSummary read_summary(const std::string& path);
void write_summary(const std::string& path, const RunSummary& s);

// The records' descriptions (summary.json's, then result.json's), as the files' reference and
// the Python module's attributes read them.
std::vector<record::RecordDoc> result_records();
// A fit as summary.json holds it, and its description (the Python module's SummaryFit).
nlohmann::json fit_json(const FitSummary& f);
record::RecordDoc fit_description();
// The measurement settings in SI, by their members' names (the case file's [measurement] in its
// units is the case reader's): drpack.AnalysisSettings's attributes, read and set through it.
const record::Fields<AnalysisSettings>& analysis_settings_fields();
// docs/results.md: every key of summary.json and result.json, and every column of series.csv,
// with what it means.
std::string results_reference();

}  // namespace drpack
