// A triaxial specimen's cylindrical mould: one curved side wall of radius lx / 2 about the
// vertical axis through (lx/2, ly/2); lx = ly is its diameter.
#include <cmath>

#include "drpack/analysis/container.hpp"
#include "drpack/core/units.hpp"

namespace drpack {

namespace {
class CylinderShape final : public ContainerShape {
 public:
  const char* name() const override { return "cylinder"; }
  bool round() const override { return true; }
  double cross_section(const Container& c) const override { return units::pi * c.radius() * c.radius(); }
  double side_gap(const Container& c, const Vec3& x) const override {
    return c.radius() - std::hypot(x.x - 0.5 * c.lx, x.y - 0.5 * c.ly);
  }
  // The square inscribed in the inset circle.
  Box3 inset(const Container& c, double margin, double z_lo, double z_hi) const override {
    const double half = (c.radius() - margin) / std::sqrt(2.0);
    const Vec3 o = c.axis();
    return {{o.x - half, o.y - half, z_lo}, {o.x + half, o.y + half, z_hi}};
  }
  std::vector<SideWall> side_walls(const Container& c) const override {
    SideWall mould;
    mould.name = "mould";
    mould.cylinder = true;
    mould.axis = c.axis();
    mould.radius = c.radius();
    mould.area = 2.0 * units::pi * c.radius() * c.lz;
    return {mould};
  }
  double deepest_wall_distance(const Container& c) const override { return c.radius(); }
  // A coaxial cylinder of radius R - d.
  InnerRegion inner_region(const Container& c, double d, double z_lo, double z_hi,
                           std::span<const Vec3> positions, std::span<const double> radii) const override {
    const Cylinder3 inner{c.axis(), c.radius() - d, z_lo, z_hi};
    return {inner.volume(), solid_volume_in_cylinder(positions, radii, inner)};
  }
  const char* core_words() const override { return "square prism inscribed in the cylinder"; }
};
}  // namespace

const ContainerShape& cylinder_shape() {
  static const CylinderShape shape;
  return shape;
}

}  // namespace drpack
