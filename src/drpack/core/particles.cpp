#include "drpack/core/particles.hpp"

#include <algorithm>
#include <numeric>

#include "drpack/core/units.hpp"

namespace drpack {

std::size_t ParticleStore::add(const Vec3& pos, double sphere_radius, double density, const Vec3& vel) {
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
  for_each_field([n](auto& field) { field.reserve(n); });
}

namespace {
// Sums in ascending order, so the result does not depend on the order the particles are stored
// in: a resumed stage (whose store may be ordered differently) sees bitwise the same totals, and
// a stop decision at a tolerance's edge cannot flip on the last bit.
double order_free_sum(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return std::accumulate(v.begin(), v.end(), 0.0);
}
}  // namespace

double ParticleStore::total_mass() const { return order_free_sum(mass); }

double ParticleStore::solid_volume() const {
  std::vector<double> cubes(radius.size());
  std::transform(radius.begin(), radius.end(), cubes.begin(), [](double r) { return r * r * r; });
  return 4.0 / 3.0 * units::pi * order_free_sum(std::move(cubes));
}

double ParticleStore::min_radius() const {
  return radius.empty() ? 0.0 : *std::min_element(radius.begin(), radius.end());
}
double ParticleStore::max_radius() const {
  return radius.empty() ? 0.0 : *std::max_element(radius.begin(), radius.end());
}

}  // namespace drpack
