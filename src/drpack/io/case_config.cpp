#include "drpack/io/case_config.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <fmt/ranges.h>
#include <toml++/toml.h>

#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"
#include "drpack/io/case_rules.hpp"
#include "drpack/physics/time_step.hpp"

namespace drpack {

namespace {
// densest.method's names, as the case file and summary.json spell them: the one list both ways.
constexpr std::array<std::pair<const char*, DensestMethod>, 4> densest_methods{{
    {"qvc", DensestMethod::qvc},
    {"qvc_smooth_walls", DensestMethod::qvc_smooth_walls},
    {"vibration", DensestMethod::vibration},
    {"qvc_then_vibration", DensestMethod::qvc_then_vibration},
}};
}  // namespace

namespace {

struct Unit {
  const char* si;          // unit of the plain key
  const char* alt_suffix;  // e.g. "_mm": the same quantity in another unit
  double alt_factor;       // SI per alternative unit
};
constexpr Unit none{"", nullptr, 1.0};
constexpr Unit length{"m", "_mm", units::mm};
constexpr Unit stress{"Pa", "_kPa", units::kPa};
constexpr Unit modulus{"Pa", "_MPa", 1.0e6};
constexpr Unit seconds{"s", nullptr, 1.0};

struct Range {
  double lo = -INFINITY, hi = INFINITY;
  bool lo_open = false, hi_open = false;
  std::string text() const {
    return fmt::format("{}{}, {}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
  }
  bool contains(double v) const { return (lo_open ? v > lo : v >= lo) && (hi_open ? v < hi : v <= hi); }
};
constexpr double inf = INFINITY;
Range positive() { return {0, inf, true, false}; }
Range non_negative() { return {0, inf, false, false}; }
Range fraction_open() { return {0, 1, true, true}; }

// Reads one table of the case file; records what it read (for unknown-key checks, the resolved
// config and the reference) so each option is declared exactly once, here.
class Reader {
 public:
  Reader(const toml::table& root, bool document) : root_(root), document_(document) {}

  double number(const std::string& key, double def, Range range, Unit unit, const std::string& help) {
    const auto [value, used_key] = lookup(key, unit);
    double v = def;
    if (value) {
      const auto d = value->value<double>();
      if (!d || value->is_boolean()) fail(used_key, fmt::format("must be a number, got {}", show(*value)));
      v = *d * (used_key == key ? 1.0 : unit.alt_factor);
      if (!std::isfinite(v)) fail(used_key, fmt::format("must be a finite number, got {}", show(*value)));
    }
    if (!range.contains(v))
      fail(used_key, fmt::format("{} is out of range {}{}", show_value(value, v), range.text(),
                                 unit.si[0] ? std::string(" ") + unit.si : ""));
    record(key, v, unit, fmt::format("{}", def), range.text(), help);
    return v;
  }

  // A number with no default: absent means the option is off.
  std::optional<double> optional_number(const std::string& key, Range range, Unit unit,
                                        const std::string& help) {
    const auto [value, used_key] = lookup(key, unit);
    if (!value) {
      record(key, nullptr, unit, "none", range.text(), help);
      return std::nullopt;
    }
    return number(key, 0.0, range, unit, help);
  }

  long integer(const std::string& key, long def, Range range, const std::string& help) {
    const auto [value, used] = lookup(key, none);
    long v = def;
    if (value) {
      const auto i = value->value_exact<int64_t>();
      if (!i) fail(key, fmt::format("must be an integer, got {}", show(*value)));
      v = static_cast<long>(*i);
    }
    if (!range.contains(static_cast<double>(v)))
      fail(key, fmt::format("{} is out of range {}", v, range.text()));
    record(key, v, none, fmt::format("{}", def), range.text(), help);
    return v;
  }

  bool boolean(const std::string& key, bool def, const std::string& help) {
    const auto [value, used] = lookup(key, none);
    bool v = def;
    if (value) {
      const auto b = value->value_exact<bool>();
      if (!b) fail(key, fmt::format("must be true or false, got {}", show(*value)));
      v = *b;
    }
    record(key, v, none, def ? "true" : "false", "true/false", help);
    return v;
  }

  // Whether the case file gives the key (in either unit), without reading it.
  bool given(const std::string& key, Unit unit) const {
    return root_.at_path(key).node() || (unit.alt_suffix && root_.at_path(key + unit.alt_suffix).node());
  }

  std::string text(const std::string& key, const std::string& def, const std::vector<std::string>& choices,
                   const std::string& help) {
    const auto [value, used] = lookup(key, none);
    std::string v = def;
    if (value) {
      const auto s = value->value_exact<std::string>();
      if (!s) fail(key, fmt::format("must be a string, got {}", show(*value)));
      v = *s;
    }
    if (!choices.empty() && std::find(choices.begin(), choices.end(), v) == choices.end())
      fail(key, fmt::format("'{}' is not one of {}", v, fmt::join(choices, ", ")));
    record(key, v, none, "\"" + def + "\"",
           choices.empty() ? "text" : fmt::format("{}", fmt::join(choices, " | ")), help);
    return v;
  }

  std::vector<double> numbers(const std::string& key, const std::vector<double>& def, Range range, Unit unit,
                              const std::string& help) {
    const auto [value, used_key] = lookup(key, unit);
    std::vector<double> v = def;
    if (value) {
      const auto* arr = value->as_array();
      if (!arr) fail(used_key, fmt::format("must be an array of numbers, got {}", show(*value)));
      v.clear();
      for (std::size_t k = 0; k < arr->size(); ++k) {
        const auto d = (*arr)[k].value<double>();
        if (!d || (*arr)[k].is_boolean())
          fail(fmt::format("{}[{}]", used_key, k), fmt::format("must be a number, got {}", show((*arr)[k])));
        const double x = *d * (used_key == key ? 1.0 : unit.alt_factor);
        if (!std::isfinite(x))
          fail(fmt::format("{}[{}]", used_key, k),
               fmt::format("must be a finite number, got {}", show((*arr)[k])));
        if (!range.contains(x))
          fail(fmt::format("{}[{}]", used_key, k), fmt::format("{} is out of range {}", *d, range.text()));
        v.push_back(x);
      }
    }
    record(key, v, unit, fmt::format("[{}]", fmt::join(def, ", ")), range.text(), help);
    return v;
  }

  std::vector<std::string> texts(const std::string& key, const std::vector<std::string>& def,
                                 const std::vector<std::string>& choices, const std::string& help) {
    const auto [value, used] = lookup(key, none);
    std::vector<std::string> v = def;
    if (value) {
      const auto* arr = value->as_array();
      if (!arr) fail(key, fmt::format("must be an array of strings, got {}", show(*value)));
      v.clear();
      for (std::size_t k = 0; k < arr->size(); ++k) {
        const auto s = (*arr)[k].value_exact<std::string>();
        if (!s) fail(fmt::format("{}[{}]", key, k), "must be a string");
        if (std::find(choices.begin(), choices.end(), *s) == choices.end())
          fail(fmt::format("{}[{}]", key, k),
               fmt::format("'{}' is not one of {}", *s, fmt::join(choices, ", ")));
        v.push_back(*s);
      }
    }
    record(key, v, none, fmt::format("[{}]", fmt::join(def, ", ")),
           fmt::format("{}", fmt::join(choices, " | ")), help);
    return v;
  }

  // A raw node for the few options with structure (grading points); nullptr when absent.
  const toml::node* raw(const std::string& key, const std::string& what, const std::string& help) {
    const toml::node* n = root_.at_path(key).node();
    if (n) used_.insert(key);
    if (document_) reference_.push_back(fmt::format("| `{}` | | | {} | {} |", key, what, help));
    return n;
  }
  void record_resolved(const std::string& key, nlohmann::json v) { set(key, std::move(v)); }

  [[noreturn]] static void fail(const std::string& key, const std::string& why) {
    throw InputError(key, why);
  }

  // Every key in the file must have been read.
  void reject_unknown() const { walk(root_, ""); }

  nlohmann::json resolved;
  std::vector<std::string> reference_;

 private:
  std::pair<const toml::node*, std::string> lookup(const std::string& key, Unit unit) {
    const toml::node* plain = root_.at_path(key).node();
    const toml::node* alt = nullptr;
    std::string alt_key;
    if (unit.alt_suffix) {
      alt_key = key + unit.alt_suffix;
      alt = root_.at_path(alt_key).node();
    }
    if (plain && alt) fail(key, fmt::format("given twice, as '{}' and '{}': keep one", key, alt_key));
    if (plain) used_.insert(key);
    if (alt) used_.insert(alt_key);
    return alt ? std::pair{alt, alt_key} : std::pair{plain, key};
  }

  template <class T>
  void record(const std::string& key, const T& v, Unit unit, const std::string& def, const std::string& range,
              const std::string& help) {
    set(key, v);
    if (!document_) return;
    std::string u = unit.si;
    if (unit.alt_suffix) u += fmt::format(" (or `{}{}`)", key.substr(key.rfind('.') + 1), unit.alt_suffix);
    reference_.push_back(fmt::format("| `{}` | {} | {} | {} | {} |", key, u, def, range, help));
  }

  void set(const std::string& key, nlohmann::json v) {
    nlohmann::json* node = &resolved;
    std::size_t start = 0;
    for (std::size_t dot; (dot = key.find('.', start)) != std::string::npos; start = dot + 1)
      node = &(*node)[key.substr(start, dot - start)];
    (*node)[key.substr(start)] = std::move(v);
  }

  void walk(const toml::table& t, const std::string& prefix) const {
    for (const auto& [k, node] : t) {
      const std::string key = prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str());
      if (used_.count(key)) continue;
      if (const auto* sub = node.as_table()) {
        walk(*sub, key);
        continue;
      }
      fail(key, "unknown key (see docs/config.md for the keys a case file may hold)");
    }
  }

  static std::string show(const toml::node& n) {
    std::ostringstream s;
    n.visit([&s](const auto& v) { s << v; });
    return s.str();
  }
  static std::string show_value(const toml::node* n, double v) { return n ? show(*n) : fmt::format("{}", v); }

  const toml::table& root_;
  bool document_;
  std::set<std::string> used_;
};

ContactParams read_contact(Reader& r, const std::string& prefix, const ContactParams& def) {
  ContactParams p;
  p.normal_stiffness = r.number(prefix + ".kn", def.normal_stiffness, positive(), {"N/m", nullptr, 1},
                                "normal stiffness k_n (linear)");
  p.shear_stiffness = r.number(prefix + ".ks", def.shear_stiffness, positive(), {"N/m", nullptr, 1},
                               "shear stiffness k_s (linear)");
  p.friction =
      r.number(prefix + ".friction", def.friction, non_negative(), none, "Coulomb friction coefficient");
  p.normal_damping_ratio =
      r.number(prefix + ".damping_normal", def.normal_damping_ratio, {0, 1, false, true}, none,
               "critical damping ratio of the normal dashpot (linear; 0.5: e = 0.163)");
  p.shear_damping_ratio = r.number(prefix + ".damping_shear", def.shear_damping_ratio, {0, 1, false, true},
                                   none, "critical damping ratio of the shear dashpot (linear)");
  p.no_tension = r.boolean(prefix + ".no_tension", def.no_tension,
                           "clamp the normal force at zero (no dashpot pull at the end of an impact)");
  p.restitution = r.number(prefix + ".restitution", def.restitution, {0, 1, true, false}, none,
                           "restitution the Hertzian dashpots are set from (hertz_mindlin)");
  p.rolling_friction = r.number(prefix + ".rolling_friction", def.rolling_friction, non_negative(), none,
                                "rolling resistance mu_r (EPSD, Ai et al. 2011); 0: none");
  p.rolling_damping = r.number(prefix + ".rolling_damping", def.rolling_damping, {0, 1, false, false}, none,
                               "rolling dashpot, fraction of critical (EPSD)");
  return p;
}

// Young's modulus and Poisson's ratio of a material, for Hertz-Mindlin.
struct Elastic {
  double youngs_modulus, poisson_ratio;
};

Elastic read_elastic(Reader& r, const std::string& prefix, bool required) {
  Elastic e{r.number(prefix + ".youngs_modulus", 0.0, non_negative(), modulus,
                     "Young's modulus (hertz_mindlin; a wall left at 0 is rigid)"),
            r.number(prefix + ".poisson_ratio", 0.25, {-1, 0.5, true, true}, none,
                     "Poisson's ratio (hertz_mindlin)")};
  if (required && !(e.youngs_modulus > 0.0))
    Reader::fail(prefix + ".youngs_modulus",
                 "the hertz_mindlin contact model needs the grains' Young's modulus");
  return e;
}

// The contact model and, for Hertz-Mindlin, each pair's effective moduli from both materials.
void read_contact_model(Reader& r, Material& m) {
  const std::string model = r.text("material.contact_model", "linear", {"linear", "hertz_mindlin"},
                                   "the contact law: the paper's linear spring-dashpot, or Hertz-Mindlin");
  const bool hertz = model == "hertz_mindlin";
  const Elastic grain = read_elastic(r, "material.particle", hertz);
  const Elastic wall = read_elastic(r, "material.wall", false);
  if (!hertz) return;
  const double wall_e = wall.youngs_modulus > 0.0 ? wall.youngs_modulus : inf;
  for (ContactParams* p : {&m.particle_particle, &m.particle_wall}) p->model = ContactModel::hertz_mindlin;
  m.particle_particle.effective_youngs_modulus = effective_youngs_modulus(
      grain.youngs_modulus, grain.poisson_ratio, grain.youngs_modulus, grain.poisson_ratio);
  m.particle_particle.effective_shear_modulus = effective_shear_modulus(
      grain.youngs_modulus, grain.poisson_ratio, grain.youngs_modulus, grain.poisson_ratio);
  m.particle_wall.effective_youngs_modulus =
      effective_youngs_modulus(grain.youngs_modulus, grain.poisson_ratio, wall_e, wall.poisson_ratio);
  m.particle_wall.effective_shear_modulus =
      effective_shear_modulus(grain.youngs_modulus, grain.poisson_ratio, wall_e, wall.poisson_ratio);
}

// The stop criterion's keys of one stage; `platen`: the stage holds a platen stress.
// A stage's safety net on simulated time and its time-series interval, under `prefix`.
StageLimits read_limits(Reader& r, const std::string& prefix, const StageLimits& def,
                        const char* max_time_help) {
  StageLimits l = def;
  l.max_time = r.number(prefix + ".max_time", def.max_time, positive(), seconds, max_time_help);
  l.sample_interval =
      r.number(prefix + ".sample_interval", def.sample_interval, positive(), seconds, "time-series interval");
  return l;
}

SteadyStateSettings read_steady(Reader& r, const std::string& prefix, const SteadyStateSettings& def,
                                bool platen) {
  SteadyStateSettings s = def;
  s.window = r.number(prefix + ".window", def.window, positive(), seconds,
                      "steady: the core porosity's trend is fitted over this window");
  s.resolved_fraction =
      r.number(prefix + ".resolved_fraction", def.resolved_fraction, positive(), none,
               "steady: trend x elapsed time below this fraction of the core porosity's standard error");
  if (platen)
    s.stress_tolerance = r.number(prefix + ".stress_tolerance", def.stress_tolerance, positive(), none,
                                  "steady: mean platen stress within this fraction of the target");
  s.max_specific_kinetic_energy =
      r.number(prefix + ".max_specific_kinetic_energy", def.max_specific_kinetic_energy, positive(),
               {"J/kg", nullptr, 1}, "steady: translational kinetic energy per unit mass below this");
  return s;
}

void read_grading(Reader& r, CaseConfig& c, const std::string& base_dir) {
  const toml::node* csv =
      r.raw("grading.csv", "path", "CSV of size_mm,percent_passing (relative to the case file)");
  const toml::node* points = r.raw("grading.points", "[[mm, %], ...]",
                                   "inline grading table: sieve size in mm, percent passing by mass");
  const std::string interp = r.text("grading.interpolation", "log", {"log", "linear"},
                                    "interpolation between sieve sizes: linear in log(size) or in size");
  c.interpolation = interp == "log" ? GradingInterpolation::log_size : GradingInterpolation::linear;
  if (csv && points) Reader::fail("grading", "give either 'csv' or 'points', not both");
  if (csv) {
    const auto path = csv->value_exact<std::string>();
    if (!path) Reader::fail("grading.csv", "must be a string path");
    std::filesystem::path p(*path);
    if (p.is_relative()) p = std::filesystem::path(base_dir) / p;
    c.grading_points = read_grading_csv(p.string());
  } else if (points) {
    const auto* arr = points->as_array();
    if (!arr) Reader::fail("grading.points", "must be an array of [size_mm, percent] pairs");
    for (std::size_t k = 0; k < arr->size(); ++k) {
      const auto* pair = (*arr)[k].as_array();
      const auto key = fmt::format("grading.points[{}]", k);
      if (!pair || pair->size() != 2) Reader::fail(key, "must be a [size_mm, percent] pair");
      const auto d = (*pair)[0].value<double>(), p = (*pair)[1].value<double>();
      if (!d || !p) Reader::fail(key, "must hold two numbers");
      c.grading_points.push_back({*d * units::mm, *p});
    }
  } else if (!r.reference_.empty()) {
    return;  // documenting only
  } else {
    Reader::fail("grading", "missing: give 'csv' or 'points'");
  }
  [[maybe_unused]] const Grading validated(c.grading_points, c.interpolation,
                                           "grading");  // throws on a bad curve
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& p : c.grading_points) pts.push_back({p.size, p.percent_passing});
  r.record_resolved("grading.points_m_percent", pts);
}

// The shortest period of a periodic cell, x d_max.
constexpr double periodic_min_dmax = 2.5;

// Whether a measurement sphere of this diameter (x d_max) at the stated centre lies in the box.
bool sphere_fits(const CaseConfig& c, double diameter_dmax) {
  const double r = 0.5 * diameter_dmax * Grading(c.grading_points, c.interpolation).max_size();
  const Vec3& o = c.analysis.sphere_centre;
  const double side = c.box.sideways_room(o);
  return side >= r && o.z - r >= 0.0 && o.z + r <= c.box.lz;
}

// What the container must hold, known before any work: the largest sphere, a core, and every
// measurement sphere (which must lie in the box, above the floor, or its porosity counts the
// walls' outside as pores).
void check_geometry(const CaseConfig& c) {
  const double d_max = Grading(c.grading_points, c.interpolation).max_size();
  const char* width = c.box.shape->round() ? "container.diameter" : "container.x";
  const char* depth = c.box.shape->round() ? "container.diameter" : "container.y";
  for (auto [key, l] : {std::pair{width, c.box.lx}, {depth, c.box.ly}, {"container.z", c.box.lz}})
    if (l <= d_max)
      Reader::fail(key, fmt::format("{} mm is not larger than the largest diameter {} mm", l / units::mm,
                                    d_max / units::mm));
  // Only the nearest image of a sphere may touch another: each period above twice the longest
  // interaction, d_max plus the skin, with room to spare for the skin and the CN tolerance.
  if (c.box.periodic_cell().active())
    for (auto [key, l] : {std::pair{"container.x", c.box.lx}, {"container.y", c.box.ly}})
      if (l < periodic_min_dmax * d_max)
        Reader::fail(key,
                     fmt::format("a periodic cell's period of {} mm is below {} x the largest diameter "
                                 "({} mm): a sphere would touch two images of another",
                                 l / units::mm, periodic_min_dmax, periodic_min_dmax * d_max / units::mm));
  // The sphere count the placement will need, checked before memory grows with no message.
  const double spheres = expected_sphere_count(c);
  if (spheres > static_cast<double>(c.placement.max_spheres))
    Reader::fail(
        "placement.max_spheres",
        fmt::format(
            "the {:.0f} x {:.0f} x {:.0f} mm container at porosity {} needs about {:.3g} spheres of this "
            "grading, "
            "more than {}: use a smaller container or a coarser grading, or raise placement.max_spheres",
            c.box.lx / units::mm, c.box.ly / units::mm, c.box.lz / units::mm, c.placement.initial_porosity,
            spheres, c.placement.max_spheres));
  const AnalysisSettings& a = c.analysis;
  const double margin = a.core_margin_dmax * d_max;
  if (2.0 * margin >= std::min(c.box.lx, c.box.ly))
    Reader::fail(
        "measurement.core_margin_dmax",
        fmt::format("{} x d_max = {:.2f} mm on each side leaves no core in a {:.1f} x {:.1f} mm box",
                    a.core_margin_dmax, margin / units::mm, c.box.lx / units::mm, c.box.ly / units::mm));
  // The bed the deposition leaves: the placed solid at a loose porosity of at most 0.48, so the
  // estimate errs shallow only for a bed looser than that (the deposited beds measured:
  // docs/RESULTS.md, "What holds at HEAD").
  const double bed = (1.0 - c.placement.initial_porosity) / (1.0 - 0.48) * c.box.lz;
  if (bed - d_max - 2.0 * margin <= 0.0)
    Reader::fail(
        "container.z",
        fmt::format(
            "the deposited bed will be about {:.0f} mm deep, too shallow for a core {} x d_max = {:.2f} mm "
            "from "
            "the floor and from its surface (itself one d_max below the highest sphere): make the container "
            "taller or lower measurement.core_margin_dmax",
            bed / units::mm, a.core_margin_dmax, margin / units::mm));
  // The stop rules and Dr's error need the core's spread over enough sub-blocks, in the densest
  // bed too, taken at porosity 0.25: below every densest bed measured, the widest grading's
  // included (docs/RESULTS.md, "What holds at HEAD"), so that the check errs tall. A spread of K blocks has K
  // - 1 degrees of freedom: with 4, one stage in 20 reads an error below 0.35 of the true one, and a stop
  // rule tested against it never passes (grading C's mu_c = 0.05 compaction: docs/RESULTS.md, "The paper's
  // section 3.5: the method on gradings A, B and C"); with 8 that is one in 300.
  const double dense_bed = (1.0 - c.placement.initial_porosity) / (1.0 - 0.25) * c.box.lz;
  const Box3 dense_core = c.box.inset(margin, margin, dense_bed - d_max - margin);
  constexpr int min_blocks = 8;
  const BlockLayout dense_layout = block_layout(dense_core, a.block_dmax * d_max);
  if (dense_core.hi.z > dense_core.lo.z && dense_layout.count() < min_blocks)
    Reader::fail(
        "measurement.block_dmax",
        fmt::format("the densest bed's core, about {:.0f} x {:.0f} x {:.0f} mm, holds only {} x {} x {} "
                    "sub-blocks of {} x d_max = {:.2f} mm; the error of its porosity needs at least "
                    "{} to be trusted by the stop rules and Dr: lower measurement.block_dmax or "
                    "measurement.core_margin_dmax, or use a larger container",
                    (dense_core.hi.x - dense_core.lo.x) / units::mm,
                    (dense_core.hi.y - dense_core.lo.y) / units::mm,
                    (dense_core.hi.z - dense_core.lo.z) / units::mm, dense_layout.nx, dense_layout.ny,
                    dense_layout.nz, a.block_dmax, a.block_dmax * d_max / units::mm, min_blocks));
  const Vec3& o = a.sphere_centre;
  const auto fits = [&](double diameter_dmax) { return sphere_fits(c, diameter_dmax); };
  const auto outside = [&](double diameter_dmax) {
    return fmt::format(
        "a sphere of {} x d_max = {:.2f} mm centred at ({:.2f}, {:.2f}, {:.2f}) mm reaches outside the "
        "{:.1f} x {:.1f} x {:.1f} mm container",
        diameter_dmax, diameter_dmax * d_max / units::mm, o.x / units::mm, o.y / units::mm, o.z / units::mm,
        c.box.lx / units::mm, c.box.ly / units::mm, c.box.lz / units::mm);
  };
  if (!fits(a.sphere_diameter_dmax))
    Reader::fail("measurement.diameter_dmax", outside(a.sphere_diameter_dmax));
  for (std::size_t k = 0; k < a.rev_diameters_dmax.size(); ++k)
    if (!fits(a.rev_diameters_dmax[k]))
      Reader::fail(fmt::format("measurement.rev_dmax[{}]", k), outside(a.rev_diameters_dmax[k]));
}

// The box or the periodic cell (x, y), or a cylinder (diameter): a case gives the keys of its
// shape only.
void read_container(Reader& r, Container& box, const Container& d0) {
  std::vector<std::string> names;
  for (const std::string_view name : container_shape_names()) names.emplace_back(name);
  box.shape = find_container_shape(
      r.text("container.shape", d0.shape_name(), names,
             "the paper's box, a cylindrical mould (a triaxial specimen's, axis vertical), or a "
             "laterally periodic cell (x and y its periods, no side walls)"));
  const bool round = box.shape->round();
  const auto refuse = [&](const char* key, const char* why) {
    if (r.given(key, length)) Reader::fail(key, why);
  };
  if (round) {
    for (const char* key : {"container.x", "container.y"})
      refuse(key, "a cylinder takes container.diameter, not x and y");
  } else {
    refuse("container.diameter",
           "a box or a periodic cell takes container.x and container.y; a diameter needs shape = "
           "\"cylinder\"");
  }
  box.lx = r.number("container.x", d0.lx, positive(), length, "box width, or the periodic cell's x period");
  box.ly = r.number("container.y", d0.ly, positive(), length, "box depth, or the periodic cell's y period");
  const double diameter = r.number("container.diameter", d0.lx, positive(), length,
                                   "cylinder's inner diameter (shape = \"cylinder\")");
  box.lz = r.number("container.z", d0.lz, positive(), length, "container height");
  if (round) box.lx = box.ly = diameter;
}

CaseConfig read(const toml::table& root, const std::string& base_dir, bool document) {
  Reader r(root, document);
  CaseConfig c;
  const CaseConfig d0;  // the structs' defaults: each default is written once, in its struct
  const Material& m0 = d0.material;
  c.name = r.text("case.name", d0.name, {}, "a name for the reports");
  read_container(r, c.box, d0.box);
  read_grading(r, c, base_dir);

  c.material.density =
      r.number("material.density", m0.density, positive(), {"kg/m3", nullptr, 1}, "particle density");
  c.material.gravity =
      r.number("material.gravity", m0.gravity, non_negative(), {"m/s2", nullptr, 1}, "gravity");
  c.material.particle_particle = read_contact(r, "material.particle", m0.particle_particle);
  c.material.particle_wall = read_contact(r, "material.wall", m0.particle_wall);
  read_contact_model(r, c.material);

  c.engine.backend = engine_kind(
      r.text("engine.backend", "drpack", {"drpack", "lammps"},
             "who runs the stages: drpack's own engine, or LAMMPS through liblammps (the linear law; "
             "`mpirun -np N drpack ...` decomposes the domain)"),
      "engine.backend");
  c.engine.time_step = r.number("engine.time_step", d0.engine.time_step, non_negative(), seconds,
                                "time step; 0 chooses it from the stability limit");
  c.engine.time_step_safety = r.number(
      "engine.time_step_safety", default_time_step_safety(wall_dashpot_timing(c.engine.backend)),
      {0, 1, true, false}, none,
      "automatic step = this x the stability limit of the stiffest, lightest contact; the default is 0.5 "
      "with engine.backend = \"lammps\", whose wall dashpots act half a step late");
  c.engine.skin_dmin =
      r.number("engine.skin_dmin", d0.engine.skin_dmin, positive(), none, "neighbour-list skin, x d_min");
  c.engine.max_overlap_fraction =
      r.number("engine.max_overlap_fraction", d0.engine.max_overlap_fraction, fraction_open(), none,
               "stop the run when an overlap exceeds this fraction of a radius");
  c.threads =
      static_cast<int>(r.integer("engine.threads", d0.threads, {0, 1024}, "OpenMP threads; 0: all cores"));
  check_engine_runs(c.engine.backend, c.material.particle_particle, "material.particle");
  check_engine_runs(c.engine.backend, c.material.particle_wall, "material.wall");

  c.placement.initial_porosity =
      r.number("placement.initial_porosity", d0.placement.initial_porosity, fraction_open(), none,
               "porosity of the random placement (paper: 0.8)");
  c.placement.seed = static_cast<std::uint64_t>(r.integer("placement.seed", 1, {0, 9.0e15}, "random seed"));
  c.placement.max_spheres =
      r.integer("placement.max_spheres", d0.placement.max_spheres, {1, 1e12},
                "refuse a case that needs more spheres than this (checked before any work)");
  c.placement.max_attempts_per_sphere =
      r.integer("placement.max_attempts", d0.placement.max_attempts_per_sphere, {1, 1e12},
                "tries per sphere before placement is declared stalled");
  for (double s : r.numbers("placement.repeat_seeds", {}, {0, 9.0e15}, none,
                            "extra seeds for the repeatability check of the loose state (paper: 3 runs)"))
    c.repeat_seeds.push_back(static_cast<std::uint64_t>(s));

  auto& d = c.deposition;
  d.initial_speed = r.number("deposition.initial_speed", d0.deposition.initial_speed, non_negative(),
                             {"m/s", nullptr, 1}, "initial downward speed (paper: 0.8)");
  d.limits = read_limits(r, "deposition", d0.deposition.limits, "safety net on simulated time");
  d.settled = read_steady(r, "deposition", d0.deposition.settled, false);

  auto& cp = c.compaction;
  cp.servo.target_stress = r.number("compaction.stress", d0.compaction.servo.target_stress, positive(),
                                    stress, "platen stress (paper: 14 kPa)");
  cp.servo.relaxation = r.number(
      "compaction.servo_relaxation", d0.compaction.servo.relaxation, {0, 1, true, false}, none,
      "fraction of the stress error the servo removes per step, were the platen contacts rigid-backed");
  cp.servo.max_speed = r.number("compaction.servo_max_speed", d0.compaction.servo.max_speed, positive(),
                                {"m/s", nullptr, 1}, "platen speed cap (also below skin / (2 dt))");
  cp.limits =
      read_limits(r, "compaction", d0.compaction.limits, "safety net on simulated time per compaction");
  cp.steady = read_steady(r, "compaction", d0.compaction.steady, true);
  c.reequilibrate =
      r.boolean("compaction.reequilibrate", d0.reequilibrate,
                "after the target, restore the material friction and re-equilibrate under the same stress");

  c.calibration.frictions = r.numbers("calibration.frictions", c.calibration.frictions, non_negative(), none,
                                      "mu_c values of the sweep (0 is always run: it is the densest state)");
  if (std::find(c.calibration.frictions.begin(), c.calibration.frictions.end(), 0.0) ==
      c.calibration.frictions.end())
    c.calibration.frictions.insert(c.calibration.frictions.begin(), 0.0);
  std::sort(c.calibration.frictions.begin(), c.calibration.frictions.end());
  c.calibration.frictions.erase(std::unique(c.calibration.frictions.begin(), c.calibration.frictions.end()),
                                c.calibration.frictions.end());
  c.calibration.parallel_runs = static_cast<int>(r.integer(
      "calibration.parallel_runs", d0.calibration.parallel_runs, {1, 64},
      "sweep compactions run side by side (one thread each; on LAMMPS under mpirun, a group of ranks each)"));

  c.target.dr = r.optional_number("target.dr", {0, 1}, none,
                                  "requested relative density in [0, 1]; absent: no target stage");
  c.target.tolerance = r.number("target.tolerance", d0.target.tolerance, positive(), none,
                                "closed loop stops when |Dr achieved - Dr requested| <= this");
  c.target.max_iterations = static_cast<int>(r.integer("target.max_iterations", d0.target.max_iterations,
                                                       {1, 50}, "closed-loop compactions at most"));

  c.vibration_enabled =
      r.boolean("vibration.enabled", d0.vibration_enabled, "run the vibration-table comparison");
  auto& v = c.vibration;
  v.amplitude = r.number("vibration.amplitude", d0.vibration.amplitude, positive(), length,
                         "floor amplitude (paper: 0.64 mm)");
  v.frequency = r.number("vibration.frequency", d0.vibration.frequency, positive(), {"Hz", nullptr, 1},
                         "floor frequency (paper: 60 Hz)");
  v.limits.max_time = r.number("vibration.max_time", d0.vibration.limits.max_time, positive(), seconds,
                               "simulated time at most (the paper needed about 25 s)");
  v.steady = read_steady(r, "vibration", d0.vibration.steady, true);
  v.limits.check_interval = 1.0 / v.frequency;    // the criterion averages over whole periods
  v.limits.sample_interval = 0.25 / v.frequency;  // the series sees every phase, not one
  const std::string platen = r.text(
      "vibration.platen", "riding_dead_load", {"riding_dead_load", "riding_servo", "dead_load", "servo"},
      "surcharge: a free platen of mass stress x area / g riding with the table (its cycle-mean "
      "stress is the set stress), the servo riding with the table, the same free platen not "
      "riding, or the plain servo");
  v.platen = platen == "servo"          ? PlatenKind::servo
             : platen == "dead_load"    ? PlatenKind::dead_load
             : platen == "riding_servo" ? PlatenKind::riding_servo
                                        : PlatenKind::riding_dead_load;
  v.servo = cp.servo;
  // The platen must be able to follow the table: at least twice its peak speed 2 pi f A
  // (0.24 m/s for the paper's table), else the bed is squeezed against it every cycle.
  v.servo.max_speed = std::max(cp.servo.max_speed, 2.0 * 2.0 * M_PI * v.frequency * v.amplitude);

  auto& a = c.analysis;
  const auto centre = r.numbers(
      "measurement.centre", {0.5 * c.box.lx, 0.5 * c.box.ly, 0.425 * c.box.lx}, {0, inf}, length,
      "measurement-sphere centre (paper: 50, 50, 42.5 mm; default: box centre in x, y and 0.425 x width up)");
  if (centre.size() != 3)
    Reader::fail("measurement.centre", fmt::format("needs 3 coordinates, got {}", centre.size()));
  a.sphere_centre = {centre[0], centre[1], centre[2]};
  a.sphere_diameter_dmax =
      r.number("measurement.diameter_dmax", d0.analysis.sphere_diameter_dmax, positive(), none,
               "the stated measurement sphere's diameter, x d_max (the paper's REV)");
  // The paper's REV study (1 to 7.5 d_max) by default, up to the largest sphere the box holds;
  // values given explicitly must all fit (check_geometry).
  std::vector<double> rev{1.0, 1.5, 2.0, 2.5, 3.0, 3.5, 4.0, 4.5, 5.0, 5.5, 6.0, 6.5, 7.0, 7.5};
  if (!document) std::erase_if(rev, [&](double k) { return !sphere_fits(c, k); });
  a.rev_diameters_dmax =
      r.numbers("measurement.rev_dmax", rev, positive(), none,
                "REV study diameters, x d_max (default: the paper's 1 to 7.5, those that fit in the box)");
  a.cn_tolerance_dmin = r.number("measurement.cn_tolerance_dmin", d0.analysis.cn_tolerance_dmin,
                                 non_negative(), none, "contact gap tolerance, x d_min (paper: 0.02)");
  a.core_margin_dmax = r.number(
      "measurement.core_margin_dmax", d0.analysis.core_margin_dmax, positive(), none,
      "core inset from the side walls, the floor and the top, x d_max (docs/RESULTS.md: the wall layer)");
  a.block_dmax = r.number(
      "measurement.block_dmax", d0.analysis.block_dmax, positive(), none,
      "smallest side of the core's sub-blocks whose spread gives the core porosity's error, x d_max");
  a.profile_layer_dmax = r.number("measurement.profile_layer_dmax", d0.analysis.profile_layer_dmax,
                                  positive(), none, "layer thickness of the porosity profiles, x d_max");
  a.sphere_positions =
      static_cast<int>(r.integer("measurement.sphere_positions", d0.analysis.sphere_positions, {2, 100000},
                                 "positions of the measurement sphere for its reading's spread"));
  const std::string dr_from = r.text("measurement.dr_from", "core", {"core", "sphere", "bulk"},
                                     "porosity Dr is taken from: the core (default), the stated measurement "
                                     "sphere (the paper's) or the bulk below the platen");
  c.porosity_measure = dr_from == "core"     ? PorosityMeasure::core
                       : dr_from == "sphere" ? PorosityMeasure::sphere
                                             : PorosityMeasure::bulk;

  std::vector<std::string> densest_names;
  for (const auto& [name, method] : densest_methods) densest_names.emplace_back(name);
  const std::string densest = r.text(
      "densest.method", "qvc", densest_names,
      "the densest state, n_min (Dr = 1): QVC at mu_c = 0 (the paper's), QVC at mu_c = 0 with the "
      "walls frictionless too, the vibration table from the loose state ([vibration], run to its stop "
      "rule or max_time), or the table from QVC mu_c = 0's state, the friction back to the material's");
  for (const auto& [name, method] : densest_methods)
    if (densest == name) c.densest = method;
  c.densest_shake_friction =
      r.number("densest.shake_friction", c.material.particle_particle.friction, non_negative(), none,
               "qvc_then_vibration: the particles' friction while QVC's state is on the table (default: "
               "material.particle's)");

  c.output.formats =
      r.texts("output.formats", c.output.formats,
              {"csv", "vtp", "lammps", "yade", "lammps-deck", "liggghts-deck", "yade-script", "pfc"},
              "specimen exports; a deck is a folder with the specimen and a script to run it");
  c.output.figures = r.boolean("output.figures", d0.output.figures,
                               "gnuplot figures (skipped with a note when gnuplot is missing)");
  c.output.render = r.boolean("output.render", d0.output.render,
                              "POV-Ray renders (skipped with a note when povray is missing)");
  c.output.checkpoint_interval =
      r.number("output.checkpoint_interval", d0.output.checkpoint_interval, positive(), seconds,
               "wall-clock time between the checkpoints of a running stage");

  r.reject_unknown();
  if (!document) {
    check_geometry(c);
    check_case_rules(c);
  }
  c.resolved = std::move(r.resolved);
  if (document) {
    std::string doc;
    for (const auto& line : r.reference_) doc += line + "\n";
    c.resolved = doc;
  }
  return c;
}

}  // namespace

const char* densest_method_name(DensestMethod m) {
  for (const auto& [name, method] : densest_methods)
    if (method == m) return name;
  return "qvc";
}

namespace {
void apply(toml::table& root, const CaseOverrides& overrides) {
  for (const auto& [key, value] : overrides) {
    toml::table* table = &root;
    std::string_view rest = key;
    for (std::size_t dot; (dot = rest.find('.')) != std::string_view::npos; rest.remove_prefix(dot + 1)) {
      table = table->emplace(rest.substr(0, dot), toml::table{}).first->second.as_table();
      if (!table) throw InputError(key, "is not a table in the case file");
    }
    table->insert_or_assign(rest, value);
  }
}
}  // namespace

CaseConfig parse_case(const std::string& text, const std::string& source, const std::string& base_dir,
                      const CaseOverrides& overrides) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw InputError(fmt::format("{}:{}:{}", source, where.line, where.column), std::string(e.description()));
  }
  apply(root, overrides);
  CaseConfig c = read(root, base_dir, false);
  c.source = {text, source, base_dir, overrides};
  return c;
}

CaseConfig parse_case(const CaseSource& s) { return parse_case(s.text, s.name, s.base_dir, s.overrides); }

std::string read_case_text(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the case file");
  std::stringstream buf;
  buf << in.rdbuf();
  return buf.str();
}

CaseConfig read_case_file(const std::string& path, const CaseOverrides& overrides) {
  const std::string dir = std::filesystem::path(path).parent_path().string();
  return parse_case(read_case_text(path), path, dir.empty() ? "." : dir, overrides);
}

std::string case_config_reference() {
  toml::table empty;
  const CaseConfig c = read(empty, ".", true);
  return "| key | unit | default | range | meaning |\n|---|---|---|---|---|\n" +
         c.resolved.get<std::string>();
}

}  // namespace drpack
