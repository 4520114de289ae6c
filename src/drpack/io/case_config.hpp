#pragma once
// A case file (TOML): everything a pipeline run needs, in typed structs, SI inside. Lengths may
// be given in m (`x`) or mm (`x_mm`), stresses in Pa or kPa; unknown keys, wrong types and
// impossible values are errors naming the key, the value and the reason, before any work starts.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drpack/analysis/grading.hpp"
#include "drpack/analysis/packing.hpp"
#include "drpack/protocol/compact.hpp"
#include "drpack/protocol/deposit.hpp"
#include "drpack/protocol/generate.hpp"
#include "drpack/protocol/specimen.hpp"
#include "drpack/protocol/vibrate.hpp"

namespace drpack {

// Where the porosity that Dr is computed from is measured.
enum class PorosityMeasure { core, sphere, bulk };

// The state every Dr is measured against (n_min, Dr = 1): QVC at mu_c = 0 (the paper's), the same
// with frictionless walls too, or the vibration table itself (docs/RESULTS.md says which matches
// the table, and why the default is what it is).
enum class DensestMethod { qvc, qvc_smooth_walls, vibration, qvc_then_vibration };
const char* densest_method_name(DensestMethod m);  // as the case file names it

struct CalibrationSettings {
  std::vector<double> frictions{0.0, 0.02, 0.05, 0.1, 0.2, 0.4, 0.8};
  int parallel_runs = 2;  // compactions run side by side, one thread each
};

struct TargetSettings {
  std::optional<double> dr;  // absent: no target stage
  double tolerance = 0.02;   // |Dr achieved - Dr requested|
  int max_iterations = 5;
};

struct OutputSettings {
  std::vector<std::string> formats{"csv", "vtp", "lammps", "yade", "lammps-deck"};
  bool figures = true;                // gnuplot, when installed
  bool render = true;                 // POV-Ray, when installed
  double checkpoint_interval = 60.0;  // wall seconds between mid-stage checkpoints
};

// Text values given on the command line in place of the case file's, by key ("engine.backend"):
// set in the file's table before it is read, so that the checks, the resolved configuration and
// the stages' hashes see them as the case's own.
using CaseOverrides = std::map<std::string, std::string>;

// What a case was read from, so that another process (an MPI rank that runs a share of the sweep)
// reads the same case again: parse_case(source) gives an equal CaseConfig.
struct CaseSource {
  std::string text;      // the TOML
  std::string name;      // the file, in messages
  std::string base_dir;  // where the case's relative paths start
  CaseOverrides overrides;
};

struct CaseConfig {
  std::string name = "case";
  Container box;
  std::vector<GradingPoint> grading_points;
  GradingInterpolation interpolation = GradingInterpolation::log_size;
  Material material;
  EngineSettings engine;
  int threads = 0;  // 0: all cores
  PlacementSettings placement;
  std::vector<std::uint64_t> repeat_seeds;  // extra deposition seeds for the repeatability check
  DepositionSettings deposition;
  CompactionSettings compaction;  // friction is set per run
  bool reequilibrate = true;      // restore material friction after the target
  CalibrationSettings calibration;
  TargetSettings target;
  bool vibration_enabled = false;
  VibrationSettings vibration;
  AnalysisSettings analysis;
  PorosityMeasure porosity_measure = PorosityMeasure::core;
  DensestMethod densest = DensestMethod::qvc;
  // qvc_then_vibration: the particles' friction on the table (the reader defaults it to the material's)
  double densest_shake_friction = Material{}.particle_particle.friction;
  OutputSettings output;

  nlohmann::json resolved;  // every option with the value used, SI, for the outputs and hashes
  CaseSource source;
  Grading grading() const { return Grading(grading_points, interpolation, "grading"); }
};

// The case file's text (hashed by the stage cache); throws InputError when it cannot be read.
std::string read_case_text(const std::string& path);
// Parses and validates; throws InputError naming the key.
CaseConfig read_case_file(const std::string& path, const CaseOverrides& overrides = {});
CaseConfig parse_case(const std::string& toml_text, const std::string& source_name,
                      const std::string& base_dir, const CaseOverrides& overrides = {});
CaseConfig parse_case(const CaseSource& source);

// The config reference (every key, unit, default, range, help), as Markdown.
std::string case_config_reference();

}  // namespace drpack
