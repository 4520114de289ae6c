// The specimen's stress from its contacts (Love-Weber) against statics: a column of spheres held
// between the floor and the platen by springs of known force carries sigma_zz = F / A exactly,
// nothing sideways, and every contact normal along z.
#include <gtest/gtest.h>

#include <cmath>

#include "drpack/protocol/specimen.hpp"
#include "drpack/protocol/specimen_stresses.hpp"
#include "support/builders.hpp"

namespace drpack {
namespace {

TEST(SpecimenStress, AColumnBetweenFloorAndPlatenCarriesForceOverArea) {
  const double r = 1.0e-3, kn = 1.0e6, kw = 1.0e7, overlap = 2.0e-6;
  const double force = kn * overlap, wall_overlap = force / kw;
  SpecimenState s;
  OwnEngine engine;
  s.gravity = {};
  s.particle_law = ContactLaw(test::contact(kn, 0.4 * kn, 0.5, 0.0));
  const int n = 5;
  double z = r - wall_overlap;
  for (int k = 0; k < n; ++k, z += 2 * r - overlap) s.particles.add({r, r, z}, r, test::density);
  const double top = z - (2 * r - overlap) + r - wall_overlap;
  const ContactParams wall = test::contact(kw, 0.4 * kw, 0.5, 0.0);
  const Container box{2 * r, 2 * r, top};
  test::add_box(s, box.lx, box.ly, box.lz, wall);
  for (Wall& w : s.walls)
    if (w.normal.z < 0) w.name = platen_wall;
  engine.compute_forces(s);
  const SpecimenStresses st = measure_specimen_stresses(s, box, top);
  const double area = box.lx * box.ly;
  EXPECT_NEAR(st.stress.zz, force / area, 1e-9 * force / area);
  EXPECT_NEAR(st.stress.xx, 0.0, 1e-12 * force / area);
  EXPECT_NEAR(st.stress.xz, 0.0, 1e-12 * force / area);
  EXPECT_EQ(st.particle_contacts, static_cast<std::size_t>(n - 1));
  EXPECT_NEAR(st.fabric.zz, 1.0, 1e-12);
  EXPECT_NEAR(st.vertical_wall_stress, force / area, 1e-9 * force / area);
  EXPECT_NEAR(st.lateral_wall_stress, 0.0, 1e-12);  // the side walls are touched, not pressed
  EXPECT_NEAR(st.k0, 0.0, 1e-12);
}

// The same along x: a row pressed between the side walls x- and x+ carries sigma_xx = F / (ly top),
// and the side walls' mean stress is the two loaded walls' force over all four walls' area.
TEST(SpecimenStress, ARowBetweenSideWallsCarriesItsForceSideways) {
  const double r = 1.0e-3, kn = 1.0e6, kw = 1.0e7, overlap = 2.0e-6;
  const double force = kn * overlap, wall_overlap = force / kw;
  SpecimenState s;
  OwnEngine engine;
  s.gravity = {};
  s.particle_law = ContactLaw(test::contact(kn, 0.4 * kn, 0.5, 0.0));
  const int n = 4;
  double x = r - wall_overlap;
  for (int k = 0; k < n; ++k, x += 2 * r - overlap) s.particles.add({x, r, 2 * r}, r, test::density);
  const double lx = x - (2 * r - overlap) + r - wall_overlap;
  const Container box{lx, 2 * r, 4 * r};
  test::add_box(s, box.lx, box.ly, box.lz, test::contact(kw, 0.4 * kw, 0.5, 0.0));
  engine.compute_forces(s);
  const double top = box.lz;
  const SpecimenStresses st = measure_specimen_stresses(s, box, top);
  const double expected = force / (box.ly * top);
  EXPECT_NEAR(st.stress.xx, expected, 1e-9 * expected);
  EXPECT_NEAR(st.stress.zz, 0.0, 1e-12 * expected);
  EXPECT_NEAR(st.fabric.xx, 1.0, 1e-12);
  EXPECT_NEAR(st.lateral_wall_stress, 2 * force / (2 * (box.lx + box.ly) * top), 1e-9 * expected);
  EXPECT_TRUE(std::isnan(st.k0));  // nothing presses on the floor or a platen: K0 is undefined
}

}  // namespace
}  // namespace drpack
