#include "drpack/engine/system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/physics/time_step.hpp"

namespace drpack {

void System::set_skin(double skin) {
  if (!(skin > 0.0)) throw InputError("skin", fmt::format("must be positive, got {}", skin));
  skin_ = skin;
  lists_valid_ = false;
}

double System::single_contact_limit(DashpotTiming wall_dashpot) const {
  // The lightest sphere against another as light, and against each wall.
  const double m =
      particles.mass.empty() ? 0.0 : *std::min_element(particles.mass.begin(), particles.mass.end());
  const double r = particles.radius.empty() ? 0.0 : particles.min_radius();
  double dt = contact_critical_time_step(particle_law_.params(), 0.5 * m, 0.5 * r);
  for (const Wall& w : walls)
    dt = std::min(dt, contact_critical_time_step(w.law.params(), m, r, wall_dashpot));
  return dt;
}

double System::critical_time_step() const { return single_contact_limit(DashpotTiming::lagged); }

void System::set_time_step(double dt) {
  if (!(dt > 0.0) || !std::isfinite(dt))
    throw InputError("time_step", fmt::format("must be a positive number of seconds, got {}", dt));
  if (particles.size() > 0) {
    const double limit = single_contact_limit(wall_dashpot_);
    if (dt > limit)
      throw InputError(
          "time_step",
          fmt::format("{:.4g} s is above the stability limit {:.4g} s of the stiffest "
                      "and lightest contact; use at most {:.4g} s",
                      dt, limit, default_time_step_safety(wall_dashpot_) * critical_time_step()));
  }
  dt_ = dt;
}

void System::set_time_step_from_safety(double safety) {
  if (!(safety > 0.0 && safety <= 1.0))
    throw InputError("time_step_safety", fmt::format("must be in (0, 1], got {}", safety));
  set_time_step(safety * critical_time_step());
}

void System::step() {
  kick_and_drift();
  for (Wall& w : walls)
    if (w.motion) w.motion->advance(w, time_ + dt_, dt_);
  if (needs_rebuild()) rebuild_neighbors();
  forces(/*then_kick=*/true);
  time_ += dt_;
  ++steps_;
}

void System::compute_forces() {
  if (needs_rebuild()) rebuild_neighbors();
  forces(/*then_kick=*/false);
}

}  // namespace drpack
