#include <gtest/gtest.h>

#include <cmath>

#include "drpack/physics/contact_geometry.hpp"
#include "drpack/physics/contact_law.hpp"
#include "drpack/physics/linear_spring_dashpot.hpp"
#include "drpack/physics/time_step.hpp"
#include "support/builders.hpp"

namespace drpack {
namespace {

TEST(ContactGeometry, SphereSphereNormalOverlapAndArms) {
  const ContactGeometry g = sphere_sphere({0, 0, 0}, 2.0, {3.0, 0, 0}, 1.5);
  EXPECT_DOUBLE_EQ(g.overlap, 0.5);
  EXPECT_EQ(g.normal, (Vec3{1, 0, 0}));
  EXPECT_DOUBLE_EQ(g.arm_i, 1.75);
  EXPECT_DOUBLE_EQ(g.arm_j, 1.25);
}

TEST(ContactGeometry, SpherePlanePointsIntoTheWall) {
  const ContactGeometry g = sphere_plane({0, 0, 0.9}, 1.0, {0, 0, 1}, 0.0);
  EXPECT_NEAR(g.overlap, 0.1, 1e-15);
  EXPECT_EQ(g.normal, (Vec3{0, 0, -1}));
}

TEST(ContactGeometry, RelativeVelocityIncludesSpin) {
  const ContactGeometry g = sphere_plane({0, 0, 1.0}, 1.0, {0, 0, 1}, 0.0);
  // Rolling without slip: v = w R along x with w about +y gives no contact-point velocity.
  const Vec3 v = contact_relative_velocity(g, {2.0, 0, 0}, {0, 2.0, 0}, {}, {});
  EXPECT_NEAR(norm(v), 0.0, 1e-12);
}

// What the servo's gain sums (Wall::velocity_response): each law's dF_n/d delta and dF_n/d v_n,
// against finite differences of its own force, linear and Hertz-Mindlin.
TEST(ContactLaw, NormalStiffnessAndDampingAreTheForcesDerivatives) {
  ContactParams hertz;
  hertz.model = ContactModel::hertz_mindlin;
  hertz.effective_youngs_modulus = 1e8;
  hertz.effective_shear_modulus = 4e7;
  hertz.restitution = 0.3;
  for (const ContactParams& p : {test::contact(1e7, 4e6, 0.5, 0.5), hertz}) {
    const ContactLaw law(p);
    const double r = 2e-3, sqrt_m = std::sqrt(9e-5), delta = 1e-5, h = 1e-9, v = 1e-3;
    const auto f_n = [&](double overlap, double v_n) {
      ContactGeometry g;
      g.normal = {0, 0, -1};
      g.overlap = overlap;
      g.arm_i = r - 0.5 * overlap;
      Vec3 spring{};
      return law.evaluate(g, g.normal * v_n, sqrt_m, r, spring, 0.0).normal_force;
    };
    const double stiffness = (f_n(delta + h, 0.0) - f_n(delta - h, 0.0)) / (2 * h);
    EXPECT_NEAR(law.normal_stiffness(delta, r), stiffness, 1e-6 * stiffness);
    const double damping = (f_n(delta, v) - f_n(delta, 0.0)) / v;
    EXPECT_NEAR(law.normal_damping(delta, sqrt_m, r), damping, 1e-9 * damping);
  }
}

TEST(LinearSpringDashpot, SlidingCapsAtMuTimesNormalAndResetsTheSpring) {
  const LinearSpringDashpot law(test::contact(1e6, 4e5, 0.3, 0.0));
  ContactGeometry g{{0, 0, -1}, 1e-5, 1e-3, 0};
  Vec3 spring{};
  // A large tangential velocity for one step: the elastic trial force far exceeds mu F_n.
  const ContactResult r = law.evaluate(g, {1.0, 0, 0}, 1.0, spring, 1e-4);
  EXPECT_NEAR(r.normal_force, 10.0, 1e-12);
  const Vec3 f_t = r.force - Vec3{0, 0, 1} * dot(r.force, Vec3{0, 0, 1});
  EXPECT_NEAR(norm(f_t), 0.3 * 10.0, 1e-12);
  EXPECT_LT(f_t.x, 0.0);                       // opposes the slip
  EXPECT_NEAR(norm(spring) * 4e5, 3.0, 1e-9);  // spring matches the cap, does not keep growing
}

TEST(LinearSpringDashpot, NoTensionClampNeverPulls) {
  const LinearSpringDashpot pulls(test::contact(1e6, 4e5, 0.3, 0.5, false));
  const LinearSpringDashpot clamped(test::contact(1e6, 4e5, 0.3, 0.5, true));
  ContactGeometry g{{0, 0, -1}, 1e-9, 1e-3, 0};
  Vec3 s1{}, s2{};
  const Vec3 separating{0, 0, 1.0};  // i moves away from the wall below it
  EXPECT_LT(pulls.evaluate(g, separating, 0.01, s1, 1e-7).normal_force, 0.0);
  EXPECT_EQ(clamped.evaluate(g, separating, 0.01, s2, 1e-7).normal_force, 0.0);
}

TEST(LinearSpringDashpot, SpringStaysInTheTangentPlaneWithItsLength) {
  const LinearSpringDashpot law(test::contact(1e6, 4e5, 10.0, 0.0));
  const Vec3 n = Vec3{1, 0, 1} * (1.0 / std::sqrt(2.0));
  ContactGeometry g{n, 1e-5, 1e-3, 1e-3};
  Vec3 spring{1e-6, 0, 0};
  law.evaluate(g, {}, 1.0, spring, 1e-6);
  EXPECT_NEAR(dot(spring, n), 0.0, 1e-18);
  EXPECT_NEAR(norm(spring), 1e-6, 1e-18);
}

TEST(TimeStep, CriticalStepOfADampedOscillator) {
  // b = 0: the classic 2 / w0.
  EXPECT_DOUBLE_EQ(critical_time_step(4.0, 1.0, 0.0), 1.0);
  EXPECT_NEAR(critical_time_step(4.0, 1.0, 0.5), std::sqrt(1.25) - 0.5, 1e-15);
}

TEST(TimeStep, TangentialModeWithRotationIsTheLimitForTable1) {
  const double m = 2650 * M_PI / 6 * 27e-9;  // a 3 mm sphere
  ContactParams wall = test::contact(1e7, 4e6, 0.8, 0.5);
  const double dt = contact_critical_time_step(wall, m, 1.5e-3);
  EXPECT_LT(dt, critical_time_step(1e7, m, 0.5));
  EXPECT_NEAR(dt, 1.42e-6, 0.01e-6);  // the reference's dt = 1e-6 s is 0.7 of it
}

}  // namespace
}  // namespace drpack
