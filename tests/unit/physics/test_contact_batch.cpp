// The SIMD batch path of the contact law must be the scalar law, bitwise: same geometry, same
// relative velocity, same force, torques and spring, for every branch (open spring, sliding,
// sticking, the exact spring turn, the no-tension clamp).
#include <gtest/gtest.h>

#include "drpack/core/rng.hpp"
#include "drpack/physics/linear_spring_dashpot.hpp"

namespace drpack {
namespace {

struct Reference {
  Vec3 force, torque_i, torque_j, spring;
};

Reference scalar(const LinearSpringDashpot& law, const ContactBatch& b, int c, const Vec3& spring_in,
                 double dt) {
  const ContactGeometry g = sphere_sphere({b.dx[c], b.dy[c], b.dz[c]}, b.d2[c], b.ri[c], b.rj[c]);
  const Vec3 v_rel = contact_relative_velocity(
      g, {b.dvx[c], b.dvy[c], b.dvz[c]}, {b.wix[c], b.wiy[c], b.wiz[c]}, {}, {b.wjx[c], b.wjy[c], b.wjz[c]});
  Vec3 spring = spring_in;
  const ContactResult r = law.evaluate(g, v_rel, b.sqrt_m_eff[c], spring, dt);
  const Vec3 u = cross(g.normal, r.force);
  return {r.force, u * g.arm_i, u * g.arm_j, spring};
}

void fill_random(ContactBatch& b, Rng& rng, std::vector<Vec3>& springs) {
  b.size = ContactBatch::capacity;
  b.worst_excess = 0.0;
  springs.clear();
  for (int c = 0; c < b.size; ++c) {
    b.ri[c] = rng.uniform(1e-3, 3e-3), b.rj[c] = rng.uniform(1e-3, 3e-3);
    Vec3 n{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    n *= 1.0 / norm(n);
    const double dist = (b.ri[c] + b.rj[c]) * rng.uniform(0.98, 0.99999);
    const Vec3 d = n * dist;
    b.dx[c] = d.x, b.dy[c] = d.y, b.dz[c] = d.z, b.d2[c] = norm2(d);
    b.dvx[c] = rng.uniform(-0.1, 0.1), b.dvy[c] = rng.uniform(-0.1, 0.1), b.dvz[c] = rng.uniform(-0.1, 0.1);
    b.wix[c] = rng.uniform(-50, 50), b.wiy[c] = rng.uniform(-50, 50), b.wiz[c] = rng.uniform(-50, 50);
    b.wjx[c] = rng.uniform(-50, 50), b.wjy[c] = rng.uniform(-50, 50), b.wjz[c] = rng.uniform(-50, 50);
    b.sqrt_m_eff[c] = std::sqrt(rng.uniform(1e-5, 1e-4));
    // A quarter without history, a quarter with a spring well out of the tangent plane (the
    // exact turn), the rest nearly tangential and of any length (sticking or sliding).
    Vec3 s{rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-1, 1)};
    s *= rng.uniform(1e-7, 1e-4);
    if (c % 4 == 0)
      s = {};
    else if (c % 4 != 1)
      s -= n * (dot(s, n) * rng.uniform(0.999, 1.0));
    springs.push_back(s);
    b.sx[c] = s.x, b.sy[c] = s.y, b.sz[c] = s.z;
  }
}

class ContactBatchLaw : public ::testing::TestWithParam<bool> {};

TEST_P(ContactBatchLaw, IsTheScalarLawBitwise) {
  ContactParams p;
  p.friction = 0.3;
  p.no_tension = GetParam();
  const LinearSpringDashpot law(p);
  Rng rng(11);
  ContactBatch b;
  std::vector<Vec3> springs;
  int exact = 0, sliding = 0;
  for (int round = 0; round < 20; ++round) {
    fill_random(b, rng, springs);
    const ContactBatch in = b;
    law.evaluate(b, 1e-6, 0.25);
    for (int c = 0; c < b.size; ++c) {
      const Reference r = scalar(law, in, c, springs[c], 1e-6);
      ASSERT_EQ((Vec3{b.fx[c], b.fy[c], b.fz[c]}), r.force) << c;
      ASSERT_EQ((Vec3{b.tix[c], b.tiy[c], b.tiz[c]}), r.torque_i) << c;
      ASSERT_EQ((Vec3{b.tjx[c], b.tjy[c], b.tjz[c]}), r.torque_j) << c;
      ASSERT_EQ((Vec3{b.sx[c], b.sy[c], b.sz[c]}), r.spring) << c;
      const Vec3 n = Vec3{in.dx[c], in.dy[c], in.dz[c]} * (1.0 / std::sqrt(in.d2[c]));
      exact += norm2(springs[c]) > 0 && dot(springs[c], n) * dot(springs[c], n) >= 1e-4 * norm2(springs[c]);
      sliding += norm(r.spring) * p.shear_stiffness <
                 0.999 * norm(springs[c] - n * dot(springs[c], n)) * p.shear_stiffness;
    }
  }
  EXPECT_GT(exact, 100);  // every branch was exercised
  EXPECT_GT(sliding, 100);
}

INSTANTIATE_TEST_SUITE_P(Clamp, ContactBatchLaw, ::testing::Bool());

TEST(ContactBatchOverlap, FlagsAnOverlapBeyondTheLimit) {
  const LinearSpringDashpot law{ContactParams{}};
  ContactBatch b;
  b.size = 2;
  for (int c = 0; c < 2; ++c) {
    b.ri[c] = b.rj[c] = 1e-3;
    b.dx[c] = b.dy[c] = 0.0;
    b.dvx[c] = b.dvy[c] = b.dvz[c] = b.wix[c] = b.wiy[c] = b.wiz[c] = b.wjx[c] = b.wjy[c] = b.wjz[c] = 0.0;
    b.sx[c] = b.sy[c] = b.sz[c] = 0.0;
    b.sqrt_m_eff[c] = 1e-2;
  }
  b.dz[0] = 1.9e-3, b.dz[1] = 1.99e-3;  // overlaps 0.1 and 0.01 of a radius
  for (int c = 0; c < 2; ++c) b.d2[c] = b.dz[c] * b.dz[c];
  law.evaluate(b, 1e-6, 0.25);
  EXPECT_LE(b.worst_excess, 0.0);
  b.size = 1;
  b.worst_excess = 0.0;
  law.evaluate(b, 1e-6, 0.05);
  EXPECT_GT(b.worst_excess, 0.0);
}

}  // namespace
}  // namespace drpack
