#pragma once
// A uniform grid of cubic cells over the bounding box of a set of points, filled by a counting
// sort: the particles of cell c are cell_particles[cell_start[c] .. cell_start[c+1]), in
// increasing index order, so every traversal is deterministic. Along a periodic axis the grid
// spans the period exactly and its neighbour cells wrap around.
#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "drpack/core/periodic_cell.hpp"
#include "drpack/core/vec3.hpp"

namespace drpack {

// The cells next to cell c (c included) along an axis of n cells, each once: clipped at the ends,
// or wrapped when the axis is periodic (an axis of one or two cells then has only those).
struct AxisNeighbors {
  int cell[3] = {0, 0, 0};
  int count = 0;
};
inline AxisNeighbors axis_neighbors(int c, int n, bool periodic) {
  AxisNeighbors a;
  if (periodic && n <= 3) {
    for (int k = 0; k < n; ++k) a.cell[a.count++] = k;
    return a;
  }
  for (int k = c - 1; k <= c + 1; ++k) {
    if (periodic)
      a.cell[a.count++] = (k + n) % n;
    else if (k >= 0 && k < n)
      a.cell[a.count++] = k;
  }
  return a;
}

class CellGrid {
 public:
  // cell_size must be at least the largest interaction distance.
  void build(std::span<const Vec3> positions, double cell_size, const PeriodicCell& cell = {});

  int cells(int axis) const { return dims_[axis]; }
  int cell_of(const Vec3& p) const;
  int coord(const Vec3& p, int axis) const;
  int flat(int cx, int cy, int cz) const { return (cz * dims_[1] + cy) * dims_[0] + cx; }
  std::span<const std::uint32_t> particles_in(int cell) const {
    return {cell_particles_.data() + cell_start_[cell], cell_particles_.data() + cell_start_[cell + 1]};
  }

  // Every point, cell by cell (z slowest): an order that keeps neighbours close in memory.
  std::span<const std::uint32_t> cell_order() const { return cell_particles_; }

  // Calls fn(j) for every point in the 27 cells around p (p's own cell included; fewer at a
  // clipped edge or across a short period), each point once.
  template <class Fn>
  void for_each_near(const Vec3& p, Fn&& fn) const {
    const AxisNeighbors nx = axis_neighbors(coord(p, 0), dims_[0], cell_.periodic(0));
    const AxisNeighbors ny = axis_neighbors(coord(p, 1), dims_[1], cell_.periodic(1));
    const AxisNeighbors nz = axis_neighbors(coord(p, 2), dims_[2], false);
    for (int z = 0; z < nz.count; ++z)
      for (int y = 0; y < ny.count; ++y)
        for (int x = 0; x < nx.count; ++x)
          for (std::uint32_t j : particles_in(flat(nx.cell[x], ny.cell[y], nz.cell[z]))) fn(j);
  }

 private:
  PeriodicCell cell_;
  Vec3 origin_{};
  double inv_cell_[3] = {1.0, 1.0, 1.0};
  int dims_[3] = {1, 1, 1};
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_particles_;
};

}  // namespace drpack
