#include "drpack/engine/specimen_state.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/engine/state_measures.hpp"

namespace drpack {

// The sums a stage measures (state_measures.hpp), over the specimen's own particles.
double kinetic_energy(const SpecimenState& s) { return measure_particles(s, {}).kinetic_energy; }

double translational_kinetic_energy(const SpecimenState& s) {
  return measure_particles(s, {}).translational_kinetic_energy;
}

double potential_energy(const SpecimenState& s) {
  const ParticleStore& p = s.particles;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) e -= p.mass[i] * dot(s.gravity, p.position[i]);
  return e;
}

double unbalanced_force_ratio(const SpecimenState& s) {
  return measure_particles(s, {}).unbalanced_force_ratio;
}

double contact_time_step_limit(const SpecimenState& s, DashpotTiming wall_dashpot) {
  const ParticleStore& p = s.particles;
  const double m = p.mass.empty() ? 0.0 : *std::min_element(p.mass.begin(), p.mass.end());
  const double r = p.radius.empty() ? 0.0 : p.min_radius();
  double dt = contact_critical_time_step(s.particle_law.params(), 0.5 * m, 0.5 * r);
  for (const Wall& w : s.walls)
    dt = std::min(dt, contact_critical_time_step(w.law.params(), m, r, wall_dashpot));
  return dt;
}

void set_time_step(SpecimenState& s, double dt, DashpotTiming wall_dashpot) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InputError("time_step", fmt::format("must be a positive number of seconds, got {}", dt));
  if (s.particles.size() > 0) {
    const double limit = contact_time_step_limit(s, wall_dashpot);
    if (dt > limit)
      throw InputError(
          "time_step",
          fmt::format("{:.4g} s is above the stability limit {:.4g} s of the stiffest "
                      "and lightest contact; use at most {:.4g} s",
                      dt, limit, default_time_step_safety(wall_dashpot) * critical_time_step(s)));
  }
  s.time_step = dt;
}

void set_time_step_from_safety(SpecimenState& s, double safety, DashpotTiming wall_dashpot) {
  if (!(safety > 0.0 && safety <= 1.0))
    throw InputError("time_step_safety", fmt::format("must be in (0, 1], got {}", safety));
  set_time_step(s, safety * critical_time_step(s), wall_dashpot);
}

}  // namespace drpack
