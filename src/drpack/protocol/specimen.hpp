#pragma once
// What the protocols share: the material (paper Table 1), the container, and the engine settings,
// and the one way a box specimen is put together from them.
#include "drpack/analysis/porosity.hpp"
#include "drpack/engine/engine.hpp"
#include "drpack/physics/time_step.hpp"

namespace drpack {

struct Material {
  ContactParams particle_particle{1.0e6, 4.0e5, 0.8, 0.5, 0.5, false};
  ContactParams particle_wall{1.0e7, 4.0e6, 0.8, 0.5, 0.5, false};
  double density = 2650.0;  // kg/m3
  double gravity = 9.81;    // m/s2
};

struct EngineSettings {
  EngineKind backend = EngineKind::drpack;
  double time_step = 0.0;                                                      // s; 0: automatic
  double time_step_safety = default_time_step_safety(DashpotTiming::centred);  // x the limit, when automatic
  double skin_dmin = 0.1;                                                      // neighbour skin, x d_min
  double max_overlap_fraction = 0.25;
};

// Names of the container's walls; the platen, when present, replaces "lid".
inline constexpr const char* floor_wall = "floor";
inline constexpr const char* lid_wall = "lid";
inline constexpr const char* platen_wall = "platen";
inline constexpr const char* mould_wall = "mould";  // a cylinder's curved wall

// The closed container around the given particles: the box [0,lx] x [0,ly] of plane walls x-, x+,
// y-, y+, the cylinder's mould wall, or no side walls in a periodic cell; the floor at z = 0 and
// the lid at z = lz.
SpecimenState make_container_specimen(ParticleStore particles, const Container& box, const Material& material,
                                      const EngineSettings& engine);

// Applies the engine settings (skin, time step) to a specimen whose particles are set.
void apply_engine_settings(SpecimenState& specimen, const EngineSettings& engine);

Wall* find_wall(SpecimenState& specimen, const char* name);

}  // namespace drpack
