#include "drpack/io/case_rules.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <string>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "drpack/core/error.hpp"
#include "drpack/core/rng.hpp"
#include "drpack/core/units.hpp"
#include "drpack/physics/contact_law.hpp"

namespace drpack {

double expected_sphere_count(const CaseConfig& c) {
  const Grading grading = c.grading();
  Rng rng(1);
  double mean_d3 = 0.0;
  for (int k = 0; k < 4096; ++k) mean_d3 += std::pow(grading.sample_diameter(rng), 3) / 4096.0;
  return (1.0 - c.placement.initial_porosity) * c.box.cross_section() * c.box.lz /
         (units::pi / 6.0 * mean_d3);
}

namespace {

// The sweep is fitted by n = a - b exp(-c mu_c): three parameters need three distinct mu_c, and
// mu_c = 0 among them, the densest state every Dr is measured against (the reader adds it).
void check_sweep(const CaseConfig& c) {
  const auto& mu = c.calibration.frictions;  // sorted, distinct, 0 first (the reader's)
  if (mu.size() < 3)
    throw InputError("calibration.frictions",
                     fmt::format("the fit n = a - b exp(-c mu_c) has three parameters and needs at least 3 "
                                 "distinct values, 0 (the densest state) among them; got {} ({})",
                                 mu.size(), fmt::join(mu, ", ")));
}

// A repeat with the deposition's own seed, or a seed twice, repeats a bed bit for bit: the
// repeatability check would measure nothing.
void check_seeds(const CaseConfig& c) {
  std::set<std::uint64_t> seen{c.placement.seed};
  for (std::uint64_t s : c.repeat_seeds)
    if (!seen.insert(s).second)
      throw InputError(
          "placement.repeat_seeds, placement.seed",
          fmt::format("seed {} is used twice: each repeat of the loose state needs a seed of its "
                      "own, other than placement.seed ({})",
                      s, c.placement.seed));
}

// An REV curve's diameters must differ, or its points stand on one another.
void check_rev(const CaseConfig& c) {
  const auto& d = c.analysis.rev_diameters_dmax;
  if (std::set<double>(d.begin(), d.end()).size() != d.size())
    throw InputError("measurement.rev_dmax",
                     fmt::format("the REV diameters must differ, got {}", fmt::join(d, ", ")));
}

// The overlap the load gives the largest spheres, at rest at the floor of the compacted bed,
// against the overlap at which a run is stopped. The vertical stress there is the platen's plus
// the bed's weight per area; a sphere of diameter d in a packing of porosity n and CN contacts
// carries a mean contact force f = pi d^2 sigma / (CN (1 - n)) (Love-Weber, monosized; CN 6 and
// n 0.35 for a dense bed); the strongest contacts carry several times the mean (the exponential
// tail of the force distribution reaches about 8 <f> over 10^4 to 10^5 contacts).
constexpr double strongest_to_mean_force = 8.0;

void check_overlap(const CaseConfig& c) {
  const double d = c.grading().max_size(), r = 0.5 * d;
  const double weight =
      c.material.density * c.material.gravity * (1.0 - c.placement.initial_porosity) * c.box.lz;
  const double sigma = c.compaction.servo.target_stress + weight;
  const double mean_force = units::pi * d * d * sigma / (6.0 * (1.0 - 0.35));
  const double limit = c.engine.max_overlap_fraction;
  struct Kind {
    const ContactParams& law;
    double r_eff;
    const char* key;
  };
  for (const Kind& k : {Kind{c.material.particle_particle, 0.5 * r, "material.particle"},
                        Kind{c.material.particle_wall, r, "material.wall"}}) {
    const double mean = ContactLaw(k.law).static_overlap(mean_force, k.r_eff) / r;
    const double strongest =
        ContactLaw(k.law).static_overlap(strongest_to_mean_force * mean_force, k.r_eff) / r;
    if (strongest > limit) {
      const bool hertz = k.law.model == ContactModel::hertz_mindlin;
      throw InputError(
          fmt::format("compaction.stress, {}.{}, engine.max_overlap_fraction", k.key,
                      hertz ? "youngs_modulus" : "kn"),
          fmt::format(
              "under {:.3g} kPa at the floor (the platen's {:.3g} kPa and the bed's weight) the largest "
              "spheres (d = {:.3g} mm) overlap about {:.3g} of their radius at a mean contact and {:.3g} "
              "at the strongest ({} x the mean force), beyond the limit of {:g} at which a run stops: "
              "stiffen the contacts or lower the stress",
              sigma / units::kPa, c.compaction.servo.target_stress / units::kPa, d / units::mm, mean,
              strongest, strongest_to_mean_force, limit));
    }
  }
}

// The spheres' states must fit in memory. The run keeps no finished stage's spheres (each is read
// from its file when a stage starts from it, or the summary reads it: StageResult::state), so it
// holds the stages running side by side in the sweep and one state read back. A running stage
// costs about 400 bytes per sphere on drpack's engine and about 1 800 on the LAMMPS engine's first
// rank on one rank (LAMMPS's atoms and lists); a state read back about 400. All come from peak
// resident sets measured (docs/PERFORMANCE.md, "Scaling from 2k to 1M spheres" and "Rank 0 lets go
// of the particles while LAMMPS holds them").
void check_memory(const CaseConfig& c) {
  const double running = c.engine.backend == EngineKind::lammps ? 1800.0 : 400.0, kept = 400.0;
  const int side_by_side =
      std::min<int>(c.calibration.parallel_runs, static_cast<int>(c.calibration.frictions.size()));
  const double spheres = expected_sphere_count(c);
  const double needed = spheres * (kept + running * side_by_side);
  const double memory =
      static_cast<double>(::sysconf(_SC_PHYS_PAGES)) * static_cast<double>(::sysconf(_SC_PAGE_SIZE));
  if (memory > 0.0 && needed > memory)
    throw InputError(
        "container, grading, calibration.parallel_runs",
        fmt::format("about {:.3g} spheres, {} stage(s) running side by side in the sweep and one state read "
                    "back, need about {:.1f} GiB, more than this machine's {:.1f} GiB: use a smaller "
                    "container, a coarser grading or fewer calibration.parallel_runs",
                    spheres, side_by_side, needed / (1 << 30), memory / (1 << 30)));
}

}  // namespace

void check_vibration_container(const CaseConfig& c, const char* asked_by) {
  if (!c.box.has_side_walls())
    throw InputError(
        fmt::format("container.shape, {}", asked_by),
        "the vibration table needs fixed side walls (a box or a cylinder): in a laterally periodic "
        "cell the whole column moves with the floor and hardly densifies (0.402 to 0.391 in 1 s on "
        "the quick cell), so it is no vibration table");
}

void check_case_rules(const CaseConfig& c) {
  if (c.vibration_enabled) check_vibration_container(c);
  if (c.densest == DensestMethod::vibration || c.densest == DensestMethod::qvc_then_vibration)
    check_vibration_container(c, "densest.method");
  check_sweep(c);
  check_seeds(c);
  check_rev(c);
  check_overlap(c);
  check_memory(c);
}

}  // namespace drpack
