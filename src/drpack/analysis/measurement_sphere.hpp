#pragma once
// Measurement spheres as in PFC: porosity from the exact solid volume inside the sphere (lens
// volumes for the particles its surface cuts), mean CN of the particles whose centres lie inside.
#include <span>
#include <vector>

#include "drpack/analysis/region_volume.hpp"
#include "drpack/core/vec3.hpp"

namespace drpack {

struct MeasurementSphere {
  Vec3 centre;
  double radius = 0.0;
};

struct SphereMeasurement {
  double diameter = 0.0;             // m
  double porosity = 1.0;             // eq. (5) with exact partial volumes
  double coordination_number = 0.0;  // eq. (6), mean over centres inside
  std::size_t particles = 0;         // centres inside
};

// Volume of the particle sphere (radius r) that lies inside the measurement sphere (radius R)
// when their centres are a distance d apart: the two-sphere lens.
double lens_volume(double R, double r, double d);

// What a reading adds up over the spheres (so that parts of a packing can be added before it is
// finished): the solid volume inside, the centres inside and their CN.
struct SphereSums {
  double solid = 0.0, inside = 0.0, cn = 0.0;
};
SphereSums sphere_sums(std::span<const Vec3> positions, std::span<const double> radii,
                       std::span<const int> contacts, const MeasurementSphere& sphere);
SphereMeasurement sphere_from_sums(const SphereSums& sums, const MeasurementSphere& sphere);

// contacts[i]: the CN of particle i (analysis/coordination.hpp); may be empty (CN not reported).
SphereMeasurement measure(std::span<const Vec3> positions, std::span<const double> radii,
                          std::span<const int> contacts, const MeasurementSphere& sphere);

// The spread (standard deviation) of the reading of one sphere of `radius` over `samples`
// positions with the sphere wholly inside `allowed`, placed by a Halton sequence so that the same
// packing always gives the same number: the standard error of a single sphere's porosity as a
// measure of the specimen's. NaN when the sphere does not fit in `allowed`.
double sphere_porosity_spread(std::span<const Vec3> positions, std::span<const double> radii,
                              const Box3& allowed, double radius, int samples = 256);

}  // namespace drpack
