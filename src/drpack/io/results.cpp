#include "drpack/io/results.hpp"

#include <cmath>
#include <fstream>

#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"
#include "drpack/io/atomic_file.hpp"

namespace drpack {

using nlohmann::json;

namespace {

// A quantity that could not be measured (an error with too few blocks) is null in the files and
// NaN in the structs.
json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }
double number(const json& j) { return j.is_number() ? j.get<double>() : NAN; }
double num(const json& j, const char* key) { return number(j.at(key)); }
template <class T>
std::optional<T> optional_of(const json& j, const char* key, T (*of)(const json&)) {
  return j.contains(key) && !j[key].is_null() ? std::optional<T>(of(j[key])) : std::nullopt;
}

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

json stage_record_json(const StageRecord& r, const AnalysisContext& context) {
  json analysis = analysis_json(r.analysis, context, r.particles);
  analysis["analysis_key"] = r.analysis_key;
  json j = {{"stage", r.stage},
            {"inputs_hash", r.inputs_hash},
            {"converged", r.converged},
            {"simulated_time_s", r.simulated_time},
            {"steps", r.steps},
            {"time_step_s", r.time_step},
            {"wall_seconds", r.wall_seconds},
            {"threads", r.threads},
            {"engine", r.engine},
            {"analysis", analysis}};
  j.update(estimate_json(r.porosity_for_dr, "porosity_for_dr", "porosity_for_dr_standard_error"));
  return j;
}

namespace {
StageRecord stage_record_of_json(const json& j) {
  StageRecord r;
  r.stage = j.at("stage").get<std::string>();
  r.inputs_hash = j.at("inputs_hash").get<std::string>();
  r.converged = j.at("converged").get<bool>();
  r.simulated_time = num(j, "simulated_time_s");
  r.steps = j.at("steps").get<std::uint64_t>();
  r.time_step = num(j, "time_step_s");
  r.wall_seconds = num(j, "wall_seconds");
  r.threads = j.at("threads").get<int>();
  r.engine = j.value("engine", "drpack");  // older records were all drpack's
  // An analysis of an older layout leaves the key empty: the stage is analysed again from its
  // state instead of being rerun.
  const json& a = j.at("analysis");
  try {
    r.particles = a.at("particles").get<std::size_t>();
    r.analysis = analysis_of_json(a);
    r.analysis_key = a.at("analysis_key").get<std::string>();
  } catch (const json::exception&) {
    r.analysis_key.clear();
  }
  r.porosity_for_dr = estimate_of(j, "porosity_for_dr", "porosity_for_dr_standard_error");
  return r;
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

json tensor_json(const SymmetricTensor& t, double scale) {
  return {{"xx", t.xx * scale}, {"yy", t.yy * scale}, {"zz", t.zz * scale},
          {"xy", t.xy * scale}, {"xz", t.xz * scale}, {"yz", t.yz * scale}};
}
SymmetricTensor tensor_of(const json& j, double scale) {
  return {num(j, "xx") * scale, num(j, "yy") * scale, num(j, "zz") * scale,
          num(j, "xy") * scale, num(j, "xz") * scale, num(j, "yz") * scale};
}

json specimen_state_json(const SpecimenState& st) {
  return {{"stress_kPa", tensor_json(st.stress, 1.0 / units::kPa)},
          {"fabric", tensor_json(st.fabric, 1.0)},
          {"particle_contacts", st.particle_contacts},
          {"vertical_wall_stress_kPa", st.vertical_wall_stress / units::kPa},
          {"lateral_wall_stress_kPa", st.lateral_wall_stress / units::kPa},
          {"k0", number_or_null(st.k0)}};
}
SpecimenState specimen_state_of(const json& j) {
  SpecimenState st;
  st.stress = tensor_of(j.at("stress_kPa"), units::kPa);
  st.fabric = tensor_of(j.at("fabric"), 1.0);
  st.particle_contacts = j.at("particle_contacts").get<std::size_t>();
  st.vertical_wall_stress = num(j, "vertical_wall_stress_kPa") * units::kPa;
  st.lateral_wall_stress = num(j, "lateral_wall_stress_kPa") * units::kPa;
  st.k0 = num(j, "k0");
  return st;
}

json state_json(const StateSummary& s) {
  json j = {{"cn", s.cn},
            {"core_cn", s.core_cn},
            {"core_particles", s.core_particles},
            {"sphere_cn", s.sphere_cn},
            {"bulk_porosity", s.bulk_porosity},
            {"mechanical_cn", s.mechanical_cn},
            {"dry_density_g_cm3", s.dry_density_g_cm3},
            {"sphere_dry_density_g_cm3", s.sphere_dry_density_g_cm3},
            {"converged", s.converged},
            {"simulated_time_s", s.simulated_time}};
  j.update(estimate_json(s.porosity, "porosity", "porosity_standard_error"));
  j.update(estimate_json(s.core_porosity, "core_porosity", "core_porosity_standard_error"));
  j.update(estimate_json(s.sphere_porosity, "sphere_porosity", "sphere_porosity_spread"));
  if (s.dr) j.update(dr_json(*s.dr));
  j["stresses"] = specimen_state_json(s.stresses);
  return j;
}
StateSummary state_of(const json& j) {
  StateSummary s;
  s.porosity = estimate_of(j, "porosity", "porosity_standard_error");
  s.cn = num(j, "cn");
  s.core_porosity = estimate_of(j, "core_porosity", "core_porosity_standard_error");
  s.core_cn = num(j, "core_cn");
  s.core_particles = j.at("core_particles").get<std::size_t>();
  s.sphere_porosity = estimate_of(j, "sphere_porosity", "sphere_porosity_spread");
  s.sphere_cn = num(j, "sphere_cn");
  s.bulk_porosity = num(j, "bulk_porosity");
  s.mechanical_cn = num(j, "mechanical_cn");
  s.dry_density_g_cm3 = num(j, "dry_density_g_cm3");
  s.sphere_dry_density_g_cm3 = num(j, "sphere_dry_density_g_cm3");
  s.converged = j.at("converged").get<bool>();
  s.simulated_time = num(j, "simulated_time_s");
  if (j.contains("dr")) s.dr = dr_of(j);
  if (j.contains("stresses")) s.stresses = specimen_state_of(j.at("stresses"));
  return s;
}

json sweep_row_json(const SweepRow& r) {
  json j = {{"mu_c", r.mu_c},
            {"cn", r.cn},
            {"sphere_porosity", r.sphere_porosity},
            {"converged", r.converged},
            {"simulated_time_s", r.simulated_time},
            {"wall_seconds", r.wall_seconds}};
  j.update(estimate_json(r.porosity, "porosity", "porosity_standard_error"));
  j.update(dr_json(r.dr));
  return j;
}
SweepRow sweep_row_of(const json& j) {
  return {num(j, "mu_c"),
          estimate_of(j, "porosity", "porosity_standard_error"),
          num(j, "cn"),
          num(j, "sphere_porosity"),
          j.at("converged").get<bool>(),
          num(j, "simulated_time_s"),
          num(j, "wall_seconds"),
          dr_of(j)};
}

json fit_json(const FitSummary& f) {
  return {{"form", f.form},
          {"a", f.a},
          {"b", f.b},
          {"c", f.c},
          {"r2", f.r2},
          {"a_standard_error", number_or_null(f.a_standard_error)},
          {"b_standard_error", number_or_null(f.b_standard_error)},
          {"c_standard_error", number_or_null(f.c_standard_error)},
          {"chi2", f.chi2},
          {"dof", f.dof}};
}
FitSummary fit_of(const json& j) {
  return {j.at("form").get<std::string>(),
          num(j, "a"),
          num(j, "b"),
          num(j, "c"),
          num(j, "r2"),
          number(j.at("a_standard_error")),
          number(j.at("b_standard_error")),
          number(j.at("c_standard_error")),
          num(j, "chi2"),
          j.at("dof").get<int>()};
}

json iteration_json(const TargetIterationRow& it) {
  json j = {{"iteration", it.iteration}, {"mu_c", it.mu_c}, {"cn", it.cn}};
  j.update(estimate_json(it.porosity, "porosity", "porosity_standard_error"));
  j.update(dr_json(it.dr));
  return j;
}
TargetIterationRow iteration_of(const json& j) {
  return {j.at("iteration").get<int>(), num(j, "mu_c"), estimate_of(j, "porosity", "porosity_standard_error"),
          num(j, "cn"), dr_of(j)};
}

json target_json(const TargetSummary& t) {
  json its = json::array();
  for (const auto& it : t.iterations) its.push_back(iteration_json(it));
  json j = {{"dr_requested", t.dr_requested},
            {"porosity_requested", t.porosity_requested},
            {"dr_achieved", t.dr_achieved.value},
            {"dr_standard_error", number_or_null(t.dr_achieved.standard_error)},
            {"cn", t.cn},
            {"cn_predicted_by_fit", t.cn_predicted_by_fit},
            {"mu_c", t.mu_c},
            {"mu_c_from_fit", t.mu_c_from_fit},
            {"within_tolerance", t.within_tolerance},
            {"tolerance", t.tolerance},
            {"dr_resolution", number_or_null(t.dr_resolution)},
            {"tolerance_resolvable", t.tolerance_resolvable},
            {"stop_reason", t.stop_reason},
            {"compactions_after_sweep", t.iterations.size()},
            {"iterations", its},
            {"specimen", state_json(t.specimen)}};
  j.update(estimate_json(t.porosity, "porosity", "porosity_standard_error"));
  if (t.reequilibrated) j["reequilibrated"] = state_json(*t.reequilibrated);
  return j;
}
TargetSummary target_of(const json& j) {
  TargetSummary t;
  t.dr_requested = num(j, "dr_requested");
  t.porosity_requested = num(j, "porosity_requested");
  t.dr_achieved = {num(j, "dr_achieved"), num(j, "dr_standard_error")};
  t.porosity = estimate_of(j, "porosity", "porosity_standard_error");
  t.cn = num(j, "cn");
  t.cn_predicted_by_fit = num(j, "cn_predicted_by_fit");
  t.mu_c = num(j, "mu_c");
  t.mu_c_from_fit = num(j, "mu_c_from_fit");
  t.within_tolerance = j.at("within_tolerance").get<bool>();
  t.tolerance = num(j, "tolerance");
  t.dr_resolution = number(j.at("dr_resolution"));
  t.tolerance_resolvable = j.at("tolerance_resolvable").get<bool>();
  t.stop_reason = j.at("stop_reason").get<std::string>();
  for (const auto& it : j.at("iterations")) t.iterations.push_back(iteration_of(it));
  t.specimen = state_of(j.at("specimen"));
  t.reequilibrated = optional_of(j, "reequilibrated", &state_of);
  return t;
}

json repeatability_json(const Repeatability& r) {
  json runs = json::array();
  for (const auto& run : r.runs) {
    json row = {{"seed", run.seed},
                {"cn", run.cn},
                {"dry_density_g_cm3", run.dry_density_g_cm3},
                {"particles", run.particles},
                {"wall_seconds", run.wall_seconds}};
    row.update(estimate_json(run.porosity, "porosity", "porosity_standard_error"));
    runs.push_back(row);
  }
  return {{"runs", runs},
          {"max_dry_density_difference_g_cm3", r.max_dry_density_difference_g_cm3},
          {"limit_g_cm3", r.limit_g_cm3},
          {"within_limit", r.within_limit}};
}
Repeatability repeatability_of(const json& j) {
  Repeatability r;
  for (const auto& row : j.at("runs"))
    r.runs.push_back({row.at("seed").get<std::uint64_t>(),
                      estimate_of(row, "porosity", "porosity_standard_error"), num(row, "cn"),
                      num(row, "dry_density_g_cm3"), row.at("particles").get<std::size_t>(),
                      num(row, "wall_seconds")});
  r.max_dry_density_difference_g_cm3 = num(j, "max_dry_density_difference_g_cm3");
  r.limit_g_cm3 = num(j, "limit_g_cm3");
  r.within_limit = j.at("within_limit").get<bool>();
  return r;
}

double correlation_of(const json& j) { return number(j); }

}  // namespace

json summary_json(const RunSummary& s) {
  json j = {{"drpack_version", s.drpack_version},
            {"drpack_commit", s.drpack_commit},
            {"physics_version", s.physics_version},
            {"case", s.case_name},
            {"case_file_hash", s.case_file_hash},
            {"threads", s.threads},
            {"engine", s.engine},
            {"porosity_measure", s.porosity_measure},
            {"densest_method", s.densest_method},
            {"particles", s.particles},
            {"core_margin_mm", s.core_margin_mm},
            {"wall_seconds", s.wall_seconds}};
  if (s.loose) j["loose"] = state_json(*s.loose);
  if (s.dense) j["dense"] = state_json(*s.dense);
  if (!s.sweep.empty()) {
    json rows = json::array();
    for (const auto& r : s.sweep) rows.push_back(sweep_row_json(r));
    j["sweep"] = rows;
  }
  if (s.fit) j["fit"] = fit_json(*s.fit);
  if (s.cn_fit) j["cn_fit"] = fit_json(*s.cn_fit);
  if (s.fit) j["loose_dense_correlation"] = number_or_null(s.loose_dense_correlation.value_or(NAN));
  if (s.target) j["target"] = target_json(*s.target);
  if (s.repeatability) j["repeatability"] = repeatability_json(*s.repeatability);
  if (s.vibration) j["vibration"] = state_json(*s.vibration);
  return j;
}

RunSummary summary_of_json(const json& j) {
  RunSummary s;
  s.drpack_version = j.at("drpack_version").get<std::string>();
  s.drpack_commit = j.value("drpack_commit", "unknown");  // summaries before the commit was kept
  s.physics_version = j.at("physics_version").get<int>();
  s.case_name = j.at("case").get<std::string>();
  s.case_file_hash = j.at("case_file_hash").get<std::string>();
  s.threads = j.at("threads").get<int>();
  s.engine = j.value("engine", "drpack");
  s.porosity_measure = j.at("porosity_measure").get<std::string>();
  s.densest_method = j.value("densest_method", "qvc");  // summaries before the choice existed
  s.particles = j.at("particles").get<std::size_t>();
  s.core_margin_mm = num(j, "core_margin_mm");
  s.wall_seconds = j.at("wall_seconds").get<std::map<std::string, double>>();
  s.loose = optional_of(j, "loose", &state_of);
  s.dense = optional_of(j, "dense", &state_of);
  if (j.contains("sweep"))
    for (const auto& r : j.at("sweep")) s.sweep.push_back(sweep_row_of(r));
  s.fit = optional_of(j, "fit", &fit_of);
  s.cn_fit = optional_of(j, "cn_fit", &fit_of);
  s.loose_dense_correlation = optional_of(j, "loose_dense_correlation", &correlation_of);
  s.target = optional_of(j, "target", &target_of);
  s.repeatability = optional_of(j, "repeatability", &repeatability_of);
  s.vibration = optional_of(j, "vibration", &state_of);
  return s;
}

RunSummary read_summary(const std::string& path) { return typed_from_file(path, &summary_of_json); }

void write_summary(const std::string& path, const RunSummary& s) { write_json_file(path, summary_json(s)); }

}  // namespace drpack
