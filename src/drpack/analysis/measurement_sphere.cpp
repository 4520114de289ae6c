#include "drpack/analysis/measurement_sphere.hpp"

#include <algorithm>
#include <cmath>

#include "drpack/core/units.hpp"

namespace drpack {

double lens_volume(double R, double r, double d) {
  const double pi = units::pi;
  if (d >= R + r) return 0.0;
  if (d <= R - r) return 4.0 / 3.0 * pi * r * r * r;  // wholly inside
  if (d <= r - R) return 4.0 / 3.0 * pi * R * R * R;  // the particle swallows the sphere
  const double s = R + r - d;
  return pi * s * s * (d * d + 2.0 * d * r - 3.0 * r * r + 2.0 * d * R + 6.0 * r * R - 3.0 * R * R) /
         (12.0 * d);
}

SphereMeasurement measure(std::span<const Vec3> positions, std::span<const double> radii,
                          std::span<const int> contacts, const MeasurementSphere& sphere) {
  double solid = 0.0;
  long cn_sum = 0;
  std::size_t inside = 0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const double d = norm(positions[i] - sphere.centre);
    if (d >= sphere.radius + radii[i]) continue;
    solid += lens_volume(sphere.radius, radii[i], d);
    if (d < sphere.radius) {
      ++inside;
      if (!contacts.empty()) cn_sum += contacts[i];
    }
  }
  SphereMeasurement m;
  m.diameter = 2.0 * sphere.radius;
  const double volume = 4.0 / 3.0 * units::pi * std::pow(sphere.radius, 3);
  m.porosity = 1.0 - solid / volume;
  m.particles = inside;
  m.coordination_number = inside > 0 ? static_cast<double>(cn_sum) / inside : 0.0;
  return m;
}

}  // namespace drpack
