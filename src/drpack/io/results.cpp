#include "drpack/io/results.hpp"

#include <cmath>
#include <fstream>

#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"
#include "drpack/io/atomic_file.hpp"
#include "drpack/io/record_fields.hpp"

namespace drpack {

using nlohmann::json;

namespace {

// A quantity that could not be measured (an error with too few blocks) is null in the files and
// NaN in the structs (record_fields.hpp).
using record::number;
using record::number_or_null;
double num(const json& j, const char* key) { return number(j.at(key)); }
json vec_json(const Vec3& v) { return {v.x, v.y, v.z}; }
Vec3 vec_of(const json& j) { return {j.at(0).get<double>(), j.at(1).get<double>(), j.at(2).get<double>()}; }

double g_cm3(double porosity, double particle_density) {
  return dry_density(porosity, particle_density) / units::g_per_cm3;
}

json sphere_json(const SphereMeasurement& m) {
  return {{"diameter_m", m.diameter},
          {"porosity", m.porosity},
          {"cn", m.coordination_number},
          {"particles", m.particles}};
}
SphereMeasurement sphere_of(const json& j) {
  return {num(j, "diameter_m"), num(j, "porosity"), num(j, "cn"), j.at("particles").get<std::size_t>()};
}

json profile_json(const std::vector<ProfileLayer>& layers) {
  json rows = json::array();
  for (const auto& l : layers)
    rows.push_back({{"from_mm", l.from / units::mm}, {"to_mm", l.to / units::mm}, {"porosity", l.porosity}});
  return rows;
}
std::vector<ProfileLayer> profile_of(const json& j) {
  std::vector<ProfileLayer> layers;
  for (const auto& l : j)
    layers.push_back({num(l, "from_mm") * units::mm, num(l, "to_mm") * units::mm, num(l, "porosity")});
  return layers;
}

json estimate_json(const PorosityEstimate& e, const char* value_key, const char* error_key) {
  return {{value_key, number_or_null(e.value)}, {error_key, number_or_null(e.standard_error)}};
}
PorosityEstimate estimate_of(const json& j, const char* value_key, const char* error_key) {
  return {num(j, value_key), num(j, error_key)};
}

json dr_json(const DrEstimate& d) {
  return {{"dr", number_or_null(d.value)}, {"dr_standard_error", number_or_null(d.standard_error)}};
}
DrEstimate dr_of(const json& j) { return {num(j, "dr"), number(j.at("dr_standard_error"))}; }

}  // namespace

json analysis_json(const PackingAnalysis& a, const AnalysisContext& context, std::size_t particles) {
  const AnalysisSettings& s = context.settings;
  const double rho = context.particle_density;
  const CoreMeasurement& c = a.core;
  json core = estimate_json(c.porosity, "porosity", "standard_error");
  core.update({{"cn", c.coordination_number},
               {"particles", c.particles},
               {"margin_dmax", s.core_margin_dmax},
               {"region_m", {{"lo", vec_json(c.region.lo)}, {"hi", vec_json(c.region.hi)}}},
               {"blocks", {c.layout.nx, c.layout.ny, c.layout.nz}},
               {"block_porosity", c.block_porosity},
               {"dry_density_g_cm3", g_cm3(c.porosity.value, rho)},
               {"top", a.held_by_platen ? "platen" : "free surface"}});
  json sphere = sphere_json(a.primary);
  sphere.update({{"spread", number_or_null(a.primary_spread)},
                 {"diameter_dmax", s.sphere_diameter_dmax},
                 {"centre_m", vec_json(s.sphere_centre)},
                 {"mechanical_cn", a.coordination.mechanical},
                 {"mean_cn", a.coordination.mean},
                 {"cn_histogram", a.coordination.histogram},
                 {"dry_density_g_cm3", g_cm3(a.primary.porosity, rho)}});
  json rev = json::array();
  for (std::size_t k = 0; k < a.rev.size(); ++k) {
    json r = sphere_json(a.rev[k]);
    r["diameter_dmax"] = k < s.rev_diameters_dmax.size() ? json(s.rev_diameters_dmax[k]) : json(nullptr);
    rev.push_back(r);
  }
  json bins = json::array();
  for (const auto& b : a.cn_size.bins)
    bins.push_back({{"d_ratio_lo", b.d_ratio_lo},
                    {"d_ratio_hi", b.d_ratio_hi},
                    {"d_ratio_mid", b.d_ratio_mid},
                    {"particles", b.particles},
                    {"mean_cn", b.mean_cn},
                    {"used_in_fit", b.used_in_fit}});
  return {{"particles", particles},
          {"core", core},
          {"measurement_sphere", sphere},
          {"rev", rev},
          {"bulk",
           {{"porosity", a.bulk_porosity},
            {"height_m", a.top},
            {"dry_density_g_cm3", g_cm3(a.bulk_porosity, rho)}}},
          {"all_particles",
           {{"mean_cn", a.coordination_all.mean},
            {"mechanical_cn", a.coordination_all.mechanical},
            {"cn_histogram", a.coordination_all.histogram}}},
          {"cn_vs_size", {{"a", a.cn_size.a}, {"b", a.cn_size.b}, {"r2", a.cn_size.r2}, {"bins", bins}}},
          {"profile_height", profile_json(a.height_profile)},
          {"profile_wall", profile_json(a.wall_profile)}};
}

PackingAnalysis analysis_of_json(const json& j) {
  PackingAnalysis a;
  const json& c = j.at("core");
  a.core.porosity = estimate_of(c, "porosity", "standard_error");
  a.core.coordination_number = num(c, "cn");
  a.core.particles = c.at("particles").get<std::size_t>();
  a.core.region = {vec_of(c.at("region_m").at("lo")), vec_of(c.at("region_m").at("hi"))};
  const json& blocks = c.at("blocks");
  a.core.layout = {blocks.at(0).get<int>(), blocks.at(1).get<int>(), blocks.at(2).get<int>()};
  a.core.block_porosity = c.at("block_porosity").get<std::vector<double>>();
  a.held_by_platen = c.at("top").get<std::string>() == "platen";
  const json& ms = j.at("measurement_sphere");
  a.primary = sphere_of(ms);
  a.primary_spread = number(ms.at("spread"));
  a.coordination.mechanical = num(ms, "mechanical_cn");
  a.coordination.mean = num(ms, "mean_cn");
  a.coordination.histogram = ms.at("cn_histogram").get<std::vector<long>>();
  a.coordination.particles = a.primary.particles;
  for (const auto& r : j.at("rev")) a.rev.push_back(sphere_of(r));
  a.bulk_porosity = num(j.at("bulk"), "porosity");
  a.top = num(j.at("bulk"), "height_m");
  const json& all = j.at("all_particles");
  a.coordination_all.mean = num(all, "mean_cn");
  a.coordination_all.mechanical = num(all, "mechanical_cn");
  a.coordination_all.histogram = all.at("cn_histogram").get<std::vector<long>>();
  a.coordination_all.particles = j.at("particles").get<std::size_t>();
  const json& cs = j.at("cn_vs_size");
  a.cn_size.a = num(cs, "a");
  a.cn_size.b = num(cs, "b");
  a.cn_size.r2 = num(cs, "r2");
  for (const auto& b : cs.at("bins"))
    a.cn_size.bins.push_back({num(b, "d_ratio_lo"), num(b, "d_ratio_hi"), num(b, "d_ratio_mid"),
                              b.at("particles").get<std::size_t>(), num(b, "mean_cn"),
                              b.at("used_in_fit").get<bool>()});
  a.height_profile = profile_of(j.at("profile_height"));
  a.wall_profile = profile_of(j.at("profile_wall"));
  return a;
}

namespace {
// result.json's fields; the analysis is written with the context it was made in (its settings,
// the particle density), which the record does not hold.
record::Fields<StageRecord> stage_record_fields(const AnalysisContext& context) {
  using S = StageRecord;
  return {record::value("stage", &S::stage),
          record::value("inputs_hash", &S::inputs_hash),
          record::value("converged", &S::converged),
          record::value("simulated_time_s", &S::simulated_time),
          record::value("steps", &S::steps),
          record::value("time_step_s", &S::time_step),
          record::value("wall_seconds", &S::wall_seconds),
          record::value("threads", &S::threads),
          {"engine", [](const S& r, json& j) { j["engine"] = r.engine; },
           [](const json& j, S& r) {
             r.engine = j.value("engine", "drpack");
           }},  // older records were all drpack's
          {"analysis",
           [context](const S& r, json& j) {
             json analysis = analysis_json(r.analysis, context, r.particles);
             analysis["analysis_key"] = r.analysis_key;
             j["analysis"] = analysis;
           },
           // An analysis of an older layout leaves the key empty: the stage is analysed again from
           // its state instead of being rerun.
           [](const json& j, S& r) {
             const json& a = j.at("analysis");
             try {
               r.particles = a.at("particles").get<std::size_t>();
               r.analysis = analysis_of_json(a);
               r.analysis_key = a.at("analysis_key").get<std::string>();
             } catch (const json::exception&) {
               r.analysis_key.clear();
             }
           }},
          {"porosity_for_dr",
           [](const S& r, json& j) {
             j.update(estimate_json(r.porosity_for_dr, "porosity_for_dr", "porosity_for_dr_standard_error"));
           },
           [](const json& j, S& r) {
             r.porosity_for_dr = estimate_of(j, "porosity_for_dr", "porosity_for_dr_standard_error");
           }}};
}
}  // namespace

json stage_record_json(const StageRecord& r, const AnalysisContext& context) {
  return record::to_json(r, stage_record_fields(context));
}

namespace {
StageRecord stage_record_of_json(const json& j) {
  return record::from_json<StageRecord>(j, stage_record_fields({}));
}

json read_json_file(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the file");
  try {
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(path, std::string("not valid JSON: ") + e.what());
  }
}

template <class T>
T typed_from_file(const std::string& path, T (*of)(const json&)) {
  const json j = read_json_file(path);
  try {
    return of(j);
  } catch (const json::exception& e) {
    throw InputError(path, std::string("a field is missing or has the wrong type: ") + e.what());
  }
}

void write_json_file(const std::string& path, const json& j) {
  write_atomically(path, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
}
}  // namespace

StageRecord read_stage_record(const std::string& path) {
  return typed_from_file(path, &stage_record_of_json);
}

void write_stage_record(const std::string& path, const StageRecord& r, const AnalysisContext& context) {
  write_json_file(path, stage_record_json(r, context));
}

double FitSummary::operator()(double mu) const {
  const double sign = form.rfind("n = a - b", 0) == 0 ? -1.0 : 1.0;
  return a + sign * b * std::exp(-c * mu);
}

namespace {

using record::Field;
using record::Fields;

// value_key and error_key side by side at the record's level: a PorosityEstimate or a DrEstimate.
template <class R, class E>
Field<R> estimate(const char* value_key, const char* error_key, E R::*member) {
  return {value_key,
          [=](const R& r, json& j) {
            j[value_key] = number_or_null((r.*member).value);
            j[error_key] = number_or_null((r.*member).standard_error);
          },
          [=](const json& j, R& r) {
            r.*member = {num(j, value_key), num(j, error_key)};
          }};
}
// The same, present only after the limits are known (a state's Dr).
template <class R>
Field<R> optional_dr(std::optional<DrEstimate> R::*member) {
  return {"dr",
          [=](const R& r, json& j) {
            if (r.*member) j.update(dr_json(*(r.*member)));
          },
          [=](const json& j, R& r) {
            if (j.contains("dr")) r.*member = dr_of(j);
          }};
}
// A text that older files lack: `fallback` then.
template <class R>
Field<R> text_or(const char* key, std::string R::*member, const char* fallback) {
  return {key, [=](const R& r, json& j) { j[key] = r.*member; },
          [=](const json& j, R& r) { r.*member = j.value(key, fallback); }};
}

json tensor_json(const SymmetricTensor& t, double scale) {
  return {{"xx", t.xx * scale}, {"yy", t.yy * scale}, {"zz", t.zz * scale},
          {"xy", t.xy * scale}, {"xz", t.xz * scale}, {"yz", t.yz * scale}};
}
SymmetricTensor tensor_of(const json& j, double scale) {
  return {num(j, "xx") * scale, num(j, "yy") * scale, num(j, "zz") * scale,
          num(j, "xy") * scale, num(j, "xz") * scale, num(j, "yz") * scale};
}
template <class R>
Field<R> tensor(const char* key, SymmetricTensor R::*member, double unit) {
  return record::custom<R, SymmetricTensor>(
      key, member, [=](const SymmetricTensor& t) { return tensor_json(t, 1.0 / unit); },
      [=](const json& j) { return tensor_of(j, unit); });
}

const Fields<SpecimenState>& specimen_state_fields() {
  using S = SpecimenState;
  static const Fields<S> f{tensor("stress_kPa", &S::stress, units::kPa),
                           tensor("fabric", &S::fabric, 1.0),
                           record::value("particle_contacts", &S::particle_contacts),
                           record::value("vertical_wall_stress_kPa", &S::vertical_wall_stress, units::kPa),
                           record::value("lateral_wall_stress_kPa", &S::lateral_wall_stress, units::kPa),
                           record::value("k0", &S::k0)};
  return f;
}

const Fields<StateSummary>& state_fields() {
  using S = StateSummary;
  static const Fields<S> f{
      estimate("porosity", "porosity_standard_error", &S::porosity),
      record::value("cn", &S::cn),
      estimate("core_porosity", "core_porosity_standard_error", &S::core_porosity),
      record::value("core_cn", &S::core_cn),
      record::value("core_particles", &S::core_particles),
      estimate("sphere_porosity", "sphere_porosity_spread", &S::sphere_porosity),
      record::value("sphere_cn", &S::sphere_cn),
      record::value("bulk_porosity", &S::bulk_porosity),
      record::value("mechanical_cn", &S::mechanical_cn),
      record::value("dry_density_g_cm3", &S::dry_density_g_cm3),
      record::value("sphere_dry_density_g_cm3", &S::sphere_dry_density_g_cm3),
      record::value("converged", &S::converged),
      record::value("simulated_time_s", &S::simulated_time),
      optional_dr(&S::dr),
      // Older summaries lack the stresses: they read as zero.
      {"stresses",
       [](const S& r, json& j) { j["stresses"] = record::to_json(r.stresses, specimen_state_fields()); },
       [](const json& j, S& r) {
         if (j.contains("stresses"))
           r.stresses = record::from_json<SpecimenState>(j["stresses"], specimen_state_fields());
       }}};
  return f;
}

const Fields<SweepRow>& sweep_row_fields() {
  using S = SweepRow;
  static const Fields<S> f{record::value("mu_c", &S::mu_c),
                           estimate("porosity", "porosity_standard_error", &S::porosity),
                           record::value("cn", &S::cn),
                           record::value("sphere_porosity", &S::sphere_porosity),
                           record::value("converged", &S::converged),
                           record::value("simulated_time_s", &S::simulated_time),
                           record::value("wall_seconds", &S::wall_seconds),
                           estimate("dr", "dr_standard_error", &S::dr)};
  return f;
}

const Fields<FitSummary>& fit_fields() {
  using S = FitSummary;
  static const Fields<S> f{record::value("form", &S::form),
                           record::value("a", &S::a),
                           record::value("b", &S::b),
                           record::value("c", &S::c),
                           record::value("r2", &S::r2),
                           record::value("a_standard_error", &S::a_standard_error),
                           record::value("b_standard_error", &S::b_standard_error),
                           record::value("c_standard_error", &S::c_standard_error),
                           record::value("chi2", &S::chi2),
                           record::value("dof", &S::dof)};
  return f;
}

const Fields<TargetIterationRow>& iteration_fields() {
  using S = TargetIterationRow;
  static const Fields<S> f{record::value("iteration", &S::iteration), record::value("mu_c", &S::mu_c),
                           estimate("porosity", "porosity_standard_error", &S::porosity),
                           record::value("cn", &S::cn), estimate("dr", "dr_standard_error", &S::dr)};
  return f;
}

const Fields<TargetSummary>& target_fields() {
  using S = TargetSummary;
  static const Fields<S> f{
      record::value("dr_requested", &S::dr_requested),
      record::value("porosity_requested", &S::porosity_requested),
      estimate("dr_achieved", "dr_standard_error", &S::dr_achieved),
      estimate("porosity", "porosity_standard_error", &S::porosity),
      record::value("cn", &S::cn),
      record::value("cn_predicted_by_fit", &S::cn_predicted_by_fit),
      record::value("mu_c", &S::mu_c),
      record::value("mu_c_from_fit", &S::mu_c_from_fit),
      record::value("within_tolerance", &S::within_tolerance),
      record::value("tolerance", &S::tolerance),
      record::value("dr_resolution", &S::dr_resolution),
      record::value("tolerance_resolvable", &S::tolerance_resolvable),
      record::value("stop_reason", &S::stop_reason),
      // For a reader of the file: how many compactions the loop took (the iterations' count).
      {"compactions_after_sweep",
       [](const S& r, json& j) { j["compactions_after_sweep"] = r.iterations.size(); },
       [](const json&, S&) {}},
      record::list("iterations", &S::iterations, iteration_fields()),
      record::nested("specimen", &S::specimen, state_fields()),
      record::optional_nested("reequilibrated", &S::reequilibrated, state_fields())};
  return f;
}

const Fields<RepeatRun>& repeat_run_fields() {
  using S = RepeatRun;
  static const Fields<S> f{record::value("seed", &S::seed),
                           estimate("porosity", "porosity_standard_error", &S::porosity),
                           record::value("cn", &S::cn),
                           record::value("dry_density_g_cm3", &S::dry_density_g_cm3),
                           record::value("particles", &S::particles),
                           record::value("wall_seconds", &S::wall_seconds)};
  return f;
}

const Fields<Repeatability>& repeatability_fields() {
  using S = Repeatability;
  static const Fields<S> f{
      record::list("runs", &S::runs, repeat_run_fields()),
      record::value("max_dry_density_difference_g_cm3", &S::max_dry_density_difference_g_cm3),
      record::value("limit_g_cm3", &S::limit_g_cm3), record::value("within_limit", &S::within_limit)};
  return f;
}

const Fields<RunSummary>& summary_fields() {
  using S = RunSummary;
  static const Fields<S> f{
      record::value("drpack_version", &S::drpack_version),
      text_or("drpack_commit", &S::drpack_commit, "unknown"),  // summaries before the commit was kept
      record::value("physics_version", &S::physics_version),
      record::value("case", &S::case_name),
      record::value("case_file_hash", &S::case_file_hash),
      record::value("threads", &S::threads),
      text_or("engine", &S::engine, "drpack"),
      record::value("porosity_measure", &S::porosity_measure),
      text_or("densest_method", &S::densest_method, "qvc"),  // summaries before the choice existed
      record::value("particles", &S::particles),
      record::value("core_margin_mm", &S::core_margin_mm),
      record::value("wall_seconds", &S::wall_seconds),
      record::optional_nested("loose", &S::loose, state_fields()),
      record::optional_nested("dense", &S::dense, state_fields()),
      {"sweep",
       [](const S& r, json& j) {
         if (!r.sweep.empty()) record::list("sweep", &S::sweep, sweep_row_fields()).write(r, j);
       },
       [](const json& j, S& r) {
         if (j.contains("sweep")) record::list("sweep", &S::sweep, sweep_row_fields()).read(j, r);
       }},
      record::optional_nested("fit", &S::fit, fit_fields()),
      record::optional_nested("cn_fit", &S::cn_fit, fit_fields()),
      // Written with the fit; null where the errors were unmeasured.
      {"loose_dense_correlation",
       [](const S& r, json& j) {
         if (r.fit) j["loose_dense_correlation"] = number_or_null(r.loose_dense_correlation.value_or(NAN));
       },
       [](const json& j, S& r) {
         if (j.contains("loose_dense_correlation") && !j["loose_dense_correlation"].is_null())
           r.loose_dense_correlation = number(j["loose_dense_correlation"]);
       }},
      record::optional_nested("target", &S::target, target_fields()),
      record::optional_nested("repeatability", &S::repeatability, repeatability_fields()),
      record::optional_nested("vibration", &S::vibration, state_fields())};
  return f;
}

}  // namespace

json summary_json(const RunSummary& s) { return record::to_json(s, summary_fields()); }

RunSummary summary_of_json(const json& j) { return record::from_json<RunSummary>(j, summary_fields()); }

RunSummary read_summary(const std::string& path) { return typed_from_file(path, &summary_of_json); }

void write_summary(const std::string& path, const RunSummary& s) { write_json_file(path, summary_json(s)); }

}  // namespace drpack
