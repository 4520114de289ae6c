#pragma once
// The automatic time step: the stability limit of central differences over the stiffest and
// lightest contact (normal, and tangential with the rotational inertia of both spheres),
// damping included, times a stated safety factor.
#include <cstdint>

#include "drpack/physics/contact_params.hpp"

namespace drpack {

// When a contact's dashpot acts: at the half-step velocity, as velocity Verlet (and LAMMPS)
// evaluates every dashpot, or at the full-step one, as drpack's engine does for wall contacts
// (physics/centred_dashpot.hpp).
enum class DashpotTiming : std::uint8_t { lagged, centred };

// The largest stable step for one contact of the given kind. For the tangential mode of a
// solid sphere (I = 2/5 m r^2) the effective mass is 2/7 of the translational one, so the
// same dashpot acts as a larger damping ratio on it. A lagged dashpot shortens the limit (omega
// dt <= 2 (sqrt(1 + zeta^2) - zeta)); a centred one does not (omega dt <= 2).
// Hertz-Mindlin's stiffness grows with the overlap; its limit is taken at the stiffness of an
// overlap of hertz_reference_overlap x R* (DEM practice keeps Hertzian overlaps below about 1 %;
// deeper ones shorten the stable step as delta^(-1/4)). Its dashpot acts as a damping ratio of
// sqrt(5/6) beta. r_eff: R* of the contact.
inline constexpr double hertz_reference_overlap = 0.01;
double contact_critical_time_step(const ContactParams& p, double effective_mass, double r_eff,
                                  DashpotTiming timing = DashpotTiming::lagged);

// The automatic step as a fraction of the single-contact limit above (the limit with lagged
// dashpots, the peers' limit). A settled bed is less stable than one contact: a light sphere held
// by several stiff contacts has a higher frequency than any one of them (docs/verification.md).
// - Lagged: 0.5. A sphere in a corner of two walls and the floor is stable below 0.536, and at
//   0.6-0.7 the smallest U153 spheres rang at the Nyquist frequency in a settled bed (net force
//   14-27 x their weight at zero velocity), which keeps a rest criterion from ever holding.
// - Centred wall dashpots: 0.8. The corner is then stable below 1.5; what limits the bed is the
//   pair contacts' modes, and in the settled U153 bed a small sphere rang from 1.0 on, not at 0.8.
double default_time_step_safety(DashpotTiming wall_dashpot);

}  // namespace drpack
