#pragma once
// A laterally periodic specimen seen through its images: the spheres wrapped into the cell, then a
// copy, shifted by a period, of every sphere within `reach` of a lateral face (twice shifted near
// a corner). A region inside the cell [0, lx] x [0, ly] then holds every sphere part the periodic
// packing puts there, so the exact-volume measures (core, sphere, profiles) work unchanged.
#include <cstdint>
#include <span>
#include <vector>

#include "drpack/core/periodic_cell.hpp"

namespace drpack {

struct ImagedPacking {
  std::vector<Vec3> positions;  // the originals first, in their order
  std::vector<double> radii;
  std::vector<std::uint32_t> source;  // entry k is particle source[k] (itself for an original)
  std::size_t originals = 0;

  // A per-particle value (a CN) carried over to the images.
  template <class T>
  std::vector<T> spread(std::span<const T> per_original) const {
    std::vector<T> out(source.size());
    for (std::size_t k = 0; k < source.size(); ++k) out[k] = per_original[source[k]];
    return out;
  }
};

// `reach` at least the largest radius. Without periodic axes: the spheres as they are, no images.
ImagedPacking with_lateral_images(std::span<const Vec3> positions, std::span<const double> radii,
                                  const PeriodicCell& cell, double reach);

}  // namespace drpack
