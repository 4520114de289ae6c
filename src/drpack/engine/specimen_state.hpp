#pragma once
// The specimen as every engine sees it: the particles, the walls with their laws, the law between
// particles, gravity, the periodic cell, the clock and the contact history as last handed back.
// It is data: an engine (engine.hpp) advances it, protocols set it up and read it between calls,
// and a state file (io/checkpoint.hpp) holds it whole. Nothing here depends on which engine runs.
#include <cstdint>
#include <vector>

#include "drpack/core/particles.hpp"
#include "drpack/core/periodic_cell.hpp"
#include "drpack/physics/contact_law.hpp"
#include "drpack/physics/time_step.hpp"
#include "drpack/physics/wall.hpp"

namespace drpack {

struct SafetyLimits {
  double max_overlap_fraction = 0.25;  // overlap / smaller radius beyond which a run is stopped
};

// The contacts' memory by particle index: the tangential springs and rolling moments of the
// touching contacts, and where the particles and walls stood when the lists that carry them were
// built (drpack's engine rebuilds its lists when the particles have moved half a skin from there,
// so a resumed run rebuilds when the uninterrupted one would have).
struct ContactHistory {
  struct Pair {
    std::uint32_t i, j;
    Vec3 spring;
    Vec3 rolling;
  };
  struct WallContact {
    std::uint32_t wall, i;
    Vec3 spring;
    Vec3 rolling;
  };
  std::vector<Pair> pairs;
  std::vector<WallContact> walls;
  std::vector<Vec3> position_at_build;  // empty: no lists were built for these particles
  std::vector<double> wall_offset_at_build;
  // The largest squared displacement from position_at_build since the build, m2; negative when
  // not kept (a state file): it is then taken from the positions now.
  double max_displacement2 = -1.0;
};

struct SpecimenState {
  ParticleStore particles;
  std::vector<Wall> walls;  // named by their role: floor, lid or platen, the sides, the mould
  ContactLaw particle_law;  // between particles; may change between calls (QVC sets mu_c)
  Vec3 gravity{0.0, 0.0, -9.81};
  // Periodic in x and y, or not (the default). Each period must exceed twice the longest
  // interaction, 2 (d_max + skin), so that only the minimum image can touch.
  PeriodicCell cell;
  double skin = 3.0e-4;       // neighbour skin, m
  double time_step = 1.0e-6;  // s: set through set_time_step, which checks it
  double time = 0.0;          // s
  std::uint64_t steps = 0;
  SafetyLimits limits;
  ContactHistory contacts;  // as the last engine handed the specimen back (Engine::store_history)
  // Set by whoever places walls or particles by hand (a platen put on the bed): the engine that
  // advances the specimen next rebuilds what it derived from the old arrangement, then clears it.
  bool rearranged = false;
};

// Translational plus rotational kinetic energy, J.
double kinetic_energy(const SpecimenState& s);
// Translational part only: without friction a sphere's spin can never change, so rest and
// steady-state criteria must not wait for it.
double translational_kinetic_energy(const SpecimenState& s);
// Gravitational potential energy relative to z = 0, J.
double potential_energy(const SpecimenState& s);
// Mean |unbalanced force| / mean weight over particles (a standard rest criterion), from the
// forces the engine left in the particles.
double unbalanced_force_ratio(const SpecimenState& s);

// The stability limit of one contact, the lightest sphere against another as light and against
// each wall, its wall dashpots timed as `wall_dashpot` (physics/time_step.hpp).
double contact_time_step_limit(const SpecimenState& s, DashpotTiming wall_dashpot);
// The same, dashpots lagged: what the time step's safety factor is a fraction of.
inline double critical_time_step(const SpecimenState& s) {
  return contact_time_step_limit(s, DashpotTiming::lagged);
}
// Sets the time step; refuses (InputError "time_step") one above the stability limit for an
// engine that times its wall dashpots as `wall_dashpot` (centred ones do not shorten it).
void set_time_step(SpecimenState& s, double dt, DashpotTiming wall_dashpot);
// dt = safety x critical_time_step(s), checked as above.
void set_time_step_from_safety(SpecimenState& s, double safety, DashpotTiming wall_dashpot);

}  // namespace drpack
