// The paper's box: four plane side walls at x = 0, lx and y = 0, ly.
#include <algorithm>

#include "drpack/analysis/container.hpp"

namespace drpack {

namespace {
class BoxShape final : public ContainerShape {
 public:
  const char* name() const override { return "box"; }
  double side_gap(const Container& c, const Vec3& x) const override {
    return std::min({x.x, c.lx - x.x, x.y, c.ly - x.y});
  }
  Box3 inset(const Container& c, double margin, double z_lo, double z_hi) const override {
    return {{margin, margin, z_lo}, {c.lx - margin, c.ly - margin, z_hi}};
  }
  std::vector<SideWall> side_walls(const Container& c) const override {
    const auto plane = [](const char* name, Vec3 normal, double offset, double area) {
      SideWall w;
      w.name = name;
      w.normal = normal;
      w.offset = offset;
      w.area = area;
      return w;
    };
    return {plane("x-", {1, 0, 0}, 0.0, c.ly * c.lz), plane("x+", {-1, 0, 0}, -c.lx, c.ly * c.lz),
            plane("y-", {0, 1, 0}, 0.0, c.lx * c.lz), plane("y+", {0, -1, 0}, -c.ly, c.lx * c.lz)};
  }
  double deepest_wall_distance(const Container& c) const override { return 0.5 * std::min(c.lx, c.ly); }
  InnerRegion inner_region(const Container& c, double d, double z_lo, double z_hi,
                           std::span<const Vec3> positions, std::span<const double> radii) const override {
    const Box3 b = inset(c, d, z_lo, z_hi);
    return {b.volume(), solid_volume_in_box(positions, radii, b)};
  }
  const char* core_words() const override { return "box"; }
};
}  // namespace

const ContainerShape& box_shape() {
  static const BoxShape shape;
  return shape;
}

}  // namespace drpack
