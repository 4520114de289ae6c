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

SphereSums sphere_sums(std::span<const Vec3> positions, std::span<const double> radii,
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
  return {solid, static_cast<double>(inside), static_cast<double>(cn_sum)};
}

SphereMeasurement sphere_from_sums(const SphereSums& sums, const MeasurementSphere& sphere) {
  SphereMeasurement m;
  m.diameter = 2.0 * sphere.radius;
  const double volume = 4.0 / 3.0 * units::pi * std::pow(sphere.radius, 3);
  m.porosity = 1.0 - sums.solid / volume;
  m.particles = static_cast<std::size_t>(sums.inside);
  m.coordination_number = sums.inside > 0.0 ? sums.cn / sums.inside : 0.0;
  return m;
}

SphereMeasurement measure(std::span<const Vec3> positions, std::span<const double> radii,
                          std::span<const int> contacts, const MeasurementSphere& sphere) {
  return sphere_from_sums(sphere_sums(positions, radii, contacts, sphere), sphere);
}

namespace {
double halton(int index, int base) {
  double f = 1.0, r = 0.0;
  for (int i = index; i > 0; i /= base) {
    f /= base;
    r += f * (i % base);
  }
  return r;
}
}  // namespace

double sphere_porosity_spread(std::span<const Vec3> positions, std::span<const double> radii,
                              const Box3& allowed, double radius, int samples) {
  const Vec3 lo = allowed.lo + Vec3{radius, radius, radius}, hi = allowed.hi - Vec3{radius, radius, radius};
  if (!(hi.x >= lo.x && hi.y >= lo.y && hi.z >= lo.z) || samples < 2) return std::nan("");
  double sum = 0.0, sum_sq = 0.0;
  for (int k = 1; k <= samples; ++k) {
    const Vec3 c{lo.x + halton(k, 2) * (hi.x - lo.x), lo.y + halton(k, 3) * (hi.y - lo.y),
                 lo.z + halton(k, 5) * (hi.z - lo.z)};
    const double n = measure(positions, radii, {}, {c, radius}).porosity;
    sum += n;
    sum_sq += n * n;
  }
  const double mean = sum / samples;
  return std::sqrt(std::max(0.0, (sum_sq - samples * mean * mean) / (samples - 1)));
}

}  // namespace drpack
