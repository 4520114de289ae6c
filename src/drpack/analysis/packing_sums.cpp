#include "drpack/analysis/packing_sums.hpp"

#include "drpack/analysis/periodic_images.hpp"
#include "drpack/core/error.hpp"

namespace drpack {

namespace {
constexpr std::size_t sphere_size = 3;  // solid, centres inside, their CN
}

std::size_t PackingSumsRequest::size() const {
  return (sphere ? sphere_size : 0) + (core ? static_cast<std::size_t>(layout.count()) + 2 : 0);
}

std::vector<double> packing_sums(std::span<const Vec3> positions, std::span<const double> radii,
                                 std::span<const int> contacts, const PackingSumsRequest& request) {
  std::vector<double> sums;
  if (request.size() == 0) return sums;
  const ImagedPacking p = with_lateral_images(positions, radii, request.cell, request.reach);
  sums.reserve(request.size());
  if (request.sphere) {
    if (contacts.size() != positions.size())
      throw SimulationError("the sphere's sums need every sphere's CN");
    const SphereSums s =
        sphere_sums(p.positions, p.radii, p.spread<int>(contacts), request.measurement_sphere);
    sums.insert(sums.end(), {s.solid, s.inside, s.cn});
  }
  if (request.core) {
    const std::vector<double> core = core_sums(p.positions, p.radii, request.core_region, request.layout);
    sums.insert(sums.end(), core.begin(), core.end());
  }
  return sums;
}

SphereMeasurement sphere_from_sums(std::span<const double> sums, const PackingSumsRequest& request) {
  if (!request.sphere || sums.size() != request.size()) throw SimulationError("no sphere in these sums");
  return sphere_from_sums(SphereSums{sums[0], sums[1], sums[2]}, request.measurement_sphere);
}

CoreMeasurement core_from_sums(std::span<const double> sums, const PackingSumsRequest& request) {
  if (!request.core || sums.size() != request.size()) throw SimulationError("no core in these sums");
  return core_from_sums(sums.subspan(request.sphere ? sphere_size : 0), request.core_region, request.layout);
}

}  // namespace drpack
