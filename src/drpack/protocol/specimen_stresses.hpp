#pragma once
// The state a specimen was prepared in, for the user's next simulation: its stress tensor from
// the contacts (Love-Weber), the fabric of its contact normals, the stresses on its walls and
// K0 = sigma_h / sigma_v. Compression is positive.
#include "drpack/analysis/porosity.hpp"
#include "drpack/engine/own_engine.hpp"

namespace drpack {

// A symmetric second-order tensor.
struct SymmetricTensor {
  double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
};

struct SpecimenStresses {
  // sigma = -(1/V) sum over contacts of branch (x) force on i, symmetrised; V is the box below
  // `top`. In equilibrium its zz part is the mean vertical stress over the height.
  SymmetricTensor stress;  // Pa
  SymmetricTensor fabric;  // (1/C) sum n (x) n over the C touching particle pairs (trace 1)
  std::size_t particle_contacts = 0;
  double vertical_wall_stress = 0;  // Pa: the platen's, or the floor's under a free surface
  double lateral_wall_stress = 0;   // Pa: the four side walls' mean over the specimen's height
  double k0 = 0;  // lateral / vertical wall stress; a periodic cell's (sxx + syy) / (2 szz) of `stress`
};

// `top`: the platen, or the bed's surface; the side walls' loaded area is their width times it.
SpecimenStresses measure_specimen_stresses(const SpecimenState& specimen, const Container& box, double top);

}  // namespace drpack
