#pragma once
// The wall contacts' dashpots, centred in time. Velocity Verlet evaluates a dashpot at the
// half-step velocity v(n+1/2), half a step behind the springs. That lag is what makes damping
// shorten the explicit limit, omega dt <= 2 (sqrt(1 + zeta^2) - zeta), and it made a small sphere
// held by several stiff wall contacts (whose dashpots scale with the springs) the stiffest mode of
// a settled bed (docs/verification.md). A wall's velocity is prescribed, so a sphere's wall
// dashpots can be evaluated at its own full-step velocity v(n+1) = v(n+1/2) + dt/2 a(n+1)
// exactly, by solving
//   (M + dt/2 C) a = F + M g
// for the accelerations a of its velocity and spin: F the forces and torques as evaluated
// (dashpots at v(n+1/2)), M its mass and inertia, C the 6 x 6 damping matrix of its wall contacts.
// Centred, a dashpot no longer shortens the limit (omega dt <= 2 whatever the damping). Pair
// contacts keep the lagged dashpot: both of their spheres move, and the light sphere wedged among
// heavier ones, which then sets the limit, is held mostly by its own velocity anyway.
#include <cstdint>
#include <span>

#include "drpack/core/vec3.hpp"

namespace drpack {

// One wall contact's dashpots, as the contact law applied them (ContactResult).
struct WallDashpot {
  std::uint32_t particle = 0;
  std::uint32_t wall = 0;
  Vec3 normal;              // unit, into the wall
  double arm = 0.0;         // from the centre to the contact point, along the normal
  double normal_eta = 0.0;  // N s/m
  double shear_eta = 0.0;   // N s/m
};

struct ForceTorque {
  Vec3 force, torque;
};

// The force and torque that give one sphere the accelerations of its centred wall dashpots:
// `contacts` are its wall contacts, `evaluated` its total force and torque as evaluated, `half_dt`
// the kick's half step. The sphere is solid (inertia 2/5 m r^2, given as `inertia`).
ForceTorque centre_wall_dashpots(std::span<const WallDashpot> contacts, double mass, double inertia,
                                 const Vec3& gravity, const ForceTorque& evaluated, double half_dt);

// What centring changed in one contact's force on the sphere, given the sphere's accelerations
// (dv/dt, dw/dt) from the solve: -half_dt (eta_n u_n + eta_s u_t) for the contact point's
// acceleration u. The wall takes the opposite, so the pair of forces stays equal and opposite.
Vec3 centred_force_change(const WallDashpot& c, const Vec3& acceleration, const Vec3& angular_acceleration,
                          double half_dt);

}  // namespace drpack
