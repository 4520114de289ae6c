#include "drpack/physics/centred_dashpot.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace drpack {
namespace {

constexpr double mass = 3.7e-5, inertia = 0.4 * 3.7e-5 * 1.5e-3 * 1.5e-3, half_dt = 5e-7;
const Vec3 gravity{0, 0, -9.81};
const ForceTorque evaluated{{1e-3, -2e-3, 4e-3}, {3e-7, 1e-7, -2e-7}};

WallDashpot floor_contact(double normal_eta, double shear_eta) {
  return {7, 0, Vec3{0.0, 0.6, -0.8}, 1.49e-3, normal_eta, shear_eta};
}

TEST(CentredDashpot, WithoutDashpotsTheForcesStandAsEvaluated) {
  const std::vector<WallDashpot> none{floor_contact(0.0, 0.0)};
  const ForceTorque f = centre_wall_dashpots(none, mass, inertia, gravity, evaluated, half_dt);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(f.force[a], evaluated.force[a], 1e-18);
    EXPECT_NEAR(f.torque[a], evaluated.torque[a], 1e-22);
  }
}

TEST(CentredDashpot, ANormalDashpotActsAsAddedMassAlongTheNormal) {
  const WallDashpot c = floor_contact(0.02, 0.0);
  const std::vector<WallDashpot> one{c};
  const ForceTorque f = centre_wall_dashpots(one, mass, inertia, gravity, evaluated, half_dt);
  const Vec3 b = evaluated.force + gravity * mass;
  const double a_n = dot(b, c.normal) / (mass + half_dt * c.normal_eta);
  const Vec3 a = f.force * (1.0 / mass) + gravity;
  EXPECT_NEAR(dot(a, c.normal), a_n, 1e-12 * std::fabs(a_n));
  const Vec3 a_t = a - c.normal * dot(a, c.normal), b_t = b - c.normal * dot(b, c.normal);
  EXPECT_NEAR(norm(a_t - b_t * (1.0 / mass)), 0.0, 1e-12 * norm(b_t) / mass);
}

// The closed form of one contact against the 6 x 6 solve: the same contact as two halves.
TEST(CentredDashpot, OneContactInClosedFormIsTheGeneralSolve) {
  const WallDashpot c = floor_contact(0.02, 0.012);
  WallDashpot half = c;
  half.normal_eta *= 0.5;
  half.shear_eta *= 0.5;
  const std::vector<WallDashpot> one{c}, halves{half, half};
  const ForceTorque a = centre_wall_dashpots(one, mass, inertia, gravity, evaluated, half_dt);
  const ForceTorque b = centre_wall_dashpots(halves, mass, inertia, gravity, evaluated, half_dt);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(a.force[k], b.force[k], 1e-12 * norm(evaluated.force));
    EXPECT_NEAR(a.torque[k], b.torque[k], 1e-12 * norm(evaluated.torque));
  }
}

// What centring changed in the sphere's force is the sum of what it changed in each contact's.
TEST(CentredDashpot, TheContactsChangesAddUpToTheSpheres) {
  const std::vector<WallDashpot> corner{{1, 0, Vec3{-1, 0, 0}, 1.5e-3, 0.02, 0.012},
                                        {1, 1, Vec3{0, -1, 0}, 1.5e-3, 0.02, 0.012},
                                        {1, 2, Vec3{0, 0, -1}, 1.5e-3, 0.03, 0.01}};
  const ForceTorque f = centre_wall_dashpots(corner, mass, inertia, gravity, evaluated, half_dt);
  const Vec3 a = f.force * (1.0 / mass) + gravity, alpha = f.torque * (1.0 / inertia);
  Vec3 force_change, torque_change;
  for (const WallDashpot& c : corner) {
    const Vec3 d = centred_force_change(c, a, alpha, half_dt);
    force_change += d;
    torque_change += cross(c.normal, d) * c.arm;
  }
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(f.force[k] - evaluated.force[k], force_change[k], 1e-12 * norm(evaluated.force));
    EXPECT_NEAR(f.torque[k] - evaluated.torque[k], torque_change[k], 1e-12 * norm(evaluated.torque));
  }
}

}  // namespace
}  // namespace drpack
