// The run's summary, assembled from its stages' results, and the whole case (run_all).
#include <omp.h>

#include <cmath>
#include <filesystem>

#include <spdlog/spdlog.h>

#include "drpack/core/units.hpp"
#include "drpack/core/version.hpp"
#include "drpack/pipeline/layout.hpp"
#include "drpack/pipeline/pipeline.hpp"
#include "drpack/pipeline/report.hpp"

namespace drpack {

namespace fs = std::filesystem;

void Pipeline::write_summary(const RunSummary& summary) const {
  drpack::write_summary(out_ + "/summary.json", summary);
}

namespace {

FitSummary fit_summary(const char* form, const PaperFit& f, const ExponentialFit& raw) {
  return {form, f.a, f.b, f.c, f.r2, raw.sa, raw.sb, raw.sc, raw.chi2, raw.dof};
}

}  // namespace

StateSummary Pipeline::state_summary(const StageResult& r) const {
  const PackingAnalysis& a = r.record.analysis;
  const double rho = config_.material.density;
  StateSummary s;
  s.porosity = r.porosity;
  s.cn = r.cn;
  s.core_porosity = a.core.porosity;
  s.core_cn = a.core.coordination_number;
  s.core_particles = a.core.particles;
  s.sphere_porosity = {a.primary.porosity, a.primary_spread};
  s.sphere_cn = a.primary.coordination_number;
  s.bulk_porosity = a.bulk_porosity;
  s.mechanical_cn = a.coordination.mechanical;
  s.dry_density_g_cm3 = dry_density(a.core.porosity.value, rho) / units::g_per_cm3;
  s.sphere_dry_density_g_cm3 = dry_density(a.primary.porosity, rho) / units::g_per_cm3;
  s.converged = r.record.converged;
  s.simulated_time = r.record.simulated_time;
  s.stresses = measure_specimen_stresses(r.state().specimen, config_.box, a.top);
  return s;
}

RunSummary Pipeline::summary_header() const {
  const Vec3& c = config_.analysis.sphere_centre;
  const auto sphere =
      fmt::format("measurement sphere of {} x d_max centred at ({:.2f}, {:.2f}, {:.2f}) mm",
                  config_.analysis.sphere_diameter_dmax, c.x / units::mm, c.y / units::mm, c.z / units::mm);
  const auto core = fmt::format(
      "core: the {} inset by {} x d_max from the side walls, the floor and the top "
      "(platen, or free surface less one d_max), errors from its sub-blocks",
      config_.box.shape->core_words(), config_.analysis.core_margin_dmax);
  RunSummary s;
  s.drpack_version = DRPACK_VERSION;
  s.drpack_commit = build_commit();
  s.physics_version = physics_version;
  s.case_name = config_.name;
  s.case_file_hash = case_hash_;
  s.threads = omp_get_max_threads();
  s.porosity_measure =
      config_.porosity_measure == PorosityMeasure::core ? core
      : config_.porosity_measure == PorosityMeasure::sphere
          ? sphere
          : std::string("bulk: container volume below the platen (loose: below the highest sphere)");
  return s;
}

CalibrationFits Pipeline::summarize_sweep(RunSummary& summary, const std::vector<StageResult>& results,
                                          const StageResult& dense) {
  const CalibrationFits fits = calibrate(results);
  summary.dense = state_summary(dense);
  summary.densest_method = densest_method_name(config_.densest);
  export_specimen(dense, "dense");
  const StageResult lo = loose();
  double wall = 0.0;
  for (std::size_t k = 0; k < results.size(); ++k) {
    const StageRecord& r = results[k].record;
    const double mu = config_.calibration.frictions[k];
    summary.sweep.push_back({mu, results[k].porosity, results[k].cn, r.analysis.primary.porosity, r.converged,
                             r.simulated_time, r.wall_seconds, measured(lo, dense, results[k], mu).dr,
                             r.engine});
    wall += r.wall_seconds;
  }
  summary.wall_seconds["sweep_cpu_wall_sum"] = wall;
  summary.fit =
      fit_summary("n = a - b exp(-c mu_c)", porosity_fit_in_paper_form(fits.porosity), fits.porosity);
  summary.cn_fit = fit_summary("CN = a + b exp(-c mu_c)", cn_fit_in_paper_form(fits.cn), fits.cn);
  summary.loose_dense_correlation =
      covariance(lo, dense) / (lo.porosity.standard_error * dense.porosity.standard_error);
  return fits;
}

void Pipeline::summarize_target(RunSummary& summary, const StageResult& lo, const StageResult& dense,
                                const CalibrationFits& fits) {
  const double dr = *config_.target.dr;
  const StageResult t = target(dr);
  const TargetOutcome& outcome = target_outcome_;
  TargetSummary ts;
  double wall = 0.0;
  for (std::size_t k = 0; k < outcome.iterations.size(); ++k) {
    const MeasuredCompaction& it = outcome.iterations[k];
    ts.iterations.push_back({static_cast<int>(k + 1), it.friction, it.porosity, it.cn, it.dr});
    wall += compact(it.friction).record.wall_seconds;  // the run's own result, kept in memory
  }
  const MeasuredCompaction& best = outcome.iterations[outcome.best];
  ts.dr_requested = dr;
  ts.porosity_requested = porosity_for_relative_density({lo.porosity.value, dense.porosity.value}, dr);
  ts.dr_achieved = best.dr;
  ts.porosity = best.porosity;
  ts.cn = best.cn;
  ts.cn_predicted_by_fit = fits.cn(best.friction);
  ts.mu_c = best.friction;
  ts.mu_c_from_fit = outcome.iterations.front().friction;
  ts.within_tolerance = outcome.reached;
  ts.tolerance = config_.target.tolerance;
  ts.dr_resolution = target_resolution_;
  ts.tolerance_resolvable = !(config_.target.tolerance < target_resolution_);
  ts.stop_reason = outcome.stop_reason;
  ts.specimen = state_summary(t);
  summary.wall_seconds["target_iterations"] = wall;
  export_specimen(t, "target");
  write_checkpoint(out_ + "/" + layout::target + "/state.drpk", t.state());
  if (config_.reequilibrate) {
    const StageResult re = reequilibrate(t);
    ts.reequilibrated = state_summary(re);
    ts.reequilibrated->dr = measured(lo, dense, re, best.friction).dr;
    summary.wall_seconds["reequilibrate"] = re.record.wall_seconds;
    export_specimen(re, "target_reequilibrated");
  }
  summary.target = std::move(ts);
}

void Pipeline::summarize_repeatability(RunSummary& summary) {
  std::vector<std::uint64_t> seeds{config_.placement.seed};
  seeds.insert(seeds.end(), config_.repeat_seeds.begin(), config_.repeat_seeds.end());
  if (seeds.size() < 2) return;
  Repeatability rep;
  double lo = INFINITY, hi = -INFINITY;
  for (std::uint64_t seed : seeds) {
    const StageResult r = loose(seed);
    const double rho = dry_density(r.core().porosity.value, config_.material.density) / units::g_per_cm3;
    lo = std::min(lo, rho);
    hi = std::max(hi, rho);
    rep.runs.push_back({seed, r.porosity, r.cn, rho, r.record.particles, r.record.wall_seconds});
  }
  rep.max_dry_density_difference_g_cm3 = hi - lo;
  rep.within_limit = hi - lo <= rep.limit_g_cm3;
  summary.repeatability = std::move(rep);
}

void Pipeline::run_all() {
  estimate_whole_run_ = true;
  RunSummary summary = summary_header();
  const StageResult lo = loose();
  summary.particles = lo.record.particles;
  summary.engine = lo.record.engine;
  summary.loose = state_summary(lo);
  summary.core_margin_mm = lo.core().region.lo.x / units::mm;
  summary.wall_seconds["deposit"] = lo.record.wall_seconds;
  export_specimen(lo, "loose");

  const auto sweep_results = sweep();
  const StageResult dense = densest(sweep_results.front());
  const CalibrationFits fits = summarize_sweep(summary, sweep_results, dense);
  if (config_.target.dr) summarize_target(summary, lo, dense, fits);
  const auto relative = [&](const StageResult& r) {
    return fs::path(r.dir).lexically_relative(out_).string();
  };
  const std::vector<ReportedState> reported{{"loose", relative(lo), lo.record},
                                            {"densest", relative(dense), dense.record}};
  write_summary(summary);  // partial summary and report while the longer stages run
  write_report(out_, config_, summary, reported);

  summarize_repeatability(summary);
  write_summary(summary);
  if (config_.vibration_enabled) {
    const StageResult v = vibrate();
    summary.vibration = state_summary(v);
    summary.vibration->dr = measured(lo, dense, v, 0.0).dr;
    summary.wall_seconds["vibration"] = v.record.wall_seconds;
  }
  write_summary(summary);
  write_report(out_, config_, summary, reported);
  spdlog::info("summary: {}/summary.json, report: {}/report.md", out_, out_);
}

}  // namespace drpack
