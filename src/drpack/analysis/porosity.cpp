#include "drpack/analysis/porosity.hpp"

#include <algorithm>

#include "drpack/core/units.hpp"

namespace drpack {

double solid_volume_below(std::span<const Vec3> positions, std::span<const double> radii, double height) {
  double v = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) {
    const double r = radii[i];
    const double t = std::clamp(height - (positions[i].z - r), 0.0, 2.0 * r);  // cap height
    v += units::pi * t * t * (3.0 * r - t) / 3.0;
  }
  return v;
}

double bulk_porosity(std::span<const Vec3> positions, std::span<const double> radii, const Container& box,
                     double height) {
  return 1.0 - solid_volume_below(positions, radii, height) / (box.cross_section() * height);
}

double bed_height(std::span<const Vec3> positions, std::span<const double> radii) {
  double h = 0.0;
  for (std::size_t i = 0; i < positions.size(); ++i) h = std::max(h, positions[i].z + radii[i]);
  return h;
}

}  // namespace drpack
