#pragma once
// Small systems for tests: a sphere above a floor, two spheres, a closed box.
#include "drpack/engine/system.hpp"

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
inline void add_box(System& s, double lx, double ly, double lz, const ContactParams& p) {
  s.walls.push_back(plane("x-", {1, 0, 0}, 0.0, p));
  s.walls.push_back(plane("x+", {-1, 0, 0}, -lx, p));
  s.walls.push_back(plane("y-", {0, 1, 0}, 0.0, p));
  s.walls.push_back(plane("y+", {0, -1, 0}, -ly, p));
  s.walls.push_back(plane("z-", {0, 0, 1}, 0.0, p));
  s.walls.push_back(plane("z+", {0, 0, -1}, -lz, p));
}

// An empty closed box with the paper's Table 1 contacts (particles 1e6 / 4e5 N/m, walls
// 1e7 / 4e6 N/m, damping ratio 0.5) and friction mu everywhere.
inline System table1_box(double lx, double ly, double lz, double mu) {
  System s;
  s.set_particle_contact(contact(1e6, 4e5, mu, 0.5));
  add_box(s, lx, ly, lz, contact(1e7, 4e6, mu, 0.5));
  return s;
}

}  // namespace drpack::test
