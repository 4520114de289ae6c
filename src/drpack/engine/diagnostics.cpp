// What the system reports about itself: energies, the unbalanced force, and the messages of a
// run that blew up.
#include "drpack/engine/system.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/physics/contact_geometry.hpp"

namespace drpack {

[[noreturn]] void System::throw_not_finite() const {
  throw SimulationError(
      fmt::format("the run blew up at t = {:.6g} s (step {}): a velocity is not finite; reduce the time step",
                  time_, steps_));
}

template <class Visit>
void System::for_each_pair_contact(Visit&& visit) const {
  const auto& x = particles.position;
  const auto& r = particles.radius;
  for (std::size_t i = 0; i < pairs_.rows(); ++i)
    for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
      const std::uint32_t j = pairs_.index[k];
      const Vec3 d = periodic_.minimum_image(x[j] - x[i]);
      const double d2 = norm2(d);
      if (d2 >= (r[i] + r[j]) * (r[i] + r[j])) continue;
      visit(i, j, k, d, sphere_sphere(d, d2, r[i], r[j]));
    }
}

template <class Visit>
void System::for_each_wall_contact(Visit&& visit) const {
  const auto& x = particles.position;
  const auto& r = particles.radius;
  for (std::size_t wi = 0; wi < walls.size() && wi < wall_contacts_.size(); ++wi) {
    const std::vector<std::uint32_t>& candidates = wall_contacts_[wi].candidates;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const std::uint32_t i = candidates[c];
      const ContactGeometry g = walls[wi].contact(x[i], r[i]);
      if (g.overlap > 0.0) visit(wi, c, i, g);
    }
  }
}

double System::max_overlap_ratio() const {
  double worst = 0.0;
  const auto& r = particles.radius;
  for_each_pair_contact(
      [&](std::size_t i, std::uint32_t j, std::uint32_t, const Vec3&, const ContactGeometry& g) {
        worst = std::max(worst, g.overlap / std::min(r[i], r[j]));
      });
  for_each_wall_contact([&](std::size_t, std::size_t, std::uint32_t i, const ContactGeometry& g) {
    worst = std::max(worst, g.overlap / r[i]);
  });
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
  const auto& r = particles.radius;
  for_each_pair_contact(
      [&](std::size_t i, std::uint32_t j, std::uint32_t, const Vec3&, const ContactGeometry& g) {
        e += particle_law_.elastic_energy(g.overlap, r[i] * r[j] / (r[i] + r[j]));
      });
  for_each_wall_contact([&](std::size_t wi, std::size_t, std::uint32_t i, const ContactGeometry& g) {
    e += walls[wi].law.elastic_energy(g.overlap, r[i]);
  });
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

std::vector<ContactForce> System::contact_forces() const {
  if (pairs_.rows() != particles.size() || wall_contacts_.size() != walls.size())
    throw SimulationError("contact forces need current neighbour lists: compute the forces first");
  std::vector<ContactForce> out;
  const auto& v = particles.velocity;
  const auto& w = particles.angular_velocity;
  const auto& r = particles.radius;
  // A copy of each spring: dt = 0 reads the law without advancing it.
  for_each_pair_contact(
      [&](std::size_t i, std::uint32_t j, std::uint32_t k, const Vec3& d, const ContactGeometry& g) {
        Vec3 spring = pair_spring_[k];
        const Vec3 v_rel = contact_relative_velocity(g, v[i], w[i], v[j], w[j]);
        const ContactResult res =
            particle_law_.evaluate(g, v_rel, pair_sqrt_mass_[k], r[i] * r[j] / (r[i] + r[j]), spring, 0.0);
        out.push_back({static_cast<std::uint32_t>(i), -1, d, res.force});
      });
  for_each_wall_contact([&](std::size_t wi, std::size_t c, std::uint32_t i, const ContactGeometry& g) {
    const Wall& wall = walls[wi];
    Vec3 spring = wall_contacts_[wi].spring[c];
    const Vec3 v_rel = contact_relative_velocity(g, v[i], w[i], wall.normal * wall.velocity, {});
    const ContactResult res = wall.law.evaluate(g, v_rel, wall_contacts_[wi].sqrt_mass[c], r[i], spring, 0.0);
    out.push_back({i, static_cast<int>(wi), g.normal * (r[i] - g.overlap), res.force});
  });
  return out;
}

}  // namespace drpack
