#pragma once
// Bulk porosity of a whole specimen: the container volume below a height (the platen, or a
// stated level of a free-surface bed) against the solid volume below it (caps for cut spheres).
#include <limits>
#include <span>

#include "drpack/analysis/container.hpp"
#include "drpack/core/vec3.hpp"

namespace drpack {

// A measured porosity with its standard error (NaN where nothing measures it).
struct PorosityEstimate {
  double value = std::numeric_limits<double>::quiet_NaN();
  double standard_error = std::numeric_limits<double>::quiet_NaN();
};

double solid_volume_below(std::span<const Vec3> positions, std::span<const double> radii, double height);
double bulk_porosity(std::span<const Vec3> positions, std::span<const double> radii, const Container& box,
                     double height);
// The top of the bed: the highest sphere top.
double bed_height(std::span<const Vec3> positions, std::span<const double> radii);

}  // namespace drpack
