// Claim: in a laterally periodic cell a contact across a face is the same contact as anywhere
// inside: an oblique, frictional impact across the cell's corner gives the velocities and spins
// of the same impact in the middle of the cell (round-off apart), and the pair conserves linear
// momentum; a sphere that leaves through a face comes back through the opposite one.
#include <gtest/gtest.h>

#include <cmath>

#include "support/builders.hpp"

namespace drpack::verify_periodic_cell {
namespace {

constexpr double period = 30e-3, r1 = 2e-3, r2 = 3e-3;

// Sphere 1 at `at`, sphere 2 diagonally up and to the +x+y side, just apart, approaching at an
// angle, with friction: the contact has normal, tangential and rolling parts.
SpecimenState oblique_pair(const Vec3& at, const PeriodicCell& cell) {
  SpecimenState s;
  s.gravity = {};
  s.cell = cell;
  s.particle_law = ContactLaw(test::contact(1e6, 4e5, 0.5, 0.5));
  const Vec3 n = Vec3{1.0, 1.0, 0.3} * (1.0 / std::sqrt(2.09));
  s.particles.add(at, r1, test::density, {0.8, 0.6, 0.0});
  s.particles.add(at + n * (r1 + r2 + 1e-6), r2, test::density, {-0.4, -0.1, -0.2});
  set_time_step(s, 2e-7, DashpotTiming::centred);
  return s;
}

TEST(PeriodicCell, AnImpactAcrossACornerIsTheImpactInsideTheCell) {
  const PeriodicCell cell{period, period};
  // Sphere 1 just inside the corner (L, L): sphere 2 lies beyond both faces, and wraps.
  SpecimenState across = oblique_pair({period - 1.5e-3, period - 1.5e-3, 10e-3}, cell);
  SpecimenState inside = oblique_pair({0.4 * period, 0.4 * period, 10e-3}, cell);
  OwnEngine across_engine, inside_engine;
  // The list rebuilds reorder the particles (in cell order, which differs between the two), so
  // each sphere is found by its size.
  const auto momentum = [](const SpecimenState& s) {
    Vec3 p{};
    for (std::size_t i = 0; i < s.particles.size(); ++i) p += s.particles.velocity[i] * s.particles.mass[i];
    return p;
  };
  const auto index_of = [](const SpecimenState& s, double r) { return s.particles.radius[0] == r ? 0 : 1; };
  const Vec3 p0 = momentum(across);
  int touching_steps = 0;
  for (int k = 0; k < 20000; ++k) {
    across_engine.advance(across, 1);
    inside_engine.advance(inside, 1);
    const Vec3 d = cell.minimum_image(across.particles.position[1] - across.particles.position[0]);
    touching_steps += norm(d) < r1 + r2;
  }
  EXPECT_GT(touching_steps, 100);  // the contact happened, across the faces
  for (double r : {r1, r2}) {
    const int a = index_of(across, r), b = index_of(inside, r);
    const Vec3 dv = across.particles.velocity[a] - inside.particles.velocity[b];
    const Vec3 dw = across.particles.angular_velocity[a] - inside.particles.angular_velocity[b];
    EXPECT_LT(norm(dv), 1e-9 * norm(inside.particles.velocity[b])) << r;
    EXPECT_LT(norm(dw), 1e-9 * norm(inside.particles.angular_velocity[b])) << r;
    EXPECT_GT(norm(inside.particles.angular_velocity[b]), 1.0) << r;  // friction spun them
  }
  EXPECT_LT(norm(momentum(across) - p0), 1e-12 * norm(p0));
  // Every position was wrapped back into the cell at the list rebuilds (half a skin of drift).
  for (const Vec3& x : across.particles.position) {
    EXPECT_GT(x.x, -across.skin);
    EXPECT_LT(x.x, period + across.skin);
  }
}

TEST(PeriodicCell, ASphereLeavingThroughAFaceComesBackThroughTheOther) {
  SpecimenState s;
  OwnEngine engine;
  s.gravity = {};
  s.cell = {period, period};
  s.particle_law = ContactLaw(test::contact(1e6, 4e5, 0.5, 0.5));
  s.particles.add({1e-3, 2e-3, 5e-3}, r1, test::density, {2.0, -0.5, 0.0});
  s.particles.add({15e-3, 15e-3, 20e-3}, r1, test::density);  // far away, at rest
  set_time_step(s, 1e-6, DashpotTiming::centred);
  engine.advance(s, 40000);  // 0.04 s: 80 mm in x, 20 mm in y, so across the x faces twice
  const Vec3 x = s.particles.position[0];
  const double expect_x = std::fmod(1e-3 + 2.0 * 0.04, period);
  const double expect_y = std::fmod(2e-3 - 0.5 * 0.04 + period, period);
  EXPECT_NEAR(PeriodicCell({period, period}).minimum_image(x - Vec3{expect_x, expect_y, 5e-3}).x, 0.0, 1e-12);
  EXPECT_NEAR(PeriodicCell({period, period}).minimum_image(x - Vec3{expect_x, expect_y, 5e-3}).y, 0.0, 1e-12);
  EXPECT_GT(engine.neighbor_rebuilds(), 10u);
}

}  // namespace
}  // namespace drpack::verify_periodic_cell
