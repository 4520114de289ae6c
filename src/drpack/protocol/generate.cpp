#include "drpack/protocol/generate.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include <fmt/format.h>

#include "drpack/core/error.hpp"
#include "drpack/core/units.hpp"
#include "drpack/neighbor/cell_grid.hpp"

namespace drpack {

namespace {

// A coarse grid of placed spheres for the overlap test: cells of the largest diameter.
class PlacementGrid {
 public:
  PlacementGrid(const Container& box, double cell) : cell_(cell), periodic_(box.periodic_cell()) {
    n_[0] = std::max(1, static_cast<int>(box.lx / cell));
    n_[1] = std::max(1, static_cast<int>(box.ly / cell));
    n_[2] = std::max(1, static_cast<int>(box.lz / cell));
    cells_.resize(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2]);
  }
  bool overlaps(const ParticleStore& p, const Vec3& x, double r) const {
    const AxisNeighbors ni = axis_neighbors(coord(x.x, 0), n_[0], periodic_.periodic(0));
    const AxisNeighbors nj = axis_neighbors(coord(x.y, 1), n_[1], periodic_.periodic(1));
    const AxisNeighbors nk = axis_neighbors(coord(x.z, 2), n_[2], false);
    for (int k = 0; k < nk.count; ++k)
      for (int j = 0; j < nj.count; ++j)
        for (int i = 0; i < ni.count; ++i)
          for (std::uint32_t q : cells_[flat(ni.cell[i], nj.cell[j], nk.cell[k])]) {
            const double touch = r + p.radius[q];
            if (norm2(periodic_.minimum_image(p.position[q] - x)) < touch * touch) return true;
          }
    return false;
  }
  void insert(const Vec3& x, std::uint32_t index) {
    cells_[flat(coord(x.x, 0), coord(x.y, 1), coord(x.z, 2))].push_back(index);
  }

 private:
  int coord(double v, int axis) const { return std::clamp(static_cast<int>(v / cell_), 0, n_[axis] - 1); }
  std::size_t flat(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * n_[1] + j) * n_[0] + i;
  }
  double cell_;
  PeriodicCell periodic_;
  int n_[3];
  std::vector<std::vector<std::uint32_t>> cells_;
};

void validate(const Grading& grading, const Container& box, const PlacementSettings& s) {
  const double d_max = grading.max_size();
  for (auto [name, l] : {std::pair{"container.x", box.lx}, {"container.y", box.ly}, {"container.z", box.lz}})
    if (!(l > d_max))
      throw InputError(name, fmt::format("{} mm is not larger than the largest diameter {} mm", l / units::mm,
                                         d_max / units::mm));
  if (!(s.initial_porosity > 0.0 && s.initial_porosity < 1.0))
    throw InputError("placement.initial_porosity",
                     fmt::format("must be in (0, 1), got {}", s.initial_porosity));
  if (1.0 - s.initial_porosity > max_random_solid_fraction)
    throw InputError("placement.initial_porosity",
                     fmt::format("{} is too dense for random placement without overlap: the solid "
                                 "fraction {:.2f} exceeds {:.2f} (random sequential addition jams "
                                 "near 0.38); use at least {:.2f}",
                                 s.initial_porosity, 1.0 - s.initial_porosity, max_random_solid_fraction,
                                 1.0 - max_random_solid_fraction));
}

}  // namespace

ParticleStore place_spheres(const Grading& grading, const Container& box, double density,
                            const PlacementSettings& s) {
  validate(grading, box, s);
  Rng rng(s.seed);
  const double target_volume = (1.0 - s.initial_porosity) * box.cross_section() * box.lz;
  std::vector<double> diameters;
  double volume = 0.0;
  while (volume < target_volume) {
    const double d = grading.sample_diameter(rng);
    diameters.push_back(d);
    volume += units::pi / 6.0 * d * d * d;
  }
  std::sort(diameters.begin(), diameters.end(), std::greater<>());

  ParticleStore p;
  p.reserve(diameters.size());
  PlacementGrid grid(box, diameters.front());
  for (double d : diameters) {
    const double r = 0.5 * d;
    long attempt = 0;
    for (;; ++attempt) {
      if (attempt == s.max_attempts_per_sphere)
        throw InputError("placement.initial_porosity",
                         fmt::format("placement stalled after {} spheres ({} attempts for a {:.3f} "
                                     "mm sphere): porosity {} cannot be reached in this container",
                                     p.size(), attempt, d / units::mm, s.initial_porosity));
      const double side = box.shape->placement_margin(r);
      const Vec3 x{rng.uniform(side, box.lx - side), rng.uniform(side, box.ly - side),
                   rng.uniform(r, box.lz - r)};
      if (box.side_gap(x) < r || grid.overlaps(p, x, r)) continue;  // a cylinder: inside its wall
      grid.insert(x, static_cast<std::uint32_t>(p.add(x, r, density)));
      break;
    }
  }
  return p;
}

}  // namespace drpack
