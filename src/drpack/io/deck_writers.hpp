#pragma once
// The per-code deck writers behind write_deck (io/deck.hpp), and what they share.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "drpack/core/units.hpp"
#include "drpack/io/deck.hpp"

namespace drpack::deck {

// Each writes the specimen and the script into dir (which exists) and returns the script's path.
std::string write_lammps(const std::string& dir, const Deck& d);
std::string write_liggghts(const std::string& dir, const Deck& d);
std::string write_yade(const std::string& dir, const Deck& d);
std::string write_pfc(const std::string& dir, const Deck& d);

inline double sphere_mass(const Deck& d, double r) {
  return d.specimen.density * 4.0 / 3.0 * units::pi * r * r * r;
}

inline double grain_mass(const Deck& d) {
  double m = 0.0;
  for (double r : d.specimen.radius) m += sphere_mass(d, r);
  return m;
}

// The smallest and largest sphere diameters, m.
inline double d_min(const Deck& d) {
  return 2.0 * *std::min_element(d.specimen.radius.begin(), d.specimen.radius.end());
}
inline double d_max(const Deck& d) {
  return 2.0 * *std::max_element(d.specimen.radius.begin(), d.specimen.radius.end());
}

// A vertical plane side wall in the peers' words: its axis ('x' or 'y'), whether it bounds the
// upper side (1) or the lower (0), and its position along the axis, m.
struct PlaneSide {
  char axis = 'x';
  int upper = 0;
  double position = 0.0;
};
inline PlaneSide plane_side(const SideWall& w) {
  const int a = std::abs(w.normal.x) > 0.5 ? 0 : 1;
  return {"xy"[a], w.normal[a] < 0.0 ? 1 : 0, w.offset * w.normal[a]};
}

// The platen's dead load, N.
inline double platen_load(const Deck& d) {
  return d.platen ? d.platen->stress * d.specimen.box.cross_section() : 0.0;
}

// The radius of the median sphere by count: for codes whose damping is set once per material,
// not per pair, the pair of two median spheres gets drpack's damping ratio exactly.
double median_radius(const Deck& d);

// The lines every script starts with (as comments, after `comment`): where it came from, units,
// the law, and what the script does (it ends by writing the positions to `after`).
std::string header(const Deck& d, const char* comment, const char* code, const char* after);

}  // namespace drpack::deck
