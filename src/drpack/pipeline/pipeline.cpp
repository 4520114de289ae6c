#include "drpack/pipeline/pipeline.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>

#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include "drpack/analysis/relative_density.hpp"
#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"
#include "drpack/io/atomic_file.hpp"
#include "drpack/io/exports.hpp"
#include "drpack/io/series_csv.hpp"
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

namespace {

std::string hash_of(std::initializer_list<json> parts) {
  json all = json::array();
  for (const auto& p : parts) all.push_back(p);
  return hash_text(all.dump());
}

std::string friction_dir(double mu) { return fmt::format("compact/mu_{:.6f}", mu); }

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

json read_json(const std::string& path) {
  std::ifstream in(path);
  return json::parse(in);
}

void write_json(const std::string& path, const json& j) {
  write_atomically(path, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
}

}  // namespace

Pipeline::Pipeline(CaseConfig config, std::string case_text, std::string out_dir)
    : config_(std::move(config)), case_hash_(hash_text(case_text)), out_(std::move(out_dir)) {
  if (config_.threads > 0) omp_set_num_threads(config_.threads);
  fs::create_directories(out_);
  write_json(out_ + "/resolved_config.json", config_.resolved);
}

json Pipeline::analysis_json(const System& s) const {
  const auto& pos = s.particles.position;
  const auto& rad = s.particles.radius;
  const PackingAnalysis a = analyze_packing(pos, rad, config_.analysis);
  const auto sphere = [](const SphereMeasurement& m) {
    return json{{"diameter_m", m.diameter}, {"porosity", m.porosity}, {"cn", m.coordination_number},
                {"particles", m.particles}};
  };
  json rev = json::array();
  for (std::size_t k = 0; k < a.rev.size(); ++k) {
    json r = sphere(a.rev[k]);
    r["diameter_dmax"] = config_.analysis.rev_diameters_dmax[k];
    rev.push_back(r);
  }
  json bins = json::array();
  for (const auto& b : a.cn_size.bins)
    bins.push_back({{"d_ratio_mid", b.d_ratio_mid}, {"particles", b.particles}, {"mean_cn", b.mean_cn},
                    {"used_in_fit", b.used_in_fit}});
  double top = bed_height(pos, rad);
  for (const Wall& w : s.walls)
    if (w.name == platen_wall) top = -w.offset;
  const double bulk = bulk_porosity(pos, rad, config_.box, top);
  json primary = sphere(a.primary);
  primary["diameter_dmax"] = config_.analysis.sphere_diameter_dmax;
  primary["centre_m"] = {config_.analysis.sphere_centre.x, config_.analysis.sphere_centre.y,
                         config_.analysis.sphere_centre.z};
  primary["mechanical_cn"] = a.coordination.mechanical;
  primary["cn_histogram"] = a.coordination.histogram;
  primary["dry_density_g_cm3"] = dry_density(a.primary.porosity, config_.material.density) / units::g_per_cm3;
  return {{"measurement_sphere", primary},
          {"rev", rev},
          {"bulk", {{"porosity", bulk}, {"height_m", top},
                    {"dry_density_g_cm3", dry_density(bulk, config_.material.density) / units::g_per_cm3}}},
          {"all_particles", {{"mean_cn", a.coordination_all.mean}, {"mechanical_cn", a.coordination_all.mechanical},
                             {"cn_histogram", a.coordination_all.histogram}}},
          {"cn_vs_size", {{"a", a.cn_size.a}, {"b", a.cn_size.b}, {"r2", a.cn_size.r2}, {"bins", bins}}},
          {"particles", s.particles.size()}};
}

double Pipeline::dr_porosity(const System&, const json& analysis) const {
  return config_.porosity_measure == PorosityMeasure::sphere
             ? analysis["measurement_sphere"]["porosity"].get<double>()
             : analysis["bulk"]["porosity"].get<double>();
}

StageResult Pipeline::run_stage_cached(
    const std::string& name, const std::string& dir_rel, const std::string& hash,
    const std::function<System()>& prepare,
    const std::function<StageOutcome(System&, const StageHooks&, StageState&)>& run, int threads) {
  const std::string dir = out_ + "/" + dir_rel;
  const std::string state_path = dir + "/state.drpk", ckpt_path = dir + "/checkpoint.drpk";
  StageResult r{dir, hash, {}, {}};
  std::optional<Checkpoint> done = readable(dir + "/result.json") ? try_read(state_path) : std::nullopt;
  if (done) {
    if (done->finished && done->inputs_hash == hash) {
      spdlog::info("{}: reusing {} (inputs unchanged)", name, dir_rel);
      r.state = std::move(*done);
      r.result = read_json(dir + "/result.json");
      r.porosity = r.result["porosity_for_dr"];
      r.cn = r.result["analysis"]["measurement_sphere"]["cn"];
      return r;
    }
  }
  System system;
  StageState state;
  double prior_wall = 0.0;
  bool resumed = false;
  if (std::optional<Checkpoint> c = try_read(ckpt_path); c && !c->finished && c->inputs_hash == hash) {
    spdlog::info("{}: resuming from the checkpoint at t = {:.4f} s", name, c->system.time());
    system = std::move(c->system);
    state = std::move(c->stage_state);
    prior_wall = c->wall_seconds;
    resumed = true;
  }
  if (!resumed) system = prepare();
  const auto start = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return prior_wall + std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  StageHooks hooks;
  hooks.progress = progress_printer(name);
  hooks.progress_every_wall_seconds = progress_interval_seconds();
  hooks.checkpoint = [&](const System& s, const StageState& st) {
    write_checkpoint(ckpt_path, {name, hash, false, elapsed(), s, st});
  };
  hooks.checkpoint_every_wall_seconds = config_.output.checkpoint_interval;
  StageOutcome outcome;
  {
    const int saved = omp_get_max_threads();
    omp_set_num_threads(threads);
    outcome = run(system, hooks, state);
    omp_set_num_threads(saved);
  }
  if (::isatty(2)) std::fprintf(stderr, "\n");
  r.result = {{"stage", name},
              {"converged", outcome.converged},
              {"simulated_time_s", outcome.time},
              {"steps", system.steps()},
              {"time_step_s", system.time_step()},
              {"wall_seconds", elapsed()},
              {"threads", threads},
              {"analysis", analysis_json(system)}};
  r.porosity = dr_porosity(system, r.result["analysis"]);
  r.cn = r.result["analysis"]["measurement_sphere"]["cn"];
  r.result["porosity_for_dr"] = r.porosity;
  spdlog::info("{}: {} after {:.3f} s simulated ({:.0f} s wall): n = {:.4f}, CN = {:.3f}", name,
               outcome.converged ? "converged" : "stopped at max_time", outcome.time, elapsed(),
               r.porosity, r.cn);
  write_series_csv(dir + "/series.csv", state.series);
  write_json(dir + "/result.json", r.result);
  r.state = {name, hash, true, elapsed(), std::move(system), std::move(state)};
  write_checkpoint(state_path, r.state);
  fs::remove(ckpt_path);
  return r;
}

StageResult Pipeline::loose(std::uint64_t seed) {
  if (const auto it = loose_cache_.find(seed); it != loose_cache_.end()) return it->second;
  const auto& c = config_;
  const json& cfg = c.resolved;
  json placement = cfg["placement"];
  placement["seed"] = seed;
  const std::string hash = hash_of({cfg["container"], cfg["grading"], cfg["material"], cfg["engine"],
                                    placement, cfg["deposition"], cfg["measurement"]});
  const std::string dir = seed == c.placement.seed ? "loose" : fmt::format("loose_seed_{}", seed);
  const auto prepare = [&, seed] {
    PlacementSettings ps = c.placement;
    ps.seed = seed;
    const Grading grading = c.grading();
    ParticleStore placed = place_spheres(grading, c.box, c.material.density, ps);
    write_grading_report(out_ + "/" + dir + "/grading.json", grading, placed);
    spdlog::info("generate: {} spheres at porosity {} (seed {})", placed.size(), ps.initial_porosity, seed);
    System s = make_box_system(std::move(placed), c.box, c.material, c.engine);
    prepare_deposition(s, c.deposition);
    return s;
  };
  const auto run = [&](System& s, const StageHooks& h, StageState& st) {
    return run_deposition(s, c.deposition, c.analysis, h, st);
  };
  StageResult r = run_stage_cached(fmt::format("deposit seed {}", seed), dir, hash, prepare, run, omp_get_max_threads());
  if (!omp_in_parallel()) loose_cache_[seed] = r;
  return r;
}

namespace {
std::string compact_hash(const std::string& loose_hash, const json& cfg, double mu) {
  return hash_of({loose_hash, cfg["compaction"], cfg["measurement"], mu});
}
}  // namespace

StageResult Pipeline::compact(double mu) {
  const StageResult base = loose();
  const int threads = omp_in_parallel() ? 1 : omp_get_max_threads();
  const auto prepare = [&] {
    System s = base.state.system;
    place_platen(s, config_.box);
    set_particle_friction(s, mu);
    return s;
  };
  const auto run = [&](System& s, const StageHooks& h, StageState& st) {
    CompactionSettings cs = config_.compaction;
    cs.friction = mu;
    return run_compaction(s, config_.box, cs, config_.analysis, h, st);
  };
  return run_stage_cached(fmt::format("compact mu={:.4f}", mu), friction_dir(mu),
                          compact_hash(base.hash, config_.resolved, mu), prepare, run, threads);
}

std::vector<StageResult> Pipeline::sweep() {
  loose();  // once, before the parallel runs share it
  const auto& mus = config_.calibration.frictions;
  std::vector<StageResult> out(mus.size());
  std::exception_ptr error;
  const int parallel = std::max(1, std::min<int>(config_.calibration.parallel_runs, omp_get_max_threads()));
#pragma omp parallel for num_threads(parallel) schedule(dynamic, 1) if (parallel > 1)
  for (std::size_t k = 0; k < mus.size(); ++k) {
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

CalibrationFits Pipeline::calibrate(const std::vector<StageResult>& sweep) {
  std::vector<CompactionPoint> points;
  for (std::size_t k = 0; k < sweep.size(); ++k)
    points.push_back({config_.calibration.frictions[k], sweep[k].porosity, sweep[k].cn});
  if (points.size() < 3)
    throw InputError("calibration.frictions", "needs at least 3 values to fit n = a - b exp(-c mu)");
  return fit_sweep(points);
}

StageResult Pipeline::target(double dr) {
  const StageResult base = loose();
  const auto sweep_results = sweep();
  const CalibrationFits fits = calibrate(sweep_results);
  std::vector<CompactionPoint> points;
  for (std::size_t k = 0; k < sweep_results.size(); ++k)
    points.push_back({config_.calibration.frictions[k], sweep_results[k].porosity, sweep_results[k].cn});
  const PorosityLimits limits{base.porosity, sweep_results.front().porosity};
  const double n_target = porosity_for_relative_density(limits, dr);
  double mu = friction_from_fit(fits, points, n_target);
  iterations_.clear();
  std::optional<StageResult> best;
  for (int k = 1; k <= config_.target.max_iterations; ++k) {
    StageResult r = compact(mu);
    const double achieved = relative_density(limits, r.porosity);
    iterations_.push_back({k, mu, r.porosity, achieved, r.cn});
    spdlog::info("target Dr {:.3f}: iteration {} mu_c = {:.5f} gives n = {:.4f}, Dr = {:.3f}", dr, k, mu,
                 r.porosity, achieved);
    if (!best || std::fabs(achieved - dr) < std::fabs(relative_density(limits, best->porosity) - dr))
      best = std::move(r);
    if (std::fabs(achieved - dr) <= config_.target.tolerance) break;
    points.push_back({mu, iterations_.back().porosity, iterations_.back().cn});
    const double next = next_friction(fits, points, n_target);
    const bool repeat = std::any_of(points.begin(), points.end(),
                                    [&](const CompactionPoint& p) { return std::fabs(p.friction - next) < 1e-6; });
    if (repeat) {
      spdlog::warn("target: the closed loop proposes an already measured mu_c = {:.5f}; stopping", next);
      break;
    }
    mu = next;
  }
  return *best;
}

StageResult Pipeline::reequilibrate(const StageResult& tgt) {
  const auto prepare = [&] {
    System s = tgt.state.system;
    set_particle_friction(s, config_.material.particle_particle.friction);
    s.set_clock(0.0, 0);
    return s;
  };
  const auto run = [&](System& s, const StageHooks& h, StageState& st) {
    CompactionSettings cs = config_.compaction;
    cs.friction = config_.material.particle_particle.friction;
    return run_compaction(s, config_.box, cs, config_.analysis, h, st);
  };
  return run_stage_cached("re-equilibrate", "target/reequilibrated", hash_of({tgt.hash, "reequilibrate"}),
                          prepare, run, omp_get_max_threads());
}

StageResult Pipeline::vibrate() {
  const StageResult base = loose();
  const auto prepare = [&] {
    System s = base.state.system;
    place_platen(s, config_.box);
    return s;
  };
  const auto run = [&](System& s, const StageHooks& h, StageState& st) {
    return run_vibration(s, config_.box, config_.vibration, config_.analysis, h, st);
  };
  return run_stage_cached("vibrate", "vibration", hash_of({base.hash, config_.resolved["vibration"], config_.resolved["compaction"]}),
                          prepare, run, omp_get_max_threads());
}

void Pipeline::export_specimen(const StageResult& s, const std::string& basename) const {
  const System& sys = s.state.system;
  SpecimenData d{sys.particles.position, sys.particles.radius,
                 contact_counts(sys.particles.position, sys.particles.radius,
                                config_.analysis.cn_tolerance_dmin * 2.0 * sys.particles.min_radius()),
                 config_.material.density, config_.box};
  for (const auto& f : config_.output.formats) {
    const ExportFormat format = parse_export_format(f);
    write_specimen(out_ + "/exports/" + basename + extension(format), d, format);
  }
  if (config_.output.render && (basename == "loose" || basename == "target" || basename == "dense"))
    render_specimen(out_ + "/figures/render_" + basename, d, config_.name + ": " + basename);
}

void Pipeline::write_summary(const json& summary) const { write_json(out_ + "/summary.json", summary); }

namespace {

json state_json(const StageResult& r) {
  const auto& a = r.result["analysis"];
  return json{{"porosity", r.porosity}, {"cn", r.cn},
              {"sphere_porosity", a["measurement_sphere"]["porosity"]},
              {"bulk_porosity", a["bulk"]["porosity"]},
              {"mechanical_cn", a["measurement_sphere"]["mechanical_cn"]},
              {"dry_density_g_cm3", a["measurement_sphere"]["dry_density_g_cm3"]},
              {"converged", r.result["converged"]},
              {"simulated_time_s", r.result["simulated_time_s"]}};
}

json fit_json(const char* form, const PaperFit& f) {
  return {{"form", form}, {"a", f.a}, {"b", f.b}, {"c", f.c}, {"r2", f.r2}};
}

}  // namespace

json Pipeline::summary_header() const {
  const Vec3& c = config_.analysis.sphere_centre;
  return {{"drpack_version", DRPACK_VERSION},
          {"case", config_.name},
          {"case_file_hash", case_hash_},
          {"porosity_measure",
           config_.porosity_measure == PorosityMeasure::sphere
               ? fmt::format("measurement sphere of {} x d_max centred at ({:.2f}, {:.2f}, {:.2f}) mm",
                             config_.analysis.sphere_diameter_dmax, c.x / units::mm, c.y / units::mm, c.z / units::mm)
               : std::string("bulk: container volume below the platen (loose: below the highest sphere)")},
          {"wall_seconds", json::object()}};
}

CalibrationFits Pipeline::summarize_sweep(json& summary, const std::vector<StageResult>& results) {
  const CalibrationFits fits = calibrate(results);
  summary["dense"] = state_json(results.front());
  export_specimen(results.front(), "dense");
  json rows = json::array();
  double wall = 0.0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const json& r = results[k].result;
    rows.push_back({{"mu_c", config_.calibration.frictions[k]}, {"porosity", results[k].porosity},
                    {"cn", results[k].cn}, {"converged", r["converged"]},
                    {"simulated_time_s", r["simulated_time_s"]}, {"wall_seconds", r["wall_seconds"]}});
    wall += r["wall_seconds"].get<double>();
  }
  summary["sweep"] = rows;
  summary["wall_seconds"]["sweep_cpu_wall_sum"] = wall;
  summary["fit"] = fit_json("n = a - b exp(-c mu_c)", porosity_fit_in_paper_form(fits.porosity));
  summary["cn_fit"] = fit_json("CN = a + b exp(-c mu_c)", cn_fit_in_paper_form(fits.cn));
  return fits;
}

void Pipeline::summarize_target(json& summary, const PorosityLimits& limits, const CalibrationFits& fits) {
  const double dr = *config_.target.dr;
  const StageResult t = target(dr);
  json its = json::array();
  double wall = 0.0, mu_best = iterations_.front().friction;
  for (const auto& it : iterations_) {
    its.push_back({{"iteration", it.iteration}, {"mu_c", it.friction}, {"porosity", it.porosity},
                   {"dr", it.dr}, {"cn", it.cn}});
    wall += read_json(out_ + "/" + friction_dir(it.friction) + "/result.json")["wall_seconds"].get<double>();
    if (it.porosity == t.porosity) mu_best = it.friction;
  }
  const double achieved = relative_density(limits, t.porosity);
  summary["target"] = {{"dr_requested", dr},
                       {"porosity_requested", porosity_for_relative_density(limits, dr)},
                       {"dr_achieved", achieved},
                       {"porosity", t.porosity},
                       {"cn", t.cn},
                       {"cn_predicted_by_fit", fits.cn(mu_best)},
                       {"mu_c", mu_best},
                       {"mu_c_from_fit", iterations_.front().friction},
                       {"within_tolerance", std::fabs(achieved - dr) <= config_.target.tolerance},
                       {"tolerance", config_.target.tolerance},
                       {"iterations", its}};
  summary["wall_seconds"]["target_iterations"] = wall;
  export_specimen(t, "target");
  write_checkpoint(out_ + "/target/state.drpk", t.state);
  if (!config_.reequilibrate) return;
  const StageResult re = reequilibrate(t);
  summary["target"]["reequilibrated"] = state_json(re);
  summary["target"]["reequilibrated"]["dr"] = relative_density(limits, re.porosity);
  summary["wall_seconds"]["reequilibrate"] = re.result["wall_seconds"];
  export_specimen(re, "target_reequilibrated");
}

void Pipeline::summarize_repeatability(json& summary) {
  std::vector<std::uint64_t> seeds{config_.placement.seed};
  seeds.insert(seeds.end(), config_.repeat_seeds.begin(), config_.repeat_seeds.end());
  if (seeds.size() < 2) return;
  json runs = json::array();
  double lo = INFINITY, hi = -INFINITY;
  for (std::uint64_t seed : seeds) {
    const StageResult r = loose(seed);
    const double rho = r.result["analysis"]["measurement_sphere"]["dry_density_g_cm3"];
    lo = std::min(lo, rho);
    hi = std::max(hi, rho);
    runs.push_back({{"seed", seed}, {"porosity", r.porosity}, {"cn", r.cn}, {"dry_density_g_cm3", rho},
                    {"particles", r.state.system.particles.size()}, {"wall_seconds", r.result["wall_seconds"]}});
  }
  // GB/T 50123 asks two parallel determinations to differ by at most 0.03 g/cm3.
  summary["repeatability"] = {{"runs", runs}, {"max_dry_density_difference_g_cm3", hi - lo},
                              {"limit_g_cm3", 0.03}, {"within_limit", hi - lo <= 0.03}};
}

void Pipeline::run_all() {
  json summary = summary_header();
  const StageResult lo = loose();
  summary["particles"] = lo.state.system.particles.size();
  summary["loose"] = state_json(lo);
  summary["wall_seconds"]["deposit"] = lo.result["wall_seconds"];
  export_specimen(lo, "loose");

  const auto sweep_results = sweep();
  const CalibrationFits fits = summarize_sweep(summary, sweep_results);
  if (config_.target.dr) summarize_target(summary, {lo.porosity, sweep_results.front().porosity}, fits);
  write_summary(summary);  // partial summary and report while the longer stages run
  write_report(out_, config_, summary);

  summarize_repeatability(summary);
  write_summary(summary);
  if (config_.vibration_enabled) {
    const StageResult v = vibrate();
    summary["vibration"] = state_json(v);
    summary["wall_seconds"]["vibration"] = v.result["wall_seconds"];
  }
  write_summary(summary);
  write_report(out_, config_, summary);
  spdlog::info("summary: {}/summary.json, report: {}/report.md", out_, out_);
}

}  // namespace drpack
