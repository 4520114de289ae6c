// Claim: the mould's curved wall is the same contact law as a plane wall, along the radius.
// - a sphere thrown radially at it rebounds with the linear law's closed-form restitution and
//   contact duration (as on a plane: the law sees only the overlap and its rate);
// - a sphere pressed against it by a steady radial force settles at the static overlap F / k_n.
#include <gtest/gtest.h>

#include <cmath>

#include "drpack/physics/contact_params.hpp"
#include "support/builders.hpp"

namespace drpack::verify_cylinder_wall {
namespace {

constexpr double radius = 0.02, r = 2.0e-3, kn = 1.0e7;

SpecimenState sphere_in_mould(double b, const Vec3& x, const Vec3& v) {
  SpecimenState s;
  s.gravity = {};
  Wall mould;
  mould.name = "mould";
  mould.shape = WallShape::cylinder;
  mould.axis = {0, 0, 0};
  mould.radius = radius;
  mould.law = ContactLaw(test::contact(kn, 4.0e6, 0.0, b));
  s.walls.push_back(mould);
  s.particles.add(x, r, test::density, v);
  return s;
}

class CylinderWallImpact : public ::testing::TestWithParam<double> {};

TEST_P(CylinderWallImpact, RadialImpactMatchesTheClosedForm) {
  const double b = GetParam();
  // Along the diagonal, so that the radial direction is not an axis.
  const Vec3 out = Vec3{1.0, 1.0, 0.0} * (1.0 / std::sqrt(2.0));
  SpecimenState s = sphere_in_mould(b, out * (radius - r - 1e-6), out * 1.0);
  const double m = s.particles.mass[0];
  const double tc = contact_duration(kn, m, b);
  set_time_step(s, tc / 2000.0, DashpotTiming::centred);
  const test::WallImpact imp = test::bounce_off_wall(s, 200000, -out);
  const double e = restitution_from_damping_ratio(b);
  EXPECT_NEAR(imp.restitution, e, 0.01 * e);
  EXPECT_NEAR(imp.duration, tc, 0.01 * tc);
  // It comes back along the same radius: no tangential kick from a curved normal.
  const Vec3& v = s.particles.velocity[0];
  EXPECT_NEAR(v.x - v.y, 0.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(DampingRatios, CylinderWallImpact, ::testing::Values(0.0, 0.3, 0.5));

TEST(CylinderWall, StaticOverlapCarriesARadialLoad) {
  // "Gravity" along +x pushes the sphere into the wall at x = radius; it comes to rest at F / k.
  SpecimenState s = sphere_in_mould(0.5, {radius - r, 0, 0}, {});
  OwnEngine engine;
  s.gravity = {9.81, 0, 0};
  set_time_step(s, 0.05 * critical_time_step(s), DashpotTiming::centred);
  engine.advance(s, 200000);
  const double overlap = s.particles.mass[0] * 9.81 / kn;
  EXPECT_NEAR(s.particles.position[0].x - (radius - r), overlap, 1e-6 * overlap);
  EXPECT_NEAR(s.particles.position[0].y, 0.0, 1e-15);
  EXPECT_NEAR(s.walls[0].gap(s.particles.position[0]), r - overlap, 1e-6 * overlap);
}

}  // namespace
}  // namespace drpack::verify_cylinder_wall
