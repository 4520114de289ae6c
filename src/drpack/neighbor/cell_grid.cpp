#include "drpack/neighbor/cell_grid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace drpack {

namespace {
// Caps the grid so a stray particle far from the rest cannot ask for billions of cells.
constexpr long max_cells = 1L << 24;
}  // namespace

void CellGrid::build(std::span<const Vec3> positions, double cell_size, const PeriodicCell& cell) {
  cell_ = cell;
  Vec3 lo{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
          std::numeric_limits<double>::max()};
  Vec3 hi = -lo;
  for (const Vec3& p : positions) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  if (positions.empty()) lo = hi = {};
  origin_ = lo;
  // Cells along an axis, in double (a far outlier must not overflow the count). A periodic axis
  // divides its period evenly, into cells at least `size` wide.
  const auto cells_along = [&](int a, double size) {
    if (cell.periodic(a)) return std::max(1.0, std::floor(cell.period(a) / size));
    return std::floor((hi[a] - lo[a]) / size) + 1.0;
  };
  double size = cell_size;
  while (cells_along(0, size) * cells_along(1, size) * cells_along(2, size) > static_cast<double>(max_cells))
    size *= 2.0;  // coarser cells stay correct, only slower
  for (int a = 0; a < 3; ++a) {
    dims_[a] = std::max(1, static_cast<int>(cells_along(a, size)));
    inv_cell_[a] = cell.periodic(a) ? dims_[a] / cell.period(a) : 1.0 / size;
  }

  const int n_cells = dims_[0] * dims_[1] * dims_[2];
  cell_start_.assign(n_cells + 1, 0);
  std::vector<int> home(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) {
    home[i] = cell_of(positions[i]);
    ++cell_start_[home[i] + 1];
  }
  for (int c = 0; c < n_cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_particles_.resize(positions.size());
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t i = 0; i < positions.size(); ++i)
    cell_particles_[fill[home[i]]++] = static_cast<std::uint32_t>(i);
}

int CellGrid::coord(const Vec3& p, int axis) const {
  if (cell_.periodic(axis)) {  // positions may have drifted out of [0, L) since they were wrapped
    const int c = static_cast<int>(std::floor(p[axis] * inv_cell_[axis]));
    return ((c % dims_[axis]) + dims_[axis]) % dims_[axis];
  }
  const int c = static_cast<int>((p[axis] - origin_[axis]) * inv_cell_[axis]);
  return std::clamp(c, 0, dims_[axis] - 1);
}

int CellGrid::cell_of(const Vec3& p) const { return flat(coord(p, 0), coord(p, 1), coord(p, 2)); }

}  // namespace drpack
