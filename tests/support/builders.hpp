#pragma once
// Small specimens for tests: a sphere above a floor, two spheres, a closed box.
#include "drpack/engine/own_engine.hpp"

namespace drpack::test {

inline constexpr double density = 2650.0;

inline ContactParams contact(double kn, double ks, double mu, double b, bool no_tension = false) {
  ContactParams p;
  p.normal_stiffness = kn;
  p.shear_stiffness = ks;
  p.friction = mu;
  p.normal_damping_ratio = b;
  p.shear_damping_ratio = b;
  p.no_tension = no_tension;
  return p;
}

inline Wall plane(const char* name, Vec3 normal, double offset, const ContactParams& p) {
  Wall w;
  w.name = name;
  w.normal = normal;
  w.offset = offset;
  w.law = ContactLaw(p);
  return w;
}

// The six faces of [0,lx] x [0,ly] x [0,lz].
inline void add_box(SpecimenState& s, double lx, double ly, double lz, const ContactParams& p) {
  s.walls.push_back(plane("x-", {1, 0, 0}, 0.0, p));
  s.walls.push_back(plane("x+", {-1, 0, 0}, -lx, p));
  s.walls.push_back(plane("y-", {0, 1, 0}, 0.0, p));
  s.walls.push_back(plane("y+", {0, -1, 0}, -ly, p));
  s.walls.push_back(plane("z-", {0, 0, 1}, 0.0, p));
  s.walls.push_back(plane("z+", {0, 0, -1}, -lz, p));
}

// An empty closed box with the paper's Table 1 contacts (particles 1e6 / 4e5 N/m, walls
// 1e7 / 4e6 N/m, damping ratio 0.5) and friction mu everywhere.
inline SpecimenState table1_box(double lx, double ly, double lz, double mu) {
  SpecimenState s;
  s.particle_law = ContactLaw(contact(1e6, 4e5, mu, 0.5));
  add_box(s, lx, ly, lz, contact(1e7, 4e6, mu, 0.5));
  return s;
}

// What one bounce of particle 0 off wall 0 measured: the rebound over the impact speed (along
// `direction`, the wall's normal at the contact) and how long the wall touched it, each contact
// edge taken at the half step. `engine` advances the specimen one step at a time.
struct WallImpact {
  double restitution, duration;
};

inline WallImpact bounce_off_wall(Engine& engine, SpecimenState& s, int max_steps,
                                  const Vec3& direction = {0, 0, 1}) {
  const double v_in = dot(s.particles.velocity[0], direction);
  double t_in = -1, t_out = -1;
  for (int n = 0; n < max_steps && t_out < 0; ++n) {
    engine.advance(s, 1);
    if (s.walls[0].contacts > 0 && t_in < 0) t_in = s.time - 0.5 * s.time_step;
    if (t_in >= 0 && s.walls[0].contacts == 0) t_out = s.time - 0.5 * s.time_step;
  }
  return {-dot(s.particles.velocity[0], direction) / v_in, t_out - t_in};
}

// The same, advanced by a fresh OwnEngine (its wall dashpots centred).
inline WallImpact bounce_off_wall(SpecimenState& s, int max_steps, const Vec3& direction = {0, 0, 1}) {
  OwnEngine engine;
  return bounce_off_wall(engine, s, max_steps, direction);
}

}  // namespace drpack::test
