#include "drpack/pipeline/pipeline.hpp"

#include <fcntl.h>
#include <omp.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>

#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "drpack/analysis/porosity.hpp"
#include "drpack/analysis/relative_density.hpp"
#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"
#include "drpack/core/version.hpp"
#include "drpack/engine/rank_groups.hpp"
#include "drpack/io/atomic_file.hpp"
#include "drpack/io/case_rules.hpp"
#include "drpack/io/deck.hpp"
#include "drpack/io/exports.hpp"
#include "drpack/io/series_csv.hpp"
#include "drpack/pipeline/layout.hpp"
#include "drpack/pipeline/progress.hpp"
#include "drpack/pipeline/report.hpp"
#include "drpack/protocol/steady_state.hpp"

namespace drpack {

namespace fs = std::filesystem;
using nlohmann::json;

std::string hash_text(const std::string& text) {
  std::uint64_t h = 1469598103934665603ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 1099511628211ULL;
  }
  return fmt::format("{:016x}", h);
}

std::string stage_hash(const std::vector<json>& inputs) {
  json all = json::array({physics_version});
  for (const auto& p : inputs) all.push_back(p);
  return hash_text(all.dump());
}

namespace {

// The measurement keys that shape a stage's state files (the time series samples the stated
// sphere, and the stop rules test the core's porosity against its sub-blocks' error); the others
// only change the analysis, which is redone from the state when they change.
json measurement_for_state(const json& cfg) {
  const json& m = cfg["measurement"];
  return {{"centre", m["centre"]},
          {"diameter_dmax", m["diameter_dmax"]},
          {"cn_tolerance_dmin", m["cn_tolerance_dmin"]},
          {"core_margin_dmax", m["core_margin_dmax"]},
          {"block_dmax", m["block_dmax"]}};
}

bool readable(const std::string& path) { return fs::exists(path); }

// A stage file from another drpack version (or damaged) is not reused: the stage is recomputed.
std::optional<Checkpoint> try_read(const std::string& path) {
  if (!readable(path)) return std::nullopt;
  try {
    return read_checkpoint(path);
  } catch (const Error& e) {
    spdlog::warn("not reusing {}: {}", path, e.what());
    return std::nullopt;
  }
}

// A result.json is only believed when it parses and names the inputs of the state beside it.
std::optional<StageRecord> try_read_record(const std::string& path, const std::string& hash) {
  if (!readable(path)) return std::nullopt;
  try {
    StageRecord r = read_stage_record(path);
    if (r.inputs_hash == hash) return r;
    spdlog::warn("not reusing {}: it belongs to other inputs than the state beside it", path);
  } catch (const Error& e) {
    spdlog::warn("not reusing {}: {}", path, e.what());
  }
  return std::nullopt;
}

void write_json(const std::string& path, const json& j) {
  write_atomically(path, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
}

void write_profile(const std::string& path, const char* column, const std::vector<ProfileLayer>& layers) {
  write_atomically(path, [&](std::ostream& out) {
    out << column << "_from_mm," << column << "_to_mm,porosity\n";
    for (const auto& l : layers)
      out << fmt::format("{:.4f},{:.4f},{:.6f}\n", l.from / units::mm, l.to / units::mm, l.porosity);
  });
}

SpecimenBounds bounds_of(const SpecimenState& s, const Container& box) {
  SpecimenBounds b{box, std::nullopt};
  for (const Wall& w : s.walls)
    if (w.name == platen_wall) b.platen = -w.offset;
  return b;
}

}  // namespace

Pipeline::Pipeline(CaseConfig config, const std::string& case_text, std::string out_dir, Role role)
    : config_(std::move(config)), case_hash_(hash_text(case_text)), out_(std::move(out_dir)) {
  if (config_.threads > 0) omp_set_num_threads(config_.threads);
  if (role == Role::sweep_share) return;  // rank 0's run holds the folder and writes its files
  fs::create_directories(out_);
  lock_.emplace(out_);
  write_json(out_ + "/resolved_config.json", config_.resolved);
}

void Pipeline::set_progress(std::function<void(const StageProgress&)> progress, double every_wall_seconds) {
  progress_ = std::move(progress);
  progress_every_ = every_wall_seconds;
}

std::string Pipeline::analysis_key() const {
  return hash_text(json::array({analysis_version, config_.resolved["measurement"]}).dump());
}

PackingAnalysis Pipeline::analyse(const SpecimenState& s, std::optional<BlockLayout> layout,
                                  const std::string& dir) const {
  const PackingAnalysis a = analyze_packing(s.particles.position, s.particles.radius, config_.analysis,
                                            bounds_of(s, config_.box), layout);
  write_profile(dir + "/profile_height.csv", "height", a.height_profile);
  write_profile(dir + "/profile_wall.csv", "wall_distance", a.wall_profile);
  return a;
}

Checkpoint StageResult::state() const { return read_checkpoint(dir + "/state.drpk"); }

void Pipeline::read_measures(StageResult& r) const {
  const PackingAnalysis& a = r.record.analysis;
  switch (config_.porosity_measure) {
    case PorosityMeasure::core:
      r.porosity = a.core.porosity;
      r.cn = a.core.coordination_number;
      break;
    case PorosityMeasure::sphere:
      r.porosity = {a.primary.porosity, a.primary_spread};
      r.cn = a.primary.coordination_number;
      break;
    case PorosityMeasure::bulk:
      r.porosity = {a.bulk_porosity, a.bulk_porosity_se};
      r.cn = a.primary.coordination_number;
      break;
  }
  r.record.porosity_for_dr = r.porosity;
}

double Pipeline::covariance(const StageResult& a, const StageResult& b) const {
  return config_.porosity_measure == PorosityMeasure::core ? porosity_covariance(a.core(), b.core()) : 0.0;
}

MeasuredCompaction Pipeline::measured(const StageResult& lo, const StageResult& dense, const StageResult& r,
                                      double friction) const {
  const PorosityCovariances cov{covariance(lo, dense), covariance(lo, r), covariance(dense, r)};
  return {friction, r.porosity, r.cn, relative_density(lo.porosity, dense.porosity, r.porosity, cov)};
}

std::optional<StageResult> Pipeline::reuse(const std::string& name, const std::string& dir_rel,
                                           const std::string& hash, std::optional<BlockLayout> layout) const {
  const std::string dir = out_ + "/" + dir_rel;
  std::optional<Checkpoint> done = try_read(dir + "/state.drpk");
  if (!done || !done->finished || done->inputs_hash != hash) return std::nullopt;
  std::optional<StageRecord> record = try_read_record(dir + "/result.json", hash);
  if (!record) return std::nullopt;
  StageResult r{dir, hash, std::move(*record), {}, 0.0};
  if (r.record.analysis_key != analysis_key()) {
    spdlog::info("{}: analysing {} again (the measurement settings or drpack's analysis changed)", name,
                 dir_rel);
    r.record.analysis = analyse(done->specimen, layout, dir);
    r.record.analysis_key = analysis_key();
    read_measures(r);
    write_stage_record(dir + "/result.json", r.record, analysis_context());
  } else {
    spdlog::info("{}: reusing {} (inputs unchanged)", name, dir_rel);
  }
  if (!readable(dir + "/series.csv")) write_series_csv(dir + "/series.csv", done->stage_state.series);
  read_measures(r);
  return r;
}

StageResult Pipeline::stage(const StageSpec& spec) {
  const std::string hash = stage_hash(spec.inputs);
  {
    const std::lock_guard<std::mutex> hold(finished_mutex_);
    if (const auto it = finished_.find(spec.dir); it != finished_.end() && it->second.hash == hash)
      return it->second;
  }
  std::optional<StageResult> kept = reuse(spec.name, spec.dir, hash, spec.layout);
  StageResult r = kept ? std::move(*kept) : compute_stage(spec, hash);
  const std::lock_guard<std::mutex> hold(finished_mutex_);
  return finished_.insert_or_assign(spec.dir, std::move(r)).first->second;
}

StageResult Pipeline::compute_stage(const StageSpec& spec, const std::string& hash) {
  const std::string& name = spec.name;
  const std::string dir = out_ + "/" + spec.dir;
  const std::string state_path = dir + "/state.drpk", ckpt_path = dir + "/checkpoint.drpk";
  StageResult r{dir, hash, {}, {}, 0.0};
  SpecimenState specimen;
  StageState state;
  double prior_wall = 0.0;
  bool resumed = false;
  if (std::optional<Checkpoint> c = try_read(ckpt_path); c && !c->finished && c->inputs_hash == hash) {
    spdlog::info("{}: resuming from the checkpoint at t = {:.4f} s", name, c->specimen.time);
    specimen = std::move(c->specimen);
    state = std::move(c->stage_state);
    prior_wall = c->wall_seconds;
    resumed = true;
  }
  if (!resumed) specimen = spec.prepare();
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return prior_wall + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  StageHooks hooks;
  if (config_.engine.backend == EngineKind::lammps) fs::create_directories(dir);  // LAMMPS's log goes there
  hooks.engine = make_engine(config_.engine.backend, dir + "/lammps.log");
  hooks.progress = progress_ ? progress_ : progress_printer(name);
  hooks.progress_every_wall_seconds = progress_ ? progress_every_ : progress_interval_seconds();
  hooks.checkpoint = [&](const SpecimenState& s, const StageState& st) {
    write_checkpoint(ckpt_path, CheckpointView{name, hash, false, elapsed(), s, st});
  };
  hooks.checkpoint_every_wall_seconds = config_.output.checkpoint_interval;
  StageOutcome outcome;
  {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(spec.threads);
    try {
      outcome = spec.run(specimen, hooks, state);
    } catch (const Interrupted&) {  // the message names the stage as the user knows it (mu_c too)
      omp_set_num_threads(saved);
      throw Interrupted(fmt::format("{} stopped at t = {:.4f} s on request; its checkpoint is written", name,
                                    specimen.time));
    }
    omp_set_num_threads(saved);
  }
  if (!progress_ && ::isatty(2)) std::fprintf(stderr, "\n");  // ends the progress line
  fs::create_directories(dir);
  r.record = {name,
              hash,
              analysis_key(),
              outcome.converged,
              outcome.time,
              specimen.steps,
              specimen.time_step,
              elapsed(),
              spec.threads,
              specimen.particles.size(),
              analyse(specimen, spec.layout, dir),
              {}};
  r.record.engine = hooks.engine->name();
  read_measures(r);
  spdlog::info("{}: {} after {:.3f} s simulated ({:.0f} s wall): n = {:.4f} +- {:.4f}, CN = {:.3f}", name,
               outcome.converged ? "converged" : "stopped at max_time", outcome.time, elapsed(),
               r.porosity.value, r.porosity.standard_error, r.cn);
  write_series_csv(dir + "/series.csv", state.series);
  // The state first: a result.json is only ever beside the state it describes.
  write_checkpoint(state_path, CheckpointView{name, hash, true, elapsed(), specimen, state});
  write_stage_record(dir + "/result.json", r.record, analysis_context());
  fs::remove(ckpt_path);
  return r;
}

TimeRange Pipeline::announce_estimate(const ParticleStore& placed, double time_step) const {
  RunEstimate e = estimate_run(config_, placed.size(), placed.solid_volume(),
                               bed_height(placed.position, placed.radius), time_step);
  if (!estimate_whole_run_) e.sweep = e.sweep_longest = e.target = {};
  spdlog::info("{}", describe(e, run_lanes(config_)));
  return e.deposition;
}

StageResult Pipeline::loose(std::uint64_t seed) {
  const auto& c = config_;
  const json& cfg = c.resolved;
  json placement = cfg["placement"];
  placement["seed"] = seed;
  const std::string dir =
      seed == c.placement.seed ? layout::loose : fmt::format("{}_seed_{}", layout::loose, seed);
  const auto place = [&, seed](const Grading& grading) {
    PlacementSettings ps = c.placement;
    ps.seed = seed;
    return place_spheres(grading, c.box, c.material.density, ps);
  };
  std::optional<TimeRange> expected;  // the deposition's simulated time, from the placement
  const auto prepare = [&] {
    const Grading grading = c.grading();
    ParticleStore placed = place(grading);
    write_grading_report(out_ + "/" + dir + "/grading.json", grading, placed);
    spdlog::info("generate: {} spheres at porosity {} (seed {})", placed.size(), c.placement.initial_porosity,
                 seed);
    SpecimenState s = make_container_specimen(std::move(placed), c.box, c.material, c.engine);
    prepare_deposition(s, c.deposition);
    expected = announce_estimate(s.particles, s.time_step);
    return s;
  };
  const auto run = [&](SpecimenState& s, const StageHooks& h, StageState& st) {
    // A resumed deposition was not placed in this process: the seed places it again, for the
    // estimate and the progress lines' expected stop.
    if (!expected) expected = announce_estimate(place(c.grading()), s.time_step);
    DepositionSettings ds = c.deposition;
    ds.limits.expected_low = expected->low;
    ds.limits.expected_high = expected->high;
    return run_deposition(s, c.box, ds, c.analysis, h, st);
  };
  return stage({fmt::format("deposit seed {}", seed),
                dir,
                {cfg["container"], cfg["grading"], cfg["material"], cfg["engine"], placement,
                 cfg["deposition"], measurement_for_state(cfg)},
                prepare,
                run,
                omp_get_max_threads(),
                std::nullopt});
}

namespace {
std::vector<json> compaction_inputs(const std::string& loose_hash, const json& cfg, double mu) {
  return {loose_hash, cfg["compaction"], measurement_for_state(cfg), mu};
}

std::vector<CompactionPoint> points_of(const std::vector<double>& frictions,
                                       const std::vector<StageResult>& runs) {
  std::vector<CompactionPoint> points;
  for (std::size_t k = 0; k < runs.size(); ++k)
    points.push_back({frictions[k], runs[k].porosity.value, runs[k].cn, runs[k].porosity.standard_error});
  return points;
}
}  // namespace

StageResult Pipeline::compact(double mu) { return compact_loose(mu, false); }

StageResult Pipeline::compact_loose(double mu, bool smooth_walls) {
  const StageResult base = loose();
  const int threads = omp_in_parallel() ? 1 : omp_get_max_threads();
  const auto prepare = [&] {
    SpecimenState s = base.state().specimen;
    place_platen(s, config_.box);
    set_particle_friction(s, mu);
    if (smooth_walls) set_wall_friction(s, 0.0);
    return s;
  };
  const auto run = [&](SpecimenState& s, const StageHooks& h, StageState& st) {
    CompactionSettings cs = config_.compaction;
    const TimeRange expected = compaction_time(mu, s.particles.size());
    cs.limits.expected_low = expected.low;
    cs.limits.expected_high = expected.high;
    return run_compaction(s, config_.box, cs, config_.analysis, h, st);
  };
  const std::vector<json> inputs = compaction_inputs(base.hash, config_.resolved, mu);
  if (smooth_walls)
    return stage({fmt::format("compact mu={:.4f}, walls frictionless", mu),
                  layout::densest_smooth_walls,
                  {stage_hash(inputs), "walls frictionless"},
                  prepare,
                  run,
                  threads,
                  base.core().layout});
  return stage({fmt::format("compact mu={:.4f}", mu), layout::compaction(mu), inputs, prepare, run, threads,
                base.core().layout});
}

std::vector<StageResult> Pipeline::sweep() {
  loose();  // once, before the parallel runs share it
  const bool lammps = config_.engine.backend == EngineKind::lammps;
  const int parallel = sweep_side_by_side(config_, run_lanes(config_));
  if (lammps && parallel > 1) return sweep_in_rank_groups(parallel);
  const auto& mus = config_.calibration.frictions;
  std::vector<StageResult> out(mus.size());
  std::exception_ptr error;
#pragma omp parallel for num_threads(parallel) schedule(dynamic, 1) if (parallel > 1 && !lammps)
  for (std::size_t k = 0; k < mus.size(); ++k) {
    // Once a compaction has failed or was interrupted, the ones not yet begun are not started: a
    // stop request would otherwise start each of them only to checkpoint it after one step.
    bool failed = false;
#pragma omp critical
    failed = static_cast<bool>(error);
    if (failed) continue;
    try {
      out[k] = compact(mus[k]);
    } catch (...) {
#pragma omp critical
      error = std::current_exception();
    }
  }
  if (error) std::rethrow_exception(error);
  return out;
}

namespace {

json error_json(const std::exception_ptr& e) {
  try {
    std::rethrow_exception(e);
  } catch (const Interrupted& x) {
    return {{"kind", "interrupted"}, {"what", x.what()}};
  } catch (const InputError& x) {
    return {{"kind", "input"}, {"field", x.field()}, {"what", x.reason()}};
  } catch (const SimulationError& x) {
    return {{"kind", "simulation"}, {"what", x.what()}};
  } catch (const std::exception& x) {
    return {{"kind", "other"}, {"what", x.what()}};
  }
}

[[noreturn]] void rethrow(const json& error) {
  const std::string kind = error.at("kind"), what = error.at("what");
  if (kind == "interrupted") throw Interrupted(what);
  if (kind == "input") throw InputError(error.at("field"), what);
  if (kind == "simulation") throw SimulationError(what);
  throw Error(what);
}

json source_json(const CaseSource& s) {
  return {{"text", s.text}, {"name", s.name}, {"base_dir", s.base_dir}, {"overrides", s.overrides}};
}
CaseSource source_of(const json& j) {
  return {j.at("text"), j.at("name"), j.at("base_dir"), j.at("overrides").get<CaseOverrides>()};
}

// The messages between ranks are CBOR: the case, the plan and the stages' records. The states
// stay in their files, which the group that ran a stage wrote in the shared output folder.
std::string cbor_of(const json& j) {
  const std::vector<std::uint8_t> bytes = json::to_cbor(j);
  return {bytes.begin(), bytes.end()};
}

}  // namespace

json Pipeline::result_json(const std::string& key, const StageResult& r) const {
  return {{"key", key},
          {"dir", r.dir},
          {"hash", r.hash},
          {"record", stage_record_json(r.record, analysis_context())}};
}

std::pair<std::string, StageResult> Pipeline::result_of(const json& j) const {
  const std::string dir = j.at("dir");
  StageResult r{dir, j.at("hash"), stage_record_of(j.at("record"), dir + "/result.json"), {}, 0.0};
  read_measures(r);
  return {j.at("key"), std::move(r)};
}

std::string Pipeline::run_share(const json& plan, int group) {
  const std::vector<double> mus = plan.at("frictions");
  json reply = {{"results", json::array()}};
  try {
    for (std::size_t k :
         plan.at("groups").at(static_cast<std::size_t>(group)).get<std::vector<std::size_t>>())
      reply["results"].push_back(result_json(layout::compaction(mus[k]), compact(mus[k])));
  } catch (...) {
    reply["error"] = error_json(std::current_exception());
  }
  return cbor_of(reply);
}

std::string sweep_share(int group, const std::string& payload) {
  try {
    const json p = json::from_cbor(payload);
    CaseConfig config = parse_case(source_of(p.at("case")));
    config.threads = p.at("threads");
    const std::string text = config.source.text;
    Pipeline share(std::move(config), text, p.at("out"), Pipeline::Role::sweep_share);
    auto [key, loose] = share.result_of(p.at("loose"));
    share.finished_.emplace(key, std::move(loose));
    return share.run_share(p.at("plan"), group);
  } catch (...) {
    return cbor_of({{"error", error_json(std::current_exception())}});
  }
}

std::vector<StageResult> Pipeline::sweep_in_rank_groups(int groups) {
  const auto& mus = config_.calibration.frictions;
  std::vector<StageResult> out;
  const auto kept = [&] {  // asked for again (the target after the sweep): this run has them all
    const std::lock_guard<std::mutex> hold(finished_mutex_);
    return std::all_of(mus.begin(), mus.end(),
                       [&](double mu) { return finished_.count(layout::compaction(mu)); });
  };
  if (kept()) {
    for (double mu : mus) out.push_back(compact(mu));  // from memory, its inputs' hash checked
    return out;
  }
  const json plan = {{"frictions", mus}, {"groups", plan_sweep_groups(mus, groups, world_ranks())}};
  spdlog::info("sweep: {} compactions in {} groups of the {} MPI ranks side by side", mus.size(), groups,
               world_ranks());
  const json payload = {{"case", source_json(config_.source)},
                        {"threads", omp_get_max_threads()},
                        {"out", out_},
                        {"loose", result_json(layout::loose, loose())},
                        {"plan", plan}};
  const std::vector<std::string> replies = run_in_rank_groups(
      groups, cbor_of(payload), [&](int group, const std::string&) { return run_share(plan, group); });
  std::optional<json> error;
  for (const std::string& r : replies) {
    if (r.empty()) {  // run_in_rank_groups lost it: its rank printed why
      error = error.value_or(
          json{{"kind", "other"}, {"what", "a group of ranks ended its share without a reply"}});
      continue;
    }
    const json reply = json::from_cbor(r);
    if (reply.contains("error") && !error) error = reply["error"];
    for (const json& result : reply.value("results", json::array())) {
      auto [key, stage] = result_of(result);
      const std::lock_guard<std::mutex> hold(finished_mutex_);
      finished_.insert_or_assign(key, std::move(stage));
    }
  }
  if (error) rethrow(*error);
  for (double mu : mus) out.push_back(finished_.at(layout::compaction(mu)));
  return out;
}

CalibrationFits Pipeline::calibrate(const std::vector<StageResult>& sweep) {
  if (sweep.size() < 3)
    throw InputError("calibration.frictions", "needs at least 3 values to fit n = a - b exp(-c mu)");
  return fit_sweep(points_of(config_.calibration.frictions, sweep));
}

StageResult Pipeline::target(double dr) {
  const StageResult base = loose();
  const auto sweep_results = sweep();
  const CalibrationFits fits = calibrate(sweep_results);
  const StageResult dense = densest(sweep_results.front());
  std::vector<MeasuredCompaction> swept;
  // QVC's mu_c = 0 is Dr = 1 by definition when it is the densest state; another densest state
  // leaves it a point below Dr = 1 like the rest.
  for (std::size_t k = config_.densest == DensestMethod::qvc ? 1 : 0; k < sweep_results.size(); ++k)
    swept.push_back(measured(base, dense, sweep_results[k], config_.calibration.frictions[k]));
  const double resolution = target_resolution_ = dr_resolution(swept);
  if (config_.target.tolerance < resolution)
    spdlog::warn(
        "target.tolerance {:g} is finer than this case resolves: one compaction's Dr has a standard error "
        "of {:.3f} (n_max, n_min and n each measured on the core). The loop may stop on noise; a larger "
        "box (the error falls as one over the square root of the core's volume) resolves more.",
        config_.target.tolerance, resolution);
  const auto compact_at = [&](double mu) { return measured(base, dense, compact(mu), mu); };
  const TargetRequest request{dr, config_.target.tolerance, config_.target.max_iterations};
  target_outcome_ = find_friction_for_dr(request, {base.porosity.value, dense.porosity.value}, fits,
                                         points_of(config_.calibration.frictions, sweep_results), compact_at);
  return compact(target_outcome_.iterations[target_outcome_.best].friction);
}

StageResult Pipeline::reequilibrate(const StageResult& tgt) {
  const auto prepare = [&] {
    SpecimenState s = tgt.state().specimen;
    set_particle_friction(s, config_.material.particle_particle.friction);
    s.time = 0.0;
    s.steps = 0;
    return s;
  };
  const auto run = [&](SpecimenState& s, const StageHooks& h, StageState& st) {
    return run_compaction(s, config_.box, config_.compaction, config_.analysis, h, st);
  };
  return stage({"re-equilibrate",
                layout::reequilibrated,
                {tgt.hash, "reequilibrate"},
                prepare,
                run,
                omp_get_max_threads(),
                tgt.core().layout});
}

StageResult Pipeline::densest(const StageResult& qvc_at_zero) {
  switch (config_.densest) {
    case DensestMethod::qvc:
      return qvc_at_zero;
    case DensestMethod::vibration:
      return vibrate();
    case DensestMethod::qvc_then_vibration:
      return vibrate_from(qvc_at_zero, "vibrate after QVC mu_c=0", layout::densest_shaken,
                          config_.densest_shake_friction, {config_.densest_shake_friction});
    case DensestMethod::qvc_smooth_walls:
      break;
  }
  return compact_loose(0.0, true);
}

StageResult Pipeline::vibrate() {
  return vibrate_from(loose(), "vibrate", layout::vibration, config_.material.particle_particle.friction, {});
}

StageResult Pipeline::vibrate_from(const StageResult& base, const char* name, const char* dir,
                                   double friction, const std::vector<nlohmann::json>& more_inputs) {
  check_vibration_container(config_);
  std::vector<nlohmann::json> inputs{base.hash, config_.resolved["vibration"],
                                     config_.resolved["compaction"]};
  inputs.insert(inputs.end(), more_inputs.begin(), more_inputs.end());
  const auto prepare = [&] {
    SpecimenState s = base.state().specimen;
    place_platen(s, config_.box);
    set_particle_friction(s, friction);  // QVC's state left it at mu_c
    return s;
  };
  const auto run = [&](SpecimenState& s, const StageHooks& h, StageState& st) {
    return run_vibration(s, config_.box, config_.vibration, config_.analysis, h, st);
  };
  return stage({name, dir, inputs, prepare, run, omp_get_max_threads(), base.core().layout});
}

void Pipeline::export_specimen(const StageResult& s, const std::string& basename) const {
  const Checkpoint state = s.state();
  const SpecimenState& sys = state.specimen;
  const double gap = config_.analysis.cn_tolerance_dmin * 2.0 * sys.particles.min_radius();
  const SpecimenData d{sys.particles.position,
                       sys.particles.radius,
                       contact_counts(sys.particles.position, sys.particles.radius, gap),
                       config_.material.density,
                       config_.box,
                       sys.particles.velocity,
                       sys.particles.angular_velocity,
                       gap};
  for (const auto& f : config_.output.formats) {
    if (const auto deck = parse_deck_format(f)) {
      const std::string source = fmt::format("{} ({}, stage {})", config_.name, out_, s.record.stage);
      const Deck deck_data = deck_of_state(sys, config_.box, config_.material.density, source);
      if (const std::string why = deck_unsupported(deck_data, *deck); !why.empty())
        spdlog::warn("no {} of the {} state: {}", f, basename, why);
      else
        write_deck(out_ + "/exports/" + basename + "_" + f, deck_data, *deck);
      continue;
    }
    const ExportFormat format = parse_export_format(f);
    write_specimen(out_ + "/exports/" + basename + extension(format), d, format);
  }
  if (config_.output.render && (basename == "loose" || basename == "target" || basename == "dense"))
    render_specimen(out_ + "/figures/render_" + basename, d, config_.name + ": " + basename);
}

}  // namespace drpack
