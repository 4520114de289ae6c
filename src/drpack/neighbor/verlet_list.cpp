#include "drpack/neighbor/verlet_list.hpp"

#include <algorithm>

#include "drpack/neighbor/cell_grid.hpp"

namespace drpack {

long NeighborList::find(std::uint32_t i, std::uint32_t j) const {
  const auto* first = index.data() + start[i];
  const auto* last = index.data() + start[i + 1];
  const auto* it = std::lower_bound(first, last, j);
  return (it != last && *it == j) ? static_cast<long>(it - index.data()) : -1;
}

namespace {

bool within(const Vec3& a, double ra, const Vec3& b, double rb, double skin, const PeriodicCell& cell) {
  const double cut = ra + rb + skin;
  return norm2(cell.minimum_image(b - a)) < cut * cut;
}

}  // namespace

void build_half_list(std::span<const Vec3> positions, std::span<const double> radii, double skin,
                     NeighborList& out, const PeriodicCell& cell) {
  const std::size_t n = positions.size();
  double r_max = 0.0;
  for (double r : radii) r_max = std::max(r_max, r);
  CellGrid grid;
  grid.build(positions, 2.0 * r_max + skin, cell);

  // Two passes (count, then fill) so rows can be built in parallel into one array.
  out.start.assign(n + 1, 0);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t count = 0;
    grid.for_each_near(positions[i], [&](std::uint32_t j) {
      if (j > i && within(positions[i], radii[i], positions[j], radii[j], skin, cell)) ++count;
    });
    out.start[i + 1] = count;
  }
  for (std::size_t i = 0; i < n; ++i) out.start[i + 1] += out.start[i];
  out.index.resize(out.start[n]);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t k = out.start[i];
    grid.for_each_near(positions[i], [&](std::uint32_t j) {
      if (j > i && within(positions[i], radii[i], positions[j], radii[j], skin, cell)) out.index[k++] = j;
    });
    std::sort(out.index.begin() + out.start[i], out.index.begin() + out.start[i + 1]);
  }
}

void build_half_list_brute_force(std::span<const Vec3> positions, std::span<const double> radii, double skin,
                                 NeighborList& out, const PeriodicCell& cell) {
  const std::size_t n = positions.size();
  out.start.assign(n + 1, 0);
  out.index.clear();
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j)
      if (within(positions[i], radii[i], positions[j], radii[j], skin, cell))
        out.index.push_back(static_cast<std::uint32_t>(j));
    out.start[i + 1] = static_cast<std::uint32_t>(out.index.size());
  }
}

}  // namespace drpack
