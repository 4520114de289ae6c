// A laterally periodic cell: no side walls, periodic in x and y with periods lx and ly (a
// specimen cut from an unbounded layer).
#include <algorithm>
#include <limits>

#include "drpack/analysis/container.hpp"

namespace drpack {

namespace {
class PeriodicShape final : public ContainerShape {
 public:
  const char* name() const override { return "periodic"; }
  double side_gap(const Container&, const Vec3&) const override {
    return std::numeric_limits<double>::infinity();
  }
  // A periodic cell's images reach one d_max beyond its faces: a sphere kept inside the cell.
  double sideways_room(const Container& c, const Vec3& x) const override {
    return std::min({x.x, x.y, c.lx - x.x, c.ly - x.y});
  }
  // No side walls to keep from: the whole period.
  Box3 inset(const Container& c, double, double z_lo, double z_hi) const override {
    return {{0.0, 0.0, z_lo}, {c.lx, c.ly, z_hi}};
  }
  std::vector<SideWall> side_walls(const Container&) const override { return {}; }
  PeriodicCell periodic_cell(const Container& c) const override { return PeriodicCell{c.lx, c.ly}; }
  double placement_margin(double) const override { return 0.0; }
  double deepest_wall_distance(const Container&) const override { return 0.0; }
  InnerRegion inner_region(const Container&, double, double, double, std::span<const Vec3>,
                           std::span<const double>) const override {
    return {};
  }
  const char* core_words() const override { return "periodic cell's whole layer (no side walls)"; }
};
}  // namespace

const ContainerShape& periodic_shape() {
  static const PeriodicShape shape;
  return shape;
}

}  // namespace drpack
