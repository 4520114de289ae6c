#pragma once
// A contact's history vectors (the tangential spring, the rolling moment) live in the tangent
// plane; as the contact rolls the normal turns, and each is turned with it, keeping its length.
// And the Coulomb cap both tangential laws share.
#include <cmath>

#include "drpack/core/vec3.hpp"

namespace drpack {

// Scale the projection by sqrt(s2 / p2) = 1 / sqrt(1 - q), q = (s.n)^2 / s2. In one step the normal
// turns by about w dt, so q ~ 1e-10 and 1 + q/2 + 3q^2/8 equals it to round-off; the exact form is
// kept for the rare large turn (a contact re-formed at another angle).
inline void turn_into_tangent_plane(Vec3& v, const Vec3& n) {
  const double s2 = norm2(v);
  if (!(s2 > 0.0)) return;
  const double sn = dot(v, n);
  const double q = sn * sn / s2;
  v -= n * sn;
  if (q < 1e-4)
    v *= 1.0 + q * (0.5 + 0.375 * q);
  else if (q < 1.0)
    v *= 1.0 / std::sqrt(1.0 - q);
}

// Coulomb's cap on the tangential force f_s = -(k_s spring + eta_s v_t): beyond mu |F_n| the
// contact slides; the force is capped and the spring reset to match so it does not keep growing.
// Returns whether it slides.
inline bool cap_by_friction(Vec3& f_s, Vec3& spring, const Vec3& v_t, double eta_s, double k_s,
                            double limit) {
  const double f_s2 = norm2(f_s);
  if (!(f_s2 > limit * limit)) return false;
  f_s *= (f_s2 > 0.0 ? limit / std::sqrt(f_s2) : 0.0);
  spring = -(f_s + v_t * eta_s) * (1.0 / k_s);
  return true;
}

}  // namespace drpack
