#pragma once
// A uniform grid of cubic cells over the bounding box of a set of points, filled by a counting
// sort: the particles of cell c are cell_particles[cell_start[c] .. cell_start[c+1]), in
// increasing index order, so every traversal is deterministic.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "drpack/core/vec3.hpp"

namespace drpack {

class CellGrid {
 public:
  // cell_size must be at least the largest interaction distance.
  void build(std::span<const Vec3> positions, double cell_size);

  int cells(int axis) const { return dims_[axis]; }
  int cell_of(const Vec3& p) const;
  int coord(const Vec3& p, int axis) const;
  int flat(int cx, int cy, int cz) const { return (cz * dims_[1] + cy) * dims_[0] + cx; }
  std::span<const std::uint32_t> particles_in(int cell) const {
    return {cell_particles_.data() + cell_start_[cell], cell_particles_.data() + cell_start_[cell + 1]};
  }

  // Every point, cell by cell (z slowest): an order that keeps neighbours close in memory.
  std::span<const std::uint32_t> cell_order() const { return cell_particles_; }

  // Calls fn(j) for every point in the 27 cells around p (p's own cell included).
  template <class Fn>
  void for_each_near(const Vec3& p, Fn&& fn) const {
    const int cx = coord(p, 0), cy = coord(p, 1), cz = coord(p, 2);
    for (int z = std::max(cz - 1, 0); z <= std::min(cz + 1, dims_[2] - 1); ++z)
      for (int y = std::max(cy - 1, 0); y <= std::min(cy + 1, dims_[1] - 1); ++y)
        for (int x = std::max(cx - 1, 0); x <= std::min(cx + 1, dims_[0] - 1); ++x)
          for (std::uint32_t j : particles_in(flat(x, y, z))) fn(j);
  }

 private:
  Vec3 origin_{};
  double inv_cell_ = 1.0;
  int dims_[3] = {1, 1, 1};
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_particles_;
};

}  // namespace drpack
