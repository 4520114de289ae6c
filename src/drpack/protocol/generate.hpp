#pragma once
// Paper 3.1 step (1): graded spheres placed at random without overlap in the container until the
// solid fraction reaches 1 - n_init. Largest first, so that placement does not stall.
#include <cstdint>

#include "drpack/analysis/grading.hpp"
#include "drpack/analysis/porosity.hpp"
#include "drpack/core/particles.hpp"

namespace drpack {

struct PlacementSettings {
  double initial_porosity = 0.8;
  std::uint64_t seed = 1;
  long max_attempts_per_sphere = 200000;
  long max_spheres = 20000000;  // a case needing more is refused up front (config)
};

// Random sequential addition jams near a solid fraction of 0.38 for equal spheres; drpack refuses
// targets above this margin instead of searching for ever.
inline constexpr double max_random_solid_fraction = 0.30;

ParticleStore place_spheres(const Grading& grading, const Container& box, double density,
                            const PlacementSettings& settings);

}  // namespace drpack
