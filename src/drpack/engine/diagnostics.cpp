// What the engine reports about the contacts of its specimen (their forces, the elastic energy,
// the deepest overlap), and the messages of a run that blew up.
#include "drpack/engine/own_engine.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/physics/contact_geometry.hpp"

namespace drpack {

[[noreturn]] void OwnEngine::throw_not_finite() const {
  throw SimulationError(
      fmt::format("the run blew up at t = {:.6g} s (step {}): a velocity is not finite; reduce the time step",
                  s_->time, s_->steps));
}

template <class Visit>
void OwnEngine::for_each_pair_contact(Visit&& visit) const {
  const auto& x = s_->particles.position;
  const auto& r = s_->particles.radius;
  for (std::size_t i = 0; i < pairs_.rows(); ++i)
    for (std::uint32_t k = pairs_.start[i]; k < pairs_.start[i + 1]; ++k) {
      const std::uint32_t j = pairs_.index[k];
      const Vec3 d = s_->cell.minimum_image(x[j] - x[i]);
      const double d2 = norm2(d);
      if (d2 >= (r[i] + r[j]) * (r[i] + r[j])) continue;
      visit(i, j, k, d, sphere_sphere(d, d2, r[i], r[j]));
    }
}

template <class Visit>
void OwnEngine::for_each_wall_contact(Visit&& visit) const {
  const auto& x = s_->particles.position;
  const auto& r = s_->particles.radius;
  for (std::size_t wi = 0; wi < s_->walls.size() && wi < wall_contacts_.size(); ++wi) {
    const std::vector<std::uint32_t>& candidates = wall_contacts_[wi].candidates;
    for (std::size_t c = 0; c < candidates.size(); ++c) {
      const std::uint32_t i = candidates[c];
      const ContactGeometry g = s_->walls[wi].contact(x[i], r[i]);
      if (g.overlap > 0.0) visit(wi, c, i, g);
    }
  }
}

double OwnEngine::max_overlap_ratio() const {
  double worst = 0.0;
  const auto& r = s_->particles.radius;
  for_each_pair_contact(
      [&](std::size_t i, std::uint32_t j, std::uint32_t, const Vec3&, const ContactGeometry& g) {
        worst = std::max(worst, g.overlap / std::min(r[i], r[j]));
      });
  for_each_wall_contact([&](std::size_t, std::size_t, std::uint32_t i, const ContactGeometry& g) {
    worst = std::max(worst, g.overlap / r[i]);
  });
  return worst;
}

[[noreturn]] void OwnEngine::throw_too_deep() const {
  throw SimulationError(
      fmt::format("the run blew up at t = {:.6g} s (step {}): an overlap reached {:.3g} of a radius (limit "
                  "{:.3g}); reduce the time step or the loading rate",
                  s_->time, s_->steps, max_overlap_ratio(), s_->limits.max_overlap_fraction));
}

double OwnEngine::elastic_energy(const SpecimenState& specimen) const {
  require_bound(specimen);
  double e = 0.0;
  const auto& r = s_->particles.radius;
  for_each_pair_contact(
      [&](std::size_t i, std::uint32_t j, std::uint32_t, const Vec3&, const ContactGeometry& g) {
        e += s_->particle_law.elastic_energy(g.overlap, r[i] * r[j] / (r[i] + r[j]));
      });
  for_each_wall_contact([&](std::size_t wi, std::size_t, std::uint32_t i, const ContactGeometry& g) {
    e += s_->walls[wi].law.elastic_energy(g.overlap, r[i]);
  });
  return e;
}

std::vector<ContactForce> OwnEngine::contact_forces(const SpecimenState& specimen) const {
  require_bound(specimen);
  std::vector<ContactForce> out;
  const auto& v = s_->particles.velocity;
  const auto& w = s_->particles.angular_velocity;
  const auto& r = s_->particles.radius;
  // A copy of each spring: dt = 0 reads the law without advancing it.
  for_each_pair_contact(
      [&](std::size_t i, std::uint32_t j, std::uint32_t k, const Vec3& d, const ContactGeometry& g) {
        Vec3 spring = pair_spring_[k];
        const Vec3 v_rel = contact_relative_velocity(g, v[i], w[i], v[j], w[j]);
        const ContactResult res =
            s_->particle_law.evaluate(g, v_rel, pair_sqrt_mass_[k], r[i] * r[j] / (r[i] + r[j]), spring, 0.0);
        out.push_back({static_cast<std::uint32_t>(i), -1, d, res.force});
      });
  for_each_wall_contact([&](std::size_t wi, std::size_t c, std::uint32_t i, const ContactGeometry& g) {
    const Wall& wall = s_->walls[wi];
    Vec3 spring = wall_contacts_[wi].spring[c];
    const Vec3 v_rel = contact_relative_velocity(g, v[i], w[i], wall.normal * wall.velocity, {});
    const ContactResult res = wall.law.evaluate(g, v_rel, wall_contacts_[wi].sqrt_mass[c], r[i], spring, 0.0);
    out.push_back({i, static_cast<int>(wi), g.normal * (r[i] - g.overlap), res.force});
  });
  return out;
}

}  // namespace drpack
