#pragma once
// The whole method for one case file, stage by stage, under an output directory. Every stage
// writes its results into its own folder; a rerun reuses a stage whose inputs (hashed) have not
// changed and resumes an interrupted one from its last checkpoint.
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "drpack/io/case_config.hpp"
#include "drpack/io/checkpoint.hpp"
#include "drpack/io/results.hpp"
#include "drpack/pipeline/output_lock.hpp"
#include "drpack/pipeline/time_estimate.hpp"
#include "drpack/protocol/calibrate.hpp"
#include "drpack/protocol/target.hpp"

namespace drpack {

struct StageResult {
  std::string dir;            // where its files are
  std::string hash;           // of its inputs
  StageRecord record;         // analysis + outcome, as in result.json
  PorosityEstimate porosity;  // on the measure Dr is taken from (measurement.dr_from)
  double cn = 0;              // on the same measure
  // Its blocks pair the states of one loose bed.
  const CoreMeasurement& core() const { return record.analysis.core; }
  // The finished state, read from its file (dir/state.drpk) each time it is asked for: the run
  // keeps every stage's result in memory (Pipeline), but none of their spheres, which at 10^7
  // spheres are several GB a state (issue #32). A group of ranks that ran a stage wrote it there.
  Checkpoint state() const;
};

// Bumped whenever a change of the engine or a protocol changes any stage's state: part of every
// stage's input hash, so a rerun after such a change recomputes instead of reusing.
inline constexpr int physics_version = 6;
// Bumped whenever result.json's analysis changes: a stage whose state is current but whose
// analysis is older (or was made with other measurement settings) is analysed again from its
// state, without rerunning it.
inline constexpr int analysis_version = 3;

// One stage of a run, as the stage cache and resume see it. Its result depends on `inputs` only
// (an upstream stage's hash and the case's keys it reads), hashed with physics_version: the same
// inputs give the stage kept in memory, or on disk, instead of a new run.
struct StageSpec {
  std::string name;  // in the log and the checkpoint ("compact mu=0.1000")
  std::string dir;   // its folder, relative to the output folder
  std::vector<nlohmann::json> inputs;
  std::function<SpecimenState()> prepare;  // the specimen a fresh run starts from
  std::function<StageOutcome(SpecimenState&, const StageHooks&, StageState&)> run;
  int threads = 1;
  std::optional<BlockLayout> layout;  // the core's sub-blocks: the loose state's, so that states pair
};
// The cache's key of a stage with these inputs.
std::string stage_hash(const std::vector<nlohmann::json>& inputs);

class Pipeline {
 public:
  // run: the run itself, which holds the output folder's lock for its life. sweep_share: a rank
  // that runs a share of that run's sweep under mpirun (sweep_share() below), into its folder.
  enum class Role { run, sweep_share };
  Pipeline(CaseConfig config, const std::string& case_text, std::string out_dir, Role role = Role::run);

  StageResult loose(std::uint64_t seed);  // generate + deposit
  StageResult loose() { return loose(config_.placement.seed); }
  StageResult compact(double friction);  // QVC from the loose state
  // Every calibration friction, calibration.parallel_runs side by side: one thread each, or on
  // the LAMMPS engine under mpirun, a group of the ranks each (rank_groups.hpp).
  std::vector<StageResult> sweep();
  CalibrationFits calibrate(const std::vector<StageResult>& sweep);
  StageResult target(double dr);  // closed loop; writes target/
  const TargetOutcome& target_outcome() const { return target_outcome_; }
  StageResult vibrate();  // the table from the loose state
  // The table from `base`'s state with the particles' friction `friction`, as the stage `name`
  // in `dir`; `more_inputs` join the stage's hashed inputs.
  StageResult vibrate_from(const StageResult& base, const char* name, const char* dir, double friction,
                           const std::vector<nlohmann::json>& more_inputs);
  // Any stage, by its spec: from memory when this run has it, else from disk when its inputs are
  // unchanged, else run (resumed from its checkpoint when there is one) and its files written.
  StageResult stage(const StageSpec& spec);
  // n_min's state, as densest.method says: QVC at mu_c = 0 (given: the sweep's first), the same
  // with frictionless walls, or the vibration table.
  StageResult densest(const StageResult& qvc_at_zero);
  void run_all();  // everything the case asks for, then summary + report
  // Replaces the progress line on stderr with `progress`, called every `every_wall_seconds` from
  // the thread running the stage (several at once in the sweep), so that an embedding such as the
  // Python module can show its own bar and poll for an interrupt.
  void set_progress(std::function<void(const StageProgress&)> progress, double every_wall_seconds);

  const CaseConfig& config() const { return config_; }
  AnalysisContext analysis_context() const { return {config_.analysis, config_.material.density}; }
  const std::string& out_dir() const { return out_; }

 private:
  // The stage run here and now (resumed from its checkpoint when there is one), its files written.
  StageResult compute_stage(const StageSpec& spec, const std::string& hash);
  // The sweep on the LAMMPS engine in `groups` groups of MPI ranks: rank 0 sends each group's
  // first rank the loose stage's record and its share of the frictions, and takes every result's
  // record back; the states are read from their files.
  std::vector<StageResult> sweep_in_rank_groups(int groups);
  friend std::string sweep_share(int group, const std::string& payload);
  // Runs `plan`'s share for `group`; the reply carries each result, or the error that stopped it.
  std::string run_share(const nlohmann::json& plan, int group);
  nlohmann::json result_json(const std::string& key, const StageResult& r) const;
  std::pair<std::string, StageResult> result_of(const nlohmann::json& j) const;
  std::optional<StageResult> reuse(const std::string& name, const std::string& dir_rel,
                                   const std::string& hash, std::optional<BlockLayout> layout) const;
  StageResult reequilibrate(const StageResult& target);
  // QVC of the loose state at mu_c; smooth_walls: the walls frictionless too (densest.method).
  StageResult compact_loose(double mu, bool smooth_walls);
  // Logs what the run will cost (time_estimate.hpp) from the spheres as placed; returns the
  // deposition's simulated time.
  TimeRange announce_estimate(const ParticleStore& placed, double time_step) const;
  void export_specimen(const StageResult& s, const std::string& basename) const;
  PackingAnalysis analyse(const SpecimenState& s, std::optional<BlockLayout> layout,
                          const std::string& dir) const;
  void read_measures(StageResult& r) const;
  std::string analysis_key() const;  // analysis_version and the measurement settings
  MeasuredCompaction measured(const StageResult& loose, const StageResult& dense, const StageResult& r,
                              double friction) const;
  double covariance(const StageResult& a, const StageResult& b) const;
  StateSummary state_summary(const StageResult& r) const;
  void write_summary(const RunSummary& summary) const;
  RunSummary summary_header() const;
  CalibrationFits summarize_sweep(RunSummary& summary, const std::vector<StageResult>& sweep,
                                  const StageResult& dense);
  void summarize_target(RunSummary& summary, const StageResult& loose, const StageResult& dense,
                        const CalibrationFits& fits);
  void summarize_repeatability(RunSummary& summary);

  CaseConfig config_;
  std::string case_hash_;
  std::string out_;
  std::optional<OutputLock> lock_;  // Role::run only
  TargetOutcome target_outcome_;
  double target_resolution_ = 0.0;  // one compaction's Dr standard error, from the sweep
  // Every stage this run has finished or reused, by folder: a stage asked for again (the loose
  // state by every compaction, the sweep by the target, the target's best iteration) comes from
  // here, its record without a second look at the disk, its state from its file when a stage
  // starts from it (StageResult::state). The sweep's threads share it.
  std::map<std::string, StageResult> finished_;
  std::mutex finished_mutex_;
  std::function<void(const StageProgress&)> progress_;  // empty: the progress line on stderr
  double progress_every_ = 1.0;
  bool estimate_whole_run_ = false;  // run_all(): the estimate before the deposition covers every stage
};

std::string hash_text(const std::string& text);  // FNV-1a 64, hex

// What a rank other than 0 does with its group's share of a sweep (the GroupWork that
// serve_lammps_ranks runs): reads the case as rank 0 did, runs its compactions into rank 0's
// output folder, and replies with their results for rank 0's run to keep in memory.
std::string sweep_share(int group, const std::string& payload);

}  // namespace drpack
