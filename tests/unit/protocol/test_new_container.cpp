// docs/architecture.md's recipe "Add a container", followed once: a channel (plane walls at
// x = 0 and lx, periodic along y) is one class here, and the placement, the specimen's walls, its
// periodic cell and the time loop take it without a change anywhere else.
#include <gtest/gtest.h>

#include <algorithm>

#include "drpack/engine/own_engine.hpp"
#include "drpack/protocol/generate.hpp"
#include "drpack/protocol/specimen.hpp"

namespace drpack {
namespace {

class ChannelShape final : public ContainerShape {
 public:
  const char* name() const override { return "channel"; }
  double side_gap(const Container& c, const Vec3& x) const override { return std::min(x.x, c.lx - x.x); }
  Box3 inset(const Container& c, double margin, double z_lo, double z_hi) const override {
    return {{margin, 0.0, z_lo}, {c.lx - margin, c.ly, z_hi}};
  }
  std::vector<SideWall> side_walls(const Container& c) const override {
    SideWall lo, hi;
    lo.name = "x-", lo.normal = {1, 0, 0}, lo.offset = 0.0, lo.area = c.ly * c.lz;
    hi.name = "x+", hi.normal = {-1, 0, 0}, hi.offset = -c.lx, hi.area = c.ly * c.lz;
    return {lo, hi};
  }
  PeriodicCell periodic_cell(const Container& c) const override { return PeriodicCell{0.0, c.ly}; }
  double deepest_wall_distance(const Container& c) const override { return 0.5 * c.lx; }
  InnerRegion inner_region(const Container& c, double d, double z_lo, double z_hi,
                           std::span<const Vec3> positions, std::span<const double> radii) const override {
    const Box3 b = inset(c, d, z_lo, z_hi);
    return {b.volume(), solid_volume_in_box(positions, radii, b)};
  }
  const char* core_words() const override { return "channel"; }
};

TEST(ContainerShape, ANewShapeIsOneClass) {
  static const ChannelShape channel;
  Container box{0.02, 0.02, 0.06};
  box.shape = &channel;
  const ParticleStore placed = place_spheres(
      Grading({{1.5e-3, 0.0}, {2.5e-3, 100.0}}, GradingInterpolation::log_size), box, 2650.0, {});
  ASSERT_GT(placed.size(), 100u);
  SpecimenState s = make_container_specimen(placed, box, Material{}, EngineSettings{});
  OwnEngine engine;
  std::vector<std::string> walls;
  for (const Wall& w : s.walls) walls.push_back(w.name);
  EXPECT_EQ(walls, (std::vector<std::string>{"x-", "x+", floor_wall, lid_wall}));
  EXPECT_TRUE(s.cell.periodic(1));
  EXPECT_FALSE(s.cell.periodic(0));
  // Falling under gravity: the walls hold the spheres in x, the cell wraps them in y.
  engine.advance(s, 2000);
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    const Vec3& x = s.particles.position[i];
    EXPECT_GT(x.x, 0.0) << i;
    EXPECT_LT(x.x, box.lx) << i;
  }
}

}  // namespace
}  // namespace drpack
