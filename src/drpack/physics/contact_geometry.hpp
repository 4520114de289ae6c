#pragma once
// Where two bodies touch: the unit normal (from body i towards body j), the overlap and the lever
// arms from each centre to the contact point. Separate from the law so it is tested on its own.
#include <cmath>

#include "drpack/core/vec3.hpp"

namespace drpack {

struct ContactGeometry {
  Vec3 normal;         // unit, from i to j (for a wall: into the wall)
  double overlap = 0;  // > 0 when touching
  double arm_i = 0;    // distance from centre i to the contact point, along +normal
  double arm_j = 0;    // distance from centre j to the contact point, along -normal
};

// What a contact law gives for one contact.
struct ContactResult {
  Vec3 force;           // on body i
  double normal_force;  // signed: > 0 pushes apart, < 0 is dashpot tension
  // The dashpots that acted on the relative velocity, N s/m: the force's damping part is
  // -(normal_dashpot v_n + shear_dashpot v_t). Zero where the no-tension clamp or the Coulomb
  // cap replaced the dashpot (the force then does not follow the velocity).
  double normal_dashpot = 0.0;
  double shear_dashpot = 0.0;
};

// Sphere-sphere from the centre offset d = xj - xi and |d|^2 (already known to a pair loop);
// the contact point sits in the middle of the overlap.
inline ContactGeometry sphere_sphere(const Vec3& d, double d2, double ri, double rj) {
  const double dist = std::sqrt(d2);
  ContactGeometry g;
  g.normal = d * (1.0 / dist);
  g.overlap = ri + rj - dist;
  g.arm_i = ri - 0.5 * g.overlap;
  g.arm_j = rj - 0.5 * g.overlap;
  return g;
}

inline ContactGeometry sphere_sphere(const Vec3& xi, double ri, const Vec3& xj, double rj) {
  const Vec3 d = xj - xi;
  return sphere_sphere(d, norm2(d), ri, rj);
}

// Sphere-plane; the plane is {x : n.x = offset} with n pointing into the domain.
inline ContactGeometry sphere_plane(const Vec3& x, double r, const Vec3& plane_normal, double offset) {
  const double gap = dot(plane_normal, x) - offset;
  ContactGeometry g;
  g.normal = -plane_normal;
  g.overlap = r - gap;
  g.arm_i = r - 0.5 * g.overlap;
  g.arm_j = 0.0;
  return g;
}

// A sphere inside a vertical cylinder (axis along z through axis.x, axis.y; radius R): the normal
// points from the axis through the sphere's centre, into the wall. A centre on the axis touches
// nothing unless the sphere is wider than the cylinder, which the container check refuses.
inline ContactGeometry sphere_in_cylinder(const Vec3& x, double r, const Vec3& axis, double radius) {
  const Vec3 radial{x.x - axis.x, x.y - axis.y, 0.0};
  const double rho = norm(radial);
  ContactGeometry g;
  g.normal = rho > 0.0 ? radial * (1.0 / rho) : Vec3{1.0, 0.0, 0.0};
  g.overlap = r - (radius - rho);
  g.arm_i = r - 0.5 * g.overlap;
  g.arm_j = 0.0;
  return g;
}

// Velocity of body i's contact point relative to body j's.
inline Vec3 contact_relative_velocity(const ContactGeometry& g, const Vec3& vi, const Vec3& wi,
                                      const Vec3& vj, const Vec3& wj) {
  return vi - vj + cross(wi * g.arm_i + wj * g.arm_j, g.normal);
}

}  // namespace drpack
