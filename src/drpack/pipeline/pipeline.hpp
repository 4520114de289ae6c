#pragma once
// The whole method for one case file, stage by stage, under an output directory. Every stage
// writes its results into its own folder; a rerun reuses a stage whose inputs (hashed) have not
// changed and resumes an interrupted one from its last checkpoint.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drpack/io/case_config.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/protocol/calibrate.hpp"

namespace drpack {

struct StageResult {
  std::string dir;               // where its files are
  std::string hash;              // of its inputs
  Checkpoint state;              // the finished state
  nlohmann::json result;         // analysis + outcome, as in result.json
  double porosity = 0, cn = 0;   // the Dr porosity (sphere or bulk, per config) and sphere CN
};

struct TargetIteration {
  int iteration = 0;
  double friction = 0, porosity = 0, dr = 0, cn = 0;
};

class Pipeline {
 public:
  Pipeline(CaseConfig config, std::string case_text, std::string out_dir);

  StageResult loose(std::uint64_t seed);    // generate + deposit
  StageResult loose() { return loose(config_.placement.seed); }
  StageResult compact(double friction);     // QVC from the loose state
  std::vector<StageResult> sweep();         // every calibration friction, in parallel
  CalibrationFits calibrate(const std::vector<StageResult>& sweep);
  StageResult target(double dr);            // closed loop; writes target/
  StageResult vibrate();
  void run_all();                           // everything the case asks for, then summary + report

  const CaseConfig& config() const { return config_; }
  const std::string& out_dir() const { return out_; }

 private:
  StageResult run_stage_cached(const std::string& name, const std::string& dir, const std::string& hash,
                               const std::function<System()>& prepare,
                               const std::function<StageOutcome(System&, const StageHooks&, StageState&)>& run,
                               int threads);
  StageResult reequilibrate(const StageResult& target);
  void export_specimen(const StageResult& s, const std::string& basename) const;
  nlohmann::json analysis_json(const System& s) const;
  double dr_porosity(const System& s, const nlohmann::json& analysis) const;
  void write_summary(const nlohmann::json& summary) const;
  nlohmann::json summary_header() const;
  CalibrationFits summarize_sweep(nlohmann::json& summary, const std::vector<StageResult>& sweep);
  void summarize_target(nlohmann::json& summary, const PorosityLimits& limits, const CalibrationFits& fits);
  void summarize_repeatability(nlohmann::json& summary);

  CaseConfig config_;
  std::string case_hash_;
  std::string out_;
  std::vector<TargetIteration> iterations_;
  // Loose states by seed: compact() needs one per call, and the sweep calls it from several
  // threads; loose() fills this before the parallel loop, so those threads only read it.
  std::map<std::uint64_t, StageResult> loose_cache_;
  nlohmann::json wall_times_ = nlohmann::json::object();
};

std::string hash_text(const std::string& text);  // FNV-1a 64, hex

}  // namespace drpack
