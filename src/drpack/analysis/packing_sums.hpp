#pragma once
// What a stage samples and checks of a packing (the stated sphere's porosity and CN, the core's
// porosity and its error) as sums over its spheres: each part of a packing (an MPI rank's own
// atoms) adds up its own spheres where they are, the parts' sums are added, and the measures are
// finished from the total (../shared/STYLE.md, "Observables are sums"). measure_primary and
// measure_core_porosity are the same sums over a whole packing.
#include <cstddef>
#include <span>
#include <type_traits>
#include <vector>

#include "drpack/analysis/core_porosity.hpp"
#include "drpack/analysis/measurement_sphere.hpp"
#include "drpack/core/periodic_cell.hpp"

namespace drpack {

// Plain numbers, so that one rank can send it to the others as bytes.
struct PackingSumsRequest {
  PeriodicCell cell;   // the images of each sphere within `reach` of a lateral face are its own
  double reach = 0.0;  // d_max
  bool sphere = false;
  MeasurementSphere measurement_sphere;
  double cn_tolerance = 0.0;  // m: a contact's largest gap (the sphere's CN)
  bool core = false;
  Box3 core_region;
  BlockLayout layout;
  std::size_t size() const;  // of its sums
};
static_assert(std::is_trivially_copyable_v<PackingSumsRequest>);

// The sums over the spheres given and their lateral images; contacts[i] is sphere i's CN (with
// every sphere of the packing, not only this part's), empty when the request has no sphere.
std::vector<double> packing_sums(std::span<const Vec3> positions, std::span<const double> radii,
                                 std::span<const int> contacts, const PackingSumsRequest& request);

// The measures, from the sums added over every part.
SphereMeasurement sphere_from_sums(std::span<const double> sums, const PackingSumsRequest& request);
CoreMeasurement core_from_sums(std::span<const double> sums, const PackingSumsRequest& request);

}  // namespace drpack
