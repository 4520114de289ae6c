#pragma once
// What a stage's samples, stop rule and progress lines read of its particles between advances:
// sums and one extreme over them (../shared/STYLE.md, "Observables are sums"). An engine whose
// particles are spread over MPI ranks (LAMMPS's) takes each part's sums where its particles are
// and adds them, instead of bringing every particle to one rank (Engine::measure); drpack's own
// engine takes them over the specimen's particles.
#include <cstddef>
#include <span>
#include <vector>

#include "drpack/analysis/packing_sums.hpp"
#include "drpack/core/periodic_cell.hpp"

namespace drpack {

struct SpecimenState;

struct StateMeasures {
  double kinetic_energy = 0.0;                // translational and rotational, J
  double translational_kinetic_energy = 0.0;  // J
  double unbalanced_force_ratio = 0.0;        // sum |f + m g| over sum m |g| (0 without gravity)
  double bed_height = 0.0;                    // the highest sphere top, m
  SphereMeasurement sphere;                   // as the request asks
  CoreMeasurement core;                       // as the request asks
};

// One part's particles: its own first (`owned` of them), then its ghosts (copies, near its own,
// of spheres that another part owns or of periodic images), which only supply contacts.
struct ParticlePart {
  std::span<const Vec3> position;  // owned, then ghosts
  std::span<const double> radius;  // owned, then ghosts
  std::size_t owned = 0;
  // Where contacts are found: the specimen's cell for a whole specimen (the minimum image), none
  // where the ghosts carry the images.
  PeriodicCell contact_cell;
  std::span<const Vec3> velocity, angular_velocity, force;  // the owned spheres'
  std::span<const double> mass, inv_inertia;
  // What the force lacks of the weight per mass: drpack's forces are the contacts' alone (then
  // gravity), LAMMPS's hold the weight already (then zero).
  Vec3 weight_missing;
  double gravity = 0.0;  // |g|
};

// The part's sums (energies, the unbalanced force, the weight, then the request's packing_sums)
// and its highest sphere top: what the parts add, and take the largest of, before they are finished.
struct PartSums {
  std::vector<double> sums;
  double top = 0.0;
};
PartSums part_sums(const ParticlePart& part, const PackingSumsRequest& request);
StateMeasures measures_from_sums(const PartSums& total, const PackingSumsRequest& request);

// Over the specimen's own particles.
StateMeasures measure_particles(const SpecimenState& specimen, const PackingSumsRequest& request);

}  // namespace drpack
