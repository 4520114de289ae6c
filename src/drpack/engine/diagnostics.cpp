// What the system reports about itself: energies, the unbalanced force, and the messages of a
// run that blew up.
#include "drpack/engine/system.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "drpack/core/error.hpp"

namespace drpack {

[[noreturn]] void System::throw_not_finite() const {
  throw SimulationError(
      fmt::format("the run blew up at t = {:.6g} s (step {}): a velocity is not finite; reduce the time step",
                  time_, steps_));
}

double System::max_overlap_ratio() const {
  double worst = 0.0;
  const auto& x = particles.position;
  const auto& r = particles.radius;
  for (std::size_t i = 0; i < pairs_.rows(); ++i)
    for (std::uint32_t j : pairs_.row(i))
      worst = std::max(worst, (r[i] + r[j] - norm(x[j] - x[i])) / std::min(r[i], r[j]));
  for (const Wall& w : walls)
    for (std::size_t i = 0; i < particles.size(); ++i)
      worst = std::max(worst, (r[i] - (dot(w.normal, x[i]) - w.offset)) / r[i]);
  return worst;
}

[[noreturn]] void System::throw_too_deep() const {
  throw SimulationError(
      fmt::format("the run blew up at t = {:.6g} s (step {}): an overlap reached {:.3g} of a radius (limit "
                  "{:.3g}); reduce the time step or the loading rate",
                  time_, steps_, max_overlap_ratio(), limits.max_overlap_fraction));
}

double System::kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    e += 0.5 * particles.mass[i] * norm2(particles.velocity[i]);
    e += 0.5 / particles.inv_inertia[i] * norm2(particles.angular_velocity[i]);
  }
  return e;
}

double System::translational_kinetic_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    e += 0.5 * particles.mass[i] * norm2(particles.velocity[i]);
  return e;
}

double System::potential_energy() const {
  double e = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    e -= particles.mass[i] * dot(gravity, particles.position[i]);
  return e;
}

double System::elastic_energy() const {
  double e = 0.0;
  const double kn = particle_law_.params().normal_stiffness;
  for (std::size_t i = 0; i < pairs_.rows(); ++i)
    for (std::uint32_t j : pairs_.row(i)) {
      const double overlap =
          particles.radius[i] + particles.radius[j] - norm(particles.position[j] - particles.position[i]);
      if (overlap > 0.0) e += 0.5 * kn * overlap * overlap;
    }
  for (const Wall& w : walls)
    for (std::size_t i = 0; i < particles.size(); ++i) {
      const double overlap = particles.radius[i] - (dot(w.normal, particles.position[i]) - w.offset);
      if (overlap > 0.0) e += 0.5 * w.law.params().normal_stiffness * overlap * overlap;
    }
  return e;
}

double System::unbalanced_force_ratio() const {
  double unbalanced = 0.0, weight = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    unbalanced += norm(particles.force[i] + gravity * particles.mass[i]);
    weight += particles.mass[i] * norm(gravity);
  }
  return weight > 0.0 ? unbalanced / weight : 0.0;
}

}  // namespace drpack
