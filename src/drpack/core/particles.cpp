#include "drpack/core/particles.hpp"

#include <algorithm>
#include <numeric>

#include "drpack/core/units.hpp"

namespace drpack {

std::size_t ParticleStore::add(const Vec3& pos, double sphere_radius, double density,
                               const Vec3& vel) {
  const double m = density * 4.0 / 3.0 * units::pi * sphere_radius * sphere_radius * sphere_radius;
  position.push_back(pos);
  velocity.push_back(vel);
  angular_velocity.push_back({});
  force.push_back({});
  torque.push_back({});
  radius.push_back(sphere_radius);
  mass.push_back(m);
  inv_mass.push_back(1.0 / m);
  inv_inertia.push_back(1.0 / (0.4 * m * sphere_radius * sphere_radius));
  id.push_back(static_cast<std::uint32_t>(id.size()));
  return size() - 1;
}

void ParticleStore::reserve(std::size_t n) {
  for (auto* v : {&position, &velocity, &angular_velocity, &force, &torque}) v->reserve(n);
  for (auto* v : {&radius, &mass, &inv_mass, &inv_inertia}) v->reserve(n);
  id.reserve(n);
}

double ParticleStore::total_mass() const { return std::accumulate(mass.begin(), mass.end(), 0.0); }

double ParticleStore::solid_volume() const {
  double v = 0.0;
  for (double r : radius) v += r * r * r;
  return 4.0 / 3.0 * units::pi * v;
}

double ParticleStore::min_radius() const {
  return radius.empty() ? 0.0 : *std::min_element(radius.begin(), radius.end());
}
double ParticleStore::max_radius() const {
  return radius.empty() ? 0.0 : *std::max_element(radius.begin(), radius.end());
}

}  // namespace drpack
