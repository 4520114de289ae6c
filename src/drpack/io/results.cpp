#include "drpack/io/results.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"
#include "drpack/io/atomic_file.hpp"
#include "drpack/io/record_fields.hpp"
#include "drpack/protocol/compact.hpp"
#include "drpack/protocol/deposit.hpp"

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

json dr_json(const DrEstimate& d) {
  return {{"dr", number_or_null(d.value)}, {"dr_standard_error", number_or_null(d.standard_error)}};
}
DrEstimate dr_of(const json& j) { return {num(j, "dr"), number(j.at("dr_standard_error"))}; }

using record::Field;
using record::Fields;

// value_key and error_key side by side at the record's level: a PorosityEstimate or a DrEstimate.
template <class R, class E>
Field<R> estimate(const char* value_key, const char* error_key, E R::*member) {
  Field<R> f{value_key,
             [=](const R& r, json& j) {
               j[value_key] = number_or_null((r.*member).value);
               j[error_key] = number_or_null((r.*member).standard_error);
             },
             [=](const json& j, R& r) {
               r.*member = {num(j, value_key), num(j, error_key)};
             }};
  f.error_key = error_key;
  return f;
}

// What result.json's analysis holds: the analysis, with the context it was made in (the
// settings and the particle density), from which its derived values (dry densities, the
// sphere's size) are written; a reader gets the analysis back, and the context stays default.
struct WrittenAnalysis {
  PackingAnalysis a;
  AnalysisContext context;
  std::size_t particles = 0;
};
using W = WrittenAnalysis;

// A field of a member, as a field of its parent.
template <class R, class T>
Field<R> inside(T R::*member, const Field<T>& f) {
  Field<R> g{f.key, [=](const R& r, json& j) { f.write(r.*member, j); },
             [=](const json& j, R& r) { f.read(j, r.*member); }};
  g.help = f.help;
  g.error_key = f.error_key;
  g.child = f.child;
  g.is_list = f.is_list;
  return g;
}
Field<W> of_analysis(const Field<PackingAnalysis>& f) { return inside(&W::a, f); }
Field<W> dry_density(const char* help, double (*porosity)(const PackingAnalysis&)) {
  return record::derived<W>(
             "dry_density_g_cm3",
             [=](const W& w) { return json(g_cm3(porosity(w.a), w.context.particle_density)); })
      .means(help);
}

const Fields<SphereMeasurement>& sphere_fields() {
  using S = SphereMeasurement;
  static const Fields<S> f{
      "Sphere",
      "a measurement sphere's reading (eq. 5 and 6 of the paper)",
      {record::value("diameter_m", &S::diameter).means("its diameter, m"),
       record::value("porosity", &S::porosity).means("porosity inside it, from the exact partial volumes"),
       record::value("cn", &S::coordination_number).means("mean coordination number of the centres inside"),
       record::value("particles", &S::particles).means("centres inside")}};
  return f;
}

const Fields<CoordinationStats>& coordination_fields() {
  using S = CoordinationStats;
  static const Fields<S> f{
      "Coordination",
      "coordination numbers of a set of particles",
      {record::value("mean_cn", &S::mean).means("mean contacts per particle"),
       record::value("mechanical_cn", &S::mechanical)
           .means("Thornton's mechanical CN: rattlers (CN 0 or 1) left out"),
       record::value("cn_histogram", &S::histogram).means("[k]: particles with k contacts")}};
  return f;
}

const Fields<CoreMeasurement>& core_fields() {
  using S = CoreMeasurement;
  static const Fields<S> f{
      "Core",
      "the core: the specimen inset from walls, floor and top, measured exactly",
      {estimate("porosity", "standard_error", &S::porosity)
           .means("its porosity from the exact solid volume, and the sub-blocks' standard error"),
       record::value("cn", &S::coordination_number).means("mean CN of the centres inside"),
       record::value("cn_standard_error", &S::coordination_number_se)
           .means("its standard error: the spread of the sub-blocks' mean CN"),
       record::value("particles", &S::particles).means("centres inside"),
       record::custom<S, Box3>(
           "region_m", &S::region,
           [](const Box3& b) {
             return json{{"lo", vec_json(b.lo)}, {"hi", vec_json(b.hi)}};
           },
           [](const json& j) {
             return Box3{vec_of(j.at("lo")), vec_of(j.at("hi"))};
           })
           .means("its corners lo and hi, m"),
       record::custom<S, BlockLayout>(
           "blocks", &S::layout,
           [](const BlockLayout& l) {
             return json{l.nx, l.ny, l.nz};
           },
           [](const json& j) {
             return BlockLayout{j.at(0).get<int>(), j.at(1).get<int>(), j.at(2).get<int>()};
           })
           .means("sub-blocks along x, y and z"),
       record::value("block_porosity", &S::block_porosity).means("each sub-block's porosity, x fastest")}};
  return f;
}

const Fields<ProfileLayer>& layer_fields() {
  using S = ProfileLayer;
  static const Fields<S> f{"Layer",
                           "one layer of a porosity profile",
                           {record::value("from_mm", &S::from, units::mm).means("where it starts, mm"),
                            record::value("to_mm", &S::to, units::mm).means("where it ends, mm"),
                            record::value("porosity", &S::porosity).means("its porosity")}};
  return f;
}

const Fields<SizeBin>& size_bin_fields() {
  using S = SizeBin;
  static const Fields<S> f{
      "SizeBin",
      "one bin of sphere size",
      {record::value("d_ratio_lo", &S::d_ratio_lo).means("d / d_min at its lower edge"),
       record::value("d_ratio_hi", &S::d_ratio_hi).means("d / d_min at its upper edge"),
       record::value("d_ratio_mid", &S::d_ratio_mid).means("d / d_min at its middle"),
       record::value("particles", &S::particles).means("spheres in it"),
       record::value("mean_cn", &S::mean_cn).means("their mean CN"),
       record::value("used_in_fit", &S::used_in_fit).means("whether it holds enough spheres for the fit")}};
  return f;
}

const Fields<CnSizeRelation>& cn_size_fields() {
  using S = CnSizeRelation;
  static const Fields<S> f{
      "CnVersusSize",
      "CN against sphere size, CN = a exp(b d / d_min)",
      {record::value("a", &S::a).means("the fit's a"), record::value("b", &S::b).means("the fit's b"),
       record::value("r2", &S::r2).means("its R^2 over the bins used"),
       record::list("bins", &S::bins, size_bin_fields()).means("the bins")}};
  return f;
}

using PA = PackingAnalysis;

const Fields<W>& core_group() {
  static const Fields<W> f{
      "",
      "",
      {of_analysis(record::flattened(&PA::core, core_fields())),
       record::derived<W>("margin_dmax", [](const W& w) { return json(w.context.settings.core_margin_dmax); })
           .means("its inset from walls, floor and top, x d_max"),
       dry_density("dry density of the core, g/cm3", [](const PA& a) { return a.core.porosity.value; }),
       of_analysis(record::custom<PA, bool>(
                       "top", &PA::held_by_platen,
                       [](const bool& held) { return json(held ? "platen" : "free surface"); },
                       [](const json& j) { return j.get<std::string>() == "platen"; })
                       .means("what bounds it above: \"platen\" or \"free surface\""))}};
  return f;
}

const Fields<W>& sphere_group() {
  static const Fields<W> f{
      "",
      "",
      {of_analysis(record::flattened(&PA::primary, sphere_fields())),
       of_analysis(record::value("spread", &PA::primary_spread)
                       .means("its reading's standard deviation over positions one d_max inside the walls")),
       record::derived<W>("diameter_dmax",
                          [](const W& w) { return json(w.context.settings.sphere_diameter_dmax); })
           .means("its diameter, x d_max"),
       record::derived<W>("centre_m", [](const W& w) { return vec_json(w.context.settings.sphere_centre); })
           .means("its centre, m"),
       of_analysis(record::flattened(&PA::coordination, coordination_fields())),
       dry_density("dry density inside it, g/cm3", [](const PA& a) { return a.primary.porosity; })}};
  return f;
}

const Fields<W>& bulk_group() {
  static const Fields<W> f{
      "",
      "",
      {of_analysis(
           record::value("porosity", &PA::bulk_porosity).means("porosity of the container below the top")),
       of_analysis(record::value("standard_error", &PA::bulk_porosity_se)
                       .means("its standard error: blocks as the core's, grouped by the walls they touch "
                              "(null in a round container)")),
       of_analysis(
           record::value("height_m", &PA::top).means("the top: the platen, or the bed's highest point, m")),
       dry_density("dry density of the bulk, g/cm3", [](const PA& a) { return a.bulk_porosity; })}};
  return f;
}

const Fields<W>& all_particles_group() {
  static const Fields<W> f{
      "", "", {of_analysis(record::flattened(&PA::coordination_all, coordination_fields()))}};
  return f;
}

// The REV study: one sphere per diameter of the settings, its diameter in d_max beside it.
Field<W> rev_field() {
  Field<W> f = record::with_child<W>(
      {"rev",
       [](const W& w, json& j) {
         json rows = json::array();
         const auto& d = w.context.settings.rev_diameters_dmax;
         for (std::size_t k = 0; k < w.a.rev.size(); ++k) {
           json row = record::to_json(w.a.rev[k], sphere_fields());
           row["diameter_dmax"] = k < d.size() ? json(d[k]) : json(nullptr);
           rows.push_back(row);
         }
         j["rev"] = rows;
       },
       [](const json& j, W& w) {
         for (const json& row : j.at("rev"))
           w.a.rev.push_back(record::from_json<SphereMeasurement>(row, sphere_fields()));
       },
       "spheres of growing diameter at the stated centre"},
      sphere_fields(), true);
  f.child = [] {
    record::RecordDoc d = record::describe(sphere_fields());
    d.name = "RevSphere";
    d.help = "one sphere of the REV study: a Sphere, with its diameter in d_max";
    d.fields.push_back({{"diameter_dmax"}, "its diameter, x d_max (the case's measurement.rev_dmax)", {}});
    return d;
  };
  return f;
}

const Fields<W>& written_analysis_fields() {
  static const Fields<W> f{
      "Analysis",
      "a specimen's analysis (`drpack analyze`, and each stage's result.json)",
      {record::value("particles", &W::particles).means("spheres in the specimen"),
       record::group("core", core_group()).means("the core"),
       record::group("measurement_sphere", sphere_group())
           .means("the stated measurement sphere, with the CN of its centres"),
       rev_field(),
       record::group("bulk", bulk_group()).means("the whole container below the top"),
       record::group("all_particles", all_particles_group()).means("every particle's CN"),
       of_analysis(record::nested("cn_vs_size", &PA::cn_size, cn_size_fields())
                       .means("CN against size over the sphere's centres")),
       of_analysis(record::list("profile_height", &PA::height_profile, layer_fields())
                       .means("porosity in layers of profile_layer_dmax from the floor up")),
       of_analysis(record::list("profile_wall", &PA::wall_profile, layer_fields())
                       .means("porosity in shells from the side walls inwards")),
       // Counts the file holds once: the sphere's CN is over its centres, the whole's over all.
       {"", [](const W&, json&) {},
        [](const json&, W& w) {
          w.a.coordination.particles = w.a.primary.particles;
          w.a.coordination_all.particles = w.particles;
        }}}};
  return f;
}

}  // namespace

const Fields<AnalysisSettings>& analysis_settings_fields() {
  using S = AnalysisSettings;
  static const Fields<S> f{
      "AnalysisSettings",
      "where and how a packing is measured (the case file's [measurement], in SI)",
      {record::custom<S, Vec3>("sphere_centre", &S::sphere_centre, vec_json, vec_of)
           .means("the stated measurement sphere's centre (x, y, z), m"),
       record::value("sphere_diameter_dmax", &S::sphere_diameter_dmax).means("its diameter, x d_max"),
       record::value("rev_diameters_dmax", &S::rev_diameters_dmax)
           .means("the REV study's diameters, x d_max"),
       record::value("cn_tolerance_dmin", &S::cn_tolerance_dmin).means("contact gap tolerance, x d_min"),
       record::value("core_margin_dmax", &S::core_margin_dmax)
           .means("the core's inset from the side walls, the floor and the top, x d_max"),
       record::value("block_dmax", &S::block_dmax)
           .means("smallest side of the core's sub-blocks whose spread gives its error, x d_max"),
       record::value("profile_layer_dmax", &S::profile_layer_dmax)
           .means("layer thickness of the porosity profiles, x d_max"),
       record::value("sphere_positions", &S::sphere_positions)
           .means("positions of the measurement sphere for its reading's spread")}};
  return f;
}

json analysis_json(const PackingAnalysis& a, const AnalysisContext& context, std::size_t particles) {
  return record::to_json(W{a, context, particles}, written_analysis_fields());
}

PackingAnalysis analysis_of_json(const json& j) {
  return record::from_json<W>(j, written_analysis_fields()).a;
}

namespace {
// result.json's fields; the analysis is written with the context it was made in (its settings,
// the particle density), which the record does not hold.
Fields<StageRecord> stage_record_fields(const AnalysisContext& context) {
  using S = StageRecord;
  return {"StageRecord",
          "one stage's outcome and its specimen's analysis: the stage folder's result.json",
          {record::value("stage", &S::stage).means("which stage: deposit, compact, target, vibrate, ..."),
           record::value("inputs_hash", &S::inputs_hash)
               .means("hash of the stage's inputs: the stage cache's key"),
           record::value("converged", &S::converged).means("whether its stop rule held before max_time"),
           record::value("simulated_time_s", &S::simulated_time).means("the stage's simulated time, s"),
           record::value("steps", &S::steps).means("time steps taken"),
           record::value("time_step_s", &S::time_step).means("the time step, s"),
           record::value("wall_seconds", &S::wall_seconds).means("wall time of the run that finished it, s"),
           record::value("threads", &S::threads).means("threads it ran on"),
           record::text_or("engine", &S::engine, "drpack")  // older records were all drpack's
               .means("who ran it: drpack, or lammps with its MPI ranks"),
           record::with_child<S>(
               {"analysis",
                [context](const S& r, json& j) {
                  json analysis = analysis_json(r.analysis, context, r.particles);
                  analysis["analysis_key"] = r.analysis_key;
                  j["analysis"] = analysis;
                },
                // An analysis of an older layout leaves the key empty: the stage is analysed again
                // from its state instead of being rerun.
                [](const json& j, S& r) {
                  const json& a = j.at("analysis");
                  try {
                    r.particles = a.at("particles").get<std::size_t>();
                    r.analysis = analysis_of_json(a);
                    r.analysis_key = a.at("analysis_key").get<std::string>();
                  } catch (const json::exception&) {
                    r.analysis_key.clear();
                  }
                },
                "its specimen's analysis, with the analysis_key (version and settings) it was made under"},
               written_analysis_fields()),
           estimate("porosity_for_dr", "porosity_for_dr_standard_error", &S::porosity_for_dr)
               .means("the porosity Dr is computed from (the case's porosity measure), with its error")}};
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
T typed_of(const json& j, const std::string& source, T (*of)(const json&)) {
  try {
    return of(j);
  } catch (const json::exception& e) {
    throw InputError(source, std::string("a field is missing or has the wrong type: ") + e.what());
  }
}

template <class T>
T typed_from_file(const std::string& path, T (*of)(const json&)) {
  return typed_of(read_json_file(path), path, of);
}

void write_json_file(const std::string& path, const json& j) {
  write_atomically(path, [&](std::ostream& out) { out << j.dump(2) << "\n"; });
}
}  // namespace

StageRecord read_stage_record(const std::string& path) {
  return typed_from_file(path, &stage_record_of_json);
}

StageRecord stage_record_of(const json& j, const std::string& source) {
  return typed_of(j, source, &stage_record_of_json);
}

void write_stage_record(const std::string& path, const StageRecord& r, const AnalysisContext& context) {
  write_json_file(path, stage_record_json(r, context));
}

double FitSummary::operator()(double mu) const {
  const double sign = form.rfind("n = a - b", 0) == 0 ? -1.0 : 1.0;
  return a + sign * b * std::exp(-c * mu);
}

namespace {

// A state's Dr, present only after the limits are known.
template <class R>
Field<R> optional_dr(std::optional<DrEstimate> R::*member) {
  Field<R> f{"dr",
             [=](const R& r, json& j) {
               if (r.*member) j.update(dr_json(*(r.*member)));
             },
             [=](const json& j, R& r) {
               if (j.contains("dr")) r.*member = dr_of(j);
             }};
  f.error_key = "dr_standard_error";
  return f;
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

const Fields<SpecimenStresses>& stresses_fields() {
  using S = SpecimenStresses;
  static const Fields<S> f{
      "Stresses",
      "the specimen's stresses and contact fabric",
      {tensor("stress_kPa", &S::stress, units::kPa)
           .means("Love-Weber stress tensor from the contacts {xx, yy, zz, xy, xz, yz}, kPa, compression "
                  "positive"),
       tensor("fabric", &S::fabric, 1.0).means("contact fabric tensor over the touching pairs (trace 1)"),
       record::value("particle_contacts", &S::particle_contacts).means("touching particle pairs"),
       record::value("vertical_wall_stress_kPa", &S::vertical_wall_stress, units::kPa)
           .means("the platen's stress, or the floor's under a free surface, kPa"),
       record::value("lateral_wall_stress_kPa", &S::lateral_wall_stress, units::kPa)
           .means("the side walls' mean stress over the specimen's height, kPa"),
       record::value("k0", &S::k0).means("lateral over vertical stress (K0)")}};
  return f;
}

const Fields<StateSummary>& state_fields() {
  using S = StateSummary;
  static const Fields<S> f{
      "State",
      "a specimen state (loose, dense, vibration, the target's specimen)",
      {estimate("porosity", "porosity_standard_error", &S::porosity)
           .means("porosity on the measure Dr is taken from (porosity_measure), with its standard error"),
       record::value("cn", &S::cn).means("coordination number on the same measure"),
       estimate("core_porosity", "core_porosity_standard_error", &S::core_porosity)
           .means("the core's porosity, and the standard error from its sub-blocks"),
       record::value("core_cn", &S::core_cn).means("mean CN of the core's centres"),
       record::value("core_particles", &S::core_particles).means("centres in the core"),
       estimate("sphere_porosity", "sphere_porosity_spread", &S::sphere_porosity)
           .means("the stated measurement sphere's porosity, and its reading's spread over positions"),
       record::value("sphere_cn", &S::sphere_cn).means("mean CN of the sphere's centres"),
       record::value("bulk_porosity", &S::bulk_porosity).means("porosity of the container below the top"),
       record::value("mechanical_cn", &S::mechanical_cn).means("Thornton's mechanical CN in the sphere"),
       record::value("dry_density_g_cm3", &S::dry_density_g_cm3).means("dry density of the core, g/cm3"),
       record::value("sphere_dry_density_g_cm3", &S::sphere_dry_density_g_cm3)
           .means("dry density in the sphere, g/cm3"),
       record::value("converged", &S::converged).means("whether the stage's stop rule held"),
       record::value("simulated_time_s", &S::simulated_time).means("the stage's simulated time, s"),
       optional_dr(&S::dr).means("its relative density and error, once n_max and n_min are known"),
       // Older summaries lack the stresses: they read as zero.
       record::with_child<S>(
           {"stresses",
            [](const S& r, json& j) { j["stresses"] = record::to_json(r.stresses, stresses_fields()); },
            [](const json& j, S& r) {
              if (j.contains("stresses"))
                r.stresses = record::from_json<SpecimenStresses>(j["stresses"], stresses_fields());
            },
            "its stresses"},
           stresses_fields())}};
  return f;
}

const Fields<SweepRow>& sweep_row_fields() {
  using S = SweepRow;
  static const Fields<S> f{
      "SweepRow",
      "one compaction of the calibration sweep",
      {record::value("mu_c", &S::mu_c).means("its inter-particle friction"),
       estimate("porosity", "porosity_standard_error", &S::porosity)
           .means("porosity reached, with its error"),
       record::value("cn", &S::cn).means("coordination number reached"),
       record::value("sphere_porosity", &S::sphere_porosity).means("the measurement sphere's porosity"),
       record::value("converged", &S::converged).means("whether its stop rule held"),
       record::value("simulated_time_s", &S::simulated_time).means("simulated time, s"),
       record::value("wall_seconds", &S::wall_seconds).means("wall time, s"),
       estimate("dr", "dr_standard_error", &S::dr).means("its relative density, with its error"),
       record::text_or("engine", &S::engine, "drpack")  // older summaries were all drpack's
           .means("who ran it: drpack, or lammps with the ranks of its group")}};
  return f;
}

const Fields<FitSummary>& fit_fields() {
  using S = FitSummary;
  static const Fields<S> f{
      "Fit",
      "a fit against mu_c in the paper's form, with its errors",
      {record::value("form", &S::form)
           .means("the formula: n = a - b exp(-c mu_c) or CN = a + b exp(-c mu_c)"),
       record::value("a", &S::a).means("a"), record::value("b", &S::b).means("b"),
       record::value("c", &S::c).means("c"), record::value("r2", &S::r2).means("R^2 of the fit"),
       record::value("a_standard_error", &S::a_standard_error)
           .means("a's standard error (null: not measured)"),
       record::value("b_standard_error", &S::b_standard_error).means("b's standard error"),
       record::value("c_standard_error", &S::c_standard_error).means("c's standard error"),
       record::value("chi2", &S::chi2).means("chi^2 against the points' errors"),
       record::value("dof", &S::dof).means("its degrees of freedom")}};
  return f;
}

const Fields<TargetIterationRow>& iteration_fields() {
  using S = TargetIterationRow;
  static const Fields<S> f{
      "TargetIteration",
      "one compaction of the closed Dr loop",
      {record::value("iteration", &S::iteration).means("its number"),
       record::value("mu_c", &S::mu_c).means("the friction it ran at"),
       estimate("porosity", "porosity_standard_error", &S::porosity).means("porosity reached"),
       record::value("cn", &S::cn).means("coordination number reached"),
       estimate("dr", "dr_standard_error", &S::dr).means("relative density reached")}};
  return f;
}

const Fields<TargetSummary>& target_fields() {
  using S = TargetSummary;
  static const Fields<S> f{
      "Target",
      "the specimen at the requested Dr",
      {record::value("dr_requested", &S::dr_requested).means("Dr asked for"),
       record::value("porosity_requested", &S::porosity_requested).means("the porosity it means, eq. (9)"),
       estimate("dr_achieved", "dr_standard_error", &S::dr_achieved)
           .means("Dr reached, with its propagated error"),
       estimate("porosity", "porosity_standard_error", &S::porosity).means("porosity reached"),
       record::value("cn", &S::cn).means("coordination number reached"),
       record::value("cn_predicted_by_fit", &S::cn_predicted_by_fit).means("CN the CN fit predicts at mu_c"),
       record::value("mu_c", &S::mu_c).means("the friction of the specimen kept"),
       record::value("mu_c_from_fit", &S::mu_c_from_fit).means("the friction the fit's inversion gave"),
       record::value("within_tolerance", &S::within_tolerance)
           .means("whether Dr reached is within the tolerance"),
       record::value("tolerance", &S::tolerance).means("the tolerance on Dr"),
       record::value("dr_resolution", &S::dr_resolution).means("the Dr error one compaction resolves"),
       record::value("tolerance_resolvable", &S::tolerance_resolvable)
           .means("whether the tolerance is at least that resolution"),
       record::value("stop_reason", &S::stop_reason).means("why the loop ended"),
       record::derived<S>("compactions_after_sweep", [](const S& r) { return json(r.iterations.size()); })
           .means("how many compactions the loop took"),
       record::list("iterations", &S::iterations, iteration_fields()).means("the loop's compactions"),
       record::nested("specimen", &S::specimen, state_fields()).means("the specimen kept"),
       record::optional_nested("reequilibrated", &S::reequilibrated, state_fields())
           .means("the specimen after re-equilibration at the case's friction, where asked")}};
  return f;
}

const Fields<RepeatRun>& repeat_run_fields() {
  using S = RepeatRun;
  static const Fields<S> f{
      "RepeatRun",
      "a loose state from another seed",
      {record::value("seed", &S::seed).means("its seed"),
       estimate("porosity", "porosity_standard_error", &S::porosity).means("its porosity"),
       record::value("cn", &S::cn).means("its coordination number"),
       record::value("dry_density_g_cm3", &S::dry_density_g_cm3).means("its dry density, g/cm3"),
       record::value("particles", &S::particles).means("its spheres"),
       record::value("wall_seconds", &S::wall_seconds).means("wall time, s")}};
  return f;
}

const Fields<Repeatability>& repeatability_fields() {
  using S = Repeatability;
  static const Fields<S> f{
      "Repeatability",
      "the loose state over seeds, against GB/T 50123's limit for parallel tests",
      {record::list("runs", &S::runs, repeat_run_fields()).means("one row per seed"),
       record::value("max_dry_density_difference_g_cm3", &S::max_dry_density_difference_g_cm3)
           .means("the largest difference of dry density between two runs, g/cm3"),
       record::value("limit_g_cm3", &S::limit_g_cm3).means("the standard's limit, g/cm3"),
       record::value("within_limit", &S::within_limit).means("whether the difference is within it")}};
  return f;
}

const Fields<RunSummary>& summary_fields() {
  using S = RunSummary;
  static const Fields<S> f{
      "Summary",
      "a whole run: summary.json",
      {record::value("drpack_version", &S::drpack_version).means("drpack's version"),
       record::text_or("drpack_commit", &S::drpack_commit, "unknown")  // summaries before the commit was kept
           .means("the build's commit"),
       record::value("physics_version", &S::physics_version)
           .means("version of the physics the stage cache keys on"),
       record::value("case", &S::case_name).means("the case's name"),
       record::value("case_file_hash", &S::case_file_hash).means("hash of the case file's text"),
       record::value("threads", &S::threads).means("threads per stage"),
       record::text_or("engine", &S::engine, "drpack").means("the engine: drpack, or lammps with its ranks"),
       record::value("porosity_measure", &S::porosity_measure).means("which porosity Dr is computed from"),
       record::text_or("densest_method", &S::densest_method, "qvc")  // summaries before the choice existed
           .means("the state n_min is measured on (densest.method)"),
       record::value("particles", &S::particles).means("spheres in the specimen"),
       record::value("core_margin_mm", &S::core_margin_mm).means("the core's inset from the walls, mm"),
       record::value("wall_seconds", &S::wall_seconds).means("wall time of each stage, s"),
       record::optional_nested("loose", &S::loose, state_fields()).means("the loosest state, n_max"),
       record::optional_nested("dense", &S::dense, state_fields()).means("the densest state, n_min"),
       record::with_child<S>({"sweep",
                              [](const S& r, json& j) {
                                if (!r.sweep.empty())
                                  record::list("sweep", &S::sweep, sweep_row_fields()).write(r, j);
                              },
                              [](const json& j, S& r) {
                                if (j.contains("sweep"))
                                  record::list("sweep", &S::sweep, sweep_row_fields()).read(j, r);
                              },
                              "the calibration sweep, one row per friction"},
                             sweep_row_fields(), true),
       record::optional_nested("fit", &S::fit, fit_fields()).means("porosity against mu_c"),
       record::optional_nested("cn_fit", &S::cn_fit, fit_fields()).means("CN against mu_c"),
       // Written with the fit; null where the errors were unmeasured.
       {"loose_dense_correlation",
        [](const S& r, json& j) {
          if (r.fit) j["loose_dense_correlation"] = number_or_null(r.loose_dense_correlation.value_or(NAN));
        },
        [](const json& j, S& r) {
          if (j.contains("loose_dense_correlation") && !j["loose_dense_correlation"].is_null())
            r.loose_dense_correlation = number(j["loose_dense_correlation"]);
        },
        "correlation of n_max's and n_min's errors (their shared sub-blocks), used in Dr's error"},
       record::optional_nested("target", &S::target, target_fields())
           .means("the specimen at the requested Dr"),
       record::optional_nested("repeatability", &S::repeatability, repeatability_fields())
           .means("the loose state over seeds"),
       record::optional_nested("vibration", &S::vibration, state_fields())
           .means("the vibration table's state, where run")}};
  return f;
}

}  // namespace

json summary_json(const RunSummary& s) { return record::to_json(s, summary_fields()); }

RunSummary summary_of_json(const json& j) { return record::from_json<RunSummary>(j, summary_fields()); }

json fit_json(const FitSummary& f) { return record::to_json(f, fit_fields()); }
record::RecordDoc fit_description() { return record::describe(fit_fields()); }

std::vector<record::RecordDoc> result_records() {
  return {record::describe(summary_fields()), record::describe(stage_record_fields({}))};
}

namespace {
std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// One table per named record, its groups and flattened members written out in it with their
// keys' paths; a nested record is linked and gets its own table after.
void describe_rows(const record::RecordDoc& doc, const std::string& prefix, std::string& out,
                   std::vector<record::RecordDoc>& todo) {
  for (const record::FieldDoc& f : doc.fields) {
    const record::RecordDoc child = f.child ? f.child() : record::RecordDoc{};
    const bool inline_group = f.child && child.name.empty();
    if (f.keys[0].empty() || (inline_group && !f.is_list)) {  // flattened or a group: its rows here
      if (f.child) describe_rows(f.child(), f.keys[0].empty() ? prefix : prefix + f.keys[0] + ".", out, todo);
      continue;
    }
    std::string keys;
    for (const std::string& k : f.keys)
      keys += (keys.empty() ? "`" : ", `") + prefix + k + (f.is_list ? "[]" : "") + "`";
    out += "| " + keys + " | " + f.help;
    if (f.child && !child.name.empty()) {
      out += " ([" + child.name + "](#" + lower(child.name) + "))";
      todo.push_back(child);
    }
    out += " |\n";
  }
}
}  // namespace

template <class Sample>
void describe_series(const SeriesLayout<Sample>& layout, std::string& out) {
  out += std::string("\n## series.csv: ") + layout.stage() + "\n\nOne row per sample interval.\n\n" +
         "| column | meaning |\n|---|---|\n";
  for (const SeriesColumn<Sample>& c : layout.columns())
    out += std::string("| `") + c.name + "` | " + c.meaning + " |\n";
}

std::string results_reference() {
  std::string out =
      "# Results reference\n\nGenerated by `drpack results-reference` from the record descriptions in "
      "`src/drpack/io/results.cpp`, which also write and read the files and give the Python module's "
      "attributes. A quantity that could not be measured is `null`.\n";
  std::vector<record::RecordDoc> todo = result_records();
  std::vector<std::string> done;
  for (std::size_t k = 0; k < todo.size(); ++k) {
    const record::RecordDoc doc = todo[k];
    if (std::find(done.begin(), done.end(), doc.name) != done.end()) continue;
    done.push_back(doc.name);
    out += "\n## " + doc.name + "\n\n" + doc.help + ".\n\n| key | meaning |\n|---|---|\n";
    describe_rows(doc, "", out, todo);
  }
  describe_series(deposition_series(), out);
  describe_series(platen_series(), out);
  return out;
}

RunSummary read_summary(const std::string& path) { return typed_from_file(path, &summary_of_json); }

void write_summary(const std::string& path, const RunSummary& s) { write_json_file(path, summary_json(s)); }

}  // namespace drpack
